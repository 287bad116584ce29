#pragma once
// A seeded simulated drive (lanes with point turns, as a coverage run) that feeds the
// simulator's sensors to a pose estimator and measures its error against the ground truth.

#include "parkbot/localization/pose_estimator.hpp"
#include "parkbot/sim/gnss_receiver_sim.hpp"
#include "parkbot/sim/inertial_models.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace parkbot::test {

struct ScenarioConfig {
    std::uint64_t seed = 1;
    int lanes = 6;
    double laneLength_m = 12.0;
    double speed_mps = 0.4;
    double step_s = 0.02;                 ///< 50 Hz sensors
    sim::GnssSimParameters gnss;
    sim::GyroParameters gyro;
    double correctionsUntil_s = 1e9;      ///< the relay stops at this time
    std::vector<sim::GnssOutage> outages;
    std::vector<sim::GnssGlitch> glitches;
    double settle_s = 20.0;               ///< errors are scored after this time (initialisation)
};

struct ScenarioResult {
    double duration_s = 0;
    double positionRms_m = 0, positionMax_m = 0;
    double yawRms_rad = 0, yawMax_rad = 0;
    double trueGyroBias_radps = 0;
    localization::PoseEstimate finalEstimate;
    localization::LocalizationHealth finalHealth;
    /// Position error at each GNSS epoch (time, error) for targeted checks.
    std::vector<std::pair<double, double>> errorTrace;
    std::vector<localization::FixType> fixTypes;
};

ScenarioResult runScenario(const ScenarioConfig& config, localization::PoseEstimator& estimator);

} // namespace parkbot::test
