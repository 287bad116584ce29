// Transports under real sockets: UDP (listening station answers whoever talks, robot sends
// to an address), TCP client/server with reconnects, serial through a real pty pair, and
// the link statistics of a real exchange.
#include "link_harness.hpp"

#include "parkbot/comms/link/serial_transport.hpp"
#include "parkbot/comms/link/tcp_transport.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/core/error.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTcpServer>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

using namespace parkbot::comms;
using parkbot::test::LinkPair;

namespace {

quint16 freeTcpPort()
{
    QTcpServer s;
    s.listen(QHostAddress::LocalHost, 0);
    return s.serverPort();
}

// Counts frames of one id arriving on a link.
struct FrameCounter {
    int count = 0;
    mavlink::Frame last;
    QMetaObject::Connection c;
    FrameCounter(link::MavlinkLink& l, std::uint32_t id)
    {
        c = QObject::connect(&l, &link::MavlinkLink::frameReceived, [this, id](const mavlink::Frame& f) {
            if (f.msgid == id) {
                ++count;
                last = f;
            }
        });
    }
    ~FrameCounter() { QObject::disconnect(c); }
};

mavlink::msg::Statustext statustext(const char* text)
{
    mavlink::msg::Statustext s;
    s.severity = 6;
    std::snprintf(s.text.data(), s.text.size(), "%s", text);
    return s;
}

} // namespace

class TestLinkTransport : public QObject {
    Q_OBJECT
private slots:
    void udpBothWays();
    void udpListenerAnswersEveryPeer();
    void udpListenerWithoutPeerDropsAndCounts();
    void tcpClientServerAndReconnect();
    void serialOverPty();
    void serialReopensAfterDeviceAppears();
    void badUrlIsAClearError();
    void statisticsOfARealExchange();
    void signedLinkRejectsUnsignedAndForeignKeys();
};

void TestLinkTransport::udpBothWays()
{
    LinkPair p;
    QVERIFY(p.introduce());
    FrameCounter atRobot(*p.robot, mavlink::msg::Statustext::kId);
    FrameCounter atStation(*p.station, mavlink::msg::Statustext::kId);
    for (int i = 0; i < 50; ++i) {
        p.station->send(statustext("to robot"));
        p.robot->send(statustext("to station"));
    }
    QTRY_COMPARE_WITH_TIMEOUT(atRobot.count, 50, 5000);
    QTRY_COMPARE_WITH_TIMEOUT(atStation.count, 50, 5000);
    QCOMPARE(atRobot.last.sysid, vehicle::kStationSysid);
    QCOMPARE(atStation.last.sysid, vehicle::kRobotSysid);
    const auto st = mavlink::decode<mavlink::msg::Statustext>(atRobot.last);
    QVERIFY(st);
    QCOMPARE(QString::fromStdString(mavlink::toString(st->text)), QStringLiteral("to robot"));
    QVERIFY(p.station->isConnected());
}

void TestLinkTransport::udpListenerAnswersEveryPeer()
{
    LinkPair p;
    QVERIFY(p.introduce());
    // A second robot (system 2) on its own socket talks to the same station port.
    link::MavlinkLink second(std::make_unique<link::UdpTransport>(QStringLiteral("127.0.0.1"), p.stationPort), 2, 1);
    second.start();
    FrameCounter heardSecond(*p.station, mavlink::msg::Heartbeat::kId);
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
            second.send(mavlink::msg::Heartbeat{});
            return heardSecond.count > 0 && heardSecond.last.sysid == 2;
        }(),
        5000);
    FrameCounter atFirst(*p.robot, mavlink::msg::Statustext::kId);
    FrameCounter atSecond(second, mavlink::msg::Statustext::kId);
    p.station->send(statustext("everyone"));
    QTRY_COMPARE_WITH_TIMEOUT(atFirst.count, 1, 3000);
    QTRY_COMPARE_WITH_TIMEOUT(atSecond.count, 1, 3000);
}

void TestLinkTransport::udpListenerWithoutPeerDropsAndCounts()
{
    link::MavlinkLink station(std::make_unique<link::UdpTransport>(QString(), parkbot::test::freeUdpPort()), 255, 190);
    station.start();
    QTest::qWait(50);
    station.send(statustext("nobody"));
    QTRY_VERIFY_WITH_TIMEOUT(station.statistics().bytesDropped > 0, 3000);
    QVERIFY(!station.isConnected());
}

