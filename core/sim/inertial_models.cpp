#include "parkbot/sim/inertial_models.hpp"

#include <cmath>

namespace parkbot::sim {

GyroModel::GyroModel(const GyroParameters& parameters, RandomSource random)
    : p_(parameters)
    , random_(random)
    , bias_radps_(random_.gaussian(parameters.initialBiasSigma_radps))
{
}

localization::GyroSample GyroModel::read(const RobotTruth& truth, double dt_s)
{
    if (dt_s > 0.0)
        bias_radps_ += random_.gaussian(p_.biasWalk_radps * std::sqrt(dt_s));
    return {truth.t_s, truth.yawRate_radps + bias_radps_ + random_.gaussian(p_.noise_radps)};
}

WheelEncoderModel::WheelEncoderModel(const EncoderParameters& parameters, RandomSource random)
    : p_(parameters)
    , leftScale_(1.0 + random.gaussian(parameters.scaleErrorSigma))
    , rightScale_(1.0 + random.gaussian(parameters.scaleErrorSigma))
{
}

localization::OdometrySample WheelEncoderModel::read(const RobotTruth& truth, double dt_s)
{
    // Whole ticks only; the fraction carries over to the next read as a real counter does.
    const auto ticks = [&](double wheel_mps, double scale, double& residual) {
        const double exact = wheel_mps * dt_s * scale * p_.ticksPerMetre + residual;
        const double whole = std::trunc(exact);
        residual = exact - whole;
        return whole / p_.ticksPerMetre;
    };
    localization::OdometrySample s;
    s.t_s = truth.t_s;
    s.dt_s = dt_s;
    s.left_m = ticks(truth.leftWheel_mps, leftScale_, leftResidual_ticks_);
    s.right_m = ticks(truth.rightWheel_mps, rightScale_, rightResidual_ticks_);
    return s;
}

} // namespace parkbot::sim
