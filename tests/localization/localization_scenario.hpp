#pragma once
// A seeded simulated drive (lanes with point turns, as a coverage run) that feeds the
// simulator's sensors to one or more pose estimators and measures their errors against the
// ground truth. Several estimators given to one run see the very same sensor samples (one
// simulation, every sample handed to each), so a comparison is of the methods alone. Used by
// test_localization and by benchmarks/localization_bench.

#include "parkbot/localization/pose_estimator.hpp"
#include "parkbot/sim/gnss_receiver_sim.hpp"
#include "parkbot/sim/inertial_models.hpp"

#include <cstdint>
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
    double traceInterval_s = 0.2;         ///< spacing of the recorded trace (plots)
    Point2 start_m{0.0, 0.0};             ///< true start of the robot's reference point
    double startYaw_rad = 0.3;            ///< true start yaw, ccw from east (lanes run along it)
};

/// One recorded instant: the truth and what the estimator believed then.
struct TracePoint {
    double t_s = 0;
    Point2 truth_m;
    double truthYaw_rad = 0;
    bool valid = false;
    Point2 estimate_m;
    double estimateYaw_rad = 0;
};

/// One GNSS epoch as the estimator took it.
struct EpochRecord {
    double t_s = 0;
    localization::FixType type = localization::FixType::None;
    Point2 antenna_m;
    bool accepted = false;  ///< the estimator counted it as used (gnssAcceptedTotal went up)
    bool rejected = false;  ///< the estimator's gate refused it (gnssRejectedTotal went up)
    bool reset = false;     ///< it triggered a glitch reset
    double positionError_m = 0; ///< estimate vs truth right after the epoch (0 while not valid)
};

struct ScenarioResult {
    std::string estimator;
    double duration_s = 0;
    double positionRms_m = 0, positionMax_m = 0;
    double yawRms_rad = 0, yawMax_rad = 0;
    double trueGyroBias_radps = 0;
    localization::PoseEstimate finalEstimate;
    localization::LocalizationHealth finalHealth;
    /// Position error once per second (time, error) for targeted checks.
    std::vector<std::pair<double, double>> errorTrace;
    std::vector<localization::FixType> fixTypes;
    std::vector<TracePoint> trace;
    std::vector<EpochRecord> epochs;
};

/// Runs one simulated drive and feeds every sample to each estimator (in the order given).
std::vector<ScenarioResult> runScenario(const ScenarioConfig& config,
                                        const std::vector<localization::PoseEstimator*>& estimators);
/// The same for one estimator.
ScenarioResult runScenario(const ScenarioConfig& config, localization::PoseEstimator& estimator);

} // namespace parkbot::test
