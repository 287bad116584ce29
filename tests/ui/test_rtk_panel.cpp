// The RTK panel against a real caster: RTKLIB's str2str (Debian rtklib) as NTRIP caster on
// loopback, fed with gpsd's RTCM 3.2 log (/work/shared/data/gnss/gpsd-rtcm3.2.log) by a paced TCP
// server here (the way test_gnss_ntrip feeds it). Driven with clicks: the mountpoint list comes
// from the caster's source table, Connect fills the per-message table (checked by
// QAbstractItemModelTester), the corrections come out for the robot's relay, and the alarm
// raises when the caster is killed and clears only after steady data once it is back.
#include "test_data.hpp"

#include "parkbot/comms/gnss/rtk_corrections_session.hpp"
#include "parkbot/ui/rtk/rtcm_message_table_model.hpp"
#include "parkbot/ui/rtk/rtk_panel.hpp"

#include <QAbstractItemModelTester>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QPointer>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTcpServer>
#include <QTcpSocket>
#include <QComboBox>
#include <QTest>
#include <QTimer>
#include <QTreeWidget>

#include <memory>

using namespace parkbot;

namespace {

// Sends data to every client, `chunk` bytes every `period_ms`, looping.
class PacedFeed : public QObject {
public:
    PacedFeed(QByteArray data, qsizetype chunk, int period_ms) : data_(std::move(data)), chunk_(chunk)
    {
        server_.listen(QHostAddress::LocalHost, 0);
        connect(&server_, &QTcpServer::newConnection, this, [this] {
            while (QTcpSocket* s = server_.nextPendingConnection()) {
                clients_.append({s, 0});
                connect(s, &QTcpSocket::disconnected, s, &QObject::deleteLater);
            }
        });
        connect(&timer_, &QTimer::timeout, this, [this] {
            for (auto& c : clients_) {
                if (!c.socket || c.socket->state() != QAbstractSocket::ConnectedState)
                    continue;
                c.socket->write(data_.mid(c.position, chunk_));
                c.position = (c.position + chunk_) % data_.size();
            }
        });
        timer_.start(period_ms);
    }
    quint16 port() const { return server_.serverPort(); }

private:
    struct Client {
        QPointer<QTcpSocket> socket;
        qsizetype position = 0;
    };
    QByteArray data_;
    qsizetype chunk_;
    QTcpServer server_;
    QTimer timer_;
    QList<Client> clients_;
};

quint16 freePort()
{
    QTcpServer s;
    s.listen(QHostAddress::LocalHost, 0);
    return s.serverPort();
}

bool waitForListener(quint16 port, int timeout_ms)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeout_ms) {
        QTcpSocket s;
        s.connectToHost(QHostAddress::LocalHost, port);
        if (s.waitForConnected(200)) {
            s.abort();
            return true;
        }
        QTest::qWait(100);
    }
    return false;
}

// str2str -in tcpcli://127.0.0.1:FEED -out ntripc://user:pass@:PORT/PARKBOT
struct Caster {
    quint16 feed, port;
    std::unique_ptr<QProcess> process;
    bool start()
    {
        const QString str2str = QStandardPaths::findExecutable(QStringLiteral("str2str"));
        if (str2str.isEmpty())
            return false;
        process = std::make_unique<QProcess>();
        process->setProcessChannelMode(QProcess::MergedChannels);
        process->start(str2str, {QStringLiteral("-in"), QStringLiteral("tcpcli://127.0.0.1:%1").arg(feed), QStringLiteral("-out"),
                                 QStringLiteral("ntripc://user:pass@:%1/PARKBOT").arg(port)});
        return process->waitForStarted(5000) && waitForListener(port, 10000);
    }
    void kill()
    {
        if (!process)
            return;
        process->kill();
        process->waitForFinished(5000);
        process.reset();
    }
    ~Caster() { kill(); }
};

/// The log without gpsd's '#' header lines: the RTCM bytes a base station would send.
QByteArray rtcmLog()
{
    QFile f(test::sharedData(QStringLiteral("gnss/gpsd-rtcm3.2.log")));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QByteArray data = f.readAll();
    while (data.startsWith('#'))
        data = data.mid(data.indexOf('\n') + 1);
    return data;
}

} // namespace

class TestRtkPanel : public QObject {
    Q_OBJECT
private slots:
    void listConnectTableAlarmAgainstStr2str();
    void refusesToConnectWithoutMountpoint();
    void ggaSentOnceThePositionIsKnown();
};

