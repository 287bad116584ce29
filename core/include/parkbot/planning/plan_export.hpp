#pragma once
// Plans as files, shared by `parkbot plan` and the station (one writer, one format):
// the report as JSON (the keys of DESIGN.md §8 and the planner's other counters), the plan
// as GeoJSON, and the plan as a QGroundControl `.plan` waypoint mission for generic rovers.
// WGS84 through the field's frame; coordinates are written with the shortest text that
// reads back to the same double.

#include "parkbot/core_export.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <string>

namespace parkbot::planning {

/// The report as one JSON object (what `parkbot plan --json` prints): the §8 keys plus
/// length_ratio, guarantee_m, boundary_cells, reversals, reference_turns,
/// boustrophedon_turns, revisited_cells, redundant_moves, redundancy, estimated_time_s,
/// angle_deg, offset_m [u, v], cell_m, clearance_m, blocks, dominoes, singles, excursions,
/// diagonal_links, transit_links, pattern.
PARKBOT_CORE_EXPORT std::string planReportJson(const PlanReport& report);

/// A GeoJSON FeatureCollection: the path (LineString [lon, lat] of every waypoint; its
/// properties: the report, "role": "path", "field": the field's name), the start (Point,
/// "role": "start") and, with withCells, the covered and the unreachable cells (each a
/// MultiPolygon of cell squares, "role": "covered-cells" / "unreachable-cells").
PARKBOT_CORE_EXPORT std::string planGeoJson(const Field& field, const CoveragePlan& plan, bool withCells);
/// planGeoJson written atomically (temporary file + rename); throws parkbot::Error naming
/// the file when it cannot be written.
PARKBOT_CORE_EXPORT void writePlanGeoJson(const std::string& path, const Field& field, const CoveragePlan& plan,
                                          bool withCells);

/// What a QGroundControl mission needs beyond the plan.
struct QgcPlanOptions {
    double altitude_m = 0.0;   ///< waypoint altitude relative to home (frame 3), metres; 0 for a ground rover
    double cruiseSpeed_mps = 0.5; ///< the mission's cruise speed, m/s
    int firmwareType = 3;      ///< MAV_AUTOPILOT: 3 ArduPilot (Rover), 12 PX4, 0 generic
};

/// The plan as a QGroundControl plan file (fileType "Plan", version 1): mission version 2
/// with one SimpleItem MAV_CMD_NAV_WAYPOINT (16) per waypoint, params
/// [0, 0, 0, null, lat, lon, alt], frame 3 (MAV_FRAME_GLOBAL_RELATIVE_ALT), vehicleType 10
/// (MAV_TYPE_GROUND_ROVER), plannedHomePosition at the plan's start [lat, lon, the field
/// origin's height]; geoFence version 2 with the boundary as the inclusion polygon and each
/// obstacle as an exclusion polygon ([lat, lon] vertices, not repeated at the end);
/// rallyPoints empty.
PARKBOT_CORE_EXPORT std::string qgcPlanJson(const Field& field, const CoveragePlan& plan, const QgcPlanOptions& options);
/// qgcPlanJson written atomically; throws parkbot::Error naming the file on failure.
PARKBOT_CORE_EXPORT void writeQgcPlan(const std::string& path, const Field& field, const CoveragePlan& plan,
                                      const QgcPlanOptions& options);

} // namespace parkbot::planning
