// LinkRecorder on two real MavlinkLinks over loopback UDP (a robot end and a station end): the
// frames both ways, the rows decoded from them, a command matched to its ack, in both modes:
// waitForDurable (parkbot trial: committed inside the signal) and the GUI's (never waits; the
// command recorded with recordCommandThen, no second row from the link).
#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/records/mavlink/link_recorder.hpp"
#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/records/utc_time.hpp"

#include <QTemporaryDir>
#include <QTest>

#include <cstring>
#include <limits>

using namespace parkbot;
namespace msg = comms::mavlink::msg;

class TestLinkRecorder : public QObject {
    Q_OBJECT
private slots:
    void recordsBothWays_data();
    void recordsBothWays();
};

void TestLinkRecorder::recordsBothWays_data()
{
    QTest::addColumn<bool>("waitForDurable");
    QTest::newRow("parkbot trial (waits)") << true;
    QTest::newRow("station GUI (never waits)") << false;
}

void TestLinkRecorder::recordsBothWays()
{
    QFETCH(bool, waitForDurable);
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("r.db"));
    const quint16 port = comms::link::UdpTransport::freeLoopbackPort();
    comms::link::MavlinkLink station(QStringLiteral("udp://:%1").arg(port), 255, 190);
    comms::link::MavlinkLink robot(QStringLiteral("udp://127.0.0.1:%1").arg(port), 1, 1);
    records::TrialRecorder recorder;
    QVERIFY(recorder.open(db));
    records::mavlink_rows::LinkRecorder::Options o;
    o.waitForDurable = waitForDurable;
    records::mavlink_rows::LinkRecorder linkRecorder(station, recorder, o);
    const records::TrialId id = recorder.beginTrial({});
    QVERIFY(id > 0);
    // The robot answers every COMMAND_LONG with an accepted ack.
    connect(&robot, &comms::link::MavlinkLink::frameReceived, &robot, [&robot](const comms::mavlink::Frame& f) {
        if (auto c = comms::mavlink::decode<msg::CommandLong>(f)) {
            msg::CommandAck ack;
            ack.command = c->command;
            ack.result = 0;
            robot.send(ack);
        }
    });
    station.start();
    robot.start();
    msg::Heartbeat hb;
    hb.type = 10; // MAV_TYPE_GROUND_ROVER
    hb.custom_mode = 2; // running
    hb.base_mode = 128;
    QTRY_VERIFY_WITH_TIMEOUT((robot.send(hb), QTest::qWait(50), linkRecorder.framesRecorded() > 0), 5000);
    for (int i = 0; i < 20; ++i) {
        msg::GlobalPositionInt g;
        g.lat = 525000000 + i;
        g.lon = 134000000;
        g.vx = 20;
        robot.send(g);
    }
    msg::Statustext st;
    std::strcpy(st.text.data(), "geofence hold");
    st.severity = 4;
    robot.send(st);
    QTRY_COMPARE_WITH_TIMEOUT(recorder.writer()->committedRows() >= 20, true, 5000);
    // A command: the GUI records it first and sends it once it is on the disk.
    msg::CommandLong cmd;
    cmd.command = 400;
    cmd.param1 = 1;
    cmd.target_system = 1;
    bool sent = false;
    if (waitForDurable) {
        station.send(cmd);
        sent = true;
    } else {
        recorder.recordCommandThen({records::nowUtcMicros(), 400, "arm", "[1]", "operator"}, [&](bool committed) {
            QVERIFY(committed);
            station.send(cmd);
            sent = true;
        });
    }
    QTRY_VERIFY_WITH_TIMEOUT(sent, 5000);
    records::SqliteTrialStore reader(db.toStdString(), {true});
    QTRY_VERIFY_WITH_TIMEOUT(!reader.commands(id).empty() && reader.commands(id).front().result.has_value(), 5000);
    const auto commands = reader.commands(id);
    QCOMPARE(commands.size(), std::size_t(1)); // one row, however it was recorded
    QCOMPARE(commands[0].result->result, 0);
    QVERIFY(commands[0].result->acked);
    QVERIFY(recorder.commitNow());
    const auto c = reader.counts(id);
    QVERIFY(c.poses >= 20);
    QCOMPARE(reader.poseAt(id, std::numeric_limits<std::int64_t>::max())->lat_deg, 52.5000019);
    QVERIFY(c.frames >= 24); // heartbeat(s), 20 positions, status text, command, ack
    const auto events = reader.events(id, 0, std::numeric_limits<std::int64_t>::max());
    bool hold = false, state = false;
    for (const auto& e : events) {
        hold |= e.kind == "status" && e.text == "geofence hold";
        state |= e.kind == "state";
    }
    QVERIFY(hold);
    QVERIFY(state);
    int toRobot = 0;
    reader.forEachFrame(id, [&](const records::FrameRow& f) { toRobot += f.direction == records::Direction::ToRobot; });
    QVERIFY(toRobot >= 1); // the COMMAND_LONG, recorded from frameSent
}

QTEST_GUILESS_MAIN(TestLinkRecorder)
#include "test_link_recorder.moc"
