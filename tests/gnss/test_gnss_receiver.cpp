// The robot-side GNSS receiver driver on a real serial device: a pseudo-terminal, whose slave
// end the driver opens with QSerialPort while the test plays a ZED-F9R log into the master end
// and reads back the corrections the driver writes. The fixes must equal what the offline
// decoder (checked against gpsd in test_gnss_gpsd) makes of the same log.
#include "gnss_test_util.hpp"
#include "pty_pair.hpp"
#include "test_data.hpp"

#include "parkbot/comms/gnss/gnss_receiver.hpp"

#include <QElapsedTimer>
#include <QTest>
#include <QThread>

#include <cerrno>
#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

using namespace parkbot::gnss;
using namespace parkbot::test;

namespace {

using Pty = parkbot::test::PtyPair;

struct FixRecorder : QObject {
    explicit FixRecorder(GnssReceiver* r)
    {
        connect(r, &GnssReceiver::fixReceived, this, [this](const GnssFix& f) { fixes.append(f); });
        connect(r, &GnssReceiver::problem, this, [this](const QString& m) { problems.append(m); });
    }
    QList<GnssFix> fixes;
    QStringList problems;
};

struct ReceiverOnThread {
    explicit ReceiverOnThread(GnssReceiver* r) : receiver(r)
    {
        receiver->moveToThread(&thread);
        QObject::connect(&thread, &QThread::finished, receiver, &QObject::deleteLater);
        thread.start();
    }
    ~ReceiverOnThread()
    {
        QMetaObject::invokeMethod(receiver, "stop", Qt::BlockingQueuedConnection);
        thread.quit();
        thread.wait();
    }
    QThread thread;
    GnssReceiver* receiver;
};

} // namespace

class TestGnssReceiver : public QObject {
    Q_OBJECT
private slots:
    void fixesFromASerialReceiverMatchTheDecoder()
    {
        const QString path = sharedData(QStringLiteral("gnss/gpsd-ublox-zed-f9r.log"));
        QVERIFY(!path.isEmpty());
        const QByteArray log = readWholeFile(path);
        const auto expected = decodeGnssStream(std::string_view(log.constData(), static_cast<std::size_t>(log.size())));
        QVERIFY(expected.size() >= 29);

        Pty pty;
        QVERIFY2(pty.ok(), "openpty failed");
        auto* receiver = new GnssReceiver(parkbot::comms::LinkUrl::parse("serial://" + pty.slaveName().toStdString() + "?baud=115200"));
        receiver->setQuietFlushMs(3000); // under a loaded CI machine the feed may pause; only the end is quiet
        FixRecorder rec(receiver);
        ReceiverOnThread worker(receiver);
        QMetaObject::invokeMethod(receiver, "start", Qt::BlockingQueuedConnection);
        QVERIFY2(rec.problems.isEmpty(), qPrintable(rec.problems.join(QLatin1Char('\n'))));
        for (qsizetype i = 0; i < log.size(); i += 1024) {
            QVERIFY(pty.write(log.mid(i, 1024)));
            QTest::qWait(1);
        }
        QTRY_COMPARE_WITH_TIMEOUT(rec.fixes.size(), static_cast<qsizetype>(expected.size()), 15000);
        for (qsizetype i = 0; i < rec.fixes.size(); ++i) {
            const GnssFix& a = rec.fixes[i];
            const GnssFix& b = expected[static_cast<std::size_t>(i)];
            QCOMPARE(isoTime(a), isoTime(b));
            QCOMPARE(a.lat_deg, b.lat_deg);
            QCOMPARE(a.lon_deg, b.lon_deg);
            QCOMPARE(a.fix, b.fix);
            QCOMPARE(a.hacc_m, b.hacc_m);
        }
        QVERIFY(rec.fixes.back().hacc_m.has_value());
    }

    void correctionsAreWrittenToThePort()
    {
        const QString path = sharedData(QStringLiteral("gnss/rtklib-testglo.rtcm3"));
        QVERIFY(!path.isEmpty());
        const QByteArray rtcm = readWholeFile(path);
        Pty pty;
        QVERIFY(pty.ok());
        auto* receiver = new GnssReceiver(parkbot::comms::LinkUrl::parse("serial://" + pty.slaveName().toStdString() + "?baud=115200"));
        ReceiverOnThread worker(receiver);
        QMetaObject::invokeMethod(receiver, "start", Qt::BlockingQueuedConnection);
        QByteArray expected, got;
        for (const auto& [offset, length] : scanRtcm3Frames(rtcm).mid(0, 200)) {
            const QByteArray frame = rtcm.mid(offset, length);
            expected += frame;
            QMetaObject::invokeMethod(receiver, "writeCorrections", Qt::QueuedConnection, Q_ARG(QByteArray, frame));
            got += pty.readAvailable();
            QTest::qWait(1);
        }
        QTRY_VERIFY_WITH_TIMEOUT((got += pty.readAvailable()).size() >= expected.size(), 10000);
        QVERIFY(got == expected);
    }

    void epochIsOutAfterAQuietSpell()
    {
        // One epoch of the ZED-F9P NMEA log, then silence: the fix must not wait for the next epoch.
        const QString path = sharedData(QStringLiteral("gnss/gpsd-ublox-zed-f9p-nmea.log"));
        QVERIFY(!path.isEmpty());
        const QByteArray log = readWholeFile(path);
        const auto all = decodeGnssStream(std::string_view(log.constData(), static_cast<std::size_t>(log.size())));
        QVERIFY(all.size() >= 2);
        Pty pty;
        QVERIFY(pty.ok());
        auto* receiver = new GnssReceiver(parkbot::comms::LinkUrl::parse("serial://" + pty.slaveName().toStdString()));
        FixRecorder rec(receiver);
        ReceiverOnThread worker(receiver);
        QMetaObject::invokeMethod(receiver, "start", Qt::BlockingQueuedConnection);
        // Everything up to the first line that carries the second epoch's time.
        const QByteArray t2 = QByteArray::fromStdString(isoTime(all[1]).substr(11, 8)).replace(":", "");
        qsizetype cut = 0;
        for (qsizetype at = 0; (at = log.indexOf('\n', at)) >= 0; ++at) {
            const qsizetype next = log.indexOf('\n', at + 1);
            if (log.mid(at + 1, next - at - 1).startsWith('$') && log.mid(at + 1, next - at - 1).contains("," + t2)) {
                cut = at + 1;
                break;
            }
        }
        QVERIFY(cut > 0);
        QVERIFY(pty.write(log.left(cut)));
        QTRY_COMPARE_WITH_TIMEOUT(rec.fixes.size(), qsizetype(1), 5000);
        QCOMPARE(isoTime(rec.fixes[0]), isoTime(all[0]));
        QCOMPARE(rec.fixes[0].lat_deg, all[0].lat_deg);
    }

    void missingPortIsAClearProblem()
    {
        auto* receiver = new GnssReceiver(parkbot::comms::LinkUrl::parse("serial:///dev/parkbot-no-such-port"));
        FixRecorder rec(receiver);
        ReceiverOnThread worker(receiver);
        QMetaObject::invokeMethod(receiver, "start", Qt::QueuedConnection);
        QTRY_COMPARE_WITH_TIMEOUT(rec.problems.size(), qsizetype(1), 5000);
        QVERIFY2(rec.problems[0].contains(QLatin1String("/dev/parkbot-no-such-port")) && rec.problems[0].contains(QLatin1String("cannot open")),
                 qPrintable(rec.problems[0]));
    }
};

QTEST_GUILESS_MAIN(TestGnssReceiver)
#include "test_gnss_receiver.moc"
