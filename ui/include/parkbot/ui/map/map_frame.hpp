#pragma once
// The map's coordinate frame. The scene of MapView is a local tangent plane around the
// map's origin: scene x = east metres, scene y = -north metres (y grows downwards on the
// screen, so north is up), from GeographicLib's LocalCartesian at the origin. Field
// geometry (already in ENU metres) is drawn exactly in it; Web Mercator tiles are placed by
// their four corners (tile_math.hpp), which within a park differs from a pure Web Mercator
// view by far less than a pixel.
//
// Why not scene = Web Mercator metres: QGraphicsView's scroll bars are ints, and at the
// closest zoom (a 0.3 m cell at 40 px, ~133 px/m) the world would be 5e9 px wide.

#include "parkbot/geo/local_frame.hpp"
#include "parkbot/geo/point.hpp"

#include <QPointF>

namespace parkbot::ui::map {

class MapFrame {
public:
    explicit MapFrame(GeoPoint origin = {});

    const LocalFrame& local() const { return frame_; }
    GeoPoint origin() const { return frame_.origin(); }

    /// Scene position (east m, -north m) of a WGS84 point.
    QPointF toScene(GeoPoint p) const;
    /// WGS84 point of a scene position (at the origin's ellipsoid height).
    GeoPoint toGeo(QPointF scene) const;
    /// Scene position of a point given in ENU metres of another frame. Exact (through
    /// WGS84) unless the frames share the origin, when it is just (x, -y).
    QPointF toScene(const LocalFrame& from, Point2 p) const;
    /// ENU metres of this map's frame for a scene position.
    static Point2 sceneToLocal(QPointF scene) { return {scene.x(), -scene.y()}; }
    static QPointF localToScene(Point2 p) { return {p.x, -p.y}; }
    /// ENU metres in frame `to` of a scene position.
    Point2 toLocal(const LocalFrame& to, QPointF scene) const;
    /// True when the other frame has the same origin (to 1e-9 degrees and 1 mm).
    bool sameOrigin(const LocalFrame& other) const;

private:
    LocalFrame frame_;
};

} // namespace parkbot::ui::map
