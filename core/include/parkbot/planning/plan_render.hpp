#pragma once
// Pictures of plans (OpenCV, no GUI): field, obstacles, covered and unreachable cells,
// the path and its start, north up.

#include "parkbot/core_export.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <string>

namespace parkbot::planning {

/// Writes a PNG of at most maxSide_px pixels on its longer side. Throws parkbot::Error
/// when the file cannot be written.
PARKBOT_CORE_EXPORT void renderPlanPng(const Field& field, const CoveragePlan& plan, const std::string& path,
                                       int maxSide_px = 1400);

} // namespace parkbot::planning