void TestRtkPanel::listConnectTableAlarmAgainstStr2str()
{
    const QByteArray log = rtcmLog();
    QVERIFY(log.size() > 20000);
    PacedFeed feed(log, 300, 100); // 3 KB/s, the log loops every ~10 s
    Caster caster{feed.port(), freePort(), nullptr};
    QVERIFY2(caster.start(), "str2str (Debian rtklib) did not start as a caster");

    gnss::RtkCorrectionsSession session;
    ui::rtk::RtkPanel panel(session);
    panel.setAlarmOptions({2.0, 4.0, 2.0}); // raise after 2 s of silence, clear after 4 s steady
    panel.resize(700, 800);
    panel.show();
    QAbstractItemModelTester tester(panel.messageModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QSignalSpy corrections(&session, &gnss::RtkCorrectionsSession::corrections);

    auto* host = panel.findChild<QLineEdit*>(QStringLiteral("casterHost"));
    auto* port = panel.findChild<QSpinBox*>(QStringLiteral("casterPort"));
    auto* version = panel.findChild<QComboBox*>(QStringLiteral("ntripVersion"));
    QVERIFY(host && port && version);
    QTest::keyClicks(host, QStringLiteral("127.0.0.1"));
    port->setValue(caster.port);
    QTest::keyClicks(panel.findChild<QLineEdit*>(QStringLiteral("casterUser")), QStringLiteral("user"));
    QTest::keyClicks(panel.findChild<QLineEdit*>(QStringLiteral("casterPassword")), QStringLiteral("pass"));
    version->setCurrentIndex(version->findData(1)); // str2str speaks NTRIP 1

    // The mountpoint browser: the caster's source table (GET /).
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("fetchMountpoints")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(panel.mountpoints().contains(QStringLiteral("PARKBOT")), 10000);
    auto* mounts = panel.findChild<QTreeWidget*>(QStringLiteral("mountpoints"));
    mounts->setCurrentItem(mounts->topLevelItem(static_cast<int>(panel.mountpoints().indexOf(QStringLiteral("PARKBOT")))));
    QCOMPARE(panel.findChild<QLineEdit*>(QStringLiteral("mountpoint"))->text(), QStringLiteral("PARKBOT"));

    panel.setRoverPosition(44.0581, -121.3153, 1100.0); // Bend, OR, where the log was recorded
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("connectCaster")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(panel.messageModel()->rowCount() >= 2 && corrections.size() >= 20, 15000);
    QTest::qWait(2500); // rates over a few ticks
    const auto rows = panel.messageModel()->rows();
    quint64 total = 0;
    for (const auto& r : rows) {
        total += r.count;
        QVERIFY(r.age_s.has_value());
        QCOMPARE(r.crcErrors, std::uint64_t(0));
    }
    QVERIFY(total >= 20);
    qInfo("message types: %d, messages: %llu, relayed %.0f B/s (%s)", panel.messageModel()->rowCount(),
          static_cast<unsigned long long>(total), session.relayedBytesPerSecond(), qPrintable(panel.relayText()));
    QVERIFY(session.relayedBytesPerSecond() > 500);
    QVERIFY(!panel.alarmShown());
    const QString snapshots = qEnvironmentVariable("PARKBOT_UI_SNAPSHOT_DIR"); // for looking at it by eye
    if (!snapshots.isEmpty())
        panel.grab().save(snapshots + QStringLiteral("/rtk-panel.png"));
    const QModelIndex first = panel.messageModel()->index(0, ui::rtk::RtcmMessageTableModel::Message);
    QVERIFY(first.data().toString().startsWith(QString::number(rows.front().type)));

    // The caster dies: the alarm raises after the debounce (2 s of silence, 1 s ticks).
    QElapsedTimer sinceKill;
    caster.kill();
    sinceKill.start();
    QTRY_VERIFY_WITH_TIMEOUT(panel.alarmShown(), 8000);
    const qint64 raisedAfter_ms = sinceKill.elapsed();
    QVERIFY2(panel.alarmText().contains(QStringLiteral("CORRECTIONS STOPPED")), qPrintable(panel.alarmText()));
    QVERIFY(raisedAfter_ms >= 1500);
    if (!snapshots.isEmpty())
        panel.grab().save(snapshots + QStringLiteral("/rtk-panel-alarm.png"));

    // Back again: the client reconnects; the alarm stays until 4 s of steady data.
    QVERIFY2(caster.start(), "str2str did not restart");
    QElapsedTimer sinceRestart;
    sinceRestart.start();
    const qsizetype before = corrections.size();
    QTRY_VERIFY_WITH_TIMEOUT(corrections.size() > before, 20000);
    const qint64 dataBack_ms = sinceRestart.elapsed();
    QVERIFY2(panel.alarmShown(), "the alarm cleared at the first message after the outage");
    QTRY_VERIFY_WITH_TIMEOUT(!panel.alarmShown(), 12000);
    const qint64 clearedAfterData_ms = sinceRestart.elapsed() - dataBack_ms;
    qInfo("alarm raised %lld ms after the caster was killed; data back %lld ms after restart; cleared %lld ms after "
          "the data resumed; raises %llu",
          static_cast<long long>(raisedAfter_ms), static_cast<long long>(dataBack_ms),
          static_cast<long long>(clearedAfterData_ms), static_cast<unsigned long long>(session.alarm().raises()));
    QVERIFY(clearedAfterData_ms >= 3000);
    QCOMPARE(session.alarm().raises(), std::uint64_t(1));

    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("disconnectCaster")), Qt::LeftButton);
    QVERIFY(!session.running());
    QVERIFY(!panel.alarmShown());
}

