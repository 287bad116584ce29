#include "parkbot/ui/map/tile_math.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace parkbot::ui::map {

namespace {
constexpr double kEquatorCircumference_m = 2.0 * std::numbers::pi * 6378137.0;
}

void tileCoordinates(GeoPoint p, int z, double& x, double& y)
{
    const double n = std::ldexp(1.0, z);
    const double lat = std::clamp(p.lat_deg, -kMaxMercatorLat_deg, kMaxMercatorLat_deg) * std::numbers::pi / 180.0;
    x = (p.lon_deg + 180.0) / 360.0 * n;
    y = (1.0 - std::asinh(std::tan(lat)) / std::numbers::pi) / 2.0 * n;
}

GeoPoint tileCorner(int z, double x, double y)
{
    const double n = std::ldexp(1.0, z);
    GeoPoint g;
    g.lon_deg = x / n * 360.0 - 180.0;
    g.lat_deg = std::atan(std::sinh(std::numbers::pi * (1.0 - 2.0 * y / n))) * 180.0 / std::numbers::pi;
    return g;
}

double tileMetresPerPixel(int z, double lat_deg)
{
    return kEquatorCircumference_m * std::cos(lat_deg * std::numbers::pi / 180.0) / (256.0 * std::ldexp(1.0, z));
}

int zoomForScale(double pixelsPerMetre, double lat_deg, int minZoom, int maxZoom)
{
    // Native resolution at zoom z: 1 / tileMetresPerPixel(z) px/m. Pick the lowest z whose
    // native px/m is at least half the view's (so tiles are drawn at most 2x enlarged).
    const double m0 = tileMetresPerPixel(0, lat_deg);
    const double z = std::log2(std::max(pixelsPerMetre, 1e-12) * m0 / 2.0);
    return std::clamp(static_cast<int>(std::ceil(z)), minZoom, maxZoom);
}

} // namespace parkbot::ui::map
