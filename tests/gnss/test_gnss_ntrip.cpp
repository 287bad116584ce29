// The NTRIP client against a real caster: RTKLIB's str2str (Debian rtklib) as NTRIP caster on
// loopback, fed from a TCP server in this test that paces rtklib-testglo.rtcm3 from an offset in
// the middle of a message. Also: NTRIP v2 with chunked transfer and GGA (str2str speaks only v1,
// so a small v2 caster written here), corrections from a TCP and a UDP base station, the CLI.
#include "gnss_test_util.hpp"
#include "test_data.hpp"

#include "parkbot/comms/gnss/base_station_source.hpp"
#include "parkbot/comms/gnss/nmea.hpp"
#include "parkbot/comms/gnss/ntrip_client.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QPointer>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QUdpSocket>

#include <memory>
#include <random>

using namespace parkbot::gnss;
using namespace parkbot::test;

namespace {

// Sends a file to every client that connects, `chunk` bytes every `period_ms`, starting at
// `offset` and looping. Plain TCP: what a base station or a receiver's TCP output looks like.
class PacedFileServer : public QObject {
public:
    PacedFileServer(QByteArray data, qsizetype offset, qsizetype chunk, int period_ms)
        : data_(std::move(data)), offset_(offset), chunk_(chunk)
    {
        server_.listen(QHostAddress::LocalHost, 0);
        connect(&server_, &QTcpServer::newConnection, this, [this] {
            while (QTcpSocket* s = server_.nextPendingConnection()) {
                clients_.append({s, offset_});
                connect(s, &QTcpSocket::disconnected, s, &QObject::deleteLater);
            }
        });
        connect(&timer_, &QTimer::timeout, this, [this] {
            for (auto& c : clients_) {
                if (!c.socket || c.socket->state() != QAbstractSocket::ConnectedState)
                    continue;
                c.socket->write(data_.mid(c.position, chunk_));
                c.position += chunk_;
                if (c.position >= data_.size())
                    c.position = 0;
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
    qsizetype offset_, chunk_;
    QTcpServer server_;
    QTimer timer_;
    QList<Client> clients_;
};

// Like runProcess, but keeps this thread's event loop running (the paced feed lives here).
ProcessResult runWithEvents(const QString& program, const QStringList& args, int timeout_ms = 20000)
{
    QProcess p;
    p.start(program, args);
    ProcessResult r;
    if (!p.waitForStarted(5000))
        return r;
    QElapsedTimer t;
    t.start();
    while (p.state() != QProcess::NotRunning && t.elapsed() < timeout_ms)
        QTest::qWait(20);
    r.finished = p.state() == QProcess::NotRunning;
    if (!r.finished) {
        p.kill();
        p.waitForFinished(2000);
    }
    r.exitCode = p.exitCode();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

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

// str2str as caster: -in tcpcli://127.0.0.1:FEED -out ntripc://user:pass@:PORT/MOUNT
class Caster {
public:
    Caster(quint16 feedPort, quint16 port) : feed_(feedPort), port_(port) {}
    ~Caster() { stop(); }
    bool start()
    {
        const QString str2str = QStandardPaths::findExecutable(QStringLiteral("str2str"));
        if (str2str.isEmpty())
            return false;
        process_ = std::make_unique<QProcess>();
        process_->setProcessChannelMode(QProcess::MergedChannels);
        process_->start(str2str, {QStringLiteral("-in"), QStringLiteral("tcpcli://127.0.0.1:%1").arg(feed_),
                                  QStringLiteral("-out"), QStringLiteral("ntripc://user:pass@:%1/MOUNT").arg(port_)});
        return process_->waitForStarted(5000) && waitForListener(port_, 10000);
    }
    void stop()
    {
        if (!process_)
            return;
        process_->kill();
        process_->waitForFinished(5000);
        process_.reset();
    }

private:
    quint16 feed_, port_;
    std::unique_ptr<QProcess> process_;
};

// Every CRC-clean frame of a byte string, found by the independent scanner of gnss_test_util.
QList<QByteArray> framesOf(const QByteArray& data)
{
    QList<QByteArray> out;
    for (const auto& [offset, length] : scanRtcm3Frames(data))
        out.append(data.mid(offset, length));
    return out;
}

// True when got is a run of consecutive frames of the (looping) file.
bool isContiguousRun(const QList<QByteArray>& file, const QList<QByteArray>& got, QString* why)
{
    if (got.isEmpty()) {
        *why = QStringLiteral("no frames");
        return false;
    }
    for (qsizetype start = 0; start < file.size(); ++start) {
        if (file[start] != got[0])
            continue;
        qsizetype k = 0;
        while (k < got.size() && file[(start + k) % file.size()] == got[k])
            ++k;
        if (k == got.size())
            return true;
        *why = QStringLiteral("frame %1 of %2 breaks the run starting at file frame %3").arg(k).arg(got.size()).arg(start);
    }
    if (why->isEmpty())
        *why = QStringLiteral("the first frame is not in the file");
    return false;
}

// Collects a client's signals in the test's thread (queued: the client runs on its own thread).
struct Recorder : QObject {
    explicit Recorder(NtripClient* c)
    {
        connect(c, &NtripClient::rtcmFrame, this, [this](const QByteArray& f) { frames.append(f); });
        connect(c, &NtripClient::failed, this, [this](const QString& m) { failed.append(m); });
        connect(c, &NtripClient::problem, this, [this](const QString& m) { problems.append(m); });
        connect(c, &NtripClient::sourceTableReceived, this, [this](const QByteArray& t) { tables.append(t); });
    }
    QList<QByteArray> frames, tables;
    QStringList failed, problems;
};

// Runs a client on its own thread, as the station does.
struct ClientOnThread {
    explicit ClientOnThread(NtripClientConfig cfg) : client(new NtripClient(std::move(cfg)))
    {
        client->moveToThread(&thread);
        QObject::connect(&thread, &QThread::finished, client, &QObject::deleteLater);
        thread.start();
    }
    ~ClientOnThread()
    {
        QMetaObject::invokeMethod(client, "stop", Qt::BlockingQueuedConnection);
        thread.quit();
        thread.wait();
    }
    void start() { QMetaObject::invokeMethod(client, "start", Qt::QueuedConnection); }
    QThread thread;
    NtripClient* client;
};

NtripClientConfig config(quint16 port, const std::string& mount, const std::string& password)
{
    NtripClientConfig c;
    c.request.host = "127.0.0.1";
    c.request.port = port;
    c.request.mountpoint = mount;
    c.request.user = "user";
    c.request.password = password;
    c.reconnect_min_ms = 200;
    c.reconnect_max_ms = 1000;
    return c;
}

} // namespace

class TestGnssNtrip : public QObject {
    Q_OBJECT
    QByteArray file_;
    QList<QByteArray> fileFrames_;
    std::unique_ptr<PacedFileServer> feed_;
    std::unique_ptr<Caster> caster_;
    quint16 casterPort_ = 0;

private slots:
    void initTestCase()
    {
        const QString path = sharedData(QStringLiteral("gnss/rtklib-testglo.rtcm3"));
        QVERIFY(!path.isEmpty());
        file_ = readWholeFile(path);
        fileFrames_ = framesOf(file_);
        QVERIFY(fileFrames_.size() > 100);
        // Offset 1001 is inside a message, so the caster's stream starts mid-message. About 8 KB/s.
        feed_ = std::make_unique<PacedFileServer>(file_, 1001, 400, 50);
        casterPort_ = freePort();
        caster_ = std::make_unique<Caster>(feed_->port(), casterPort_);
        QVERIFY2(caster_->start(), "str2str (Debian rtklib) did not start as a caster");
    }
    void cleanupTestCase() { caster_.reset(); }

    void streamFromStr2strIsCrcClean()
    {
        ClientOnThread c(config(casterPort_, "MOUNT", "pass"));
        Recorder rec(c.client);
        c.start();
        QTRY_VERIFY_WITH_TIMEOUT(rec.frames.size() >= 60, 15000);
        QString why;
        QVERIFY2(isContiguousRun(fileFrames_, rec.frames, &why), qPrintable(why));
        QCOMPARE(c.client->connections(), 1);
    }

    void wrongPasswordIsA401()
    {
        ClientOnThread c(config(casterPort_, "MOUNT", "wrong"));
        Recorder rec(c.client);
        c.start();
        QTRY_COMPARE_WITH_TIMEOUT(rec.failed.size(), 1, 10000);
        const QString m = rec.failed.at(0);
        QVERIFY2(m.contains(QLatin1String("401")) && m.contains(QLatin1String("password")), qPrintable(m));
        QCOMPARE(rec.frames.size(), 0);
        QCOMPARE(c.client->reconnects(), 0); // a wrong password is not retried
    }

    void wrongMountpointShowsTheSourceTable()
    {
        ClientOnThread c(config(casterPort_, "NOPE", "pass"));
        Recorder rec(c.client);
        c.start();
        QTRY_COMPARE_WITH_TIMEOUT(rec.failed.size(), 1, 10000);
        QCOMPARE(rec.tables.size(), 1);
        const QByteArray text = rec.tables.at(0);
        const SourceTable t = parseSourceTable(std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
        QVERIFY(t.complete);
        QVERIFY(t.find("MOUNT"));
        const QString m = rec.failed.at(0);
        QVERIFY2(m.contains(QLatin1String("'NOPE'")) && m.contains(QLatin1String("offers: MOUNT")), qPrintable(m));
    }

    void casterThatGoesAwayIsReconnected()
    {
        ClientOnThread c(config(casterPort_, "MOUNT", "pass"));
        Recorder rec(c.client);
        c.start();
        QTRY_VERIFY_WITH_TIMEOUT(rec.frames.size() >= 10, 15000);
        caster_->stop();
        QTRY_VERIFY_WITH_TIMEOUT(rec.problems.size() >= 1, 10000);
        QTest::qWait(1500); // it retries (connection refused) while the caster is down
        const qsizetype before = rec.frames.size();
        QVERIFY2(caster_->start(), "str2str did not restart");
        QTRY_VERIFY_WITH_TIMEOUT(rec.frames.size() >= before + 20, 20000);
        QTRY_COMPARE_WITH_TIMEOUT(c.client->connections(), 2, 1000);
        QVERIFY(c.client->reconnects() >= 2);
        // Frames after the reconnection are CRC-clean and consecutive again.
        const QList<QByteArray> after = rec.frames.mid(before);
        QString why;
        QVERIFY2(isContiguousRun(fileFrames_, after, &why), qPrintable(why));
    }

    void cliAgainstStr2str()
    {
        const QString parkbot = binary(QStringLiteral("parkbot"));
        const QString url = QStringLiteral("ntrip://user:pass@127.0.0.1:%1/MOUNT").arg(casterPort_);
        const QString out = QDir::temp().filePath(QStringLiteral("parkbot-ntrip-%1.rtcm3").arg(QCoreApplication::applicationPid()));
        const ProcessResult r = runWithEvents(parkbot, {QStringLiteral("ntrip"), url, QStringLiteral("--seconds"), QStringLiteral("3"),
                                                     QStringLiteral("--gga"), QStringLiteral("35.9,138.4"), QStringLiteral("--out"), out,
                                                     QStringLiteral("--json")});
        QVERIFY(r.finished);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const auto objects = jsonLines(r.out);
        QCOMPARE(objects.size(), 1);
        const QJsonObject o = objects.front();
        const QJsonObject messages = o.value(QStringLiteral("messages")).toObject();
        QVERIFY2(messages.value(QStringLiteral("1004")).toInteger() > 5, r.out.constData());
        QVERIFY(o.contains(QStringLiteral("bytes_per_s")));
        QVERIFY(o.value(QStringLiteral("types")).toObject().value(QStringLiteral("1004")).toObject().contains(QStringLiteral("rate_hz")));
        // The base (1005) of the RTKLIB sample is in Japan; the rover given is about 3 km away.
        const double baseline = o.value(QStringLiteral("baseline_m")).toDouble(-1);
        QVERIFY2(baseline > 0 && baseline < 10000, r.out.constData());
        QVERIFY(!o.contains(QStringLiteral("warning")) || !o.value(QStringLiteral("warning")).toString().contains(QLatin1String("km")));
        // What --out recorded counts the same as the JSON.
        const ProcessResult s = runWithEvents(parkbot, {QStringLiteral("rtcm"), QStringLiteral("stats"), out, QStringLiteral("--json")});
        QFile::remove(out);
        QCOMPARE(jsonLines(s.out).front().value(QStringLiteral("messages")).toObject(), messages);

        const ProcessResult bad = runWithEvents(parkbot, {QStringLiteral("ntrip"), QStringLiteral("ntrip://user:wrong@127.0.0.1:%1/MOUNT").arg(casterPort_),
                                                       QStringLiteral("--seconds"), QStringLiteral("5")});
        QCOMPARE(bad.exitCode, 1);
        const QList<QByteArray> errLines = bad.err.trimmed().split('\n');
        QVERIFY2(errLines.last().startsWith("parkbot ntrip: ") && errLines.last().contains("401"), bad.err.constData());

        const ProcessResult far = runWithEvents(parkbot, {QStringLiteral("ntrip"), url, QStringLiteral("--seconds"), QStringLiteral("2"),
                                                       QStringLiteral("--gga"), QStringLiteral("52.5,13.4"), QStringLiteral("--json")});
        QCOMPARE(far.exitCode, 0);
        QVERIFY2(jsonLines(far.out).front().value(QStringLiteral("warning")).toString().contains(QLatin1String("more than 10 km")),
                 far.out.constData());

        // A base station without a caster: the paced feed as a TCP base.
        const ProcessResult tcp = runWithEvents(parkbot, {QStringLiteral("ntrip"), QStringLiteral("tcp://127.0.0.1:%1").arg(feed_->port()),
                                                          QStringLiteral("--seconds"), QStringLiteral("2"), QStringLiteral("--json")});
        QVERIFY2(tcp.exitCode == 0, tcp.err.constData());
        QVERIFY(jsonLines(tcp.out).front().value(QStringLiteral("messages")).toObject().value(QStringLiteral("1004")).toInteger() > 5);

        // A malformed URL is a usage error that names the URL.
        const ProcessResult url2 = runWithEvents(parkbot, {QStringLiteral("ntrip"), QStringLiteral("ntrip://host:99999/M")});
        QCOMPARE(url2.exitCode, 2);
        QVERIFY2(url2.err.contains("ntrip://host:99999/M") && url2.err.contains("bad port"), url2.err.constData());
    }

    void ntripV2ChunkedWithGga()
    {
        // A v2 caster: checks the request, answers chunked with random chunk sizes, records GGA.
        QTcpServer server;
        QVERIFY(server.listen(QHostAddress::LocalHost, 0));
        QByteArray request, upstream;
        QPointer<QTcpSocket> peer;
        std::mt19937 rng(20261213);
        qsizetype position = 0;
        QTimer sender;
        connect(&server, &QTcpServer::newConnection, this, [&] {
            peer = server.nextPendingConnection();
            connect(peer, &QTcpSocket::readyRead, this, [&] {
                upstream += peer->readAll();
                if (request.isEmpty() && upstream.contains("\r\n\r\n")) {
                    request = upstream.left(upstream.indexOf("\r\n\r\n") + 4);
                    upstream.remove(0, request.size());
                    peer->write("HTTP/1.1 200 OK\r\nNtrip-Version: Ntrip/2.0\r\nContent-Type: gnss/data\r\n"
                                "Transfer-Encoding: chunked\r\n\r\n");
                    sender.start(20);
                }
            });
        });
        connect(&sender, &QTimer::timeout, this, [&] {
            if (!peer || position >= file_.size())
                return;
            const qsizetype n = std::min<qsizetype>(std::uniform_int_distribution<int>(1, 700)(rng), file_.size() - position);
            peer->write(QByteArray::number(n, 16) + "\r\n" + file_.mid(position, n) + "\r\n");
            position += n;
            if (position >= file_.size())
                peer->write("0\r\n\r\n");
        });
        NtripClientConfig cfg = config(server.serverPort(), "V2MOUNT", "pa:ss");
        cfg.rover = Geodetic{35.9, 138.4, 50.0};
        cfg.gga_interval_ms = 300;
        ClientOnThread c(cfg);
        Recorder rec(c.client);
        c.start();
        QTRY_VERIFY_WITH_TIMEOUT(position >= file_.size(), 20000);
        QTRY_COMPARE_WITH_TIMEOUT(rec.frames.size(), fileFrames_.size(), 5000);
        QVERIFY(rec.frames == fileFrames_);
        QVERIFY2(request.startsWith("GET /V2MOUNT HTTP/1.1\r\n"), request.constData());
        QVERIFY(request.contains("Ntrip-Version: Ntrip/2.0\r\n"));
        QVERIFY2(request.contains("Authorization: Basic " + QByteArray("user:pa:ss").toBase64() + "\r\n"), request.constData());
        QVERIFY(request.contains("Ntrip-GGA: $GPGGA,"));
        // GGA sentences in the stream, each with a valid checksum, one per interval.
        const QList<QByteArray> lines = upstream.trimmed().split('\n');
        QVERIFY2(lines.size() >= 3, upstream.constData());
        for (const QByteArray& l : lines) {
            const NmeaResult g = parseNmea(std::string_view(l.constData(), static_cast<std::size_t>(l.size())));
            QVERIFY2(g.sentence && g.sentence->kind == NmeaKind::Gga, l.constData());
            QVERIFY(std::abs(*g.sentence->gga.lat_deg - 35.9) < 1e-6 && std::abs(*g.sentence->gga.lon_deg - 138.4) < 1e-6);
        }
    }

    void baseStationOverTcpAndUdp()
    {
        // TCP: the paced file server is the base station's TCP output.
        {
            BaseStationSource source(parkbot::comms::LinkUrl::parse("tcp://127.0.0.1:" + std::to_string(feed_->port())));
            QSignalSpy frames(&source, &BaseStationSource::rtcmFrame);
            source.start();
            QTRY_VERIFY_WITH_TIMEOUT(frames.size() >= 30, 10000);
            QList<QByteArray> got;
            for (const auto& a : frames)
                got.append(a.at(0).toByteArray());
            QString why;
            QVERIFY2(isContiguousRun(fileFrames_, got, &why), qPrintable(why));
            source.stop();
        }
        // UDP: one datagram per message, as a base station's radio modem bridge sends them.
        {
            const quint16 port = freePort();
            BaseStationSource source(parkbot::comms::LinkUrl::parse("udp://:" + std::to_string(port)));
            QSignalSpy frames(&source, &BaseStationSource::rtcmFrame);
            source.start();
            QUdpSocket tx;
            for (qsizetype i = 0; i < 50; ++i)
                tx.writeDatagram(fileFrames_[i], QHostAddress::LocalHost, port);
            QTRY_COMPARE_WITH_TIMEOUT(frames.size(), 50, 5000);
            for (qsizetype i = 0; i < 50; ++i)
                QCOMPARE(frames.at(i).at(0).toByteArray(), fileFrames_[i]);
            QCOMPARE(source.diagnostics().counts().crc_errors, std::uint64_t{0});
            source.stop();
        }
    }
};

QTEST_GUILESS_MAIN(TestGnssNtrip)
#include "test_gnss_ntrip.moc"
