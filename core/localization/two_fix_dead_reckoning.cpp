#include "parkbot/localization/two_fix_dead_reckoning.hpp"

#include <cmath>

namespace parkbot::localization {

TwoFixDeadReckoning::TwoFixDeadReckoning(const TwoFixParameters& parameters)
    : p_(parameters)
{
}

void TwoFixDeadReckoning::addGyro(const GyroSample& sample)
{
    // The raw reading, bias and all: the paper does not estimate it.
    if (lastGyro_s_ >= 0.0 && sample.t_s > lastGyro_s_) {
        const double dYaw = sample.yawRate_radps * (sample.t_s - lastGyro_s_);
        yaw_rad_ = wrapAngle_rad(yaw_rad_ + dYaw);
        yawChangeSinceFix_rad_ += dYaw;
    }
    lastGyro_s_ = sample.t_s;
    yawRate_radps_ = sample.yawRate_radps;
    t_s_ = std::max(t_s_, sample.t_s);
}

void TwoFixDeadReckoning::addOdometry(const OdometrySample& sample)
{
    if (!(sample.dt_s > 0.0))
        return;
    const double distance_m = 0.5 * (sample.left_m + sample.right_m);
    speed_mps_ = distance_m / sample.dt_s;
    position_m_.x += distance_m * std::cos(yaw_rad_);
    position_m_.y += distance_m * std::sin(yaw_rad_);
    t_s_ = std::max(t_s_, sample.t_s);
}

void TwoFixDeadReckoning::addGnss(const GnssFix& fix)
{
    if (fix.type < p_.minFix)
        return;
    t_s_ = std::max(t_s_, fix.t_s);
    if (previousFix_) {
        const Point2 d = fix.antenna_m - previousFix_->antenna_m;
        if (std::abs(yawChangeSinceFix_rad_) <= p_.maxStraightYawChange_rad && norm(d) >= p_.minBaseline_m) {
            // dYaw = atan2(dNorth, dEast) - yaw_imu, with yaw_imu the mean over the straight run.
            const double yawImu = wrapAngle_rad(yawAtPreviousFix_rad_ + 0.5 * yawChangeSinceFix_rad_);
            double course = std::atan2(d.y, d.x);
            if (speed_mps_ < 0.0)
                course = wrapAngle_rad(course + 3.14159265358979323846);
            yaw_rad_ = wrapAngle_rad(yaw_rad_ + wrapAngle_rad(course - yawImu));
            hasYaw_ = true;
        }
    }
    position_m_ = fix.antenna_m; // the paper uses the receiver's position as the robot's
    hasPosition_ = true;
    previousFix_ = fix;
    yawAtPreviousFix_rad_ = yaw_rad_;
    yawChangeSinceFix_rad_ = 0.0;
    health_.lastGnssAccepted_s = fix.t_s;
    ++health_.gnssAcceptedTotal;
    health_.initialised = hasPosition_ && hasYaw_;
    health_.positionSigma_m = fix.hAcc_m;
}

PoseEstimate TwoFixDeadReckoning::estimate() const
{
    PoseEstimate e;
    e.t_s = t_s_;
    e.valid = hasPosition_ && hasYaw_;
    e.position_m = position_m_;
    e.yaw_rad = yaw_rad_;
    e.speed_mps = speed_mps_;
    e.yawRate_radps = yawRate_radps_;
    e.positionSigma_m = health_.positionSigma_m;
    return e;
}

} // namespace parkbot::localization
