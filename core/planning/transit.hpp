#pragma once
// Internal: transit between parts of free space that no cell-to-cell move joins (a neck
// narrower than a cell on this grid, a slanted passage). The detection zone square moves
// on a finer lattice of positions (steps of cell / kTransitSteps along the grid axes);
// a position is allowed when the whole square lies in free space, so every axis step
// (the union of two overlapping squares) does too; diagonal steps are checked for the
// two small triangles they sweep besides. Breadth-first: fewest lattice steps.

#include "parkbot/planning/coverage_grid.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace parkbot::planning::detail {

inline constexpr int kTransitSteps = 4;      ///< lattice steps per cell side
inline constexpr int kTransitMargin_cells = 12; ///< search window around the pocket, cells

struct TransitPath {
    std::int32_t fromCell = -1; ///< grid index of the reached cell (a target)
    std::int32_t toCell = -1;   ///< grid index of the pocket cell the path ends at
    std::vector<Point2> uv;     ///< square centres strictly between them, grid frame metres, from -> to
};

/// Searches a path from any pocket cell to the nearest cell isTarget accepts, within a
/// window of kTransitMargin_cells around the pocket. region: the free space (local ENU
/// metres) the grid was rasterised from; pocket: grid indices (j * nx + i).
std::optional<TransitPath> findTransit(const PolygonSet& region, const CoverageGrid& grid,
                                       const std::vector<std::int32_t>& pocket,
                                       const std::function<bool(std::int32_t gridCell)>& isTarget);

} // namespace parkbot::planning::detail
