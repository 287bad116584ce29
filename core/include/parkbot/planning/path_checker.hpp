#pragma once
// An independent check of a coverage path: it knows nothing of the planner's grid or
// tree. It rebuilds free space from the field (boundary shrunk and obstacles grown by
// the clearance) and sweeps the detection zone square along every segment.

#include "parkbot/core_export.hpp"
#include "parkbot/field/field.hpp"

#include <cstddef>
#include <vector>

namespace parkbot::planning {

struct PathCheck {
    std::size_t segments = 0;
    std::size_t invalid_segments = 0; ///< segments whose swept square leaves free space
    std::size_t distinct_cells = 0;   ///< distinct lattice positions passed (if counted), see checkPath
    double length_m = 0.0;
};

/// cell_m: side of the detection zone square, metres; angle_rad: its orientation (the
/// grid's lane direction, CCW from east). A segment is valid when the square, moved
/// along it, stays inside free space (touching within 10 um allowed). countCells also
/// counts the distinct positions the square passes on the lattice of cell_m steps (along
/// angle_rad and across) through the first waypoint (costs memory).
PARKBOT_CORE_EXPORT PathCheck checkPath(const Field& field, double clearance_m, double cell_m, double angle_rad,
                                        const std::vector<Point2>& waypoints_local, bool countCells = false);

} // namespace parkbot::planning
