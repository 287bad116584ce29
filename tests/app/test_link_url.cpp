// The link address form used everywhere.
#include "parkbot/comms/link_url.hpp"
#include "parkbot/core/error.hpp"

#include <QTest>

using parkbot::comms::LinkUrl;

class TestLinkUrl : public QObject {
    Q_OBJECT
private slots:
    void parses();
    void rejects_data();
    void rejects();
};

void TestLinkUrl::parses()
{
    LinkUrl u = LinkUrl::parse("udp://:14550");
    QCOMPARE(u.scheme, LinkUrl::Scheme::Udp);
    QVERIFY(u.listens());
    QCOMPARE(u.port, std::uint16_t(14550));
    u = LinkUrl::parse("udp://127.0.0.1:14551");
    QCOMPARE(u.host, std::string("127.0.0.1"));
    QVERIFY(!u.listens());
    u = LinkUrl::parse("tcp://[::1]:5760");
    QCOMPARE(u.scheme, LinkUrl::Scheme::Tcp);
    QCOMPARE(u.host, std::string("::1"));
    u = LinkUrl::parse("serial:///dev/ttyUSB0?baud=115200");
    QCOMPARE(u.scheme, LinkUrl::Scheme::Serial);
    QCOMPARE(u.device, std::string("/dev/ttyUSB0"));
    QCOMPARE(u.baud, std::uint32_t(115200));
    QCOMPARE(LinkUrl::parse("serial:///dev/ttyS1").baud, std::uint32_t(57600));
    QCOMPARE(LinkUrl::parse("udp://10.0.0.2:14550").toString(), std::string("udp://10.0.0.2:14550"));
}

void TestLinkUrl::rejects_data()
{
    QTest::addColumn<QString>("url");
    QTest::addColumn<QString>("message");
    QTest::newRow("no scheme") << "14550" << "expected udp://";
    QTest::newRow("bad scheme") << "http://x:1" << "unknown scheme 'http'";
    QTest::newRow("no port") << "udp://host" << "missing port";
    QTest::newRow("port range") << "udp://:70000" << "port '70000'";
    QTest::newRow("port text") << "tcp://h:abc" << "port 'abc'";
    QTest::newRow("serial no device") << "serial://?baud=9600" << "needs a device";
    QTest::newRow("serial bad baud") << "serial:///dev/ttyS0?baud=fast" << "baud rate 'fast'";
    QTest::newRow("serial option") << "serial:///dev/ttyS0?parity=odd" << "unknown serial option";
}

void TestLinkUrl::rejects()
{
    QFETCH(QString, url);
    QFETCH(QString, message);
    try {
        LinkUrl::parse(url.toStdString());
        QFAIL("accepted");
    } catch (const parkbot::Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(message), e.what());
        QVERIFY(QString::fromUtf8(e.what()).contains(url));
    }
}

QTEST_GUILESS_MAIN(TestLinkUrl)
#include "test_link_url.moc"
