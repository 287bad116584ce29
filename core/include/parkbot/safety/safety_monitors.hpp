#pragma once
// The small monitors whose verdicts become the mission's failsafes: the station's heartbeat,
// the RTK gate and the battery. Each is a pure function of the samples it is given and the
// robot's clock, with hysteresis where flapping would stop and start the robot.

#include "parkbot/core_export.hpp"
#include "parkbot/localization/sensor_samples.hpp"

namespace parkbot::safety {

/// Link loss: no heartbeat from the station for `timeout_s` (default 3 s).
class PARKBOT_CORE_EXPORT LinkLossMonitor {
public:
    explicit LinkLossMonitor(double timeout_s = 3.0);
    void heartbeat(double t_s) { last_s_ = t_s; seen_ = true; }
    /// True when the link counts as lost at t_s (also before the first heartbeat).
    bool lost(double t_s) const { return !seen_ || t_s - last_s_ > timeout_s_; }
    double timeout_s() const { return timeout_s_; }

private:
    double timeout_s_;
    double last_s_ = 0.0;
    bool seen_ = false;
};

/// RTK gate: hold while the fix is worse than required or the position is too uncertain;
/// release only after it has been good for `goodFor_s` (so one good epoch does not restart it).
struct RtkGateParameters {
    localization::FixType required = localization::FixType::RtkFixed;
    double maxPositionSigma_m = 0.1;
    double goodFor_s = 2.0;
    double staleAfter_s = 3.0; ///< no GNSS epoch for this long counts as a bad fix
};

class PARKBOT_CORE_EXPORT RtkGate {
public:
    explicit RtkGate(const RtkGateParameters& parameters = {});
    /// One GNSS epoch and the estimator's current position sigma.
    void update(double t_s, localization::FixType fix, double positionSigma_m);
    /// True while the robot must hold.
    bool hold(double t_s) const;

private:
    RtkGateParameters p_;
    double goodSince_s_ = -1.0;
    double lastEpoch_s_ = -1e9;
};

/// Low battery, with a recovery margin (a loaded battery sags, an idle one recovers).
class PARKBOT_CORE_EXPORT BatteryMonitor {
public:
    BatteryMonitor(double lowBelow_percent = 15.0, double recoverAbove_percent = 20.0);
    bool update(double remaining_percent);
    bool low() const { return low_; }

private:
    double low_percent_, recover_percent_;
    bool low_ = false;
};

} // namespace parkbot::safety
