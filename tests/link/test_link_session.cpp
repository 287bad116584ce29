// Station and robot endpoints end to end over real UDP: the station's VehicleDirectory
// finds the robot, a VehicleSession follows its state and telemetry and commands it; the
// robot's RobotEndpoint executes, applies stream rates and notices a lost station.
#include "link_harness.hpp"

#include "parkbot/comms/vehicle/robot_endpoint.hpp"
#include "parkbot/comms/vehicle/param_protocol.hpp"
#include "parkbot/comms/vehicle/rtcm_relay.hpp"
#include "parkbot/comms/vehicle/vehicle_directory.hpp"

#include "parkbot/core/error.hpp"

#include <QSignalSpy>

#include <cstring>
#include <random>

using namespace parkbot::comms;
using namespace parkbot::comms::vehicle;
using parkbot::test::LinkPair;

class TestLinkSession : public QObject {
    Q_OBJECT
private slots:
    void stationFindsCommandsAndWatchesRobot();
    void regressionFirstHeartbeatSetsSessionState();
    void rtcmRelayReassembles();
    void parameters();
};

void TestLinkSession::stationFindsCommandsAndWatchesRobot()
{
    LinkPair p;
    HeartbeatService::Options fast;
    fast.interval_ms = 100;
    fast.lossTimeout_ms = 500;
    mavlink::msg::Heartbeat own;
    own.type = kMavTypeGroundRover;
    own.system_status = 3; // standby
    RobotEndpoint::Options ro;
    ro.heartbeat = fast;
    RobotEndpoint robot(*p.robot, own, ro);
    robot.rates().setDefault(mavlink::msg::GlobalPositionInt::kId, 200000); // 5 Hz
    robot.commands().setHandler(cmd::kComponentArmDisarm, [&](const mavlink::msg::CommandLong& c, CommandSource) {
        auto hb = robot.heartbeat().own();
        hb.base_mode = c.param1 == 1.0f ? 128 : 0;
        robot.heartbeat().setOwn(hb);
        return CommandReply{};
    });
    VehicleDirectory station(*p.station, fast);
    QSignalSpy appeared(&station, &VehicleDirectory::vehicleAppeared);
    QSignalSpy stationFound(&robot, &RobotEndpoint::stationFound);
    QSignalSpy stationLost(&robot, &RobotEndpoint::stationLost);
    robot.start();
    station.start();
    QTRY_COMPARE_WITH_TIMEOUT(appeared.count(), 1, 3000);
    VehicleSession* v = station.vehicle(kRobotSysid);
    QVERIFY(v);
    QCOMPARE(v->state().type, kMavTypeGroundRover);
    QVERIFY(v->state().linkAlive);
    QTRY_COMPARE_WITH_TIMEOUT(stationFound.count(), 1, 3000);

    // Telemetry: the robot offers position at 50 Hz, its 5 Hz stream rate lets ~1 in 10 out.
    QSignalSpy positions(v, &VehicleSession::globalPosition);
    QSignalSpy texts(v, &VehicleSession::statusText);
    mavlink::msg::GlobalPositionInt gp;
    gp.lat = 473977420;
    gp.lon = 85455940;
    int offered = 0, sent = 0;
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 1000) {
        ++offered;
        sent += robot.sendTelemetry(gp) ? 1 : 0;
        QTest::qWait(20);
    }
    QVERIFY2(sent >= 4 && sent <= 7, qPrintable(QString::number(sent)));
    QTRY_COMPARE_WITH_TIMEOUT(positions.count(), sent, 2000);
    QCOMPARE(positions.front().front().value<mavlink::msg::GlobalPositionInt>().lat, 473977420);
    robot.statusText(6, QStringLiteral("Parkbot ready"));
    QTRY_COMPARE_WITH_TIMEOUT(texts.count(), 1, 2000);
    QCOMPARE(texts.front().at(1).toString(), QStringLiteral("Parkbot ready"));
    // Longer than STATUSTEXT's 50 bytes: chunked by the robot, joined by the session (it was cut).
    const QString longText = QStringLiteral("pickup: still trash in view after attempt 1, raking again \u2026 (m\u00e4h)");
    QVERIFY(longText.toUtf8().size() > 50);
    robot.statusText(4, longText);
    QTRY_COMPARE_WITH_TIMEOUT(texts.count(), 2, 2000);
    QCOMPARE(texts.at(1).at(1).toString(), longText);
    QCOMPARE(texts.at(1).at(0).toInt(), 4);

    // Commands through the session; the state follows the robot's next heartbeat.
    std::optional<CommandOutcome> armed;
    v->arm(true, [&](const CommandOutcome& o) { armed = o; });
    QTRY_VERIFY_WITH_TIMEOUT(armed.has_value(), 3000);
    QVERIFY(armed->success());
    QTRY_VERIFY_WITH_TIMEOUT(v->state().armed, 3000);
    std::optional<CommandOutcome> rate, refused;
    v->setMessageInterval(mavlink::msg::GlobalPositionInt::kId, -1, [&](const CommandOutcome& o) { rate = o; });
    v->setMessageInterval(mavlink::msg::Attitude::kId, 100000, [&](const CommandOutcome& o) { refused = o; });
    QTRY_VERIFY_WITH_TIMEOUT(rate.has_value() && refused.has_value(), 3000);
    QVERIFY(rate->success());
    QCOMPARE(refused->result, MavResult::Unsupported); // the robot does not produce that stream
    QCOMPARE(robot.rates().interval_us(mavlink::msg::GlobalPositionInt::kId), std::int64_t(-1));
    QVERIFY(!robot.sendTelemetry(gp));
    std::optional<CommandOutcome> pause;
    v->pause(true, [&](const CommandOutcome& o) { pause = o; });
    QTRY_VERIFY_WITH_TIMEOUT(pause.has_value(), 3000);
    QCOMPARE(pause->result, MavResult::Unsupported); // no handler registered: visible, not silent

    // The link goes quiet both ways: each side notices within its loss timeout.
    QSignalSpy lost(v, &VehicleSession::linkLost);
    p.robot->stop();
    QTRY_COMPARE_WITH_TIMEOUT(lost.count(), 1, 3000);
    QVERIFY(!v->state().linkAlive);
    QTRY_COMPARE_WITH_TIMEOUT(stationLost.count(), 1, 3000);
    QVERIFY(!robot.stationAlive());
}

