#pragma once
// Internal: a second, honest reference for the tour's turns, computed from the covered
// cells alone (nothing of the planner's units, trees or tour): the turns of a real
// boustrophedon walked on the same grid with 4-connected moves.

#include "parkbot/planning/coverage_grid.hpp"

#include <functional>

#include <cstddef>

namespace parkbot::planning::detail {

/// Row runs (maximal runs of Covered cells along the lanes) are each driven once, end to
/// end. The walk starts at the west end of the first run (lowest row, westmost) and, from
/// the end of each run, goes to the nearest end of a run not driven yet along a shortest
/// 4-connected path over covered cells, with the fewest turns among the shortest paths
/// (ties: the first found), then drives that run to its other end. Returns every heading
/// change (a 180 degree reversal counts once, as in PlanReport::turns). The walk is open
/// (no way back to the start, which favours it against the closed tour); a part that no
/// 4-connected path reaches (joined by a diagonal or transit move) is started afresh from
/// its first run without counting the move there.
/// poll (optional) is called now and then and may throw to abandon the walk (cancel).
std::size_t boustrophedonTurns(const CoverageGrid& grid, const std::function<void()>& poll = {});

} // namespace parkbot::planning::detail
