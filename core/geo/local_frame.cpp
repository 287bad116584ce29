#include "parkbot/geo/local_frame.hpp"

#include "parkbot/core/error.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <sstream>

namespace parkbot {

struct LocalFrame::Impl {
    GeographicLib::LocalCartesian lc;
};

bool isValidLatLon(double lat_deg, double lon_deg)
{
    return std::isfinite(lat_deg) && std::isfinite(lon_deg) && lat_deg >= -90.0 && lat_deg <= 90.0
        && lon_deg >= -180.0 && lon_deg <= 180.0;
}

LocalFrame::LocalFrame(GeoPoint origin)
    : origin_(origin)
{
    if (!isValidLatLon(origin.lat_deg, origin.lon_deg) || !std::isfinite(origin.height_m)) {
        std::ostringstream msg;
        msg.precision(10);
        msg << "local frame origin (" << origin.lat_deg << ", " << origin.lon_deg
            << ") is not a valid latitude/longitude in degrees";
        throw Error(msg.str());
    }
    impl_ = std::make_unique<Impl>(
        Impl{GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, origin.height_m)});
}

LocalFrame::LocalFrame(const LocalFrame& other)
    : origin_(other.origin_)
    , impl_(std::make_unique<Impl>(*other.impl_))
{
}

LocalFrame& LocalFrame::operator=(const LocalFrame& other)
{
    if (this != &other) {
        origin_ = other.origin_;
        impl_ = std::make_unique<Impl>(*other.impl_);
    }
    return *this;
}

LocalFrame::~LocalFrame() = default;

std::array<double, 3> LocalFrame::toLocal(GeoPoint p) const
{
    std::array<double, 3> enu{};
    impl_->lc.Forward(p.lat_deg, p.lon_deg, p.height_m, enu[0], enu[1], enu[2]);
    return enu;
}

GeoPoint LocalFrame::toGeo(double east_m, double north_m, double up_m) const
{
    GeoPoint g;
    impl_->lc.Reverse(east_m, north_m, up_m, g.lat_deg, g.lon_deg, g.height_m);
    return g;
}

Point2 LocalFrame::toLocal2(GeoPoint p) const
{
    auto enu = toLocal(p);
    return {enu[0], enu[1]};
}

GeoPoint LocalFrame::toGeo2(Point2 p) const
{
    // The tangent plane rises above the ellipsoid away from the origin; find the "up"
    // that puts the point back at the origin's height. Converges in 2-3 steps for any
    // field-sized distance (the correction is ~d^2 / 2R).
    double up = -(p.x * p.x + p.y * p.y) / (2.0 * 6371000.0);
    GeoPoint g = toGeo(p.x, p.y, up);
    for (int i = 0; i < 4 && std::abs(g.height_m - origin_.height_m) > 1e-9; ++i) {
        up -= g.height_m - origin_.height_m;
        g = toGeo(p.x, p.y, up);
    }
    g.height_m = origin_.height_m;
    return g;
}

double geodesicDistance_m(GeoPoint a, GeoPoint b)
{
    double s12 = 0.0;
    GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12);
    return s12;
}

} // namespace parkbot
