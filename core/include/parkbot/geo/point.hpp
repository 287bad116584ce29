#pragma once
// Basic coordinate types. Conventions used in the whole project:
//  - Geographic: WGS84 latitude/longitude in degrees (north/east positive), height in
//    metres above the ellipsoid.
//  - Local: ENU metres from a field origin (x = east, y = north, z = up).
//  - Angles in the local frame: yaw_rad counter-clockwise from east (math convention),
//    in (-pi, pi]. Where a "heading" (clockwise from north) is needed, e.g. MAVLink,
//    the name says so: heading_deg / heading_rad.

#include "parkbot/core_export.hpp"

#include <cmath>

namespace parkbot {

/// A WGS84 position.
struct GeoPoint {
    double lat_deg = 0.0;  ///< latitude, degrees, [-90, 90]
    double lon_deg = 0.0;  ///< longitude, degrees, [-180, 180]
    double height_m = 0.0; ///< height above the WGS84 ellipsoid, metres
};

/// A point (or vector) in a local ENU frame, metres. x east, y north.
struct Point2 {
    double x = 0.0; ///< east, metres
    double y = 0.0; ///< north, metres

    friend Point2 operator+(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
    friend Point2 operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
    friend Point2 operator*(double s, Point2 a) { return {s * a.x, s * a.y}; }
    friend bool operator==(Point2 a, Point2 b) { return a.x == b.x && a.y == b.y; }
};

inline double dot(Point2 a, Point2 b) { return a.x * b.x + a.y * b.y; }
/// z component of the 3-D cross product: > 0 when b is counter-clockwise of a.
inline double cross(Point2 a, Point2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Point2 a) { return std::hypot(a.x, a.y); }
/// Distance between two local points, metres.
inline double distance_m(Point2 a, Point2 b) { return norm(b - a); }
/// Direction from a to b, radians counter-clockwise from east, (-pi, pi].
inline double bearingCcwFromEast_rad(Point2 a, Point2 b) { return std::atan2(b.y - a.y, b.x - a.x); }
/// Direction from a to b as a compass heading, radians clockwise from north, [0, 2 pi).
PARKBOT_CORE_EXPORT double headingCwFromNorth_rad(Point2 a, Point2 b);
/// Wraps an angle to (-pi, pi].
PARKBOT_CORE_EXPORT double wrapAngle_rad(double angle_rad);

} // namespace parkbot
