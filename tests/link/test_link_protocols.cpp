// Protocol endpoints over a real UDP link pair (no impairment): heartbeat and link-loss,
// commands (outcomes, IN_PROGRESS, execute-once), mission and fence transfer both ways,
// interrupted and refused uploads keeping the current mission.
#include "link_harness.hpp"

#include "parkbot/comms/vehicle/command_receiver.hpp"
#include "parkbot/comms/vehicle/command_sender.hpp"
#include "parkbot/comms/vehicle/heartbeat_service.hpp"
#include "parkbot/comms/vehicle/mission_client.hpp"
#include "parkbot/comms/vehicle/mission_server.hpp"

#include "parkbot/core/error.hpp"

#include <QSignalSpy>
#include <QTimer>

#include <random>

using namespace parkbot::comms;
using namespace parkbot::comms::vehicle;
using parkbot::test::LinkPair;

namespace {

std::vector<MissionItem> randomMission(std::size_t n, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> lat(47.0, 47.01), lon(8.0, 8.01);
    std::vector<parkbot::GeoPoint> pts;
    for (std::size_t i = 0; i < n; ++i)
        pts.push_back({lat(rng), lon(rng), 0});
    return waypointsToItems(pts, 0.3f);
}

bool sameItems(const std::vector<MissionItem>& a, const std::vector<MissionItem>& b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].command != b[i].command || a[i].seq != b[i].seq
            || a[i].param1 != b[i].param1 || a[i].param2 != b[i].param2 || a[i].frame != b[i].frame)
            return false;
    return true;
}

mavlink::msg::CommandLong commandWith(std::uint16_t command, float p1, std::uint8_t confirmation)
{
    mavlink::msg::CommandLong c;
    c.command = command;
    c.param1 = p1;
    c.target_system = kRobotSysid;
    c.target_component = kRobotCompid;
    c.confirmation = confirmation;
    return c;
}

} // namespace

class TestLinkProtocols : public QObject {
    Q_OBJECT
private slots:
    void heartbeatAndLinkLoss();
    void commandOutcomes();
    void commandInProgress();
    void commandTimesOutWithAVisibleOutcome();
    void resentCommandExecutesOnce();
    void regressionLateAckDoesNotCompleteNextCommand();
    void missionUploadAndDownload();
    void fenceRoundTrip();
    void interruptedUploadKeepsCurrentMission();
    void invalidUploadKeepsCurrentMission();
    void emptyUploadClears();
};

void TestLinkProtocols::heartbeatAndLinkLoss()
{
    LinkPair p;
    mavlink::msg::Heartbeat robotHb;
    robotHb.type = kMavTypeGroundRover;
    robotHb.system_status = 4; // MAV_STATE_ACTIVE
    HeartbeatService::Options fast;
    fast.interval_ms = 100;
    fast.lossTimeout_ms = 400;
    HeartbeatService robot(*p.robot, robotHb, fast);
    mavlink::msg::Heartbeat gcsHb;
    gcsHb.type = kMavTypeGcs;
    HeartbeatService station(*p.station, gcsHb, fast);
    QSignalSpy found(&station, &HeartbeatService::peerFound);
    QSignalSpy lost(&station, &HeartbeatService::peerLost);
    QSignalSpy robotFound(&robot, &HeartbeatService::peerFound);
    robot.start();
    station.start();
    QTRY_COMPARE_WITH_TIMEOUT(found.count(), 1, 3000);
    QCOMPARE(found.front().front().value<std::uint8_t>(), kRobotSysid);
    QTRY_COMPARE_WITH_TIMEOUT(robotFound.count(), 1, 3000); // the station answers the robot
    QVERIFY(station.isAlive(kRobotSysid));
    QCOMPARE(station.lastHeartbeat(kRobotSysid).system_status, std::uint8_t(4));
    QCOMPARE(station.lastHeartbeat(kRobotSysid).mavlink_version, std::uint8_t(3));
    // The robot goes silent: lost after the timeout, not before.
    QElapsedTimer t;
    t.start();
    robot.stop();
    QTRY_COMPARE_WITH_TIMEOUT(lost.count(), 1, 3000);
    QVERIFY2(t.elapsed() >= 300, qPrintable(QString::number(t.elapsed())));
    QVERIFY(!station.isAlive(kRobotSysid));
    robot.start();
    QTRY_COMPARE_WITH_TIMEOUT(found.count(), 2, 3000);
}

