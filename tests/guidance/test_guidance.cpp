// Path following on the simulated skid-steer robot: lanes 0.3 m apart with point turns, driven
// in closed loop on the true pose and on the EKF's estimate from simulated sensors.
#include "parkbot/core/error.hpp"
#include "parkbot/guidance/path_follower.hpp"
#include "parkbot/localization/ekf_localizer.hpp"
#include "parkbot/sim/gnss_receiver_sim.hpp"
#include "parkbot/sim/inertial_models.hpp"
#include "parkbot/sim/skid_steer_robot.hpp"

#include <QTest>

#include <cmath>

using namespace parkbot;
using namespace parkbot::guidance;

namespace {

std::vector<Point2> lawnPath(int lanes, double length_m, double spacing_m)
{
    std::vector<Point2> path;
    for (int i = 0; i < lanes; ++i) {
        const double y = i * spacing_m;
        if (i % 2 == 0) {
            path.push_back({0.0, y});
            path.push_back({length_m, y});
        } else {
            path.push_back({length_m, y});
            path.push_back({0.0, y});
        }
    }
    return path;
}

/// Distance of p from the segment a-b, metres.
double segmentDistance_m(Point2 p, Point2 a, Point2 b)
{
    const Point2 d = b - a;
    const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
    return distance_m(p, a + t * d);
}

struct DriveResult {
    bool finished = false;
    double duration_s = 0;
    double crossTrackRms_m = 0, crossTrackMax_m = 0; ///< true pose against its leg, on the lanes
    int pointTurns = 0;
    double finalDistanceToEnd_m = 0;
};

DriveResult drive(const std::vector<Point2>& path, bool useEkf, std::uint64_t seed, double maxTime_s = 2000)
{
    PathFollower follower(path);
    sim::SkidSteerRobot robot({}, sim::RandomSource(seed, 1), {-0.2, 0.05}, 0.2);
    sim::GyroModel gyro({}, sim::RandomSource(seed, 2));
    sim::WheelEncoderModel encoders({}, sim::RandomSource(seed, 3));
    sim::GnssReceiverSim gnss({}, sim::RandomSource(seed, 4));
    localization::EkfLocalizer ekf;
    const double dt = 0.02;
    DriveResult r;
    double sum2 = 0;
    long n = 0;
    FollowerMode previous = FollowerMode::Following;
    GuidanceOutput cmd;
    // Creep forward until the EKF has a yaw from GNSS velocity and an RTK-fixed position (the
    // robot's RTK gate holds it until then), then stop and start the mission.
    const auto ready = [&] { return ekf.estimate().valid && ekf.estimate().positionSigma_m < 0.05; };
    while (useEkf && !ready() && robot.truth().t_s < 30) {
        robot.step(dt, robot.truth().t_s < 4 ? 0.2 : 0.0, 0.0);
        gnss.correctionsReceived(robot.truth().t_s);
        ekf.addGyro(gyro.read(robot.truth(), dt));
        ekf.addOdometry(encoders.read(robot.truth(), dt));
        if (auto fix = gnss.poll(robot.truth()))
            ekf.addGnss(*fix);
    }
    const double start_s = robot.truth().t_s;
    while (robot.truth().t_s - start_s < maxTime_s) {
        const sim::RobotTruth& truth = robot.truth();
        Point2 position = truth.position_m;
        double yaw = truth.yaw_rad;
        if (useEkf) {
            const auto e = ekf.estimate();
            position = e.position_m;
            yaw = e.yaw_rad;
        }
        cmd = follower.update(position, yaw);
        if (cmd.mode == FollowerMode::PointTurn && previous != FollowerMode::PointTurn)
            ++r.pointTurns;
        previous = cmd.mode;
        if (follower.done()) {
            r.finished = true;
            break;
        }
        robot.step(dt, cmd.speed_mps, cmd.yawRate_radps);
        gnss.correctionsReceived(truth.t_s);
        ekf.addGyro(gyro.read(truth, dt));
        ekf.addOdometry(encoders.read(truth, dt));
        if (auto fix = gnss.poll(truth))
            ekf.addGnss(*fix);
        // Score the long lanes (even legs) after the first (which starts off the path), away
        // from their ends where the turn happens.
        const Point2 a = path[cmd.leg], b = path[cmd.leg + 1];
        const Point2 p = truth.position_m;
        const double along = dot(p - a, (1.0 / distance_m(a, b)) * (b - a));
        if (cmd.leg % 2 == 0 && cmd.leg > 0 && cmd.mode == FollowerMode::Following && along > 0.5 && along < distance_m(a, b) - 0.5) {
            const double e = segmentDistance_m(p, a, b);
            sum2 += e * e;
            ++n;
            r.crossTrackMax_m = std::max(r.crossTrackMax_m, e);
        }
    }
    r.duration_s = robot.truth().t_s - start_s;
    r.crossTrackRms_m = n ? std::sqrt(sum2 / double(n)) : 0.0;
    r.finalDistanceToEnd_m = distance_m(robot.truth().position_m, path.back());
    return r;
}

} // namespace

class TestGuidance : public QObject {
    Q_OBJECT
private slots:
    void followsLanesOnTruePose();
    void followsLanesOnTheEkf();
    void gentleBendsAreDrivenWithoutStopping();
    void resumeContinuesFromTheLeg();
    void badPathsAreRefused();
    void pointTurnsKeepTheirOwnYawRateLimit();
};

