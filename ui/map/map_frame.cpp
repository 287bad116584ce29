#include "parkbot/ui/map/map_frame.hpp"

#include <cmath>

namespace parkbot::ui::map {

MapFrame::MapFrame(GeoPoint origin)
    : frame_(origin)
{
}

QPointF MapFrame::toScene(GeoPoint p) const
{
    const Point2 enu = frame_.toLocal2(p);
    return {enu.x, -enu.y};
}

GeoPoint MapFrame::toGeo(QPointF scene) const
{
    return frame_.toGeo2(sceneToLocal(scene));
}

bool MapFrame::sameOrigin(const LocalFrame& other) const
{
    const GeoPoint a = frame_.origin();
    const GeoPoint b = other.origin();
    return std::abs(a.lat_deg - b.lat_deg) < 1e-9 && std::abs(a.lon_deg - b.lon_deg) < 1e-9 &&
           std::abs(a.height_m - b.height_m) < 1e-3;
}

QPointF MapFrame::toScene(const LocalFrame& from, Point2 p) const
{
    if (sameOrigin(from))
        return localToScene(p);
    return toScene(from.toGeo2(p));
}

Point2 MapFrame::toLocal(const LocalFrame& to, QPointF scene) const
{
    if (sameOrigin(to))
        return sceneToLocal(scene);
    return to.toLocal2(toGeo(scene));
}

} // namespace parkbot::ui::map
