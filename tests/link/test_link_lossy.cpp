// The lossy-link proofs, through the seeded UDP relay (tests/tools/udp_relay.hpp) between
// two real UDP links: 30% loss each way plus duplication, reordering, delay and corruption.
//  - a 100-item mission upload succeeds every time, in < 60 s, with the default timeouts
//  - 1000 commands: >= 99.9% acked within 3 s of their first transmission, each executed once
#include "link_harness.hpp"

#include "parkbot/comms/vehicle/command_receiver.hpp"
#include "parkbot/comms/vehicle/command_sender.hpp"
#include "parkbot/comms/vehicle/mission_client.hpp"
#include "parkbot/comms/vehicle/mission_server.hpp"
#include "parkbot/comms/vehicle/image_transfer.hpp"
#include "parkbot/comms/vehicle/param_protocol.hpp"
#include "test_data.hpp"

#include <QFile>

#include <QNetworkDatagram>
#include <QSignalSpy>

#include <random>

using namespace parkbot::comms;
using namespace parkbot::comms::vehicle;
using parkbot::test::Impairments;
using parkbot::test::LinkPair;

namespace {

Impairments lossy30()
{
    Impairments i;
    i.loss = 0.30;
    i.duplicate = 0.05;
    i.reorder = 0.05;
    i.corrupt = 0.02;
    i.minDelay_ms = 1;
    i.maxDelay_ms = 15;
    i.reorderDelay_ms = 40;
    return i;
}

std::vector<MissionItem> mission(std::size_t n, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> lat(-60, 60), lon(-179, 179);
    std::vector<parkbot::GeoPoint> pts;
    for (std::size_t i = 0; i < n; ++i)
        pts.push_back({lat(rng), lon(rng), 0});
    return waypointsToItems(pts, 0.3f);
}

struct UploadRun {
    bool ok = false;
    double seconds = 0;
    int resends = 0;
    QString error;
};

UploadRun uploadThroughRelay(std::uint64_t seed, MissionServer::Options so, MissionClient::Options co)
{
    const Impairments up = lossy30(), down = lossy30();
    LinkPair p(&up, &down, seed);
    UploadRun run;
    if (!p.introduce(10000)) {
        run.error = QStringLiteral("station never heard the robot");
        return run;
    }
    MissionServer server(*p.robot, so);
    MissionClient client(*p.station, kRobotSysid, kRobotCompid, co);
    const auto items = mission(100, seed);
    std::optional<MissionTransferResult> r;
    client.upload(MissionType::Mission, items, [&](const MissionTransferResult& res) { r = res; });
    (void)QTest::qWaitFor([&] { return r.has_value(); }, 120000);
    if (!r) {
        run.error = QStringLiteral("no result");
        return run;
    }
    run.seconds = r->elapsed_s;
    run.resends = r->resends;
    run.error = r->error;
    const auto& got = server.current(MissionType::Mission);
    bool same = got.size() == items.size();
    for (std::size_t i = 0; same && i < items.size(); ++i)
        same = got[i].x == items[i].x && got[i].y == items[i].y && got[i].seq == i;
    run.ok = r->ok && same;
    if (r->ok && !same)
        run.error = QStringLiteral("robot's mission differs from the uploaded one");
    qInfo("seed %llu: upload %s in %.2f s, %d station resends; relay to robot: %llu in, %llu dropped, %llu dup, "
          "%llu corrupted",
          static_cast<unsigned long long>(seed), run.ok ? "ok" : "FAILED", run.seconds, run.resends,
          static_cast<unsigned long long>(p.relay->relay().toClientCounts().in.load()),
          static_cast<unsigned long long>(p.relay->relay().toClientCounts().dropped.load()),
          static_cast<unsigned long long>(p.relay->relay().toClientCounts().duplicated.load()),
          static_cast<unsigned long long>(p.relay->relay().toClientCounts().corrupted.load()));
    return run;
}

} // namespace

class TestLinkLossy : public QObject {
    Q_OBJECT
private slots:
    void relayIsSeededAndImpairs();
    void missionUploadAt30PercentLossDefaultTimeouts_data();
    void missionUploadAt30PercentLossDefaultTimeouts();
    void thousandCommandsAt30PercentLoss();
    void parameterListAt30PercentLoss();
    void jpegThumbnailAt30PercentLoss();
};

