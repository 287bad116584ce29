#include "localization_scenario.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/sim/skid_steer_robot.hpp"

#include <cmath>

namespace parkbot::test {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Open-loop commands: lanes along x, alternating direction, joined by two point turns and a
// short hop, like a boustrophedon coverage run. Returns (speed, yaw rate, duration) legs.
struct Leg {
    double speed_mps, yawRate_radps, duration_s;
};

std::vector<Leg> lawnLegs(const ScenarioConfig& c)
{
    std::vector<Leg> legs;
    const double turnRate = 0.8;
    legs.push_back({0.0, 0.0, 2.0}); // standing still at power-up
    for (int lane = 0; lane < c.lanes; ++lane) {
        legs.push_back({c.speed_mps, 0.0, c.laneLength_m / c.speed_mps});
        const double sign = (lane % 2 == 0) ? 1.0 : -1.0;
        legs.push_back({0.0, sign * turnRate, (kPi / 2) / turnRate});
        legs.push_back({c.speed_mps, 0.0, 0.3 / c.speed_mps});
        legs.push_back({0.0, sign * turnRate, (kPi / 2) / turnRate});
    }
    return legs;
}

// Running sums of one estimator's errors.
struct Scoring {
    double sumPos2 = 0, sumYaw2 = 0;
    long scored = 0;
};

} // namespace

std::vector<ScenarioResult> runScenario(const ScenarioConfig& c, const std::vector<localization::PoseEstimator*>& estimators)
{
    if (estimators.empty())
        throw Error("localisation scenario: no estimator given");
    if (!(c.step_s > 0.0) || !(c.traceInterval_s > 0.0))
        throw Error("localisation scenario: step and trace interval must be positive");
    sim::SkidSteerRobot robot({}, sim::RandomSource(c.seed, 1), c.start_m, c.startYaw_rad);
    sim::GyroModel gyro(c.gyro, sim::RandomSource(c.seed, 2));
    sim::WheelEncoderModel encoders({}, sim::RandomSource(c.seed, 3));
    sim::GnssReceiverSim gnss(c.gnss, sim::RandomSource(c.seed, 4));
    for (const auto& o : c.outages)
        gnss.addOutage(o);
    for (const auto& g : c.glitches)
        gnss.addGlitch(g);

    std::vector<ScenarioResult> results(estimators.size());
    std::vector<Scoring> scoring(estimators.size());
    for (std::size_t k = 0; k < estimators.size(); ++k)
        results[k].estimator = estimators[k]->name();
    const int perSecond = static_cast<int>(std::lround(1.0 / c.step_s));
    const int perTrace = std::max(1, static_cast<int>(std::lround(c.traceInterval_s / c.step_s)));
    long step = 0;
    double nextCorrection_s = 0.0;
    for (const Leg& leg : lawnLegs(c)) {
        const int steps = static_cast<int>(std::lround(leg.duration_s / c.step_s));
        for (int i = 0; i < steps; ++i, ++step) {
            robot.step(c.step_s, leg.speed_mps, leg.yawRate_radps);
            const sim::RobotTruth& truth = robot.truth();
            if (truth.t_s >= nextCorrection_s && truth.t_s < c.correctionsUntil_s) {
                gnss.correctionsReceived(truth.t_s); // RTCM at 1 Hz from the relay
                nextCorrection_s += 1.0;
            }
            const localization::GyroSample g = gyro.read(truth, c.step_s);
            const localization::OdometrySample o = encoders.read(truth, c.step_s);
            const std::optional<localization::GnssFix> fix = gnss.poll(truth);
            for (std::size_t k = 0; k < estimators.size(); ++k) {
                localization::PoseEstimator& estimator = *estimators[k];
                ScenarioResult& r = results[k];
                estimator.addGyro(g);
                estimator.addOdometry(o);
                if (fix) {
                    const localization::LocalizationHealth before = estimator.health();
                    estimator.addGnss(*fix);
                    const localization::LocalizationHealth after = estimator.health();
                    r.fixTypes.push_back(fix->type);
                    EpochRecord rec;
                    rec.t_s = fix->t_s;
                    rec.type = fix->type;
                    rec.antenna_m = fix->antenna_m;
                    rec.accepted = after.gnssAcceptedTotal > before.gnssAcceptedTotal;
                    rec.rejected = after.gnssRejectedTotal > before.gnssRejectedTotal;
                    rec.reset = after.glitchResets > before.glitchResets;
                    const localization::PoseEstimate e = estimator.estimate();
                    rec.positionError_m = e.valid ? distance_m(e.position_m, truth.position_m) : 0.0;
                    r.epochs.push_back(rec);
                }
                const localization::PoseEstimate e = estimator.estimate();
                if (step % perTrace == 0)
                    r.trace.push_back({truth.t_s, truth.position_m, truth.yaw_rad, e.valid, e.position_m, e.yaw_rad});
                if (!e.valid || truth.t_s < c.settle_s)
                    continue;
                const double dPos = distance_m(e.position_m, truth.position_m);
                const double dYaw = std::abs(wrapAngle_rad(e.yaw_rad - truth.yaw_rad));
                Scoring& s = scoring[k];
                s.sumPos2 += dPos * dPos;
                s.sumYaw2 += dYaw * dYaw;
                ++s.scored;
                r.positionMax_m = std::max(r.positionMax_m, dPos);
                r.yawMax_rad = std::max(r.yawMax_rad, dYaw);
                if (i % perSecond == 0)
                    r.errorTrace.emplace_back(truth.t_s, dPos);
            }
        }
    }
    for (std::size_t k = 0; k < estimators.size(); ++k) {
        ScenarioResult& r = results[k];
        r.duration_s = robot.truth().t_s;
        if (scoring[k].scored > 0) {
            r.positionRms_m = std::sqrt(scoring[k].sumPos2 / double(scoring[k].scored));
            r.yawRms_rad = std::sqrt(scoring[k].sumYaw2 / double(scoring[k].scored));
        }
        r.trueGyroBias_radps = gyro.bias_radps();
        r.finalEstimate = estimators[k]->estimate();
        r.finalHealth = estimators[k]->health();
    }
    return results;
}

ScenarioResult runScenario(const ScenarioConfig& c, localization::PoseEstimator& estimator)
{
    return runScenario(c, std::vector<localization::PoseEstimator*>{&estimator}).front();
}

} // namespace parkbot::test
