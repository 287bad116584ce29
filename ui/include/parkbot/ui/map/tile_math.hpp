#pragma once
// Web Mercator (EPSG:3857) slippy-map tile arithmetic, XYZ scheme (y = 0 at the north edge).
// MBTiles stores TMS rows: tmsRow = 2^z - 1 - y.

#include "parkbot/geo/point.hpp"

#include <QHashFunctions>

namespace parkbot::ui::map {

struct TileId {
    int z = 0; ///< zoom level, 0..24
    int x = 0; ///< column, 0 .. 2^z - 1, from longitude -180
    int y = 0; ///< row, 0 .. 2^z - 1, from the north edge (XYZ)
    friend bool operator==(TileId a, TileId b) { return a.z == b.z && a.x == b.x && a.y == b.y; }
};

inline size_t qHash(TileId t, size_t seed = 0) noexcept
{
    return ::qHash((quint64(t.z) << 48) ^ (quint64(t.x) << 24) ^ quint64(t.y), seed);
}

/// Latitude limit of Web Mercator, degrees.
inline constexpr double kMaxMercatorLat_deg = 85.0511287798066;

/// Fractional tile coordinates of a WGS84 point at zoom z (x from the west, y from the north).
void tileCoordinates(GeoPoint p, int z, double& x, double& y);
/// WGS84 position of the tile corner (x, y) at zoom z (fractional allowed; x, y from the NW).
GeoPoint tileCorner(int z, double x, double y);
/// TMS row of an XYZ row: 2^z - 1 - y.
inline int tmsRow(int z, int y) { return (1 << z) - 1 - y; }
/// Ground metres per pixel of a 256-px tile at zoom z and latitude lat.
double tileMetresPerPixel(int z, double lat_deg);
/// The zoom level whose tiles best match a view of pixelsPerMetre ground px/m at lat
/// (tiles shown at 1x to 2x their native size), clamped to [minZoom, maxZoom].
int zoomForScale(double pixelsPerMetre, double lat_deg, int minZoom, int maxZoom);

} // namespace parkbot::ui::map
