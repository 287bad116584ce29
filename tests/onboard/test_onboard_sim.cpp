// The real parkbot-onboard --sim process against a station made of the real comms classes
// (MavlinkLink over UDP, VehicleDirectory/VehicleSession): the robot plans, reports its plan
// digest, is armed and started over MAVLink, runs the whole paper-field mission with its
// camera, and reports detections, pickups and the simulation truth.
#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"
#include "parkbot/comms/vehicle/rtcm_relay.hpp"
#include "parkbot/comms/vehicle/vehicle_directory.hpp"
#include "parkbot/comms/vehicle/vehicle_session.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "test_data.hpp"

#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <map>

using namespace parkbot;
using namespace parkbot::comms;
namespace msg = parkbot::comms::mavlink::msg;

namespace {

quint16 freeUdpPort() { return comms::link::UdpTransport::freeLoopbackPort(); }

struct Seen {
    int globalPositions = 0, gpsRaw = 0, verdicts = 0, detections = 0, pickups = 0, truths = 0;
    int verdictsInField = 0; ///< verdicts whose patch position lies within the field's bounding box
    std::optional<msg::ParkbotPlanDigest> digest;
    std::optional<msg::ParkbotSimTruth> truth;
    QStringList texts;
    QList<int> severities; ///< of texts, one for one
};

} // namespace

class TestOnboardSim : public QObject {
    Q_OBJECT
private slots:
    void wholeMissionOverMavlink();
    void correctionsOverTheLinkDecideTheFix();
    void radioBudgetAtRealTime();
    void badCommandLinesAreRefused();
};