void TestLinkLossy::relayIsSeededAndImpairs()
{
    // The relay's decisions come from the seed: two relays with one seed drop the same
    // datagrams of the same stream.
    std::vector<std::uint64_t> dropped;
    for (int run = 0; run < 2; ++run) {
        Impairments i;
        i.loss = 0.3;
        Impairments none;
        const quint16 sink = parkbot::test::freeUdpPort();
        QUdpSocket server;
        QVERIFY(server.bind(QHostAddress::LocalHost, sink));
        parkbot::test::RelayThread relay(0, QHostAddress::LocalHost, sink, i, none, 42);
        QVERIFY(relay.started());
        QUdpSocket client;
        std::vector<int> arrived;
        for (int k = 0; k < 200; ++k)
            client.writeDatagram(QByteArray::number(k), QHostAddress::LocalHost, relay.relay().port());
        // Done when every datagram is either dropped or delivered, and every delivered one has
        // arrived. Regression: waiting only for "all in, all delivered arrived" ended at once when
        // the relay had taken in all 200 but sent none yet (both counts 0), failing 2 runs in 6.
        const parkbot::test::RelayCounts& counts = relay.relay().toServerCounts();
        (void)QTest::qWaitFor(
            [&] {
                while (server.hasPendingDatagrams())
                    arrived.push_back(server.receiveDatagram().data().toInt());
                return counts.in.load() == 200 && counts.delivered.load() + counts.dropped.load() == 200 + counts.duplicated.load()
                       && arrived.size() == counts.delivered.load();
            },
            5000);
        QCOMPARE(relay.relay().toServerCounts().in.load(), std::uint64_t(200));
        std::uint64_t sum = 0;
        for (int a : arrived)
            sum = sum * 31 + static_cast<std::uint64_t>(a);
        dropped.push_back(relay.relay().toServerCounts().dropped.load() * 1000003 + sum);
        const auto d = relay.relay().toServerCounts().dropped.load();
        QVERIFY2(d > 40 && d < 80, qPrintable(QString::number(d))); // 30% of 200, +-4.6 sigma
    }
    QCOMPARE(dropped[0], dropped[1]);
}

void TestLinkLossy::missionUploadAt30PercentLossDefaultTimeouts_data()
{
    QTest::addColumn<quint64>("seed");
    QTest::newRow("seed 1") << quint64(1);
#ifdef PARKBOT_LINK_SOAK
    // test_link_lossy_soak (LABEL soak): many more seeds for "succeeds every time".
    for (quint64 seed = 2; seed <= 22; ++seed)
        QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed))) << seed;
#endif
}

void TestLinkLossy::missionUploadAt30PercentLossDefaultTimeouts()
{
    QFETCH(quint64, seed);
    const UploadRun run = uploadThroughRelay(seed, MissionServer::Options{}, MissionClient::Options{});
    QVERIFY2(run.ok, qPrintable(run.error));
    QVERIFY2(run.seconds < 60.0, qPrintable(QString::number(run.seconds)));
}

void TestLinkLossy::thousandCommandsAt30PercentLoss()
{
    const Impairments up = lossy30(), down = lossy30();
    LinkPair p(&up, &down, 1000);
    QVERIFY(p.introduce(10000));
    CommandReceiver receiver(*p.robot);
    // 15 command numbers (MAV_CMD_WAYPOINT_USER_1 .. MAV_CMD_USER_5) keep 15 commands in
    // flight at once; param1 numbers every command so each execution is identified.
    constexpr int kCommands = 1000;
    std::vector<int> executions(kCommands, 0);
    std::vector<std::uint16_t> numbers;
    for (std::uint16_t c = 31000; c <= 31014; ++c) {
        numbers.push_back(c);
        receiver.setHandler(c, [&](const mavlink::msg::CommandLong& cmd, CommandSource) {
            const int k = static_cast<int>(cmd.param1);
            if (k >= 0 && k < kCommands)
                ++executions[static_cast<std::size_t>(k)];
            return CommandReply{};
        });
    }
    CommandSender sender(*p.station, kRobotSysid, kRobotCompid); // default timing: 200 ms x 15
    std::vector<CommandOutcome> outcomes;
    for (int k = 0; k < kCommands; ++k)
        sender.send(numbers[static_cast<std::size_t>(k) % numbers.size()], {static_cast<float>(k)},
                    [&](const CommandOutcome& o) { outcomes.push_back(o); });
    (void)QTest::qWaitFor([&] { return outcomes.size() == kCommands; }, 180000);
    QCOMPARE(outcomes.size(), std::size_t(kCommands));
    int ackedIn3s = 0, acked = 0, maxAttempts = 0;
    double worst = 0;
    for (const auto& o : outcomes) {
        acked += o.acked && o.result == MavResult::Accepted;
        ackedIn3s += o.acked && o.result == MavResult::Accepted && o.elapsed_s <= 3.0;
        maxAttempts = std::max(maxAttempts, o.attempts);
        if (o.acked)
            worst = std::max(worst, o.elapsed_s);
    }
    int once = 0, twice = 0, never = 0;
    for (int e : executions) {
        once += e == 1;
        twice += e > 1;
        never += e == 0;
    }
    qInfo("1000 commands: %d acked, %d within 3 s, slowest ack %.2f s, most attempts %d; executed once %d, "
          "more than once %d, never %d; robot answered %llu repeats",
          acked, ackedIn3s, worst, maxAttempts, once, twice, never, static_cast<unsigned long long>(receiver.repeatsAnswered()));
    QVERIFY2(ackedIn3s >= 999, qPrintable(QString::number(ackedIn3s)));
    QCOMPARE(twice, 0);
    // A command acked was executed; one never acked may or may not have been (its acks lost).
    QVERIFY(once >= acked);
}