void TestLinkTransport::tcpClientServerAndReconnect()
{
    const quint16 port = freeTcpPort();
    auto server = std::make_unique<link::MavlinkLink>(QStringLiteral("tcp://:%1").arg(port), 255, 190);
    link::MavlinkLink client(QStringLiteral("tcp://127.0.0.1:%1").arg(port), 1, 1);
    server->start();
    client.start();
    QTRY_VERIFY_WITH_TIMEOUT(client.isConnected(), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(server->isConnected(), 5000);
    {
        FrameCounter atServer(*server, mavlink::msg::Statustext::kId);
        FrameCounter atClient(client, mavlink::msg::Statustext::kId);
        for (int i = 0; i < 100; ++i) {
            client.send(statustext("up"));
            server->send(statustext("down"));
        }
        QTRY_COMPARE_WITH_TIMEOUT(atServer.count, 100, 5000);
        QTRY_COMPARE_WITH_TIMEOUT(atClient.count, 100, 5000);
    }
    // The server goes away and comes back: the client reconnects by itself.
    server.reset();
    QTRY_VERIFY_WITH_TIMEOUT(!client.isConnected(), 5000);
    server = std::make_unique<link::MavlinkLink>(QStringLiteral("tcp://:%1").arg(port), 255, 190);
    server->start();
    QTRY_VERIFY_WITH_TIMEOUT(client.isConnected(), 10000);
    FrameCounter atServer(*server, mavlink::msg::Statustext::kId);
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
            client.send(statustext("again"));
            return atServer.count > 0;
        }(),
        5000);
}

void TestLinkTransport::serialOverPty()
{
    // A real pseudo-terminal pair: the link opens the slave side with QSerialPort (termios
    // set to 57600 8N1), the test reads and writes the master side like a radio would.
    int master = -1, slave = -1;
    char name[256] = {};
    QVERIFY(openpty(&master, &slave, name, nullptr, nullptr) == 0);
    termios raw{};
    tcgetattr(slave, &raw);
    cfmakeraw(&raw);
    tcsetattr(slave, TCSANOW, &raw);
    link::MavlinkLink robot(QStringLiteral("serial://%1?baud=57600").arg(QString::fromLatin1(name)), 1, 1);
    robot.start();
    QTRY_VERIFY_WITH_TIMEOUT(robot.isConnected(), 5000);

    // Robot -> "radio": bytes on the master side parse as the frame sent.
    robot.send(statustext("over serial"));
    mavlink::Parser parser;
    std::vector<mavlink::Frame> got;
    fcntl(master, F_SETFL, O_NONBLOCK);
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
            std::uint8_t buf[512];
            const ssize_t n = ::read(master, buf, sizeof buf);
            if (n > 0)
                parser.feed(buf, static_cast<std::size_t>(n), [&](mavlink::Parser::Parsed&& p) { got.push_back(p.frame); });
            return !got.empty();
        }(),
        5000);
    QCOMPARE(got.front().msgid, mavlink::msg::Statustext::kId);

    // "Radio" -> robot, split into 3-byte pieces as a slow UART delivers them.
    FrameCounter atRobot(robot, mavlink::msg::Heartbeat::kId);
    mavlink::Sender s{255, 190, 0};
    const auto bytes = mavlink::serialize(mavlink::encode(mavlink::msg::Heartbeat{}, s));
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        QVERIFY(::write(master, bytes.data() + i, std::min<std::size_t>(3, bytes.size() - i)) > 0);
        QTest::qWait(2);
    }
    QTRY_COMPARE_WITH_TIMEOUT(atRobot.count, 1, 5000);
    robot.stop();
    QTest::qWait(50);
    ::close(slave);
    ::close(master);
}

void TestLinkTransport::serialReopensAfterDeviceAppears()
{
    // The device does not exist yet (a radio not plugged in): one clear problem, then the
    // link keeps retrying and opens once the device is there.
    const QString path = QDir::tempPath() + QStringLiteral("/parkbot-test-radio-%1").arg(QCoreApplication::applicationPid());
    QFile::remove(path);
    link::MavlinkLink robot(QStringLiteral("serial://%1?baud=115200").arg(path), 1, 1);
    QSignalSpy problems(&robot, &link::MavlinkLink::problem);
    robot.start();
    QTRY_VERIFY_WITH_TIMEOUT(problems.count() >= 1, 3000);
    QVERIFY2(problems.front().front().toString().contains(path), qPrintable(problems.front().front().toString()));
    QVERIFY(!robot.isConnected());
    int master = -1, slave = -1;
    char name[256] = {};
    QVERIFY(openpty(&master, &slave, name, nullptr, nullptr) == 0);
    QVERIFY(QFile::link(QString::fromLatin1(name), path));
    QTRY_VERIFY_WITH_TIMEOUT(robot.isConnected(), 5000);
    QCOMPARE(problems.count(), 1); // reported once per outage, not every retry
    robot.stop();
    QTest::qWait(50);
    QFile::remove(path);
    ::close(slave);
    ::close(master);
}