void TestOnboardSim::wholeMissionOverMavlink()
{
    const QString field = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    const quint16 port = freeUdpPort();
    link::MavlinkLink station(QStringLiteral("udp://:%1").arg(port), vehicle::kStationSysid, vehicle::kStationCompid);
    vehicle::VehicleDirectory directory(station);
    Seen seen;
    QObject::connect(&directory, &vehicle::VehicleDirectory::vehicleAppeared, [&seen](vehicle::VehicleSession* v) {
        QObject::connect(v, &vehicle::VehicleSession::frameFromVehicle, [&seen](const mavlink::Frame& f) {
            if (mavlink::decode<msg::GlobalPositionInt>(f))
                ++seen.globalPositions;
            else if (mavlink::decode<msg::GpsRawInt>(f))
                ++seen.gpsRaw;
            else if (auto c = mavlink::decode<msg::ParkbotFrameClassification>(f)) {
                ++seen.verdicts;
                // The paper field spans about 37.36878-37.36887 N, 122.03630-122.03620 W.
                const double lat = c->lat * 1e-7, lon = c->lon * 1e-7;
                seen.verdictsInField += lat > 37.3687 && lat < 37.3690 && lon > -122.0365 && lon < -122.0360;
            }
            else if (mavlink::decode<msg::ParkbotDetection>(f))
                ++seen.detections;
            else if (mavlink::decode<msg::ParkbotPickupResult>(f))
                ++seen.pickups;
            else if (auto d = mavlink::decode<msg::ParkbotPlanDigest>(f))
                seen.digest = d;
            else if (auto t = mavlink::decode<msg::ParkbotSimTruth>(f)) {
                seen.truth = t;
                ++seen.truths;
            }
        });
        QObject::connect(v, &vehicle::VehicleSession::statusText,
                         [&seen](std::uint8_t severity, const QString& text) {
                             seen.texts << text;
                             seen.severities << severity;
                         });
    });
    QSignalSpy appeared(&directory, &vehicle::VehicleDirectory::vehicleAppeared);
    station.start();
    directory.start();

    QProcess robot;
    robot.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    robot.start(test::binary(QStringLiteral("parkbot-onboard")),
                {QStringLiteral("--sim"), QStringLiteral("--field"), field, QStringLiteral("--trash"), QStringLiteral("6"),
                 QStringLiteral("--distractors"), QStringLiteral("0"), QStringLiteral("--seed"), QStringLiteral("4"),
                 QStringLiteral("--speed-up"), QStringLiteral("0"), QStringLiteral("--exit-when-done"),
                 QStringLiteral("--link"), QStringLiteral("udp://127.0.0.1:%1").arg(port)});
    QVERIFY(robot.waitForStarted(5000));
    QTRY_VERIFY2_WITH_TIMEOUT(directory.vehicle(vehicle::kRobotSysid) != nullptr, "no heartbeat from parkbot-onboard",
                              10000);
    QCOMPARE(appeared.count(), 1);
    vehicle::VehicleSession* v = directory.vehicle(vehicle::kRobotSysid);
    QTest::qWait(1500); // let the station's heartbeat reach the robot before the commands

    // The station plans the same field and compares digests before it starts the robot.
    const auto loaded = loadFieldFile(field.toStdString());
    // (Before any fence the robot plans the --field file with its parameters' starting values: the
    // mission's planner parameters after the trip through float32.)
    const std::string ours =
        planning::planCoverage(loaded.fields.at(0), vehicle::asSentOverMavlink(autonomy::defaultMissionPlanner())).report.digest;
    QTRY_VERIFY_WITH_TIMEOUT(seen.digest.has_value(), 5000);
    const std::string theirs(reinterpret_cast<const char*>(seen.digest->digest.data()), ours.size());
    QCOMPARE(theirs, ours);

    std::optional<vehicle::CommandOutcome> armed, started;
    v->arm(true, [&](const vehicle::CommandOutcome& o) { armed = o; });
    QTRY_VERIFY_WITH_TIMEOUT(armed.has_value(), 5000);
    QVERIFY2(armed->success(), qPrintable(armed->describe()));
    v->startMission([&](const vehicle::CommandOutcome& o) { started = o; });
    QTRY_VERIFY_WITH_TIMEOUT(started.has_value(), 5000);
    QVERIFY2(started->success(), qPrintable(started->describe()));
    // Starting twice is refused with a reason, not executed.
    std::optional<vehicle::CommandOutcome> again;
    v->startMission([&](const vehicle::CommandOutcome& o) { again = o; });
    QTRY_VERIFY_WITH_TIMEOUT(again.has_value(), 5000);
    QCOMPARE(again->result, vehicle::MavResult::Denied);

    // Wait with the event loop running: the station must keep its heartbeat and link going.
    QSignalSpy finished(&robot, &QProcess::finished);
    QVERIFY2(finished.wait(240000), "the simulated mission did not finish in 240 s");
    QCOMPARE(robot.exitStatus(), QProcess::NormalExit);
    QCoreApplication::processEvents();
    QTest::qWait(200);
    for (const QString& text : seen.texts.mid(std::max<qsizetype>(0, seen.texts.size() - 12)))
        qInfo("robot said: %s", qPrintable(text));
    QCOMPARE(robot.exitCode(), 0);

    qInfo("received: %d GLOBAL_POSITION_INT, %d GPS_RAW_INT, %d frame verdicts, %d detections, %d pickups, %d truth",
          seen.globalPositions, seen.gpsRaw, seen.verdicts, seen.detections, seen.pickups, seen.truths);
    QVERIFY(seen.truth.has_value());
    qInfo("truth at %.0f simulated s: %d of %d picked, %d driven over", double(seen.truth->time_usec) * 1e-6,
          seen.truth->items_collected, seen.truth->items_total, seen.truth->items_driven_over);
    QCOMPARE(int(seen.truth->items_total), 6);
    QVERIFY(seen.truth->items_driven_over >= 5);
    QVERIFY(seen.globalPositions > 10);
    QVERIFY(seen.verdicts > 1000);
    // regression: every verdict carries its patch's position (it was 0, 0)
    QCOMPARE(seen.verdictsInField, seen.verdicts);
    // Every detection ends in a pickup report; a bounded retry (the item still in view) adds one
    // report per extra attempt.
    QVERIFY2(seen.pickups >= seen.detections && seen.pickups <= 3 * seen.detections,
             qPrintable(QString("%1 pickups for %2 detections").arg(seen.pickups).arg(seen.detections)));
    // The extensions of the truth: the stages nest, the figures are measured.
    QVERIFY(seen.truth->items_detected <= seen.truth->items_driven_over);
    QVERIFY(seen.truth->items_picked_of_detected <= seen.truth->items_detected);
    QCOMPARE(int(seen.truth->mission_done), 1);
    QVERIFY(seen.truth->mission_s > 100);
    QVERIFY(seen.truth->position_rms_m > 0 && seen.truth->position_rms_m < 0.05);
    QVERIFY(seen.truth->crosstrack_max_m >= seen.truth->crosstrack_rms_m);
    QVERIFY(seen.texts.join(QLatin1Char('\n')).contains(QStringLiteral("done: coverage complete")));
    // Regression (found looking at the station's messages): the end-of-trial truth goes out three
    // times for a lossy link, and its message went with it, so the operator read it three times.
    QCOMPARE(seen.texts.filter(QRegularExpression(QStringLiteral("^truth: "))).size(), 1);
    QCOMPARE(seen.truths >= 3, true); // the truth itself is still repeated
    // Regression: a missed item was an INFO message like any other; it is a warning (4). Seed 4
    // misses one (the same seed, the same trial).
    int failed = 0;
    for (qsizetype i = 0; i < seen.texts.size(); ++i)
        if (seen.texts[i].startsWith(QStringLiteral("pickup failed: "))) {
            ++failed;
            QCOMPARE(seen.severities[i], 4);
        } else if (seen.texts[i].startsWith(QStringLiteral("picked: "))) {
            QCOMPARE(seen.severities[i], 6);
        }
    QVERIFY(failed >= 1);
}