void TestLinkSession::regressionFirstHeartbeatSetsSessionState()
{
    // The session used to be made after the first heartbeat had been delivered, so its
    // state stayed empty until the second one (a second later).
    LinkPair p;
    VehicleDirectory station(*p.station);
    VehicleSession* seen = nullptr;
    VehicleState stateAtAppearance;
    QObject::connect(&station, &VehicleDirectory::vehicleAppeared, [&](VehicleSession* v) {
        seen = v;
        stateAtAppearance = v->state();
    });
    mavlink::msg::Heartbeat hb;
    hb.type = kMavTypeGroundRover;
    hb.base_mode = 128;
    // Resent until heard: the station's worker may not have bound its port yet.
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
            if (!seen)
                p.robot->send(hb);
            return seen != nullptr;
        }(),
        3000);
    QCOMPARE(stateAtAppearance.type, kMavTypeGroundRover);
    QVERIFY(stateAtAppearance.armed);
}

void TestLinkSession::rtcmRelayReassembles()
{
    // Messages of 1 to 4 fragments (and an exact multiple of 180, which ends with an empty
    // fragment) through real UDP; one message loses a fragment on the way and must be
    // dropped whole, not delivered cut.
    LinkPair p;
    QVERIFY(p.introduce());
    RtcmSender sender(*p.station);
    RtcmReceiver receiver(*p.robot);
    std::vector<QByteArray> got;
    QObject::connect(&receiver, &RtcmReceiver::rtcm, [&](const QByteArray& m) { got.push_back(m); });
    std::mt19937 rng(9);
    std::vector<QByteArray> sent;
    for (int size : {23, 180, 181, 360, 500, 719}) {
        QByteArray m(size, '\0');
        for (auto& c : m)
            c = static_cast<char>(rng());
        m[0] = static_cast<char>(0xD3);
        sent.push_back(m);
        sender.send(m);
    }
    QTRY_COMPARE_WITH_TIMEOUT(got.size(), sent.size(), 3000);
    QCOMPARE(got, sent);
    // 180 bytes fit one unfragmented packet; 360 is 2 full fragments + an empty one.
    QCOMPARE(sender.packetsSent(), quint64(1 + 1 + 2 + 3 + 3 + 4));

    // Drop the second fragment of a 3-fragment message (built by hand from the fragmenter).
    QByteArray lossy(400, 'x');
    lossy[0] = static_cast<char>(0xD3);
    const auto frags = parkbot::gnss::fragmentRtcm(
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(lossy.constData()), 400), 20);
    QCOMPARE(frags.packets.size(), std::size_t(3));
    for (std::size_t i = 0; i < frags.packets.size(); ++i) {
        if (i == 1)
            continue;
        mavlink::msg::GpsRtcmData m;
        m.flags = frags.packets[i].flags;
        m.len = static_cast<std::uint8_t>(frags.packets[i].data.size());
        std::memcpy(m.data.data(), frags.packets[i].data.data(), m.len);
        p.station->send(m);
    }
    sender.send(sent[3]); // the next fragmented message, another sequence id, drops the broken one
    QTRY_COMPARE_WITH_TIMEOUT(got.size(), sent.size() + 1, 3000);
    QCOMPARE(got.back(), sent[3]);
    QCOMPARE(receiver.dropped(), quint64(1));
}

