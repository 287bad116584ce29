#include "parkbot/field/field.hpp"

namespace parkbot {

Field::Field(std::string name, LocalFrame frame, Ring boundary, std::vector<Obstacle> obstacles)
    : name_(std::move(name))
    , frame_(std::move(frame))
    , boundary_(std::move(boundary))
    , obstacles_(std::move(obstacles))
{
}

double Field::boundaryArea_m2() const { return std::abs(signedArea_m2(boundary_)); }

double Field::area_m2() const
{
    double a = boundaryArea_m2();
    for (const Obstacle& o : obstacles_)
        a -= std::abs(signedArea_m2(o.ring));
    return a;
}

PolygonWithHoles Field::polygon() const
{
    PolygonWithHoles p;
    p.outer = boundary_;
    for (const Obstacle& o : obstacles_)
        p.holes.push_back(o.ring);
    return p;
}

std::vector<GeoPoint> Field::toGeo(const Ring& ring) const
{
    std::vector<GeoPoint> out;
    out.reserve(ring.size());
    for (Point2 p : ring)
        out.push_back(frame_.toGeo2(p));
    return out;
}

} // namespace parkbot