void TestLinkProtocols::commandOutcomes()
{
    LinkPair p;
    QVERIFY(p.introduce());
    CommandReceiver receiver(*p.robot);
    receiver.setHandler(cmd::kComponentArmDisarm, [](const mavlink::msg::CommandLong& c, CommandSource) {
        return CommandReply{c.param1 == 1.0f ? MavResult::Accepted : MavResult::Denied, 0, 7};
    });
    CommandSender sender(*p.station, kRobotSysid, kRobotCompid);
    std::vector<CommandOutcome> outcomes;
    auto keep = [&](const CommandOutcome& o) { outcomes.push_back(o); };
    sender.send(cmd::kComponentArmDisarm, {1.0f}, keep);
    sender.send(cmd::kComponentArmDisarm, {0.5f}, keep); // queued behind the first (same number)
    sender.send(cmd::kDoSetMode, {1.0f}, keep);          // no handler
    QTRY_COMPARE_WITH_TIMEOUT(outcomes.size(), std::size_t(3), 5000);
    std::map<std::uint16_t, std::vector<MavResult>> by;
    for (const auto& o : outcomes) {
        QVERIFY(o.acked);
        by[o.command].push_back(o.result);
    }
    QCOMPARE(by[cmd::kComponentArmDisarm], (std::vector<MavResult>{MavResult::Accepted, MavResult::Denied}));
    QCOMPARE(by[cmd::kDoSetMode], (std::vector<MavResult>{MavResult::Unsupported}));
    QCOMPARE(outcomes.front().resultParam2, 7);
    QVERIFY(outcomes.front().describe().contains(QStringLiteral("accepted")));
    QCOMPARE(receiver.executed(), quint64(2));
}

void TestLinkProtocols::commandInProgress()
{
    LinkPair p;
    QVERIFY(p.introduce());
    CommandReceiver receiver(*p.robot);
    int runs = 0;
    receiver.setHandler(cmd::kMissionStart, [&](const mavlink::msg::CommandLong&, CommandSource from) {
        ++runs;
        // Long-running: report 40% now, finish 300 ms later (longer than the ack timeout,
        // so a sender that did not honour IN_PROGRESS would resend or give up).
        QTimer::singleShot(300, &receiver, [&receiver, from] {
            receiver.finish(from, cmd::kMissionStart, CommandReply{MavResult::Accepted, 100, 0});
        });
        return CommandReply{MavResult::InProgress, 40, 0};
    });
    CommandSender::Options o;
    o.ackTimeout_ms = 50;
    o.maxAttempts = 3;
    CommandSender sender(*p.station, kRobotSysid, kRobotCompid, o);
    QSignalSpy progress(&sender, &CommandSender::progress);
    std::optional<CommandOutcome> outcome;
    sender.send(cmd::kMissionStart, {}, [&](const CommandOutcome& r) { outcome = r; });
    QTRY_VERIFY_WITH_TIMEOUT(outcome.has_value(), 5000);
    QVERIFY(outcome->success());
    QVERIFY(progress.count() >= 1);
    QCOMPARE(progress.front().at(2).toInt(), 40);
    QVERIFY(outcome->elapsed_s >= 0.25);
    QCOMPARE(runs, 1);
}

void TestLinkProtocols::commandTimesOutWithAVisibleOutcome()
{
    LinkPair p;
    QVERIFY(p.introduce());
    // No receiver on the robot: nobody acks.
    CommandSender::Options o;
    o.ackTimeout_ms = 40;
    o.maxAttempts = 4;
    CommandSender sender(*p.station, kRobotSysid, kRobotCompid, o);
    int sentToRobot = 0;
    std::vector<std::uint8_t> confirmations;
    QObject::connect(p.robot.get(), &link::MavlinkLink::frameReceived, [&](const mavlink::Frame& f) {
        if (auto c = mavlink::decode<mavlink::msg::CommandLong>(f)) {
            ++sentToRobot;
            confirmations.push_back(c->confirmation);
        }
    });
    std::optional<CommandOutcome> outcome;
    sender.send(cmd::kComponentArmDisarm, {1.0f}, [&](const CommandOutcome& r) { outcome = r; });
    QTRY_VERIFY_WITH_TIMEOUT(outcome.has_value(), 5000);
    QVERIFY(!outcome->acked);
    QCOMPARE(outcome->attempts, 4);
    QVERIFY(outcome->describe().contains(QStringLiteral("no answer")));
    QTRY_COMPARE_WITH_TIMEOUT(sentToRobot, 4, 2000);
    QCOMPARE(confirmations, (std::vector<std::uint8_t>{0, 1, 2, 3}));
    QCOMPARE(sender.pending(), 0);
}

