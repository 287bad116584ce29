#pragma once
// The coverage planner's parameters as MAVLink parameters (PARAM_SET / PARAM_VALUE, float32):
// the station sets them on the robot before it sends the fence, the robot plans with them.
// A float32 holds 0.3 as 0.30000001, so the station plans with asSentOverMavlink(params)
// (the same values after the trip) to get the plan, and the digest, the robot will get.

#include "parkbot/comms/vehicle/param_protocol.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace parkbot::comms::vehicle {

inline constexpr const char* kParamPlanCell = "PLAN_CELL_M";         ///< cell side, m
inline constexpr const char* kParamPlanPattern = "PLAN_PATTERN";     ///< 0 scan, 1 spiral
inline constexpr const char* kParamPlanAutoAngle = "PLAN_AUTO_ANGLE"; ///< 1: search the grid angle
inline constexpr const char* kParamPlanAngle = "PLAN_ANGLE_DEG";     ///< lane direction, deg CCW from east
inline constexpr const char* kParamPlanOffsetU = "PLAN_OFFSET_U_M";  ///< grid offset along the lanes, m
inline constexpr const char* kParamPlanOffsetV = "PLAN_OFFSET_V_M";  ///< grid offset across the lanes, m
inline constexpr const char* kParamPlanClearance = "PLAN_CLEARANCE_M"; ///< extra distance to edges, m

/// The robot's parameter table for the planner: names, types, ranges, and the values it starts with.
std::vector<Parameter> plannerParameterTable(const planning::PlannerParams& defaults = {});

/// (name, value) for each planner parameter, in the order the station sets them.
std::vector<std::pair<std::string, float>> plannerParameterValues(const planning::PlannerParams& params);

/// The planner parameters from named values (e.g. ParamServer::value); a name without a value
/// keeps the planner's default. The start point is not a parameter (the robot starts where it is
/// put down: the plan's default start).
planning::PlannerParams plannerParamsFrom(const std::function<std::optional<float>(const std::string&)>& lookup);

/// params after the trip through float32 parameters: what the robot will plan with.
planning::PlannerParams asSentOverMavlink(const planning::PlannerParams& params);

} // namespace parkbot::comms::vehicle
