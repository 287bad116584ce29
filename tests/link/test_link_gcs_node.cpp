// A third-party ground station reads Parkbot: node-mavlink (tools/mavlink/gcs_listen.js, a
// real node subprocess) listens on UDP like QGroundControl; Parkbot's RobotEndpoint sends
// its heartbeat and telemetry to it over a real socket. node-mavlink must decode every
// frame (CRC with its own CRC_EXTRA tables) to the values sent, and Parkbot must see the
// node GCS's heartbeat as its station.
#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/vehicle/robot_endpoint.hpp"
#include "test_data.hpp"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QTest>

using namespace parkbot::comms;
using namespace parkbot::comms::vehicle;

class TestLinkGcsNode : public QObject {
    Q_OBJECT
private slots:
    void nodeMavlinkGcsReadsHeartbeatAndTelemetry();
};

void TestLinkGcsNode::nodeMavlinkGcsReadsHeartbeatAndTelemetry()
{
    const QString script = parkbot::test::sourceFile(QStringLiteral("tools/mavlink/gcs_listen.js"));
    const QString modules = parkbot::test::sourceFile(QStringLiteral("tools/node_modules/node-mavlink/package.json"));
    QVERIFY2(QFile::exists(script), qPrintable(script));
    QVERIFY2(QFile::exists(modules), "node-mavlink missing: run scripts/bootstrap (npm install in tools/)");
    QProcess node;
    node.setProcessChannelMode(QProcess::SeparateChannels);
    // Needs: HEARTBEAT 0, SYS_STATUS 1, GPS_RAW_INT 24, ATTITUDE 30, GLOBAL_POSITION_INT 33.
    node.start(QStringLiteral("node"), {script, QStringLiteral("0"), QStringLiteral("20"), QStringLiteral("--need"),
                                        QStringLiteral("0,1,24,30,33")});
    QVERIFY2(node.waitForStarted(5000), qPrintable(node.errorString()));
    QVERIFY2(node.waitForReadyRead(10000), qPrintable(QString::fromUtf8(node.readAllStandardError())));
    const QJsonObject first = QJsonDocument::fromJson(node.readLine()).object();
    const int port = first.value(QStringLiteral("port")).toInt();
    QVERIFY2(port > 0, "gcs_listen.js printed no port");

    link::MavlinkLink l(QStringLiteral("udp://127.0.0.1:%1").arg(port), kRobotSysid, kRobotCompid);
    mavlink::msg::Heartbeat own;
    own.type = kMavTypeGroundRover;
    own.autopilot = kMavAutopilotGeneric;
    own.base_mode = 128 | 1; // armed, custom mode enabled
    own.custom_mode = 4;
    own.system_status = 4;
    RobotEndpoint robot(l, own);
    QSignalSpy station(&robot, &RobotEndpoint::stationFound);
    l.start();
    robot.start();

    mavlink::msg::GlobalPositionInt gp;
    gp.time_boot_ms = 123456;
    gp.lat = 473977420;
    gp.lon = 85455940;
    gp.alt = 408000;
    gp.hdg = 27000;
    gp.vx = -12;
    mavlink::msg::Attitude at;
    at.yaw = 1.25f;
    at.roll = -0.01f;
    mavlink::msg::SysStatus ss;
    ss.voltage_battery = 24100;
    ss.battery_remaining = 87;
    ss.current_battery = -1;
    mavlink::msg::GpsRawInt gps;
    gps.time_usec = 1765000000123456ull;
    gps.fix_type = 6; // RTK fixed
    gps.lat = gp.lat;
    gps.lon = gp.lon;
    gps.satellites_visible = 23;
    gps.h_acc = 14; // mm
    QElapsedTimer t;
    t.start();
    while (node.state() == QProcess::Running && t.elapsed() < 15000) {
        robot.send(gp);
        robot.send(at);
        robot.send(ss);
        robot.send(gps);
        node.waitForFinished(200);
        QCoreApplication::processEvents();
    }
    QVERIFY2(node.state() == QProcess::NotRunning, "node-mavlink GCS did not see everything within 15 s");
    const QByteArray out = node.readAllStandardOutput();
    const QJsonObject summary = QJsonDocument::fromJson(out.trimmed().split('\n').last()).object();
    QVERIFY2(!summary.isEmpty(), out.constData());
    qInfo("node-mavlink GCS: %s", out.trimmed().split('\n').last().left(300).constData());
    QCOMPARE(summary.value(QStringLiteral("bad_frames")).toInt(), 0);
    const QJsonObject last = summary.value(QStringLiteral("last")).toObject();
    const QJsonObject hb = last.value(QStringLiteral("0")).toObject();
    QCOMPARE(hb.value(QStringLiteral("type")).toInt(), int(kMavTypeGroundRover));
    QCOMPARE(hb.value(QStringLiteral("base_mode")).toInt(), 129);
    QCOMPARE(hb.value(QStringLiteral("custom_mode")).toInt(), 4);
    QCOMPARE(hb.value(QStringLiteral("mavlink_version")).toInt(), 3);
    const QJsonObject pos = last.value(QStringLiteral("33")).toObject();
    QCOMPARE(pos.value(QStringLiteral("lat")).toInt(), 473977420);
    QCOMPARE(pos.value(QStringLiteral("lon")).toInt(), 85455940);
    QCOMPARE(pos.value(QStringLiteral("hdg")).toInt(), 27000);
    QCOMPARE(pos.value(QStringLiteral("vx")).toInt(), -12);
    QCOMPARE(pos.value(QStringLiteral("time_boot_ms")).toInt(), 123456);
    QVERIFY(std::abs(last.value(QStringLiteral("30")).toObject().value(QStringLiteral("yaw")).toDouble() - 1.25) < 1e-6);
    const QJsonObject sys = last.value(QStringLiteral("1")).toObject();
    QCOMPARE(sys.value(QStringLiteral("voltage_battery")).toInt(), 24100);
    QCOMPARE(sys.value(QStringLiteral("battery_remaining")).toInt(), 87);
    QCOMPARE(sys.value(QStringLiteral("current_battery")).toInt(), -1);
    const QJsonObject raw = last.value(QStringLiteral("24")).toObject();
    QCOMPARE(raw.value(QStringLiteral("fix_type")).toInt(), 6);
    QCOMPARE(raw.value(QStringLiteral("time_usec")).toString(), QStringLiteral("1765000000123456"));
    QCOMPARE(raw.value(QStringLiteral("h_acc")).toInt(), 14);
    // And the other way: the node GCS's heartbeat made it Parkbot's station.
    QTRY_VERIFY_WITH_TIMEOUT(station.count() >= 1, 3000);
}

QTEST_GUILESS_MAIN(TestLinkGcsNode)
#include "test_link_gcs_node.moc"
