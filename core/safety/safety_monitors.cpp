#include "parkbot/safety/safety_monitors.hpp"

#include "parkbot/core/error.hpp"

#include <cmath>
#include <string>

namespace parkbot::safety {

LinkLossMonitor::LinkLossMonitor(double timeout_s)
    : timeout_s_(timeout_s)
{
    if (!(timeout_s > 0.0) || !std::isfinite(timeout_s))
        throw Error("link-loss timeout " + std::to_string(timeout_s) + " s must be positive");
}

RtkGate::RtkGate(const RtkGateParameters& parameters)
    : p_(parameters)
{
    if (!(p_.maxPositionSigma_m > 0.0) || !(p_.goodFor_s >= 0.0) || !(p_.staleAfter_s > 0.0))
        throw Error("RTK gate: position sigma limit and stale time must be positive, good-for time >= 0");
}

void RtkGate::update(double t_s, localization::FixType fix, double positionSigma_m)
{
    lastEpoch_s_ = t_s;
    const bool good = fix >= p_.required && positionSigma_m <= p_.maxPositionSigma_m;
    if (!good)
        goodSince_s_ = -1.0;
    else if (goodSince_s_ < 0.0)
        goodSince_s_ = t_s;
}

bool RtkGate::hold(double t_s) const
{
    if (t_s - lastEpoch_s_ > p_.staleAfter_s)
        return true;
    return goodSince_s_ < 0.0 || t_s - goodSince_s_ < p_.goodFor_s;
}

BatteryMonitor::BatteryMonitor(double lowBelow_percent, double recoverAbove_percent)
    : low_percent_(lowBelow_percent)
    , recover_percent_(recoverAbove_percent)
{
    if (!(recoverAbove_percent >= lowBelow_percent))
        throw Error("battery: recovery level must not be below the low level");
}

bool BatteryMonitor::update(double remaining_percent)
{
    if (remaining_percent < low_percent_)
        low_ = true;
    else if (remaining_percent > recover_percent_)
        low_ = false;
    return low_;
}

} // namespace parkbot::safety
