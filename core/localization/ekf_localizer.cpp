#include "parkbot/localization/ekf_localizer.hpp"

#include "parkbot/core/error.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace parkbot::localization {

namespace {

constexpr double kPi = 3.14159265358979323846;

void requirePositive(double value, const char* name)
{
    if (!(value > 0.0) || !std::isfinite(value))
        throw Error(std::string("EKF parameter ") + name + " = " + std::to_string(value) + " must be positive");
}

} // namespace

PoseEstimator::~PoseEstimator() = default;

EkfLocalizer::EkfLocalizer(const EkfParameters& parameters)
    : p_(parameters)
{
    requirePositive(p_.accelNoise_mps2, "accelNoise_mps2");
    requirePositive(p_.yawAccelNoise_radps2, "yawAccelNoise_radps2");
    requirePositive(p_.gyroBiasWalk_radps, "gyroBiasWalk_radps");
    requirePositive(p_.odometryScaleWalk, "odometryScaleWalk");
    requirePositive(p_.gyroNoise_radps, "gyroNoise_radps");
    requirePositive(p_.odometryNoise_mps, "odometryNoise_mps");
    requirePositive(p_.gateSigma, "gateSigma");
    requirePositive(p_.glitchResetAfter_s, "glitchResetAfter_s");
    requirePositive(p_.floorRtkFixed_m, "floorRtkFixed_m");
    requirePositive(p_.odometryTrackWidth_m, "odometryTrackWidth_m");
    requirePositive(p_.odometryYawRateNoise_radps, "odometryYawRateNoise_radps");
    requirePositive(p_.odoYawScaleWalk, "odoYawScaleWalk");
    requirePositive(p_.odoYawOffsetWalk_radpm, "odoYawOffsetWalk_radpm");
    requirePositive(p_.initialOdoYawScaleSigma, "initialOdoYawScaleSigma");
    requirePositive(p_.initialOdoYawOffsetSigma_radpm, "initialOdoYawOffsetSigma_radpm");
    if (!(p_.gnssErrorCorrelation_s >= 0.0) || !(p_.gnssWhiteShare > 0.0 && p_.gnssWhiteShare <= 1.0))
        throw Error("EKF parameters gnssErrorCorrelation_s = " + std::to_string(p_.gnssErrorCorrelation_s) +
                    " must be >= 0 and gnssWhiteShare = " + std::to_string(p_.gnssWhiteShare) + " in (0, 1]");
    if (!(p_.odometryYawRateTurnNoise >= 0.0))
        throw Error("EKF parameter odometryYawRateTurnNoise = " + std::to_string(p_.odometryYawRateTurnNoise) +
                    " must not be negative");
    x_(Scale) = 1.0;
    x_(OdoYawScale) = 1.0;
    P_.setZero();
    P_(X, X) = P_(Y, Y) = 1e6;
    P_(Yaw, Yaw) = kPi * kPi;
    P_(V, V) = 1.0;
    P_(W, W) = 1.0;
    P_(Bias, Bias) = p_.initialBiasSigma_radps * p_.initialBiasSigma_radps;
    P_(Scale, Scale) = p_.initialScaleSigma * p_.initialScaleSigma;
    P_(OdoYawScale, OdoYawScale) = p_.initialOdoYawScaleSigma * p_.initialOdoYawScaleSigma;
    P_(OdoYawOffset, OdoYawOffset) = p_.initialOdoYawOffsetSigma_radpm * p_.initialOdoYawOffsetSigma_radpm;
}

