#include "parkbot/sim/skid_steer_robot.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace parkbot::sim {

namespace {

double approach(double current, double target, double maxStep)
{
    return current + std::clamp(target - current, -maxStep, maxStep);
}

} // namespace

SkidSteerRobot::SkidSteerRobot(const SkidSteerParameters& parameters, RandomSource random, Point2 start_m,
                               double startYaw_rad)
    : p_(parameters)
    , random_(random)
{
    const std::pair<double, const char*> limits[] = {{p_.trackWidth_m, "track width"},
                                                     {p_.maxSpeed_mps, "maximum speed"},
                                                     {p_.maxAccel_mps2, "maximum acceleration"},
                                                     {p_.maxYawRate_radps, "maximum yaw rate"},
                                                     {p_.maxYawAccel_radps2, "maximum yaw acceleration"}};
    for (const auto& [value, what] : limits)
        if (!(value > 0.0) || !std::isfinite(value))
            throw Error(std::string("robot ") + what + " " + std::to_string(value) + " must be positive");
    if (p_.turnSlip < 0.0 || p_.turnSlip >= 1.0)
        throw Error("robot turn slip " + std::to_string(p_.turnSlip) + " must be in [0, 1)");
    truth_.position_m = start_m;
    truth_.yaw_rad = wrapAngle_rad(startYaw_rad);
}

void SkidSteerRobot::step(double dt_s, double commandSpeed_mps, double commandYawRate_radps)
{
    if (!(dt_s > 0.0))
        return;
    const double v = std::clamp(commandSpeed_mps, -p_.maxSpeed_mps, p_.maxSpeed_mps);
    const double w = std::clamp(commandYawRate_radps, -p_.maxYawRate_radps, p_.maxYawRate_radps);
    wheelSpeedCmd_mps_ = approach(wheelSpeedCmd_mps_, v, p_.maxAccel_mps2 * dt_s);
    wheelYawRateCmd_radps_ = approach(wheelYawRateCmd_radps_, w, p_.maxYawAccel_radps2 * dt_s);

    // Wheel surface speeds from the ramped command.
    const double half = 0.5 * p_.trackWidth_m;
    truth_.leftWheel_mps = wheelSpeedCmd_mps_ - wheelYawRateCmd_radps_ * half;
    truth_.rightWheel_mps = wheelSpeedCmd_mps_ + wheelYawRateCmd_radps_ * half;

    // Ground motion: random longitudinal slip, and skidding eats part of the differential.
    const double slip = 1.0 - random_.gaussian(p_.slipSigma);
    truth_.speed_mps = wheelSpeedCmd_mps_ * slip;
    truth_.yawRate_radps = wheelYawRateCmd_radps_ * (1.0 - p_.turnSlip) * slip;

    // Exact integration of a constant-curvature arc over the step.
    const double yaw0 = truth_.yaw_rad;
    const double dYaw = truth_.yawRate_radps * dt_s;
    const double ds = truth_.speed_mps * dt_s;
    if (std::abs(dYaw) < 1e-9) {
        truth_.position_m.x += ds * std::cos(yaw0);
        truth_.position_m.y += ds * std::sin(yaw0);
    } else {
        const double r = ds / dYaw;
        truth_.position_m.x += r * (std::sin(yaw0 + dYaw) - std::sin(yaw0));
        truth_.position_m.y += -r * (std::cos(yaw0 + dYaw) - std::cos(yaw0));
    }
    truth_.yaw_rad = wrapAngle_rad(yaw0 + dYaw);
    truth_.distance_m += std::abs(ds);
    truth_.t_s += dt_s;
}

void SkidSteerRobot::halt()
{
    wheelSpeedCmd_mps_ = wheelYawRateCmd_radps_ = 0.0;
    truth_.speed_mps = truth_.yawRate_radps = 0.0;
    truth_.leftWheel_mps = truth_.rightWheel_mps = 0.0;
}

} // namespace parkbot::sim