void TestLinkProtocols::resentCommandExecutesOnce()
{
    LinkPair p;
    QVERIFY(p.introduce());
    CommandReceiver receiver(*p.robot);
    std::vector<float> executed;
    receiver.setHandler(cmd::kUser1, [&](const mavlink::msg::CommandLong& c, CommandSource) {
        executed.push_back(c.param1);
        return CommandReply{};
    });
    int acks = 0;
    QObject::connect(p.station.get(), &link::MavlinkLink::frameReceived,
                     [&](const mavlink::Frame& f) { acks += mavlink::decode<mavlink::msg::CommandAck>(f) ? 1 : 0; });
    mavlink::Sender s{kStationSysid, kStationCompid, 0};
    const auto send = [&](const mavlink::Frame& f) { p.station->sendFrame(f, mavlink::msg::CommandLong::kCrcExtra); };
    // 1: first transmission, a resend, the same frame duplicated, and a late copy of the
    // first transmission arriving after the resend (reordering).
    const mavlink::Frame first = mavlink::encode(commandWith(cmd::kUser1, 1, 0), s);
    send(first);
    send(mavlink::encode(commandWith(cmd::kUser1, 1, 1), s));
    send(first);
    // 2: the resend arrives before the (delayed) original.
    const mavlink::Frame original2 = mavlink::encode(commandWith(cmd::kUser1, 2, 0), s);
    send(mavlink::encode(commandWith(cmd::kUser1, 2, 1), s));
    send(original2);
    // 3: a new command with the same parameters as 2's neighbour 1 sent fresh later is
    // new: parameter 3 is distinct, sent once.
    send(mavlink::encode(commandWith(cmd::kUser1, 3, 0), s));
    QTRY_COMPARE_WITH_TIMEOUT(acks, 6, 3000);
    QCOMPARE(executed, (std::vector<float>{1, 2, 3}));
    QCOMPARE(receiver.repeatsAnswered(), quint64(3));
    // The same command again, fresh (confirmation 0, new frame) after one that went
    // through first time: a deliberate repeat, executed again.
    send(mavlink::encode(commandWith(cmd::kUser1, 3, 0), s));
    QTRY_COMPARE_WITH_TIMEOUT(acks, 7, 3000);
    QCOMPARE(executed, (std::vector<float>{1, 2, 3, 3}));
}

void TestLinkProtocols::regressionLateAckDoesNotCompleteNextCommand()
{
    // Found by test_link_lossy: a delayed copy of command A's ack arrived after the sender
    // had started command B with the same number, and completed B as accepted although B
    // never reached the robot. Here the robot acks A at once and again 60 ms later (a late
    // duplicate), and never answers B: B must end without an ack.
    LinkPair p;
    QVERIFY(p.introduce());
    mavlink::Sender robotSide{kRobotSysid, kRobotCompid, 0};
    QObject::connect(p.robot.get(), &link::MavlinkLink::frameReceived, [&](const mavlink::Frame& f) {
        const auto c = mavlink::decode<mavlink::msg::CommandLong>(f);
        if (!c || c->param1 != 1.0f)
            return; // B (param1 2) is "lost"
        mavlink::msg::CommandAck a;
        a.command = c->command;
        a.target_system = kStationSysid;
        a.target_component = kStationCompid;
        const mavlink::Frame ackFrame = mavlink::encode(a, robotSide);
        p.robot->sendFrame(ackFrame, mavlink::msg::CommandAck::kCrcExtra);
        QTimer::singleShot(60, p.robot.get(), [&p, ackFrame] { p.robot->sendFrame(ackFrame, mavlink::msg::CommandAck::kCrcExtra); });
    });
    CommandSender::Options o;
    o.ackTimeout_ms = 100;
    o.maxAttempts = 2;
    CommandSender sender(*p.station, kRobotSysid, kRobotCompid, o);
    std::optional<CommandOutcome> a, b;
    sender.send(cmd::kUser1, {1.0f}, [&](const CommandOutcome& r) { a = r; });
    sender.send(cmd::kUser1, {2.0f}, [&](const CommandOutcome& r) { b = r; });
    QTRY_VERIFY_WITH_TIMEOUT(a.has_value() && b.has_value(), 5000);
    QVERIFY(a->success());
    QVERIFY2(!b->acked, qPrintable(b->describe()));
    QCOMPARE(b->attempts, 2);
}