void EkfLocalizer::predictTo(double t_s)
{
    if (!hasTime_) {
        t_s_ = t_s;
        hasTime_ = true;
        return;
    }
    const double dt = t_s - t_s_;
    if (!(dt > 0.0))
        return; // same instant or a sample slightly out of order: no motion to add
    t_s_ = t_s;
    const double yaw = x_(Yaw), v = x_(V);
    const double c = std::cos(yaw), s = std::sin(yaw);
    // Exact enough at 50 Hz: Euler on position with the yaw at the start of the step.
    x_(X) += v * c * dt;
    x_(Y) += v * s * dt;
    x_(Yaw) = wrapAngle_rad(yaw + x_(W) * dt);

    Covariance F = Covariance::Identity();
    F(X, Yaw) = -v * s * dt;
    F(X, V) = c * dt;
    F(Y, Yaw) = v * c * dt;
    F(Y, V) = s * dt;
    F(Yaw, W) = dt;
    Covariance Q = Covariance::Zero();
    Q(V, V) = p_.accelNoise_mps2 * p_.accelNoise_mps2 * dt;
    Q(W, W) = p_.yawAccelNoise_radps2 * p_.yawAccelNoise_radps2 * dt;
    Q(Bias, Bias) = p_.gyroBiasWalk_radps * p_.gyroBiasWalk_radps * dt;
    Q(Scale, Scale) = p_.odometryScaleWalk * p_.odometryScaleWalk * dt;
    Q(OdoYawScale, OdoYawScale) = p_.odoYawScaleWalk * p_.odoYawScaleWalk * dt;
    Q(OdoYawOffset, OdoYawOffset) = p_.odoYawOffsetWalk_radpm * p_.odoYawOffsetWalk_radpm * dt;
    if (p_.gnssErrorCorrelation_s > 0.0) {
        const double a = std::exp(-dt / p_.gnssErrorCorrelation_s);
        x_(GnssErrX) *= a;
        x_(GnssErrY) *= a;
        F(GnssErrX, GnssErrX) = F(GnssErrY, GnssErrY) = a;
        Q(GnssErrX, GnssErrX) = Q(GnssErrY, GnssErrY) = gnssCorrelatedVar_m2_ * (1.0 - a * a);
    }
    P_ = F * P_ * F.transpose() + Q;
}

template <int M>
bool EkfLocalizer::update(const Eigen::Matrix<double, M, 1>& innovation, const Eigen::Matrix<double, M, kStates>& H,
                          const Eigen::Matrix<double, M, M>& R, bool gate)
{
    const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + R;
    const Eigen::LDLT<Eigen::Matrix<double, M, M>> ldlt(S);
    if (ldlt.info() != Eigen::Success)
        return false;
    if (gate) {
        // Mahalanobis distance against a gate of gateSigma standard deviations.
        const double d2 = innovation.dot(ldlt.solve(innovation));
        if (!(d2 <= p_.gateSigma * p_.gateSigma))
            return false;
    }
    const Eigen::Matrix<double, kStates, M> K = P_ * H.transpose() * ldlt.solve(Eigen::Matrix<double, M, M>::Identity());
    x_ += K * innovation;
    x_(Yaw) = wrapAngle_rad(x_(Yaw));
    // Joseph form keeps P symmetric and positive through many small updates.
    const Covariance IKH = Covariance::Identity() - K * H;
    P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
    return true;
}

void EkfLocalizer::addGyro(const GyroSample& sample)
{
    predictTo(sample.t_s);
    Eigen::Matrix<double, 1, 1> nu;
    nu(0) = sample.yawRate_radps - (x_(W) + x_(Bias));
    Eigen::Matrix<double, 1, kStates> H = Eigen::Matrix<double, 1, kStates>::Zero();
    H(0, W) = 1.0;
    H(0, Bias) = 1.0;
    Eigen::Matrix<double, 1, 1> R;
    R(0) = p_.gyroNoise_radps * p_.gyroNoise_radps;
    update<1>(nu, H, R, false);
}

void EkfLocalizer::addOdometry(const OdometrySample& sample)
{
    if (!(sample.dt_s > 0.0))
        return;
    predictTo(sample.t_s);
    const double measured_mps = 0.5 * (sample.left_m + sample.right_m) / sample.dt_s;
    Eigen::Matrix<double, 1, 1> nu;
    nu(0) = measured_mps - x_(Scale) * x_(V);
    Eigen::Matrix<double, 1, kStates> H = Eigen::Matrix<double, 1, kStates>::Zero();
    H(0, V) = x_(Scale);
    H(0, Scale) = x_(V);
    Eigen::Matrix<double, 1, 1> R;
    R(0) = p_.odometryNoise_mps * p_.odometryNoise_mps;
    update<1>(nu, H, R, false);
    if (!p_.useOdometryYawRate)
        return;
    // Differential yaw rate = yaw scale x yaw rate + offset x speed (a wheel-size mismatch turns
    // the robot's idea of "straight").
    const double measuredYawRate = (sample.right_m - sample.left_m) / (p_.odometryTrackWidth_m * sample.dt_s);
    nu(0) = measuredYawRate - (x_(OdoYawScale) * x_(W) + x_(OdoYawOffset) * x_(V));
    H.setZero();
    H(0, W) = x_(OdoYawScale);
    H(0, OdoYawScale) = x_(W);
    H(0, V) = x_(OdoYawOffset);
    H(0, OdoYawOffset) = x_(V);
    const double turn = p_.odometryYawRateTurnNoise * x_(W);
    R(0) = p_.odometryYawRateNoise_radps * p_.odometryYawRateNoise_radps + turn * turn;
    update<1>(nu, H, R, false);
}

