#pragma once
// The interface both localisers implement, so the onboard loop (and a comparison run) can
// feed the same samples to either. Samples must arrive in time order per sensor; an
// estimator predicts forward to each sample's time itself.

#include "parkbot/core_export.hpp"
#include "parkbot/localization/sensor_samples.hpp"

#include <string>

namespace parkbot::localization {

/// How much the localisation can be trusted right now (for the RTK gate and the station).
struct LocalizationHealth {
    bool initialised = false;       ///< has a position and a yaw
    double positionSigma_m = 0.0;   ///< 1-sigma radial position uncertainty, metres
    double yawSigma_rad = 0.0;      ///< 1-sigma yaw uncertainty, radians
    double lastGnssAccepted_s = -1; ///< robot time of the last GNSS position it used; -1 never
    int gnssRejectedInARow = 0;     ///< consecutive GNSS positions refused by the innovation gate
    int gnssRejectedTotal = 0;
    int gnssAcceptedTotal = 0;
    int glitchResets = 0;           ///< times a persistent disagreement was resolved in GNSS's favour
};

class PARKBOT_CORE_EXPORT PoseEstimator {
public:
    virtual ~PoseEstimator();
    /// Short name for reports: "ekf" or "paper-two-fix".
    virtual std::string name() const = 0;
    virtual void addGyro(const GyroSample& sample) = 0;
    virtual void addOdometry(const OdometrySample& sample) = 0;
    virtual void addGnss(const GnssFix& fix) = 0;
    virtual PoseEstimate estimate() const = 0;
    virtual LocalizationHealth health() const = 0;
};

} // namespace parkbot::localization
