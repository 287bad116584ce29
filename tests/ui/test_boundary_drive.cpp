// Recording a boundary by driving the real simulated robot: `parkbot-onboard --sim` as a child
// process on loopback UDP, armed, driven by hand with MANUAL_CONTROL (forward, turn right, ...
// three sides of a square), its GPS_RAW_INT positions fed to the BoundaryRecorder, the ring closed.
#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/station/boundary_recorder.hpp"
#include "parkbot/comms/station/onboard_process.hpp"
#include "parkbot/comms/vehicle/manual_control.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/comms/vehicle/vehicle_directory.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "test_data.hpp"

#include <QSignalSpy>
#include <QTest>

#include <optional>

using namespace parkbot;
using namespace parkbot::comms;

class TestBoundaryDrive : public QObject {
    Q_OBJECT
private slots:
    void driveThreeSidesAndClose();
};

void TestBoundaryDrive::driveThreeSidesAndClose()
{
    const quint16 port = link::UdpTransport::freeLoopbackPort();
    link::MavlinkLink mav(QStringLiteral("udp://:%1").arg(port), vehicle::kStationSysid, vehicle::kStationCompid);
    vehicle::VehicleDirectory directory(mav);
    mav.start();
    directory.start();
    station::OnboardSimOptions o;
    o.fieldPath = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    o.speedUp = 1.0;
    o.exitWhenDone = false;
    o.executable = test::binary(QStringLiteral("parkbot-onboard"));
    station::OnboardProcess robot(o);
    QStringList lines;
    connect(&robot, &station::OnboardProcess::stderrLine, this, [&](const QString& l) { lines << l; });
    robot.start(port);
    QVERIFY2(QTest::qWaitFor([&] { return directory.vehicle(vehicle::kRobotSysid) != nullptr; }, 15000),
             qPrintable(lines.join('\n')));
    vehicle::VehicleSession* session = directory.vehicle(vehicle::kRobotSysid);

    station::BoundaryRecorder recorder;
    std::optional<mavlink::msg::GpsRawInt> lastRaw;
    connect(session, &vehicle::VehicleSession::gpsRaw, &recorder, &station::BoundaryRecorder::addGpsRaw);
    connect(session, &vehicle::VehicleSession::gpsRaw, this, [&](const mavlink::msg::GpsRawInt& m) { lastRaw = m; });
    std::optional<vehicle::CommandOutcome> rate, arm;
    session->setMessageInterval(mavlink::msg::GpsRawInt::kId, 100000, [&](const vehicle::CommandOutcome& c) { rate = c; });
    QVERIFY(QTest::qWaitFor([&] { return rate.has_value(); }, 5000));
    QVERIFY2(rate->success(), qPrintable(rate->describe()));
    // The simulated receiver reaches RTK fixed with the simulated base station's corrections.
    QVERIFY2(QTest::qWaitFor([&] { return lastRaw && lastRaw->fix_type == 6; }, 20000),
             qPrintable(QStringLiteral("fix type %1").arg(lastRaw ? lastRaw->fix_type : -1)));
    session->arm(true, [&](const vehicle::CommandOutcome& c) { arm = c; });
    QVERIFY(QTest::qWaitFor([&] { return arm.has_value(); }, 5000));
    QVERIFY2(arm->success(), qPrintable(arm->describe()));

    recorder.start();
    vehicle::ManualControlSender drive(mav, vehicle::kRobotSysid);
    const auto hold = [&](double forward, double turn, int ms) {
        drive.setAxes(forward, turn);
        QTest::qWait(ms);
        drive.stop();
        QTest::qWait(600); // stopped (the trailing zeros) before the next move
    };
    for (int side = 0; side < 3; ++side) {
        hold(1.0, 0.0, 4000);   // ~1.2 m at 0.3 m/s
        if (side < 2)
            hold(0.0, 1.0, 1960); // ~90 degrees right at 0.8 rad/s
    }
    const int points = recorder.pointCount();
    const double length = recorder.length_m();
    qInfo("recorded %d points, %.2f m driven (%s)", points, length, qPrintable(recorder.status()));
    QVERIFY2(points >= 12, qPrintable(recorder.status()));
    QVERIFY2(length > 2.5 && length < 4.5, qPrintable(recorder.status()));
    const LocalFrame frame(recorder.points().front());
    for (std::size_t i = 1; i < recorder.points().size(); ++i) {
        const double d = distance_m(frame.toLocal2(recorder.points()[i - 1]), frame.toLocal2(recorder.points()[i]));
        QVERIFY2(d >= 0.199 && d < 0.4, qPrintable(QString::number(d)));
    }
    QSignalSpy closed(&recorder, &station::BoundaryRecorder::ringClosed);
    QString why;
    QVERIFY2(recorder.close(&why), qPrintable(why));
    QCOMPARE(closed.size(), 1);
    const auto ring = closed.at(0).at(0).value<QList<GeoPoint>>();
    // Three sides of a ~1.2 m square: the ring spans about 1.2 m each way.
    double maxX = -1e9, minX = 1e9, maxY = -1e9, minY = 1e9;
    for (const GeoPoint& g : ring) {
        const Point2 p = frame.toLocal2(g);
        maxX = std::max(maxX, p.x), minX = std::min(minX, p.x), maxY = std::max(maxY, p.y), minY = std::min(minY, p.y);
    }
    qInfo("ring of %lld points spans %.2f m x %.2f m; closed length %.2f m", static_cast<long long>(ring.size()), maxX - minX,
          maxY - minY, recorder.length_m());
    QVERIFY(maxX - minX > 0.8 && maxY - minY > 0.8);
    session->arm(false);
    QTest::qWait(300);
    robot.stop(1000);
}

QTEST_GUILESS_MAIN(TestBoundaryDrive)
#include "test_boundary_drive.moc"