Point2 EkfLocalizer::antennaOffset(double yaw_rad) const
{
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    const Point2 l = p_.antennaLeverArm_m;
    return {c * l.x - s * l.y, s * l.x + c * l.y};
}

double EkfLocalizer::gnssSigma_m(const GnssFix& fix) const
{
    double floor_m = p_.floorSingle_m;
    switch (fix.type) {
    case FixType::RtkFixed: floor_m = p_.floorRtkFixed_m; break;
    case FixType::RtkFloat: floor_m = p_.floorRtkFloat_m; break;
    case FixType::Dgps: floor_m = p_.floorDgps_m; break;
    default: break;
    }
    return std::max(floor_m, std::isfinite(fix.hAcc_m) ? fix.hAcc_m : floor_m);
}

void EkfLocalizer::resetGnssError(double sigma_m, FixType type)
{
    // A new kind of solution has an error of its own: forget the old one.
    const double white = p_.gnssErrorCorrelation_s > 0.0 ? p_.gnssWhiteShare : 1.0;
    gnssCorrelatedVar_m2_ = (1.0 - white * white) * sigma_m * sigma_m;
    gnssErrorFor_ = type;
    for (int i : {int(GnssErrX), int(GnssErrY)}) {
        x_(i) = 0.0;
        P_.row(i).setZero();
        P_.col(i).setZero();
        P_(i, i) = gnssCorrelatedVar_m2_;
    }
}

void EkfLocalizer::initialiseFrom(const GnssFix& fix, double sigma_m)
{
    resetGnssError(sigma_m, fix.type);
    const Point2 offset = hasYaw_ ? antennaOffset(x_(Yaw)) : Point2{};
    x_(X) = fix.antenna_m.x - offset.x;
    x_(Y) = fix.antenna_m.y - offset.y;
    // Without a yaw the lever arm is unknown: widen the position by its length.
    const double leverSigma_m = hasYaw_ ? 0.0 : norm(p_.antennaLeverArm_m);
    const double var = sigma_m * sigma_m + leverSigma_m * leverSigma_m;
    for (int i : {int(X), int(Y)}) {
        P_.row(i).setZero();
        P_.col(i).setZero();
        P_(i, i) = var;
    }
    hasPosition_ = true;
}

