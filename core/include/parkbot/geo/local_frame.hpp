#pragma once
// WGS84 <-> local ENU metres around a field origin, on GeographicLib's LocalCartesian.
//
// The 2-D functions (toLocal2 / toGeo2) work on the horizontal plane of the field:
// toGeo2 puts the point back on the origin's height above the ellipsoid (not on the
// tangent plane), so toLocal2(toGeo2(p)) == p to well below a millimetre.

#include "parkbot/core_export.hpp"
#include "parkbot/geo/point.hpp"

#include <array>
#include <memory>

namespace parkbot {

class PARKBOT_CORE_EXPORT LocalFrame {
public:
    /// origin: latitude in [-90, 90] degrees, longitude in [-180, 180] degrees. Throws
    /// parkbot::Error when outside those ranges or not finite.
    explicit LocalFrame(GeoPoint origin);
    LocalFrame(const LocalFrame& other);
    LocalFrame& operator=(const LocalFrame& other);
    ~LocalFrame();

    GeoPoint origin() const { return origin_; }

    /// ENU metres (east, north, up) of a geographic point.
    std::array<double, 3> toLocal(GeoPoint p) const;
    /// Geographic point of ENU metres (east, north, up).
    GeoPoint toGeo(double east_m, double north_m, double up_m) const;

    /// Horizontal ENU position (east, north) of a geographic point, metres.
    Point2 toLocal2(GeoPoint p) const;
    /// Geographic point at horizontal ENU position p and the origin's ellipsoid height.
    GeoPoint toGeo2(Point2 p) const;

private:
    GeoPoint origin_;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Geodesic distance between two WGS84 points on the ellipsoid, metres.
PARKBOT_CORE_EXPORT double geodesicDistance_m(GeoPoint a, GeoPoint b);
/// True when lat in [-90, 90] and lon in [-180, 180], both finite.
PARKBOT_CORE_EXPORT bool isValidLatLon(double lat_deg, double lon_deg);

} // namespace parkbot
