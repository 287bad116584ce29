#include "parkbot/comms/vehicle/planner_parameters.hpp"

#include <cmath>

namespace parkbot::comms::vehicle {

std::vector<Parameter> plannerParameterTable(const planning::PlannerParams& d)
{
    // Ranges: what the planner accepts (it refuses cells <= 0.05 m itself, with its message).
    return {
        {kParamPlanCell, float(d.cell_m), kParamReal32, 0.05f, 10.0f},
        {kParamPlanPattern, d.pattern == planning::Pattern::Spiral ? 1.0f : 0.0f, kParamUint8, 0.0f, 1.0f},
        {kParamPlanAutoAngle, d.autoAngle ? 1.0f : 0.0f, kParamUint8, 0.0f, 1.0f},
        {kParamPlanAngle, float(d.angle_deg), kParamReal32, -360.0f, 360.0f},
        {kParamPlanOffsetU, float(d.offsetU_m), kParamReal32, -100.0f, 100.0f},
        {kParamPlanOffsetV, float(d.offsetV_m), kParamReal32, -100.0f, 100.0f},
        {kParamPlanClearance, float(d.clearance_m), kParamReal32, 0.0f, 5.0f},
    };
}

std::vector<std::pair<std::string, float>> plannerParameterValues(const planning::PlannerParams& p)
{
    return {
        {kParamPlanCell, float(p.cell_m)},
        {kParamPlanPattern, p.pattern == planning::Pattern::Spiral ? 1.0f : 0.0f},
        {kParamPlanAutoAngle, p.autoAngle ? 1.0f : 0.0f},
        {kParamPlanAngle, float(p.angle_deg)},
        {kParamPlanOffsetU, float(p.offsetU_m)},
        {kParamPlanOffsetV, float(p.offsetV_m)},
        {kParamPlanClearance, float(p.clearance_m)},
    };
}

planning::PlannerParams plannerParamsFrom(const std::function<std::optional<float>(const std::string&)>& lookup)
{
    planning::PlannerParams p;
    const auto get = [&lookup](const char* name, double& out) {
        if (const auto v = lookup(name))
            out = double(*v);
    };
    get(kParamPlanCell, p.cell_m);
    get(kParamPlanAngle, p.angle_deg);
    get(kParamPlanOffsetU, p.offsetU_m);
    get(kParamPlanOffsetV, p.offsetV_m);
    get(kParamPlanClearance, p.clearance_m);
    if (const auto v = lookup(kParamPlanPattern))
        p.pattern = std::lround(*v) == 1 ? planning::Pattern::Spiral : planning::Pattern::Scan;
    if (const auto v = lookup(kParamPlanAutoAngle))
        p.autoAngle = std::lround(*v) == 1;
    return p;
}

planning::PlannerParams asSentOverMavlink(const planning::PlannerParams& params)
{
    const auto values = plannerParameterValues(params);
    planning::PlannerParams p = plannerParamsFrom([&values](const std::string& name) -> std::optional<float> {
        for (const auto& [n, v] : values)
            if (n == name)
                return v;
        return std::nullopt;
    });
    // Not parameters: the estimate's figures stay as the station has them; the start is left
    // out, as the robot leaves it out.
    p.speed_mps = params.speed_mps;
    p.turnTime_s = params.turnTime_s;
    p.maxCells = params.maxCells;
    return p;
}

} // namespace parkbot::comms::vehicle
