#include "localization_scenario.hpp"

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

} // namespace

ScenarioResult runScenario(const ScenarioConfig& c, localization::PoseEstimator& estimator)
{
    sim::SkidSteerRobot robot({}, sim::RandomSource(c.seed, 1), {0.0, 0.0}, 0.3);
    sim::GyroModel gyro(c.gyro, sim::RandomSource(c.seed, 2));
    sim::WheelEncoderModel encoders({}, sim::RandomSource(c.seed, 3));
    sim::GnssReceiverSim gnss(c.gnss, sim::RandomSource(c.seed, 4));
    for (const auto& o : c.outages)
        gnss.addOutage(o);
    for (const auto& g : c.glitches)
        gnss.addGlitch(g);

    ScenarioResult r;
    double sumPos2 = 0, sumYaw2 = 0;
    long scored = 0;
    double nextCorrection_s = 0.0;
    for (const Leg& leg : lawnLegs(c)) {
        const int steps = static_cast<int>(std::lround(leg.duration_s / c.step_s));
        for (int i = 0; i < steps; ++i) {
            robot.step(c.step_s, leg.speed_mps, leg.yawRate_radps);
            const sim::RobotTruth& truth = robot.truth();
            if (truth.t_s >= nextCorrection_s && truth.t_s < c.correctionsUntil_s) {
                gnss.correctionsReceived(truth.t_s); // RTCM at 1 Hz from the relay
                nextCorrection_s += 1.0;
            }
            estimator.addGyro(gyro.read(truth, c.step_s));
            estimator.addOdometry(encoders.read(truth, c.step_s));
            if (auto fix = gnss.poll(truth)) {
                estimator.addGnss(*fix);
                r.fixTypes.push_back(fix->type);
            }
            const localization::PoseEstimate e = estimator.estimate();
            if (!e.valid || truth.t_s < c.settle_s)
                continue;
            const double dPos = distance_m(e.position_m, truth.position_m);
            const double dYaw = std::abs(wrapAngle_rad(e.yaw_rad - truth.yaw_rad));
            sumPos2 += dPos * dPos;
            sumYaw2 += dYaw * dYaw;
            ++scored;
            r.positionMax_m = std::max(r.positionMax_m, dPos);
            r.yawMax_rad = std::max(r.yawMax_rad, dYaw);
            if (i % static_cast<int>(std::lround(1.0 / c.step_s)) == 0)
                r.errorTrace.emplace_back(truth.t_s, dPos);
        }
    }
    r.duration_s = robot.truth().t_s;
    if (scored > 0) {
        r.positionRms_m = std::sqrt(sumPos2 / double(scored));
        r.yawRms_rad = std::sqrt(sumYaw2 / double(scored));
    }
    r.trueGyroBias_radps = gyro.bias_radps();
    r.finalEstimate = estimator.estimate();
    r.finalHealth = estimator.health();
    return r;
}

} // namespace parkbot::test
