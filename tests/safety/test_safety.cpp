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