void TestLinkLossy::parameterListAt30PercentLoss()
{
    const Impairments up = lossy30(), down = lossy30();
    LinkPair p(&up, &down, 77);
    QVERIFY(p.introduce(10000));
    ParamServer server(*p.robot);
    for (int i = 0; i < 100; ++i)
        server.add({"PB_P" + std::to_string(i), static_cast<float>(i), kParamInt32, 0.0f, 1000.0f});
    ParamClient client(*p.station, kRobotSysid, kRobotCompid);
    std::optional<ParamResult> all;
    client.fetchAll([&](const ParamResult& r) { all = r; });
    QTRY_VERIFY_WITH_TIMEOUT(all.has_value(), 30000);
    QVERIFY2(all->ok, qPrintable(all->error));
    QCOMPARE(all->values.size(), std::size_t(100));
    for (int i = 0; i < 100; ++i)
        QCOMPARE(all->values[static_cast<std::size_t>(i)].value, static_cast<float>(i));
    std::optional<ParamResult> set;
    client.set("PB_P42", 420.0f, kParamInt32, [&](const ParamResult& r) { set = r; });
    QTRY_VERIFY_WITH_TIMEOUT(set.has_value(), 10000);
    QVERIFY2(set->ok, qPrintable(set->error));
    QCOMPARE(*server.value("PB_P42"), 420.0f);
}

void TestLinkLossy::jpegThumbnailAt30PercentLoss()
{
    // A real camera JPEG from the shared data (24 KB, 95 packets) through the lossy relay.
    QFile f(parkbot::test::sharedData(QStringLiteral("images/grass-objects/images/captured_image_113_png.jpg")));
    QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(f.fileName()));
    const QByteArray jpeg = f.readAll();
    QVERIFY(jpeg.startsWith("\xFF\xD8"));
    const Impairments up = lossy30(), down = lossy30();
    LinkPair p(&up, &down, 5);
    QVERIFY(p.introduce(10000));
    ImageSender sender(*p.robot);
    ImageReceiver receiver(*p.station, kRobotSysid);
    std::optional<QByteArray> got;
    int w = 0, h = 0;
    QObject::connect(&receiver, &ImageReceiver::image, [&](const QByteArray& j, int width, int height) {
        got = j;
        w = width;
        h = height;
    });
    // The handshake itself may be lost: the robot sends the thumbnail again until it is
    // seen (what a detection event's thumbnail does: it is announced in PARKBOT_DETECTION).
    int announcements = 0;
    QElapsedTimer t;
    t.start();
    while (!got && t.elapsed() < 20000) {
        if (!receiver.receiving()) {
            sender.send(jpeg, 300, 300, 80);
            ++announcements;
        }
        QTest::qWait(500);
    }
    QVERIFY2(got.has_value(), "image not delivered in 20 s");
    QCOMPARE(got->size(), jpeg.size());
    QVERIFY(*got == jpeg);
    QCOMPARE(w, 300);
    QCOMPARE(h, 300);
    qInfo("95-packet JPEG at 30%% loss: delivered after %d announcement(s), %llu repeats on request, in %.1f s", announcements,
          static_cast<unsigned long long>(sender.repeats()), static_cast<double>(t.elapsed()) / 1000.0);
    QVERIFY(sender.repeats() >= 1); // 95 packets at 30% loss never all arrive in one pass
}

QTEST_GUILESS_MAIN(TestLinkLossy)
#include "test_link_lossy.moc"
