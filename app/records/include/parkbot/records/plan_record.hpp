#pragma once
// The plan a trial runs, as the records keep it (plans table, schema v3): the planner
// parameters, the path and the planner's report as JSON, and the plan digest. Recorded by the
// station and `parkbot trial` at a trial's start (TrialStore::planFor), so a trial names the
// exact plan it ran.

#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <cstdint>
#include <string>

namespace parkbot::records {

struct PlanRecord {
    std::int64_t fieldVersionId = 0; ///< field_versions.id, 0 none
    std::string parametersJson;      ///< {"cell_m","pattern","auto_angle","angle_deg","offset_u_m","offset_v_m","clearance_m"}
    std::string pathGeoJson;         ///< planning::planGeoJson without cells (WGS84)
    std::string metricsJson;         ///< planning::planReportJson
    std::string digest;              ///< the planner's digest
};

/// The record of plan (planned on field with params); fieldVersionId as given.
PlanRecord planRecordFor(const Field& field, const planning::CoveragePlan& plan, const planning::PlannerParams& params,
                         std::int64_t fieldVersionId);

} // namespace parkbot::records
