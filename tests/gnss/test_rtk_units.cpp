// The RTK panel's logic without sockets: the debounced "corrections stopped" alarm driven by a
// fake clock (a flapping stream raises once; clearing needs steady data), and the per-type CRC
// error count on the real RTCM 3.2 log of gpsd with frames corrupted on purpose.
#include "gnss_test_util.hpp"
#include "test_data.hpp"

#include "parkbot/comms/gnss/corrections_alarm.hpp"
#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/comms/gnss/rtcm_diagnostics.hpp"
#include "parkbot/comms/gnss/rtk_corrections_session.hpp"

#include <QTest>

#include <random>

using namespace parkbot::gnss;

class TestRtkUnits : public QObject {
    Q_OBJECT
private slots:
    void alarmRaisesAfterSilence();
    void flappingStreamRaisesOnce();
    void clearingNeedsSteadyData();
    void disarmedNeverRaises();
    void seededFlappingNeverSpams();
    void crcErrorsCountedByType();
};

void TestRtkUnits::alarmRaisesAfterSilence()
{
    CorrectionsAlarm a({5.0, 10.0, 2.0});
    a.arm(100.0);
    for (double t = 100.0; t < 104.9; t += 0.1) { // nothing ever arrives
        QVERIFY(!a.update(t));
    }
    QVERIFY(!a.raised());
    QVERIFY(a.update(105.0));
    QVERIFY(a.raised());
    QCOMPARE(a.raises(), std::uint64_t(1));
    QVERIFY(!a.update(106.0)); // stays raised, no second change
    QCOMPARE(a.silence_s(106.0), 6.0);
}

void TestRtkUnits::flappingStreamRaisesOnce()
{
    // Data for 1 s, silence for 6 s, over and over: each silence is longer than the raise time,
    // but the stream never holds for 10 s, so the alarm raises once and stays up.
    CorrectionsAlarm a({5.0, 10.0, 2.0});
    a.arm(0);
    int changes = 0;
    for (int cycle = 0; cycle < 10; ++cycle) {
        const double t0 = cycle * 7.0;
        for (double t = t0; t < t0 + 7.0; t += 0.25) {
            if (t < t0 + 1.0)
                a.onData(t);
            changes += a.update(t) ? 1 : 0;
        }
    }
    QCOMPARE(a.raises(), std::uint64_t(1));
    QCOMPARE(changes, 1);
    QVERIFY(a.raised());
}

void TestRtkUnits::clearingNeedsSteadyData()
{
    CorrectionsAlarm a({5.0, 10.0, 2.0});
    a.arm(0);
    QVERIFY(a.update(5.0) && a.raised());
    // Data back at 20 s, 1 Hz: clears at 30 s (10 s of steady data), not before.
    double cleared = -1;
    for (double t = 20.0; t <= 40.0; t += 0.5) {
        if (std::fmod(t, 1.0) == 0.0)
            a.onData(t);
        if (a.update(t) && !a.raised())
            cleared = t;
        if (t < 30.0)
            QVERIFY2(a.raised(), qPrintable(QString::number(t)));
    }
    QCOMPARE(cleared, 30.0);
    // A 3 s gap in the steady run restarts its count.
    CorrectionsAlarm b({5.0, 10.0, 2.0});
    b.arm(0);
    b.update(6.0);
    for (double t = 10.0; t <= 16.0; t += 1.0) {
        b.onData(t);
        b.update(t);
    }
    b.update(18.5); // 2.5 s without data: longer than the steady gap
    for (double t = 19.0; t <= 28.0; t += 1.0) {
        b.onData(t);
        b.update(t);
    }
    QVERIFY2(b.raised(), "cleared though the steady run was broken at 16-19 s");
    // 10 s after the run restarted at 19 s.
    b.onData(29.0);
    QVERIFY(b.update(29.0));
    QVERIFY(!b.raised());
}

void TestRtkUnits::disarmedNeverRaises()
{
    CorrectionsAlarm a;
    QVERIFY(!a.update(1000.0));
    a.arm(0);
    a.update(6.0);
    QVERIFY(a.raised());
    a.disarm();
    QVERIFY(!a.raised());
    QVERIFY(!a.update(100.0));
}

void TestRtkUnits::seededFlappingNeverSpams()
{
    // Random gaps (seeded): however the stream flaps, a raise comes at least raiseAfter_s after
    // the last change and a clear at least clearAfter_s after the raise.
    for (std::uint32_t seed = 1; seed <= 20; ++seed) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> gap(0.1, 8.0);
        CorrectionsAlarm a({5.0, 10.0, 2.0});
        a.arm(0);
        double lastChange = 0, nextData = 0;
        int changes = 0;
        for (int tick = 0; tick <= 6000; ++tick) { // 600 s in 0.1 s steps
            const double t = tick * 0.1;
            if (t >= nextData) {
                a.onData(t);
                nextData = t + gap(rng);
            }
            if (!a.update(t))
                continue;
            const double since = t - lastChange;
            const QString where = QStringLiteral("seed %1 t %2 since %3").arg(seed).arg(t).arg(since);
            QVERIFY2(since >= (a.raised() ? 5.0 : 10.0) - 1e-6, qPrintable(where));
            lastChange = t;
            ++changes;
        }
        QVERIFY(changes <= 600 / 15 * 2 + 2);
    }
}

void TestRtkUnits::crcErrorsCountedByType()
{
    const QByteArray log = parkbot::test::readWholeFile(parkbot::test::sharedData(QStringLiteral("gnss/gpsd-rtcm3.2.log")));
    QVERIFY(log.size() > 10000);
    const auto frames = parkbot::test::scanRtcm3Frames(log);
    QVERIFY(frames.size() > 20);
    // The clean log: no CRC error.
    RtcmCrcScanner clean;
    for (qsizetype i = 0; i < log.size(); i += 97) // in pieces, as a socket delivers it
        clean.feed(std::string_view(log.constData() + i, static_cast<std::size_t>(std::min<qsizetype>(97, log.size() - i))));
    QCOMPARE(clean.total(), std::uint64_t(0));
    // Flip one payload byte (past the 12-bit type) in three frames: three CRC errors, by type.
    QByteArray bad = log;
    std::map<int, std::uint64_t> want;
    for (int k : {3, 10, 17}) {
        const auto [offset, length] = frames[k];
        const auto* p = reinterpret_cast<const std::uint8_t*>(log.constData() + offset + 3);
        want[*rtcm3MessageType({p, static_cast<std::size_t>(length - 6)})]++;
        bad[offset + 3 + 4] = static_cast<char>(bad[offset + 3 + 4] ^ 0x40);
    }
    RtcmCrcScanner s;
    s.feed(std::string_view(bad.constData(), static_cast<std::size_t>(bad.size())));
    QCOMPARE(s.total(), std::uint64_t(3));
    QCOMPARE(s.byType(), want);
    // The library's splitter sees them too (it may count a stray 0xD3 inside a broken frame as well).
    RtcmDiagnostics d;
    d.addBytes(std::string_view(bad.constData(), static_cast<std::size_t>(bad.size())), 0);
    QVERIFY(d.splitterStats().rtcm3_crc_errors >= 3);
    // In pieces, the same count.
    RtcmCrcScanner pieces;
    for (qsizetype i = 0; i < bad.size(); i += 61)
        pieces.feed(std::string_view(bad.constData() + i, static_cast<std::size_t>(std::min<qsizetype>(61, bad.size() - i))));
    QCOMPARE(pieces.byType(), want);
}

QTEST_GUILESS_MAIN(TestRtkUnits)
#include "test_rtk_units.moc"
