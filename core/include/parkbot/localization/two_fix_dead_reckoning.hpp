#pragma once
// The paper's localisation, kept as a baseline to compare against: dead reckoning from the
// gyro and the wheels between GNSS fixes, the position replaced by each fix, and the yaw
// corrected from two consecutive fixes taken while driving straight:
//   dYaw = atan2(dNorth, dEast) - yaw_imu
// As printed the paper takes atan(dlat/dlon) of raw degrees; here the fixes are already in
// local ENU metres, which is the corrected form (a degree of longitude is cos(lat) shorter).
// No bias or scale is estimated, so the gyro's drift shows between corrections.

#include "parkbot/core_export.hpp"
#include "parkbot/localization/pose_estimator.hpp"

#include <optional>

namespace parkbot::localization {

struct TwoFixParameters {
    double maxStraightYawChange_rad = 0.035; ///< at most this much turning between the two fixes (~2 deg)
    double minBaseline_m = 0.2;              ///< the two fixes must be this far apart
    FixType minFix = FixType::RtkFloat;      ///< fixes worse than this are ignored
};

class PARKBOT_CORE_EXPORT TwoFixDeadReckoning final : public PoseEstimator {
public:
    explicit TwoFixDeadReckoning(const TwoFixParameters& parameters = {});

    std::string name() const override { return "paper-two-fix"; }
    void addGyro(const GyroSample& sample) override;
    void addOdometry(const OdometrySample& sample) override;
    void addGnss(const GnssFix& fix) override;
    PoseEstimate estimate() const override;
    LocalizationHealth health() const override { return health_; }

private:
    TwoFixParameters p_;
    Point2 position_m_;
    double yaw_rad_ = 0.0;
    double yawRate_radps_ = 0.0;
    double speed_mps_ = 0.0;
    double lastGyro_s_ = -1.0;
    double t_s_ = 0.0;
    bool hasPosition_ = false;
    bool hasYaw_ = false;
    std::optional<GnssFix> previousFix_;
    double yawChangeSinceFix_rad_ = 0.0;  ///< gyro-integrated turning since the previous fix
    double yawAtPreviousFix_rad_ = 0.0;
    LocalizationHealth health_;
};

} // namespace parkbot::localization