void TestOnboardSim::correctionsOverTheLinkDecideTheFix()
{
    // --corrections link: the simulated receiver is RTK fixed only while the station relays RTCM
    // (GPS_RTCM_DATA), and drops to float a few seconds after the relay stops.
    const quint16 port = freeUdpPort();
    link::MavlinkLink station(QStringLiteral("udp://:%1").arg(port), vehicle::kStationSysid, vehicle::kStationCompid);
    vehicle::VehicleDirectory directory(station);
    vehicle::RtcmSender relay(station);
    int lastFixType = -1;
    QObject::connect(&directory, &vehicle::VehicleDirectory::vehicleAppeared, [&](vehicle::VehicleSession* v) {
        QObject::connect(v, &vehicle::VehicleSession::gpsRaw,
                         [&](const msg::GpsRawInt& g) { lastFixType = g.fix_type; });
    });
    station.start();
    directory.start();
    QProcess robot;
    robot.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    robot.start(test::binary(QStringLiteral("parkbot-onboard")),
                {QStringLiteral("--sim"), QStringLiteral("--field"),
                 test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")), QStringLiteral("--corrections"),
                 QStringLiteral("link"), QStringLiteral("--link"), QStringLiteral("udp://127.0.0.1:%1").arg(port)});
    QVERIFY(robot.waitForStarted(5000));
    QTRY_VERIFY_WITH_TIMEOUT(directory.vehicle(vehicle::kRobotSysid) != nullptr, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(lastFixType >= 0, 5000);
    QVERIFY2(lastFixType < 5, qPrintable(QString::number(lastFixType))); // no corrections yet: no RTK

    // A 1005 station message (any payload with the type in its first 12 bits), framed with CRC-24Q.
    std::vector<std::uint8_t> payload(19, 0);
    payload[0] = 0x3E;
    payload[1] = 0xD0;
    const std::string frame = gnss::rtcm3Frame(payload);
    const QByteArray rtcm(frame.data(), static_cast<qsizetype>(frame.size()));
    QTimer sender;
    QObject::connect(&sender, &QTimer::timeout, [&] { relay.send(rtcm); });
    sender.start(1000);
    relay.send(rtcm);
    QTRY_VERIFY2_WITH_TIMEOUT(lastFixType == 6, qPrintable(QString::number(lastFixType)), 12000); // RTK fixed
    sender.stop();
    QTRY_VERIFY2_WITH_TIMEOUT(lastFixType == 5, qPrintable(QString::number(lastFixType)), 12000); // float
    robot.kill();
    robot.waitForFinished(5000);
}

void TestOnboardSim::radioBudgetAtRealTime()
{
    // What the robot sends at the default rates while it runs a mission in real time, per
    // message, against a 57,600 baud radio's ~5 KB/s for both directions together.
    const quint16 port = freeUdpPort();
    link::MavlinkLink station(QStringLiteral("udp://:%1").arg(port), vehicle::kStationSysid, vehicle::kStationCompid);
    vehicle::VehicleDirectory directory(station);
    std::map<std::uint32_t, std::pair<int, std::size_t>> perId; // frames, bytes on the wire
    bool counting = false;
    QObject::connect(&directory, &vehicle::VehicleDirectory::vehicleAppeared, [&](vehicle::VehicleSession* v) {
        QObject::connect(v, &vehicle::VehicleSession::frameFromVehicle, [&](const mavlink::Frame& f) {
            if (!counting)
                return;
            auto& e = perId[f.msgid];
            ++e.first;
            e.second += mavlink::serialize(f).size();
        });
    });
    station.start();
    directory.start();
    QProcess robot;
    robot.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    robot.start(test::binary(QStringLiteral("parkbot-onboard")),
                {QStringLiteral("--sim"), QStringLiteral("--field"),
                 test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")), QStringLiteral("--seed"),
                 QStringLiteral("2"), QStringLiteral("--link"), QStringLiteral("udp://127.0.0.1:%1").arg(port)});
    QVERIFY(robot.waitForStarted(5000));
    QTRY_VERIFY_WITH_TIMEOUT(directory.vehicle(vehicle::kRobotSysid) != nullptr, 10000);
    vehicle::VehicleSession* v = directory.vehicle(vehicle::kRobotSysid);
    QTest::qWait(1500);
    std::optional<vehicle::CommandOutcome> armed, started;
    v->arm(true, [&](const vehicle::CommandOutcome& o) { armed = o; });
    QTRY_VERIFY_WITH_TIMEOUT(armed && armed->success(), 5000);
    v->startMission([&](const vehicle::CommandOutcome& o) { started = o; });
    QTRY_VERIFY_WITH_TIMEOUT(started && started->success(), 5000);
    // custom_mode 2 = running (after the heading creep and the RTK hold-off)
    QTRY_VERIFY_WITH_TIMEOUT(v->state().customMode == 2, 15000);
    const link::LinkStats before = station.statistics();
    counting = true;
    const double window_s = 20.0;
    QTest::qWait(static_cast<int>(window_s * 1000));
    counting = false;
    const link::LinkStats after = station.statistics();
    robot.kill();
    robot.waitForFinished(5000);

    std::size_t robotBytes = 0;
    for (const auto& [id, e] : perId) {
        robotBytes += e.second;
        qInfo("msgid %6u: %5.1f frames/s %7.1f B/s", id, e.first / window_s, double(e.second) / window_s);
    }
    const double in_Bps = double(after.bytesIn - before.bytesIn) / window_s;
    const double out_Bps = double(after.bytesOut - before.bytesOut) / window_s;
    qInfo("robot -> station %.0f B/s (frames %.0f B/s), station -> robot %.0f B/s, both %.0f B/s of ~5000", in_Bps,
          double(robotBytes) / window_s, out_Bps, in_Bps + out_Bps);
    QVERIFY(in_Bps > 100); // telemetry really flowed
    QVERIFY2(in_Bps + out_Bps < 5000, qPrintable(QString::number(in_Bps + out_Bps)));
}

void TestOnboardSim::badCommandLinesAreRefused()
{
    QProcess p;
    p.start(test::binary(QStringLiteral("parkbot-onboard")), {QStringLiteral("--sim")});
    QVERIFY(p.waitForFinished(10000));
    QCOMPARE(p.exitCode(), 2);
    QVERIFY(p.readAllStandardError().contains("--sim needs --field FIELD"));

    p.start(test::binary(QStringLiteral("parkbot-onboard")),
            {QStringLiteral("--sim"), QStringLiteral("--field"), test::sharedData(QStringLiteral("fields/f2c-strips.geojson"))});
    QVERIFY(p.waitForFinished(10000));
    QCOMPARE(p.exitCode(), 1);
    QVERIFY(p.readAllStandardError().contains("not closed"));

    p.start(test::binary(QStringLiteral("parkbot-onboard")), {QStringLiteral("--sim"), QStringLiteral("--field"),
                                                             QStringLiteral("x.geojson"), QStringLiteral("--speed-up"),
                                                             QStringLiteral("fast")});
    QVERIFY(p.waitForFinished(10000));
    QCOMPARE(p.exitCode(), 2);
    QVERIFY(p.readAllStandardError().contains("--speed-up fast"));
}

QTEST_GUILESS_MAIN(TestOnboardSim)
#include "test_onboard_sim.moc"
