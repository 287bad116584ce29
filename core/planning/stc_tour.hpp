#pragma once
// Internal: the spanning-tree coverage tour over a rasterised grid (see docs/planning.md).
//
// 1. Units: complete 2x2 blocks on the block lattice (the parity with most blocks),
//    then dominoes (two free cells) matched among the leftover cells of partial blocks,
//    then single cells. Each block or domino is a small closed cycle of cells.
// 2. A spanning forest over units whose facing sides are parallel cell edges; merging
//    two cycles across such a side (swap the two parallel edges for the two cross edges)
//    keeps one cycle, so each tree becomes one Hamiltonian cycle of its cells. That is
//    STC (Gabriely & Rimon) when every unit is a block; dominoes let lanes run into
//    partial blocks instead of dropping them. Scan-STC links the units along the lanes,
//    then joins the lanes' cycles across any facing edges (also offset by one cell:
//    diagonal moves) where that adds the fewest turns (stc_merge.cpp).
// 3. Trees and singles are then linked by a breadth-first search over free cells: every
//    cell 4-connected to the start is reached; each link is an excursion out and back.
//    When that search runs dry, a diagonal move between two cells that only share a
//    corner (both cells beside the corner blocked) joins what lies beyond, if the
//    caller's geometric test says the swept square stays in free space; failing that, a
//    transit path off the cell grid (transit.hpp) through free space.

#include "parkbot/planning/coverage_grid.hpp"
#include "transit.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace parkbot::planning::detail {

enum class TreePattern { Scan, Spiral };

struct TourStats {
    std::size_t blocks = 0;    ///< complete 2x2 units
    std::size_t dominoes = 0;  ///< two-cell units
    std::size_t singles = 0;   ///< one-cell units (each costs an excursion)
    std::size_t components = 0; ///< unit trees and singles reached from the start
    std::size_t excursions = 0; ///< out-and-back links between trees / singles
    std::size_t diagonal_links = 0; ///< of those, made by a diagonal move
    std::size_t transit_links = 0;  ///< of those, made by a transit path off the cell grid
};

/// Whether the detection zone square may move diagonally between two free cells (grid
/// indices j * nx + i) that share a corner: the swept square stays in free space.
using DiagonalTest = std::function<bool(std::int32_t fromCell, std::int32_t toCell)>;
/// A transit path from a cell isTarget accepts to one of the pocket's cells, or none.
using TransitSearch = std::function<std::optional<TransitPath>(const std::vector<std::int32_t>& pocket,
                                                               const std::function<bool(std::int32_t)>& isTarget)>;

/// The tour: grid indices (>= 0) and transit points (-1 - k for transitUv[k], grid frame).
struct Tour {
    std::vector<std::int32_t> steps;
    std::vector<Point2> transitUv;
};

/// The closed tour from startCell (a free grid index j * nx + i) through every free cell
/// 4-connected to it, or joined by a diagonal move diagonalOk allows or a transit path;
/// consecutive grid entries are 8-neighbours and the last equals the first. Cells it
/// visits are marked Covered in grid.
/// checkpoint (optional) is called between stages with the fraction done (0..1) and may
/// throw to abandon the tour.
Tour buildTour(CoverageGrid& grid, TreePattern pattern, std::int32_t startCell, const DiagonalTest& diagonalOk,
               const TransitSearch& transit, TourStats& stats, const std::function<void(double)>& checkpoint = {});

} // namespace parkbot::planning::detail
