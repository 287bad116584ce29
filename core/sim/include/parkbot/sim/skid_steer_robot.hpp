#pragma once
// The simulated robot's body: a skid-steer platform that follows speed and yaw-rate commands
// within its limits, with wheel slip. It holds the ground truth; sensors read from it.
// Frames: local ENU metres, yaw_rad counter-clockwise from east.

#include "parkbot/geo/point.hpp"
#include "parkbot/sim/random_source.hpp"

namespace parkbot::sim {

struct SkidSteerParameters {
    double trackWidth_m = 0.45;        ///< distance between left and right wheel contact lines
    double maxSpeed_mps = 0.6;         ///< forward/backward speed limit
    double maxAccel_mps2 = 0.8;        ///< forward acceleration limit
    double maxYawRate_radps = 1.2;     ///< yaw-rate limit
    double maxYawAccel_radps2 = 3.0;   ///< yaw acceleration limit
    double slipSigma = 0.02;           ///< random longitudinal slip, share of wheel speed (1 sigma)
    double turnSlip = 0.08;            ///< share of the wheels' differential lost to skidding when turning
};

/// The true state of the robot.
struct RobotTruth {
    double t_s = 0.0;
    Point2 position_m;          ///< reference point between the wheels, local ENU
    double yaw_rad = 0.0;       ///< counter-clockwise from east
    double speed_mps = 0.0;     ///< true forward speed over ground
    double yawRate_radps = 0.0; ///< true yaw rate
    double leftWheel_mps = 0.0; ///< wheel surface speeds (what the encoders turn with)
    double rightWheel_mps = 0.0;
    double distance_m = 0.0;    ///< total path length driven
};

class SkidSteerRobot {
public:
    /// Throws parkbot::Error for a non-positive limit.
    SkidSteerRobot(const SkidSteerParameters& parameters, RandomSource random, Point2 start_m, double startYaw_rad);

    /// Advances by dt_s following the commanded forward speed and yaw rate (clamped to the limits,
    /// reached with bounded acceleration).
    void step(double dt_s, double commandSpeed_mps, double commandYawRate_radps);
    /// Stops at once (e-stop: brakes, no ramp).
    void halt();

    const RobotTruth& truth() const { return truth_; }
    const SkidSteerParameters& parameters() const { return p_; }

private:
    SkidSteerParameters p_;
    RandomSource random_;
    RobotTruth truth_;
    double wheelSpeedCmd_mps_ = 0.0;   ///< ramped forward speed the wheels are driven at
    double wheelYawRateCmd_radps_ = 0.0;
};

} // namespace parkbot::sim
