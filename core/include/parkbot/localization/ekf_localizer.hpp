#pragma once
// Extended Kalman filter over the robot's planar motion, fusing wheel odometry, the gyro and
// GNSS (position and, when moving, velocity). State (local ENU frame):
//   x_m, y_m           robot reference point (between the wheels)
//   yaw_rad            counter-clockwise from east
//   speed_mps          forward speed
//   yawRate_radps      true yaw rate
//   gyroBias_radps     gyro reading minus true yaw rate (slowly wandering)
//   odometryScale      odometry's distance / true distance (wheel wear, tyre pressure, slip)
//   odoYawScale        wheels' differential yaw rate / true yaw rate (skidding in turns, track width)
//   odoYawOffset_radpm differential yaw rate per metre driven straight (left/right wheel size mismatch)
//   gnssError_m (x, y) the receiver's slowly wandering position error (multipath, atmosphere), a
//                      first-order Gauss-Markov process: taking it as white made the filter read its
//                      drift over a few seconds as a heading error
// Speed and yaw rate are states (driven by acceleration noise) observed by odometry and the
// gyro, so the bias and the scales become observable once GNSS sees the robot move; yaw is
// observable from GNSS velocity (no two-fix trick needed). The wheels' differential is a second,
// noisier yaw-rate sensor whose errors do not wander like the gyro's bias: once its scale and
// offset are learnt it holds the bias during a GNSS outage. GNSS positions pass a 5-sigma
// innovation gate; a disagreement that persists is taken as a real jump (glitch reset).

#include "parkbot/core_export.hpp"
#include "parkbot/localization/pose_estimator.hpp"

#include <Eigen/Core>

namespace parkbot::localization {

struct EkfParameters {
    Point2 antennaLeverArm_m;            ///< antenna position in the body frame (x forward, y left), metres
    double accelNoise_mps2 = 0.5;        ///< random-walk density of speed, m/s^2 / sqrt(Hz)
    double yawAccelNoise_radps2 = 1.5;   ///< random-walk density of yaw rate, rad/s^2 / sqrt(Hz)
    double gyroBiasWalk_radps = 2e-4;    ///< random-walk density of the gyro bias, rad/s / sqrt(s)
    double odometryScaleWalk = 1e-4;     ///< random-walk density of the odometry scale, 1 / sqrt(s)
    double gyroNoise_radps = 0.01;       ///< white noise of one gyro sample, rad/s (1 sigma)
    double odometryNoise_mps = 0.03;     ///< white noise of one odometry speed, m/s (1 sigma), slip included
    /// Yaw rate from the wheels' differential, (right - left) / track: its noise per sample
    /// (ticks, slip) and the share of the yaw rate added to it in turns (skidding varies).
    bool useOdometryYawRate = true;
    double odometryTrackWidth_m = 0.45;        ///< nominal; the scale state absorbs an error
    double odometryYawRateNoise_radps = 0.02;  ///< about one tick per side per 50 Hz sample
    double odometryYawRateTurnNoise = 0.05;
    double odoYawScaleWalk = 1e-3;             ///< random-walk density of the yaw scale, 1 / sqrt(s)
    double odoYawOffsetWalk_radpm = 1e-4;      ///< random-walk density of the offset, rad/m / sqrt(s)
    double initialOdoYawScaleSigma = 0.15;
    double initialOdoYawOffsetSigma_radpm = 0.1;
    /// Correlation time of the GNSS position error, seconds (0: all of it white), and the share of
    /// the position sigma that is white (the rest is the correlated part).
    double gnssErrorCorrelation_s = 10.0;
    double gnssWhiteShare = 0.3;
    double minVelocitySpeed_mps = 0.15;  ///< GNSS velocity is used for yaw only above this speed
    double gateSigma = 5.0;              ///< innovation gate, in standard deviations
    double glitchResetAfter_s = 5.0;     ///< GNSS refused for this long with a usable fix -> reset to it
    /// Floors of the GNSS position sigma per fix type (a receiver's hAcc can be optimistic), metres.
    double floorRtkFixed_m = 0.01, floorRtkFloat_m = 0.1, floorDgps_m = 0.4, floorSingle_m = 1.2;
    double initialBiasSigma_radps = 0.02;
    double initialScaleSigma = 0.05;
};

class PARKBOT_CORE_EXPORT EkfLocalizer final : public PoseEstimator {
public:
    static constexpr int kStates = 11;
    using StateVector = Eigen::Matrix<double, kStates, 1>;
    using Covariance = Eigen::Matrix<double, kStates, kStates>;

    /// Throws parkbot::Error when a parameter is out of range (names it).
    explicit EkfLocalizer(const EkfParameters& parameters = {});

    std::string name() const override { return "ekf"; }
    void addGyro(const GyroSample& sample) override;
    void addOdometry(const OdometrySample& sample) override;
    void addGnss(const GnssFix& fix) override;
    PoseEstimate estimate() const override;
    LocalizationHealth health() const override;

    const StateVector& state() const { return x_; }
    const Covariance& covariance() const { return P_; }

private:
    enum Index { X = 0, Y, Yaw, V, W, Bias, Scale, OdoYawScale, OdoYawOffset, GnssErrX, GnssErrY };
    void predictTo(double t_s);
    /// Scalar or vector measurement update; returns false (and changes nothing) when gated out.
    template <int M>
    bool update(const Eigen::Matrix<double, M, 1>& innovation, const Eigen::Matrix<double, M, kStates>& H,
                const Eigen::Matrix<double, M, M>& R, bool gate);
    void initialiseFrom(const GnssFix& fix, double sigma_m);
    Point2 antennaOffset(double yaw_rad) const;
    double gnssSigma_m(const GnssFix& fix) const;

    EkfParameters p_;
    StateVector x_ = StateVector::Zero();
    Covariance P_ = Covariance::Identity();
    double t_s_ = 0.0;
    bool hasTime_ = false;
    bool hasPosition_ = false;
    bool hasYaw_ = false;
    double firstRejected_s_ = -1.0;
    double gnssCorrelatedVar_m2_ = 0.0; ///< stationary variance of the correlated GNSS error now
    FixType gnssErrorFor_ = FixType::None; ///< fix type that variance belongs to
    void resetGnssError(double sigma_m, FixType type);
    LocalizationHealth health_;
};

} // namespace parkbot::localization
