// Safety checks: the geofence on a square test field and the paper's field, the link-loss
// monitor, the RTK gate and the battery monitor.
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/safety/geofence.hpp"
#include "parkbot/safety/safety_monitors.hpp"
#include "test_data.hpp"

#include <QTest>

#include <cmath>

using namespace parkbot;
using namespace parkbot::safety;
using localization::FixType;

namespace {

// A 10 m square with a 2 m square obstacle in the middle.
Field squareField()
{
    Ring boundary{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    Obstacle tree{"tree", {{4, 4}, {4, 6}, {6, 6}, {6, 4}}};
    return Field("square", LocalFrame({37.0, -122.0, 0.0}), boundary, {tree});
}

} // namespace

class TestSafety : public QObject {
    Q_OBJECT
private slots:
    void geofenceAllowsTheLanes();
    void geofenceLooksAheadByTheStoppingDistance();
    void geofenceKeepsOutOfObstacles();
    void geofenceOnThePaperField();
    void geofenceRefusesAFieldTooNarrow();
    void regressionHeldRobotDoesNotCreepUpToTheFence();
    void regressionFlickeringSpeedSignDoesNotReleaseTheFence();
    void regressionFenceAllowsForTheEstimatesUncertainty();
    void linkLossAfterTimeout();
    void rtkGateHoldsUntilFixedForAWhile();
    void batteryHasHysteresis();
};

void TestSafety::geofenceAllowsTheLanes()
{
    const Geofence fence(squareField());
    // A lane a half-width (0.25 m) from the edge, standing still: allowed with 0.05 m slack.
    const auto c = fence.check({5.0, 0.25}, 0.0, 0.0);
    QVERIFY(!c.breach);
    QVERIFY2(std::abs(c.clearance_m - 0.05) < 1e-3, qPrintable(QString::number(c.clearance_m)));
    QVERIFY(fence.check({0.19, 5.0}, 0.0, 0.0).breach); // body 6 cm over the west edge
}

void TestSafety::geofenceLooksAheadByTheStoppingDistance()
{
    const Geofence fence(squareField());
    // Driving east at 0.5 m/s: stops after 0.1 + 0.156 m; 0.5 m before the allowed edge is fine,
    // 0.2 m before it is not.
    const auto far = fence.check({10.0 - 0.2 - 0.5, 2.0}, 0.0, 0.5);
    QVERIFY(!far.breach);
    QVERIFY(std::abs(far.stoppingDistance_m - (0.5 * 0.2 + 0.25 / 1.6)) < 1e-9);
    QVERIFY(fence.check({10.0 - 0.2 - 0.2, 2.0}, 0.0, 0.5).breach);
    // The same place driving away from the edge is fine.
    QVERIFY(!fence.check({10.0 - 0.2 - 0.2, 2.0}, M_PI, 0.5).breach);
    // Reversing towards it is not.
    QVERIFY(fence.check({10.0 - 0.2 - 0.2, 2.0}, M_PI, -0.5).breach);
}

void TestSafety::geofenceKeepsOutOfObstacles()
{
    const Geofence fence(squareField());
    QVERIFY(fence.check({5.0, 5.0}, 0.0, 0.0).breach);  // inside the tree
    QVERIFY(fence.check({3.85, 5.0}, 0.0, 0.0).breach); // body into the tree
    QVERIFY(!fence.check({3.75, 5.0}, M_PI / 2, 0.0).breach);
}

void TestSafety::geofenceOnThePaperField()
{
    const auto r = loadFieldFile(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")).toStdString());
    QVERIFY(r.ok());
    const Field& f = r.fields.at(0);
    const Geofence fence(f);
    const double allowed = area_m2(fence.allowedArea());
    qInfo("paper field %.2f m^2, allowed area for the robot's reference point %.2f m^2", f.area_m2(), allowed);
    QVERIFY(allowed > 0.5 * f.area_m2() && allowed < f.area_m2());
    // Every boundary vertex is outside the allowed area.
    for (Point2 v : f.boundary())
        QVERIFY(fence.check(v, 0.0, 0.0).breach);
}

void TestSafety::geofenceRefusesAFieldTooNarrow()
{
    Ring strip{{0, 0}, {10, 0}, {10, 0.3}, {0, 0.3}};
    const Field f("strip", LocalFrame({37.0, -122.0, 0.0}), strip, {});
    try {
        Geofence fence(f);
        QFAIL("accepted a 0.3 m strip for a 0.5 m robot");
    } catch (const Error& e) {
        QVERIFY(std::string(e.what()).find("strip") != std::string::npos);
    }
}

void TestSafety::regressionHeldRobotDoesNotCreepUpToTheFence()
{
    // geofence_bench found the body 5-7 cm past the boundary: a robot the fence had stopped was
    // released as soon as it stood still (stop point = its position), crept on, was stopped again,
    // and so on up to the allowed area's edge, where any estimate error carried the body past the
    // tolerance. A robot driving east at the fence, braking only on its verdicts, 50 Hz:
    const double edge = 10.0 - 0.2; // allowed area's east edge for the reference point
    const auto approach = [&](const Geofence& fence, int& holds) {
        double x = 8.0, v = 0.0;
        const double dt = 0.02, accel = 0.8, cruise = 0.3;
        bool held = false;
        for (int i = 0; i < 60 * 50; ++i) {
            const bool breach = fence.check({x, 2.0}, 0.0, v + 1e-4).breach; // an estimate is never exactly 0
            holds += breach && !held ? 1 : 0;
            held = breach;
            v = breach ? std::max(0.0, v - accel * dt) : std::min(cruise, v + accel * dt);
            x += v * dt;
        }
        return edge - x;
    };
    GeofenceParameters noFloor;
    noFloor.minLookAhead_m = 0.0;
    int holdsBefore = 0, holds = 0;
    const double before = approach(Geofence(squareField(), noFloor), holdsBefore);
    const Geofence fence(squareField());
    const double after = approach(fence, holds);
    qInfo("stopped %.4f m before the allowed edge after %d holds (without the floor %.4f m after %d holds)", after,
          holds, before, holdsBefore);
    QVERIFY2(before < 0.005, qPrintable(QString::number(before))); // the old behaviour, for the record
    // The floor less the braking from the speed reached inside it (v with 0.2 v + v^2/1.6 = 0.03).
    QVERIFY2(after >= 0.015, qPrintable(QString::number(after)));
    QVERIFY(after < 0.2); // it did drive up to the fence
    // Exactly 0 is a position test: the same point standing still is inside.
    QVERIFY(!fence.check({edge - 0.01, 2.0}, 0.0, 0.0).breach);
    QVERIFY(fence.check({edge - 0.01, 2.0}, 0.0, 1e-4).breach);
    QVERIFY(!fence.check({edge - 0.05, 2.0}, M_PI, 1e-4).breach); // creeping, clear both ways
    GeofenceParameters bad;
    bad.minLookAhead_m = -0.1;
    QVERIFY_THROWS_EXCEPTION(Error, Geofence(squareField(), bad));
}

void TestSafety::regressionFlickeringSpeedSignDoesNotReleaseTheFence()
{
    // At rest the EKF's speed flickers around 0; the look-ahead followed its sign, so a robot
    // held facing the fence was released (looking backwards) whenever the estimate dipped below
    // 0, crept on, and ended 9 cm past the boundary in geofence_bench.
    const Geofence fence(squareField());
    const double edge = 10.0 - 0.2;
    const Point2 atFence{edge - 0.02, 2.0};
    QVERIFY(fence.check(atFence, 0.0, +1e-4).breach);
    QVERIFY(fence.check(atFence, 0.0, -1e-4).breach);
    // Backing slowly towards the fence is held too, and creeping well inside is not.
    QVERIFY(fence.check(atFence, M_PI, -0.05).breach);
    QVERIFY(!fence.check({5.0, 2.0}, 0.0, -1e-4).breach);
    // Faster, the direction is the speed's: reversing away from the fence at 0.3 m/s is fine.
    QVERIFY(!fence.check({edge - 0.1, 2.0}, 0.0, -0.3).breach);
    QVERIFY(fence.check({edge - 0.1, 2.0}, 0.0, 0.3).breach);
    GeofenceParameters bad;
    bad.eitherWayBelow_mps = -1.0;
    QVERIFY_THROWS_EXCEPTION(Error, Geofence(squareField(), bad));
}

void TestSafety::regressionFenceAllowsForTheEstimatesUncertainty()
{
    // geofence_bench: the fence stopped the estimated body at the tolerance and the estimate's own
    // 1-3.5 cm error carried the true body past it (65 of 1000 runs). The stop point must now clear
    // the allowed edge by 2 sigma of the estimate.
    const Geofence fence(squareField());
    const Point2 p{5.0, 0.2 + 0.03}; // standing 3 cm inside the allowed area's south edge
    QVERIFY(!fence.check(p, 0.0, 0.0, 0.0).breach);  // a true pose
    QVERIFY(!fence.check(p, 0.0, 0.0, 0.01).breach); // RTK fixed: 2 cm needed, 3 cm there
    QVERIFY(fence.check(p, 0.0, 0.0, 0.02).breach);  // 4 cm needed
    // On an edge lane (the planner's half-width from the edge, 5 cm inside the allowed area) a
    // robot with an RTK-fixed estimate keeps driving.
    QVERIFY(!fence.check({5.0, 0.25}, 0.0, 0.2, 0.012).breach);
    GeofenceParameters bad;
    bad.uncertaintySigmas = -1;
    QVERIFY_THROWS_EXCEPTION(parkbot::Error, Geofence(squareField(), bad));
}

void TestSafety::linkLossAfterTimeout()
{
    LinkLossMonitor m(3.0);
    QVERIFY(m.lost(0.0)); // nothing heard yet
    m.heartbeat(1.0);
    QVERIFY(!m.lost(3.9));
    QVERIFY(m.lost(4.1));
    m.heartbeat(4.2);
    QVERIFY(!m.lost(4.3));
    QVERIFY_THROWS_EXCEPTION(Error, LinkLossMonitor(0.0));
}

void TestSafety::rtkGateHoldsUntilFixedForAWhile()
{
    RtkGate gate;
    QVERIFY(gate.hold(0.0));
    gate.update(1.0, FixType::RtkFixed, 0.02);
    QVERIFY(gate.hold(1.5));  // good for only 0.5 s
    gate.update(3.0, FixType::RtkFixed, 0.02);
    QVERIFY(!gate.hold(3.1)); // good since 1.0
    gate.update(4.0, FixType::RtkFloat, 0.15);
    QVERIFY(gate.hold(4.0));
    gate.update(5.0, FixType::RtkFixed, 0.2); // fixed, but the estimator is not sure yet
    QVERIFY(gate.hold(5.0));
    gate.update(6.0, FixType::RtkFixed, 0.02);
    gate.update(8.0, FixType::RtkFixed, 0.02);
    QVERIFY(!gate.hold(8.0));
    QVERIFY(gate.hold(11.5)); // no epoch for 3.5 s: stale
}

void TestSafety::batteryHasHysteresis()
{
    BatteryMonitor b(15, 20);
    QVERIFY(!b.update(50));
    QVERIFY(b.update(14.9));
    QVERIFY(b.update(17)); // recovered a little under no load: still low
    QVERIFY(!b.update(21));
    QVERIFY_THROWS_EXCEPTION(Error, BatteryMonitor(20, 10));
}

QTEST_GUILESS_MAIN(TestSafety)
#include "test_safety.moc"