void TestLinkTransport::badUrlIsAClearError()
{
    try {
        link::MavlinkLink l(QStringLiteral("udp://:notaport"), 1, 1);
        QFAIL("accepted a bad URL");
    } catch (const parkbot::Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("notaport")), e.what());
    }
}

void TestLinkTransport::statisticsOfARealExchange()
{
    LinkPair p;
    QVERIFY(p.introduce());
    FrameCounter atStation(*p.station, mavlink::msg::RadioStatus::kId);
    mavlink::msg::RadioStatus radio;
    radio.rssi = 180;
    radio.remrssi = 170;
    radio.noise = 40;
    radio.remnoise = 45;
    radio.txbuf = 95;
    p.robot->send(radio);
    // Frames 1..20 of a burst of 40 are built but never sent (a hole in the robot's
    // sequence numbers, as a radio dropping them would leave): the station must see 20 lost.
    mavlink::Sender s{1, 2, 100}; // its own stream (component 2), so only this hole counts
    for (int i = 0; i < 40; ++i) {
        mavlink::Frame f = mavlink::encode(statustext("x"), s);
        if (i == 0 || i > 20)
            p.robot->sendFrame(f, mavlink::msg::Statustext::kCrcExtra);
    }
    QTRY_COMPARE_WITH_TIMEOUT(atStation.count, 1, 3000);
    QTRY_VERIFY_WITH_TIMEOUT(p.station->statistics().framesIn >= 21, 3000);
    const link::LinkStats st = p.station->statistics();
    QVERIFY(st.radio.valid);
    QCOMPARE(st.radio.rssi, std::uint8_t(180));
    QCOMPARE(st.radio.remnoise, std::uint8_t(45));
    QCOMPARE(st.framesLost, std::uint64_t(20));
    QVERIFY(st.in_Bps > 0);
    QVERIFY(p.robot->statistics().out_Bps > 0);
    QVERIFY(st.bytesIn >= 21 * 12);
}

void TestLinkTransport::signedLinkRejectsUnsignedAndForeignKeys()
{
    // Both ends sign with one key and accept only signed frames (the codec's SHA-256
    // signing); an intruder without the key (unsigned, then with another key) is rejected
    // and counted, and its frames never reach the protocol layer.
    LinkPair p;
    const auto key = mavlink::keyFromPassphrase("parkbot test key");
    p.station->setSigning(key, 1, true);
    p.robot->setSigning(key, 2, true);
    QVERIFY(p.introduce());
    FrameCounter atStation(*p.station, mavlink::msg::Statustext::kId);
    FrameCounter atRobot(*p.robot, mavlink::msg::Statustext::kId);
    p.robot->send(statustext("signed up"));
    p.station->send(statustext("signed down"));
    QTRY_COMPARE_WITH_TIMEOUT(atStation.count, 1, 3000);
    QTRY_COMPARE_WITH_TIMEOUT(atRobot.count, 1, 3000);
    QVERIFY(atStation.last.isSigned());
    QCOMPARE(atStation.last.signatureLinkId(), std::uint8_t(2));

    link::MavlinkLink intruder(std::make_unique<link::UdpTransport>(QStringLiteral("127.0.0.1"), p.stationPort), 1, 1);
    intruder.start();
    QTest::qWait(50);
    for (int i = 0; i < 5; ++i)
        intruder.send(statustext("unsigned"));
    QTRY_VERIFY_WITH_TIMEOUT(p.station->statistics().rejectedSignatures >= 5, 3000);
    intruder.setSigning(mavlink::keyFromPassphrase("wrong key"), 3, false);
    for (int i = 0; i < 5; ++i)
        intruder.send(statustext("foreign"));
    QTRY_VERIFY_WITH_TIMEOUT(p.station->statistics().rejectedSignatures >= 10, 3000);
    QCOMPARE(atStation.count, 1);
}

QTEST_GUILESS_MAIN(TestLinkTransport)
#include "test_link_transport.moc"
