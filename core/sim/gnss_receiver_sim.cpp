#include "parkbot/sim/gnss_receiver_sim.hpp"

#include "parkbot/core/error.hpp"

#include <cmath>
#include <string>

namespace parkbot::sim {

using localization::FixType;

GnssReceiverSim::GnssReceiverSim(const GnssSimParameters& parameters, RandomSource random)
    : p_(parameters)
    , random_(random)
{
    if (!(p_.rate_hz > 0.0) || p_.rate_hz > 100.0)
        throw Error("GNSS rate " + std::to_string(p_.rate_hz) + " Hz must be in (0, 100]");
    if (!(p_.errorCorrelation_s > 0.0))
        throw Error("GNSS error correlation time must be positive");
    // Start the correlated error in its steady state (unit variance per axis).
    error_m_ = {random_.gaussian(1.0), random_.gaussian(1.0)};
}

void GnssReceiverSim::correctionsReceived(double t_s)
{
    if (t_s - lastCorrection_s_ > p_.fixedMaxCorrectionAge_s)
        correctionsSince_s_ = t_s; // a new run of corrections: the ambiguities must be fixed again
    lastCorrection_s_ = t_s;
}

double GnssReceiverSim::correctionAge_s(double t_s) const { return t_s - lastCorrection_s_; }

FixType GnssReceiverSim::currentFixType(double t_s) const
{
    for (const GnssOutage& o : outages_)
        if (t_s >= o.from_s && t_s < o.to_s)
            return FixType::None;
    const double age = correctionAge_s(t_s);
    if (age <= p_.fixedMaxCorrectionAge_s)
        return t_s - correctionsSince_s_ >= p_.fixAcquisition_s ? FixType::RtkFixed : FixType::RtkFloat;
    if (age <= p_.floatMaxCorrectionAge_s)
        return FixType::RtkFloat;
    if (age <= p_.dgpsMaxCorrectionAge_s)
        return FixType::Dgps;
    return FixType::Single;
}

double GnssReceiverSim::sigmaFor(FixType type) const
{
    switch (type) {
    case FixType::RtkFixed: return p_.sigmaFixed_m;
    case FixType::RtkFloat: return p_.sigmaFloat_m;
    case FixType::Dgps: return p_.sigmaDgps_m;
    default: return p_.sigmaSingle_m;
    }
}

std::optional<localization::GnssFix> GnssReceiverSim::poll(const RobotTruth& truth)
{
    const double t = truth.t_s;
    if (t + 1e-9 < nextSolution_s_)
        return std::nullopt;
    nextSolution_s_ += 1.0 / p_.rate_hz;
    if (nextSolution_s_ <= t)
        nextSolution_s_ = t + 1.0 / p_.rate_hz;

    // Gauss-Markov error, unit variance, advanced to now.
    if (lastErrorUpdate_s_ >= 0.0) {
        const double a = std::exp(-(t - lastErrorUpdate_s_) / p_.errorCorrelation_s);
        const double q = std::sqrt(std::max(0.0, 1.0 - a * a));
        error_m_ = {a * error_m_.x + q * random_.gaussian(1.0), a * error_m_.y + q * random_.gaussian(1.0)};
    }
    lastErrorUpdate_s_ = t;

    const FixType type = currentFixType(t);
    lastType_ = type;
    if (type == FixType::None)
        return std::nullopt;
    const double sigma = sigmaFor(type);
    const double c = std::cos(truth.yaw_rad), s = std::sin(truth.yaw_rad);
    const Point2 l = p_.antennaLeverArm_m;
    const Point2 antenna = truth.position_m + Point2{c * l.x - s * l.y, s * l.x + c * l.y};

    localization::GnssFix fix;
    fix.t_s = t;
    fix.type = type;
    fix.antenna_m = antenna + sigma * error_m_;
    for (const GnssGlitch& g : glitches_)
        if (t >= g.from_s && t < g.to_s)
            fix.antenna_m = fix.antenna_m + g.offset_m;
    // A receiver's accuracy estimate is itself a little off.
    fix.hAcc_m = sigma * (1.0 + std::abs(random_.gaussian(0.2)));
    const Point2 antennaVel{truth.speed_mps * c - truth.yawRate_radps * (s * l.x + c * l.y),
                            truth.speed_mps * s + truth.yawRate_radps * (c * l.x - s * l.y)};
    fix.velocity_mps = Point2{antennaVel.x + random_.gaussian(p_.velocityNoise_mps),
                              antennaVel.y + random_.gaussian(p_.velocityNoise_mps)};
    fix.vAcc_mps = std::max(0.02, 1.5 * p_.velocityNoise_mps);
    return fix;
}

} // namespace parkbot::sim
