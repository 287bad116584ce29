#include "parkbot/safety/geofence.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace parkbot::safety {

namespace {

double segmentDistance_m(Point2 p, Point2 a, Point2 b)
{
    const Point2 d = b - a;
    const double len2 = dot(d, d);
    const double t = len2 > 0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    return distance_m(p, a + t * d);
}

double ringDistance_m(const Ring& ring, Point2 p)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ring.size(); ++i)
        best = std::min(best, segmentDistance_m(p, ring[i], ring[(i + 1) % ring.size()]));
    return best;
}

} // namespace

Geofence::Geofence(const Field& field, const GeofenceParameters& parameters)
    : p_(parameters)
{
    if (!(p_.bodyHalfWidth_m > 0.0) || !(p_.tolerance_m >= 0.0) || !(p_.decel_mps2 > 0.0) || !(p_.reaction_s >= 0.0) ||
        !(p_.minLookAhead_m >= 0.0) || !(p_.eitherWayBelow_mps >= 0.0) || !(p_.uncertaintySigmas >= 0.0))
        throw Error("geofence: body half-width and deceleration must be positive, tolerance, reaction time, "
                    "least look-ahead, both-ways speed and uncertainty sigmas >= 0");
    const double shrink_m = std::max(0.0, p_.bodyHalfWidth_m - p_.tolerance_m);
    allowed_ = shrink_m > 0 ? offsetOf({field.polygon()}, -shrink_m) : PolygonSet{field.polygon()};
    if (allowed_.empty())
        throw Error("geofence: field '" + field.name() + "' leaves no room for a robot " +
                    std::to_string(2 * p_.bodyHalfWidth_m) + " m wide");
}

double Geofence::clearanceOf(Point2 p) const
{
    bool inside = false;
    double edge = std::numeric_limits<double>::infinity();
    for (const PolygonWithHoles& poly : allowed_) {
        edge = std::min(edge, ringDistance_m(poly.outer, p));
        bool here = containsPoint(poly.outer, p);
        for (const Ring& hole : poly.holes) {
            edge = std::min(edge, ringDistance_m(hole, p));
            if (here && containsPoint(hole, p))
                here = false;
        }
        inside = inside || here;
    }
    return inside ? edge : -edge;
}

GeofenceCheck Geofence::check(Point2 position_m, double yaw_rad, double speed_mps, double positionSigma_m) const
{
    GeofenceCheck c;
    const double v = std::abs(speed_mps);
    c.stoppingDistance_m = v * p_.reaction_s + v * v / (2.0 * p_.decel_mps2);
    if (v > 0.0)
        c.stoppingDistance_m = std::max(c.stoppingDistance_m, p_.minLookAhead_m);
    const double direction = speed_mps < 0 ? -1.0 : 1.0;
    const Point2 heading{std::cos(yaw_rad), std::sin(yaw_rad)};
    c.stopPoint_m = position_m + (direction * c.stoppingDistance_m) * heading;
    c.clearance_m = clearanceOf(c.stopPoint_m);
    if (v > 0.0 && v < p_.eitherWayBelow_mps) {
        // Creeping: the sign of an estimated speed this small says little about where the robot
        // goes next (the estimate flickers around 0 at rest), so both ways must be clear.
        const Point2 back = position_m - (direction * c.stoppingDistance_m) * heading;
        const double clearanceBack = clearanceOf(back);
        if (clearanceBack < c.clearance_m) {
            c.clearance_m = clearanceBack;
            c.stopPoint_m = back;
        }
    }
    c.breach = c.clearance_m < p_.uncertaintySigmas * std::max(positionSigma_m, 0.0);
    return c;
}

} // namespace parkbot::safety