void TestLinkSession::parameters()
{
    LinkPair p;
    QVERIFY(p.introduce());
    ParamServer server(*p.robot);
    for (int i = 0; i < 30; ++i)
        server.add({"PB_TEST_" + std::to_string(i), static_cast<float>(i) * 0.5f, kParamReal32, 0.0f, 100.0f});
    server.add({"STC_CELL_M", 0.3f, kParamReal32, 0.1f, 2.0f});
    QVERIFY_THROWS_EXCEPTION(parkbot::Error, server.add({"THIS_NAME_IS_TOO_LONG", 1, kParamReal32}));
    QSignalSpy changed(&server, &ParamServer::changed);
    QSignalSpy refused(&server, &ParamServer::refused);
    ParamClient::Options o;
    o.timeout_ms = 100;
    o.maxRetries = 3;
    ParamClient client(*p.station, kRobotSysid, kRobotCompid, o);
    std::optional<ParamResult> all;
    QVERIFY(client.fetchAll([&](const ParamResult& r) { all = r; }));
    QTRY_VERIFY_WITH_TIMEOUT(all.has_value(), 5000);
    QVERIFY2(all->ok, qPrintable(all->error));
    QCOMPARE(all->values.size(), std::size_t(31));
    QCOMPARE(all->values[7].name, std::string("PB_TEST_7"));
    QCOMPARE(all->values[7].value, 3.5f);
    QCOMPARE(all->values[30].name, std::string("STC_CELL_M"));

    std::optional<ParamResult> set, bad, unknown;
    client.set("STC_CELL_M", 0.5f, kParamReal32, [&](const ParamResult& r) { set = r; });
    QTRY_VERIFY_WITH_TIMEOUT(set.has_value(), 3000);
    QVERIFY2(set->ok, qPrintable(set->error));
    QCOMPARE(*server.value("STC_CELL_M"), 0.5f);
    QCOMPARE(changed.count(), 1);
    client.set("STC_CELL_M", 7.0f, kParamReal32, [&](const ParamResult& r) { bad = r; });
    QTRY_VERIFY_WITH_TIMEOUT(bad.has_value(), 3000);
    QVERIFY(!bad->ok);
    QVERIFY2(bad->error.contains(QStringLiteral("keeps 0.5")), qPrintable(bad->error));
    QCOMPARE(refused.count(), 1);
    QCOMPARE(*server.value("STC_CELL_M"), 0.5f);
    client.set("NO_SUCH", 1.0f, kParamReal32, [&](const ParamResult& r) { unknown = r; });
    QTRY_VERIFY_WITH_TIMEOUT(unknown.has_value(), 3000);
    QVERIFY(!unknown->ok);
    QVERIFY2(unknown->error.contains(QStringLiteral("NO_SUCH")), qPrintable(unknown->error));

    // One by name: the value the robot keeps; a name it does not have fails, naming it.
    std::optional<ParamResult> read, readUnknown;
    QVERIFY(client.read("STC_CELL_M", [&](const ParamResult& r) { read = r; }));
    QTRY_VERIFY_WITH_TIMEOUT(read.has_value(), 3000);
    QVERIFY2(read->ok, qPrintable(read->error));
    QCOMPARE(read->values.size(), std::size_t(1));
    QCOMPARE(read->values[0].name, std::string("STC_CELL_M"));
    QCOMPARE(read->values[0].value, 0.5f);
    std::optional<ParamResult> refusedRead;
    QVERIFY(client.read("PB_TEST_1", {}));
    QVERIFY(!client.read("PB_TEST_2", [&](const ParamResult& r) { refusedRead = r; })); // one operation at a time
    QVERIFY(refusedRead && !refusedRead->ok);
    QTRY_VERIFY(!client.busy());
    QVERIFY(client.read("NO_SUCH", [&](const ParamResult& r) { readUnknown = r; }, 1)); // retries of its own
    QTRY_VERIFY_WITH_TIMEOUT(readUnknown.has_value(), 3000);
    QVERIFY(!readUnknown->ok);
    QVERIFY2(readUnknown->error.contains(QStringLiteral("after 1 retries reading NO_SUCH")), qPrintable(readUnknown->error));
}

QTEST_GUILESS_MAIN(TestLinkSession)
#include "test_link_session.moc"