void TestLinkProtocols::missionUploadAndDownload()
{
    LinkPair p;
    QVERIFY(p.introduce());
    MissionServer server(*p.robot);
    MissionClient client(*p.station, kRobotSysid, kRobotCompid);
    QSignalSpy replaced(&server, &MissionServer::missionReplaced);
    const auto items = randomMission(120, 7);
    std::optional<MissionTransferResult> up;
    QVERIFY(client.upload(MissionType::Mission, items, [&](const MissionTransferResult& r) { up = r; }));
    QVERIFY(client.busy());
    // A second transfer while one runs is refused with a visible result, not queued silently.
    std::optional<MissionTransferResult> refused;
    QVERIFY(!client.download(MissionType::Mission, [&](const MissionTransferResult& r) { refused = r; }));
    QVERIFY(refused && !refused->ok && refused->error.contains(QStringLiteral("another transfer")));
    QTRY_VERIFY_WITH_TIMEOUT(up.has_value(), 10000);
    QVERIFY2(up->ok, qPrintable(up->error));
    QCOMPARE(replaced.count(), 1);
    QVERIFY(sameItems(server.current(MissionType::Mission), items));

    std::optional<MissionTransferResult> down;
    QVERIFY(client.download(MissionType::Mission, [&](const MissionTransferResult& r) { down = r; }));
    QTRY_VERIFY_WITH_TIMEOUT(down.has_value(), 10000);
    QVERIFY2(down->ok, qPrintable(down->error));
    QVERIFY(sameItems(down->items, items));
}

void TestLinkProtocols::fenceRoundTrip()
{
    LinkPair p;
    QVERIFY(p.introduce());
    MissionServer server(*p.robot);
    server.setValidator([](MissionType t, const std::vector<MissionItem>& items) -> std::optional<std::string> {
        if (t != MissionType::Fence)
            return std::nullopt;
        try {
            itemsToFence(items);
            return std::nullopt;
        } catch (const parkbot::Error& e) {
            return std::string(e.what());
        }
    });
    MissionClient client(*p.station, kRobotSysid, kRobotCompid);
    FencePolygons fence;
    fence.inclusion = {{47.0, 8.0, 0}, {47.0, 8.001, 0}, {47.001, 8.001, 0}, {47.001, 8.0, 0}};
    fence.exclusions = {{{47.0002, 8.0002, 0}, {47.0002, 8.0004, 0}, {47.0004, 8.0003, 0}},
                        {{47.0006, 8.0006, 0}, {47.0006, 8.0008, 0}, {47.0008, 8.0008, 0}, {47.0008, 8.0006, 0}}};
    std::optional<MissionTransferResult> up, down;
    client.upload(MissionType::Fence, fenceToItems(fence), [&](const MissionTransferResult& r) { up = r; });
    QTRY_VERIFY_WITH_TIMEOUT(up.has_value(), 10000);
    QVERIFY2(up->ok, qPrintable(up->error));
    QVERIFY(server.current(MissionType::Mission).empty()); // types are kept apart
    client.download(MissionType::Fence, [&](const MissionTransferResult& r) { down = r; });
    QTRY_VERIFY_WITH_TIMEOUT(down.has_value(), 10000);
    QVERIFY2(down->ok, qPrintable(down->error));
    const FencePolygons back = itemsToFence(down->items);
    QCOMPARE(back.inclusion.size(), std::size_t(4));
    QCOMPARE(back.exclusions.size(), std::size_t(2));
    QCOMPARE(back.exclusions[1].size(), std::size_t(4));
    QVERIFY(std::abs(back.exclusions[0][2].lat_deg - 47.0004) < 1e-7);
    QVERIFY(std::abs(back.inclusion[1].lon_deg - 8.001) < 1e-7);
}

