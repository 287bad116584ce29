#pragma once
// What the live-map tests share: a map origin, local metres to WGS84 on a map's frame, a
// hand-made coverage grid, and "is this pixel drawn" against the map's plain background.

#include "parkbot/geo/point.hpp"
#include "parkbot/planning/coverage_grid.hpp"
#include "parkbot/ui/map/map_frame.hpp"

#include <QColor>

#include <cstdlib>

namespace parkbot::test::livemap {

inline const GeoPoint kOrigin{48.137, 11.575, 520.0};
inline constexpr double kPi = 3.14159265358979323846;

inline GeoPoint geoAtLocal(const ui::map::MapFrame& f, double east_m, double north_m)
{
    return f.toGeo(ui::map::MapFrame::localToScene({east_m, north_m}));
}

/// A hand-made coverage grid: nx x ny free cells at 30 degrees (tests block some).
inline planning::CoverageGrid makeGrid(int nx, int ny)
{
    planning::CoverageGrid g;
    g.spec.cell_m = 0.3;
    g.spec.angle_rad = 30.0 * kPi / 180.0;
    g.u0_m = -2.0;
    g.v0_m = 1.0;
    g.nx = nx;
    g.ny = ny;
    g.cells.assign(static_cast<std::size_t>(nx * ny), planning::CellState::Free);
    return g;
}

/// The colour is far from the map's plain background.
inline bool drawn(QRgb c)
{
    const QColor bg(0xe8, 0xec, 0xe4);
    return std::abs(qRed(c) - bg.red()) + std::abs(qGreen(c) - bg.green()) + std::abs(qBlue(c) - bg.blue()) > 60;
}

} // namespace parkbot::test::livemap