void TestGuidance::followsLanesOnTruePose()
{
    const auto path = lawnPath(10, 8.0, 0.3);
    const DriveResult r = drive(path, false, 1);
    qInfo("true pose: %.1f s, cross-track RMS %.4f m, max %.4f m, %d point turns, end off by %.3f m", r.duration_s,
          r.crossTrackRms_m, r.crossTrackMax_m, r.pointTurns, r.finalDistanceToEnd_m);
    QVERIFY(r.finished);
    QVERIFY2(r.crossTrackRms_m < 0.01, qPrintable(QString::number(r.crossTrackRms_m)));
    QVERIFY2(r.crossTrackMax_m < 0.02, qPrintable(QString::number(r.crossTrackMax_m)));
    QVERIFY(r.pointTurns >= 18); // two per lane change, plus the start
    QVERIFY(r.finalDistanceToEnd_m < 0.06);
}

void TestGuidance::followsLanesOnTheEkf()
{
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const auto path = lawnPath(10, 8.0, 0.3);
        const DriveResult r = drive(path, true, seed);
        qInfo("seed %d EKF: %.1f s, cross-track RMS %.4f m, max %.4f m, end off by %.3f m", int(seed), r.duration_s,
              r.crossTrackRms_m, r.crossTrackMax_m, r.finalDistanceToEnd_m);
        QVERIFY(r.finished);
        // Lanes are 0.3 m apart: half a lane is 0.15 m; stay well inside it.
        QVERIFY2(r.crossTrackRms_m < 0.03, qPrintable(QString::number(r.crossTrackRms_m)));
        QVERIFY2(r.crossTrackMax_m < 0.08, qPrintable(QString::number(r.crossTrackMax_m)));
    }
}

void TestGuidance::gentleBendsAreDrivenWithoutStopping()
{
    PathFollower f({{0, 0}, {5, 0}, {10, 1.5}}); // a 17 degree bend
    sim::SkidSteerRobot robot({}, sim::RandomSource(3, 1), {0, 0}, 0.0);
    double minSpeedAtBend = 1e9;
    for (int i = 0; i < 5000 && !f.done(); ++i) {
        const auto out = f.update(robot.truth().position_m, robot.truth().yaw_rad);
        QVERIFY(out.mode != FollowerMode::PointTurn);
        if (distance_m(robot.truth().position_m, {5, 0}) < 0.3)
            minSpeedAtBend = std::min(minSpeedAtBend, robot.truth().speed_mps);
        robot.step(0.02, out.speed_mps, out.yawRate_radps);
    }
    QVERIFY(f.done());
    QVERIFY2(minSpeedAtBend > 0.25, qPrintable(QString::number(minSpeedAtBend)));
}

void TestGuidance::resumeContinuesFromTheLeg()
{
    const auto path = lawnPath(4, 3.0, 0.3);
    PathFollower f(path);
    f.resumeAt(4);
    const auto out = f.update(path[4], 0.0);
    QCOMPARE(out.leg, std::size_t(4));
    QVERIFY(std::abs(out.distanceDone_m - (3 + 0.3 + 3 + 0.3)) < 1e-9);
    QVERIFY_THROWS_EXCEPTION(Error, f.resumeAt(99));
}

void TestGuidance::badPathsAreRefused()
{
    QVERIFY_THROWS_EXCEPTION(Error, PathFollower({{1, 1}}));
    QVERIFY_THROWS_EXCEPTION(Error, PathFollower({{1, 1}, {1, 1}}));
    QVERIFY_THROWS_EXCEPTION(Error, PathFollower({{0, 0}, {NAN, 1}}));
    FollowerParameters p;
    p.lookAhead_m = 0;
    try {
        PathFollower f({{0, 0}, {1, 0}}, p);
        QFAIL("accepted a zero look-ahead");
    } catch (const Error& e) {
        QVERIFY(std::string(e.what()).find("look-ahead") != std::string::npos);
    }
}

void TestGuidance::pointTurnsKeepTheirOwnYawRateLimit()
{
    // A right angle at (1, 0): facing east at the vertex the robot must turn in place to north.
    FollowerParameters p;
    p.pointTurnMaxYawRate_radps = 0.5;
    PathFollower slow({{0, 0}, {1, 0}, {1, 1}}, p);
    PathFollower fast({{0, 0}, {1, 0}, {1, 1}});
    slow.update({0.99, 0.0}, 0.0);
    fast.update({0.99, 0.0}, 0.0);
    const GuidanceOutput s = slow.update({1.0, 0.0}, 0.0), f = fast.update({1.0, 0.0}, 0.0);
    QCOMPARE(s.mode, FollowerMode::PointTurn);
    QCOMPARE(f.mode, FollowerMode::PointTurn);
    QCOMPARE(s.yawRate_radps, 0.5);
    QCOMPARE(f.yawRate_radps, 1.0); // the default: the follower's maximum
    QCOMPARE(s.speed_mps, 0.0);
    p.pointTurnMaxYawRate_radps = -1;
    QVERIFY_THROWS_EXCEPTION(Error, PathFollower({{0, 0}, {1, 0}}, p));
}

QTEST_GUILESS_MAIN(TestGuidance)
#include "test_guidance.moc"
