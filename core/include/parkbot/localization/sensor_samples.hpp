#pragma once
// Sensor samples as the localisation sees them, from real drivers or the simulator alike.
// Frames: positions in the field's local ENU frame (metres, x east, y north); yaw_rad
// counter-clockwise from east; rates positive counter-clockwise. Times t_s are seconds on
// the robot's clock (monotonic, simulated seconds under simulation).

#include "parkbot/geo/point.hpp"

#include <optional>
#include <string>

namespace parkbot::localization {

/// GNSS solution quality, best last (the order is used for comparisons).
enum class FixType { None, Single, Dgps, RtkFloat, RtkFixed };

/// "none" | "single" | "dgps" | "rtk-float" | "rtk-fixed" (the CLI's and protocol's names).
PARKBOT_CORE_EXPORT std::string fixTypeName(FixType type);

/// One yaw-rate reading of the gyro (z axis, up).
struct GyroSample {
    double t_s = 0.0;
    double yawRate_radps = 0.0; ///< counter-clockwise positive, rad/s, includes the sensor's bias
};

/// Wheel odometry over one interval ending at t_s: distances rolled by each side's wheels.
struct OdometrySample {
    double t_s = 0.0;
    double left_m = 0.0;  ///< distance of the left wheels since the previous sample, metres (signed)
    double right_m = 0.0; ///< distance of the right wheels since the previous sample, metres (signed)
    double dt_s = 0.0;    ///< length of the interval, seconds (> 0)
};

/// One GNSS epoch, already converted into the local frame. The position is the antenna's.
struct GnssFix {
    double t_s = 0.0;
    FixType type = FixType::None;
    Point2 antenna_m;                    ///< antenna position, local ENU metres
    double hAcc_m = 0.0;                 ///< reported horizontal accuracy (1 sigma), metres
    std::optional<Point2> velocity_mps;  ///< ground velocity (east, north), m/s, when the receiver gives it
    double vAcc_mps = 0.05;              ///< accuracy of the velocity (1 sigma per axis), m/s
};

/// What a pose estimator believes at a time.
struct PoseEstimate {
    double t_s = 0.0;
    bool valid = false;          ///< false until a position and a yaw have been established
    Point2 position_m;           ///< robot reference point (between the wheels), local ENU metres
    double yaw_rad = 0.0;        ///< counter-clockwise from east, (-pi, pi]
    double speed_mps = 0.0;      ///< forward speed, m/s
    double yawRate_radps = 0.0;  ///< counter-clockwise, rad/s (bias removed)
    double gyroBias_radps = 0.0; ///< estimated gyro bias, rad/s (0 where not estimated)
    double odometryScale = 1.0; ///< estimated odometry distance / true distance
    double positionSigma_m = 0.0; ///< 1-sigma horizontal position uncertainty (radial), metres
    double yawSigma_rad = 0.0;    ///< 1-sigma yaw uncertainty, radians
};

} // namespace parkbot::localization