void TestRtkPanel::refusesToConnectWithoutMountpoint()
{
    gnss::RtkCorrectionsSession session;
    ui::rtk::RtkPanel panel(session);
    panel.show();
    QTest::keyClicks(panel.findChild<QLineEdit*>(QStringLiteral("casterHost")), QStringLiteral("127.0.0.1"));
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("connectCaster")), Qt::LeftButton);
    QVERIFY(!session.running());
    QVERIFY2(panel.statusText().contains(QStringLiteral("mountpoint")), qPrintable(panel.statusText()));
    QVERIFY(panel.findChild<QPushButton*>(QStringLiteral("connectCaster"))->isEnabled());
    // A caster that is not there: the mountpoint list says so instead of hanging.
    auto* port = panel.findChild<QSpinBox*>(QStringLiteral("casterPort"));
    port->setValue(freePort());
    auto s = panel.settings();
    s.sourceTableTimeout_ms = 3000;
    QSignalSpy failed(&session, &gnss::RtkCorrectionsSession::sourceTableFailed);
    session.fetchSourceTable(s);
    QTRY_COMPARE_WITH_TIMEOUT(failed.size(), 1, 6000);
}

void TestRtkPanel::ggaSentOnceThePositionIsKnown()
{
    // A minimal NTRIP 1 caster: answers ICY 200 OK, streams the log, keeps what the rover sends.
    const QByteArray log = rtcmLog();
    QTcpServer caster;
    QVERIFY(caster.listen(QHostAddress::LocalHost, 0));
    QPointer<QTcpSocket> client;
    QByteArray fromRover;
    bool answered = false;
    connect(&caster, &QTcpServer::newConnection, this, [&] {
        client = caster.nextPendingConnection();
        connect(client, &QTcpSocket::readyRead, this, [&] {
            fromRover += client->readAll();
            if (!answered && fromRover.contains("\r\n\r\n")) {
                answered = true;
                fromRover.clear();
                client->write("ICY 200 OK\r\n\r\n");
                client->write(log.left(4000));
            }
        });
    });
    gnss::RtkCorrectionsSession session;
    gnss::RtkCorrectionsSession::Settings s;
    s.host = QStringLiteral("127.0.0.1");
    s.port = caster.serverPort();
    s.mountpoint = QStringLiteral("ROVER");
    s.ntripVersion = 1;
    QSignalSpy corrections(&session, &gnss::RtkCorrectionsSession::corrections);
    session.start(s); // before the robot has a fix: no position, no GGA
    QTRY_VERIFY_WITH_TIMEOUT(corrections.size() > 0, 10000);
    QTest::qWait(1000);
    QVERIFY2(!fromRover.contains("GGA,"), fromRover.constData());
    session.setRoverPosition(44.0581, -121.3153, 1100.0);
    QTRY_VERIFY2_WITH_TIMEOUT(fromRover.contains("GGA,") && fromRover.contains(",4403.48"), fromRover.constData(), 5000);
    qInfo("GGA once the position came: %s", fromRover.trimmed().constData());
    session.stop();
}

QTEST_MAIN(TestRtkPanel)
#include "test_rtk_panel.moc"
