#pragma once
// The coverage grid: square cells of size cell_m laid over a field at an angle.
//
// Grid frame: u along the lanes, v across them. A local ENU point p (metres) maps to
//   u =  cos(angle) * p.x + sin(angle) * p.y,   v = -sin(angle) * p.x + cos(angle) * p.y
// with angle_rad counter-clockwise from east. Cell (i, j) covers
//   u in [u0_m + i * cell_m, u0_m + (i + 1) * cell_m], v in [v0_m + j * cell_m, ...].
// Cells are stored row-major (index j * nx + i).

#include "parkbot/core_export.hpp"
#include "parkbot/geo/polygon_ops.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace parkbot::planning {

/// Where the grid lies: cell size, lane direction and the grid lines' offset.
struct GridSpec {
    double cell_m = 0.3;    ///< cell side, metres (> 0)
    double angle_rad = 0.0; ///< lane direction, radians counter-clockwise from east
    double offsetU_m = 0.0; ///< grid lines at u = offsetU_m + k * cell_m (metres, any value)
    double offsetV_m = 0.0; ///< grid lines at v = offsetV_m + k * cell_m
};

/// State of one cell.
enum class CellState : std::uint8_t {
    Blocked = 0,  ///< the detection zone square does not fit in free space
    Free = 1,     ///< free, not (yet) covered
    Covered = 2,  ///< free and on the path
};

struct PARKBOT_CORE_EXPORT CoverageGrid {
    GridSpec spec;
    double u0_m = 0.0; ///< u of the grid's lower-left corner, metres
    double v0_m = 0.0; ///< v of the grid's lower-left corner, metres
    int nx = 0;        ///< cells along u
    int ny = 0;        ///< cells along v
    std::vector<CellState> cells; ///< nx * ny, row-major

    bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny; }
    CellState at(int i, int j) const { return cells[static_cast<std::size_t>(j) * nx + i]; }
    bool isFree(int i, int j) const { return inside(i, j) && at(i, j) != CellState::Blocked; }
    std::size_t freeCount() const;

    /// Local ENU (metres) -> grid frame (u, v) in metres, and back.
    Point2 toGridFrame(Point2 local) const;
    Point2 toLocal(Point2 uv) const;
    /// Centre of cell (i, j) in local ENU metres.
    Point2 cellCentre(int i, int j) const;
    /// The cell containing a local point (may be outside the grid: check inside()).
    void cellOf(Point2 local, int& i, int& j) const;
};

/// Number of cells a grid over the region's bounding box would have (nx * ny),
/// computed without allocating, so huge requests can be refused first.
PARKBOT_CORE_EXPORT double estimateGridCells(const PolygonSet& region, const GridSpec& spec);

/// Marks every cell whose whole square lies inside the region (outer rings minus holes)
/// as Free. Scanline rasterisation: per row of cells, the region's inside intervals on
/// the row's centre line minus the u-extent of every edge piece inside the row strip;
/// O(cells + edges x rows they span). Squares touching the region's edge within 1 um
/// count as inside. Throws parkbot::Error when the grid would exceed maxCells.
PARKBOT_CORE_EXPORT CoverageGrid rasterise(const PolygonSet& region, const GridSpec& spec, double maxCells);

} // namespace parkbot::planning