void TestLinkProtocols::interruptedUploadKeepsCurrentMission()
{
    LinkPair p;
    QVERIFY(p.introduce());
    MissionServer::Options so;
    so.itemTimeout_ms = 30;
    so.maxItemRetries = 5;
    MissionServer server(*p.robot, so);
    const auto current = randomMission(5, 1);
    server.setCurrent(MissionType::Mission, current);
    QSignalSpy failed(&server, &MissionServer::uploadFailed);
    QSignalSpy replaced(&server, &MissionServer::missionReplaced);
    MissionClient::Options co;
    co.ackTimeout_ms = 100;
    co.maxRetries = 3;
    auto client = std::make_unique<MissionClient>(*p.station, kRobotSysid, kRobotCompid, co);
    std::optional<MissionTransferResult> up;
    client->upload(MissionType::Mission, randomMission(200, 2), [&](const MissionTransferResult& r) { up = r; });
    // Cut the station off after some items: it stops answering requests.
    int requests = 0;
    QObject::connect(p.station.get(), &link::MavlinkLink::frameReceived, [&](const mavlink::Frame& f) {
        if (f.msgid == mavlink::msg::MissionRequestInt::kId && ++requests == 20)
            client.reset();
    });
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
    QVERIFY2(failed.front().at(1).toString().contains(QStringLiteral("current mission kept")),
             qPrintable(failed.front().at(1).toString()));
    QCOMPARE(replaced.count(), 0);
    QVERIFY(sameItems(server.current(MissionType::Mission), current));
    QVERIFY(!server.uploadInProgress());
}

void TestLinkProtocols::invalidUploadKeepsCurrentMission()
{
    LinkPair p;
    QVERIFY(p.introduce());
    MissionServer server(*p.robot);
    FencePolygons good;
    good.inclusion = {{47.0, 8.0, 0}, {47.0, 8.001, 0}, {47.001, 8.001, 0}};
    server.setCurrent(MissionType::Fence, fenceToItems(good));
    server.setValidator([](MissionType, const std::vector<MissionItem>& items) -> std::optional<std::string> {
        try {
            itemsToFence(items);
            return std::nullopt;
        } catch (const parkbot::Error& e) {
            return std::string(e.what());
        }
    });
    QSignalSpy failed(&server, &MissionServer::uploadFailed);
    MissionClient client(*p.station, kRobotSysid, kRobotCompid);
    auto bad = fenceToItems(good);
    bad[1].param1 = 4; // vertex count disagrees with its polygon
    std::optional<MissionTransferResult> up;
    client.upload(MissionType::Fence, bad, [&](const MissionTransferResult& r) { up = r; });
    QTRY_VERIFY_WITH_TIMEOUT(up.has_value(), 5000);
    QVERIFY(!up->ok);
    QCOMPARE(up->result, MissionResult::Invalid);
    QVERIFY2(up->error.contains(QStringLiteral("invalid")), qPrintable(up->error));
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed.front().at(1).toString().contains(QStringLiteral("fence item 1")), qPrintable(failed.front().at(1).toString()));
    QVERIFY(sameItems(server.current(MissionType::Fence), fenceToItems(good)));
}

void TestLinkProtocols::emptyUploadClears()
{
    LinkPair p;
    QVERIFY(p.introduce());
    MissionServer server(*p.robot);
    server.setCurrent(MissionType::Mission, randomMission(3, 3));
    MissionClient client(*p.station, kRobotSysid, kRobotCompid);
    std::optional<MissionTransferResult> up;
    client.upload(MissionType::Mission, {}, [&](const MissionTransferResult& r) { up = r; });
    QTRY_VERIFY_WITH_TIMEOUT(up.has_value(), 5000);
    QVERIFY2(up->ok, qPrintable(up->error));
    QVERIFY(server.current(MissionType::Mission).empty());
}

QTEST_GUILESS_MAIN(TestLinkProtocols)
#include "test_link_protocols.moc"
