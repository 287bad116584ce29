#pragma once
// Simulated gyro and wheel encoders. The gyro has a constant bias drawn at power-up, a random
// walk on top and white noise, so integrating it alone drifts in yaw (the paper's Fig. 3A).
// The encoders count ticks of each side's wheels with a scale error per side.

#include "parkbot/localization/sensor_samples.hpp"
#include "parkbot/sim/random_source.hpp"
#include "parkbot/sim/skid_steer_robot.hpp"

namespace parkbot::sim {

struct GyroParameters {
    double initialBiasSigma_radps = 0.005; ///< turn-on bias, 1 sigma (0.29 deg/s)
    double biasWalk_radps = 1e-4;          ///< random-walk density of the bias, rad/s / sqrt(s)
    double noise_radps = 0.005;            ///< white noise per sample, 1 sigma
};

class GyroModel {
public:
    GyroModel(const GyroParameters& parameters, RandomSource random);
    /// Reading at the truth's time; dt_s since the previous reading drives the random walk.
    localization::GyroSample read(const RobotTruth& truth, double dt_s);
    double bias_radps() const { return bias_radps_; }

private:
    GyroParameters p_;
    RandomSource random_;
    double bias_radps_;
};

struct EncoderParameters {
    double ticksPerMetre = 2000.0; ///< encoder resolution at the wheel surface
    double scaleErrorSigma = 0.02; ///< per-side scale error drawn at start, 1 sigma (tyre radius, wear)
};

class WheelEncoderModel {
public:
    WheelEncoderModel(const EncoderParameters& parameters, RandomSource random);
    /// Distances each side's encoder reports since the previous read, quantised to ticks.
    localization::OdometrySample read(const RobotTruth& truth, double dt_s);
    double leftScale() const { return leftScale_; }
    double rightScale() const { return rightScale_; }

private:
    EncoderParameters p_;
    double leftScale_, rightScale_;
    double leftResidual_ticks_ = 0.0, rightResidual_ticks_ = 0.0;
};

} // namespace parkbot::sim
