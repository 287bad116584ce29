#pragma once
// The coverage planner: a field in, a closed path of waypoints that sweeps the robot's
// detection zone over every reachable free cell, and its report (DESIGN.md §8).
// Deterministic: the same field and parameters give the same waypoints and digest on
// every machine that runs this library (station and robot).

#include "parkbot/core/error.hpp"
#include "parkbot/core_export.hpp"
#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_grid.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace parkbot::planning {

enum class Pattern {
    Scan,   ///< Scan-STC: the spanning tree prefers links along the lanes (straight lanes, few turns)
    Spiral, ///< Spiral-STC: equal weights, depth-first right/straight/left as in Gabriely & Rimon
};
PARKBOT_CORE_EXPORT const char* patternName(Pattern p);
/// "scan" or "spiral"; throws parkbot::Error otherwise.
PARKBOT_CORE_EXPORT Pattern patternFromName(const std::string& name);

/// Half the robot's body width minus half the detection zone, metres: a 0.5 m wide robot
/// whose 0.3 m detection zone is centred on its axis keeps its body 0.1 m further in.
inline constexpr double kDefaultClearance_m = 0.10;
/// Grids larger than this (cells over the bounding box) are refused.
inline constexpr double kMaxGridCells = 50e6;
/// Cells this small or smaller are refused (metres).
inline constexpr double kMinCell_m = 0.05;

struct PlannerParams {
    double cell_m = 0.3;            ///< cell side = detection zone side, metres (> kMinCell_m)
    Pattern pattern = Pattern::Scan;
    bool autoAngle = false;         ///< try the boundary's edge directions, a sweep and offsets
    double angle_deg = 0.0;         ///< lane direction, degrees counter-clockwise from east
    double offsetU_m = 0.0;         ///< grid line offset along the lanes, metres
    double offsetV_m = 0.0;         ///< grid line offset across the lanes, metres
    double clearance_m = kDefaultClearance_m; ///< extra distance to boundary and obstacles, metres (>= 0)
    std::optional<Point2> start;    ///< robot position, local ENU metres; default: the free cell nearest
                                    ///< the first boundary vertex in the largest connected part
    double speed_mps = 0.5;         ///< driving speed for the time estimate, m/s
    double turnTime_s = 3.0;        ///< time per turn (90 or 180 degrees) for the estimate, s
    double maxCells = kMaxGridCells;
    /// Optional: called from the planning thread between stages and inside the long loops
    /// (at least every ~50 ms of work at 50 ha) with the fraction done, 0..1 (monotonic).
    /// Returning false cancels: planCoverage then throws PlanCancelled. Never changes the plan.
    std::function<bool(double fraction)> progress;
};

/// Thrown by planCoverage when PlannerParams::progress returned false.
class PARKBOT_CORE_EXPORT PlanCancelled : public Error {
public:
    PlanCancelled();
};

struct PlanReport {
    std::size_t free_cells = 0;        ///< cells whose square fits in free space
    std::size_t covered_cells = 0;     ///< free cells on the path
    std::size_t unreachable_cells = 0; ///< free cells not 4-connected to the start
    double coverage = 0.0;             ///< covered / free cells
    double area_coverage = 0.0;        ///< swept area / field area (boundary minus obstacles)
    double length_m = 0.0;             ///< path length, metres
    double lower_bound_m = 0.0;        ///< free cells x cell size, metres
    double guarantee_m = 0.0;          ///< Full Spiral STC's bound: (free + boundary cells) x cell, metres
    std::size_t boundary_cells = 0;    ///< free cells with a blocked 8-neighbour
    std::size_t turns = 0;             ///< heading changes (90 and 180 degrees; 45/135 at diagonal links)
    std::size_t reversals = 0;         ///< of those, 180 degree turns
    std::size_t reference_turns = 0;   ///< boustrophedon row runs on the same grid: 2 (runs - 1)
    std::size_t boustrophedon_turns = 0; ///< turns of a real boustrophedon walk over the covered cells
                                         ///< (4-connected moves between row runs; boustrophedon_walk.hpp)
    std::size_t invalid_segments = 0;  ///< from the independent checker (checkPath)
    std::size_t waypoints = 0;
    std::size_t revisited_cells = 0;   ///< covered cells passed more than once
    std::size_t redundant_moves = 0;   ///< moves beyond one per covered cell
    double estimated_time_s = 0.0;     ///< length / speed + turns x turn time
    double plan_ms = 0.0;              ///< wall time of planning (grid, tree, path), ms
    double angle_deg = 0.0;            ///< lane direction used, degrees CCW from east
    double offsetU_m = 0.0;
    double offsetV_m = 0.0;
    double cell_m = 0.0;
    double clearance_m = 0.0;
    Pattern pattern = Pattern::Scan;
    std::size_t blocks = 0, dominoes = 0, singles = 0, excursions = 0; ///< tour structure
    std::size_t diagonal_links = 0;    ///< excursions made by a diagonal move (cells sharing a corner)
    std::size_t transit_links = 0;     ///< excursions made by a transit path off the cell grid
    std::string digest;                ///< planDigest(waypoints_local)
};

struct CoveragePlan {
    PlanReport report;
    CoverageGrid grid;                 ///< cell states after planning (Covered / Free = unreachable)
    PolygonSet freeRegion;             ///< field minus clearance, local ENU metres
    Point2 start;                      ///< the start cell's centre, local ENU metres
    std::vector<Point2> waypoints_local; ///< closed: last == first
    std::vector<GeoPoint> waypoints_geo;
};

/// Plans the coverage of the field. Throws parkbot::Error (message says what and where)
/// for: cell <= kMinCell_m, clearance < 0, a grid over maxCells (with the estimate and the
/// smallest cell size that fits), a start outside the field, a free area smaller than one
/// 2x2 block; PlanCancelled when params.progress asked to stop.
PARKBOT_CORE_EXPORT CoveragePlan planCoverage(const Field& field, const PlannerParams& params);

/// Stable hash of waypoints: FNV-1a 64 over the count and each coordinate rounded to 1 mm
/// (as little-endian int64), as 16 lower-case hex digits.
PARKBOT_CORE_EXPORT std::string planDigest(const std::vector<Point2>& waypoints_local);

} // namespace parkbot::planning