void EkfLocalizer::addGnss(const GnssFix& fix)
{
    if (fix.type == FixType::None || !std::isfinite(fix.antenna_m.x) || !std::isfinite(fix.antenna_m.y))
        return;
    predictTo(fix.t_s);
    const double sigma_m = gnssSigma_m(fix);
    if (!hasPosition_ || !hasYaw_) {
        // Until the yaw is known the lever arm's direction is not: take the fix as it is.
        initialiseFrom(fix, sigma_m);
        health_.lastGnssAccepted_s = fix.t_s;
        ++health_.gnssAcceptedTotal;
    } else {
        if (fix.type != gnssErrorFor_)
            resetGnssError(sigma_m, fix.type);
        const Point2 offset = antennaOffset(x_(Yaw));
        Eigen::Vector2d nu(fix.antenna_m.x - (x_(X) + offset.x + x_(GnssErrX)),
                           fix.antenna_m.y - (x_(Y) + offset.y + x_(GnssErrY)));
        Eigen::Matrix<double, 2, kStates> H = Eigen::Matrix<double, 2, kStates>::Zero();
        H(0, X) = 1.0;
        H(1, Y) = 1.0;
        H(0, Yaw) = -offset.y; // d(offset.x)/dyaw
        H(1, Yaw) = offset.x;  // d(offset.y)/dyaw
        H(0, GnssErrX) = 1.0;
        H(1, GnssErrY) = 1.0;
        // The white part of the sigma; the correlated part is in the state (its variance above).
        const double white = p_.gnssErrorCorrelation_s > 0.0 ? p_.gnssWhiteShare : 1.0;
        const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * (white * sigma_m) * (white * sigma_m);
        if (update<2>(nu, H, R, true)) {
            health_.lastGnssAccepted_s = fix.t_s;
            health_.gnssRejectedInARow = 0;
            ++health_.gnssAcceptedTotal;
            firstRejected_s_ = -1.0;
        } else {
            ++health_.gnssRejectedInARow;
            ++health_.gnssRejectedTotal;
            if (firstRejected_s_ < 0)
                firstRejected_s_ = fix.t_s;
            // A receiver that keeps disagreeing for seconds is more likely right than the
            // dead reckoning (ArduPilot's glitch reset): jump to it, widen the yaw.
            if (fix.t_s - firstRejected_s_ >= p_.glitchResetAfter_s) {
                initialiseFrom(fix, sigma_m);
                P_(Yaw, Yaw) = std::max(P_(Yaw, Yaw), 0.1 * 0.1);
                ++health_.glitchResets;
                health_.gnssRejectedInARow = 0;
                firstRejected_s_ = -1.0;
                health_.lastGnssAccepted_s = fix.t_s;
            }
        }
    }

    if (!fix.velocity_mps)
        return;
    const Point2 vel = *fix.velocity_mps;
    const double groundSpeed = norm(vel);
    if (groundSpeed < p_.minVelocitySpeed_mps)
        return;
    // Moving forward is the normal case; a course opposite to the yaw means reversing.
    if (!hasYaw_ || P_(Yaw, Yaw) > 0.5 * 0.5) {
        const double course = std::atan2(vel.y, vel.x);
        const bool reversing = hasYaw_ && x_(V) < 0.0;
        x_(Yaw) = wrapAngle_rad(reversing ? course + kPi : course);
        P_.row(Yaw).setZero();
        P_.col(Yaw).setZero();
        const double courseSigma = fix.vAcc_mps / groundSpeed;
        P_(Yaw, Yaw) = courseSigma * courseSigma + 0.05 * 0.05;
        hasYaw_ = true;
        return;
    }
    // Antenna velocity = body velocity + yaw rate x lever arm.
    const double yaw = x_(Yaw), v = x_(V), w = x_(W);
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Point2 off = antennaOffset(yaw);
    const Eigen::Vector2d predicted(v * c - w * off.y, v * s + w * off.x);
    Eigen::Vector2d nu(vel.x - predicted(0), vel.y - predicted(1));
    Eigen::Matrix<double, 2, kStates> H = Eigen::Matrix<double, 2, kStates>::Zero();
    H(0, Yaw) = -v * s - w * off.x;
    H(1, Yaw) = v * c - w * off.y;
    H(0, V) = c;
    H(1, V) = s;
    H(0, W) = -off.y;
    H(1, W) = off.x;
    const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * fix.vAcc_mps * fix.vAcc_mps;
    update<2>(nu, H, R, true);
}

PoseEstimate EkfLocalizer::estimate() const
{
    PoseEstimate e;
    e.t_s = t_s_;
    e.valid = hasPosition_ && hasYaw_;
    e.position_m = {x_(X), x_(Y)};
    e.yaw_rad = x_(Yaw);
    e.speed_mps = x_(V);
    e.yawRate_radps = x_(W);
    e.gyroBias_radps = x_(Bias);
    e.odometryScale = x_(Scale);
    e.positionSigma_m = std::sqrt(std::max(0.0, P_(X, X) + P_(Y, Y)));
    e.yawSigma_rad = std::sqrt(std::max(0.0, P_(Yaw, Yaw)));
    return e;
}

LocalizationHealth EkfLocalizer::health() const
{
    LocalizationHealth h = health_;
    const PoseEstimate e = estimate();
    h.initialised = e.valid;
    h.positionSigma_m = e.positionSigma_m;
    h.yawSigma_rad = e.yawSigma_rad;
    return h;
}

} // namespace parkbot::localization
