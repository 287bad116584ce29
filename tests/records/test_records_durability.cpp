// Durability of the records (issue 12 must-show): a real child process (records_child) records
// a 50 Hz telemetry stream and a command every 200 ms through TrialRecorder and is SIGKILLed
// at seeded random moments. After each kill: PRAGMA integrity_check is ok, every row the child
// saw committed is there, at most 250 ms of telemetry before the kill is missing, every command
// it sent is there, and the next open lists the trial as interrupted. Runs:
// PARKBOT_DURABILITY_RUNS (default 10; scripts/soak-records runs 100), seed PARKBOT_DURABILITY_SEED.
// Also a real full disk (a 320 KiB tmpfs) and a real read-only filesystem, in a private mount
// namespace (unshare -m) where the machine allows it: the child reports the failure and keeps
// its 50 Hz loop running.
#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/records/utc_time.hpp"
#include "test_data.hpp"

#include <QDir>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <sqlite3.h>
#include <csignal>

using namespace parkbot::records;

namespace {

QString child() { return parkbot::test::binary(QStringLiteral("records_child")); }

std::string integrity(const std::string& path)
{
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* s = nullptr;
    std::string out = "(cannot check)";
    if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
        out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    sqlite3_finalize(s);
    sqlite3_close(db);
    return out;
}

struct ChildLog {
    TrialId trial = 0;
    std::int64_t committedPoses = 0, lastCommitted_us = 0;
    std::vector<std::int64_t> commands; ///< t_us of each command the child saw committed
    QStringList failures;
    long long ticks = -1;
};

ChildLog parse(const QByteArray& out)
{
    ChildLog log;
    for (const QByteArray& line : out.split('\n')) {
        const QList<QByteArray> w = line.trimmed().split(' ');
        if (w.size() >= 2 && w[0] == "trial")
            log.trial = w[1].toLongLong();
        else if (w.size() == 3 && w[0] == "committed") {
            log.committedPoses = w[1].toLongLong();
            log.lastCommitted_us = w[2].toLongLong();
        } else if (w.size() == 3 && w[0] == "command")
            log.commands.push_back(w[2].toLongLong());
        else if (w.size() >= 2 && w[0] == "failed")
            log.failures << QString::fromUtf8(line.mid(7));
        else if (w.size() == 2 && w[0] == "ticks")
            log.ticks = w[1].toLongLong();
    }
    return log;
}

bool canUnshare()
{
    QProcess p;
    p.start(QStringLiteral("unshare"), {QStringLiteral("-m"), QStringLiteral("true")});
    return p.waitForFinished(5000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
}

/// Runs sh -c script in a private mount namespace; returns stdout (stderr appended on failure).
QByteArray unshared(const QString& script, int timeout_ms = 30000)
{
    QProcess p;
    p.start(QStringLiteral("unshare"), {QStringLiteral("-m"), QStringLiteral("sh"), QStringLiteral("-c"), script});
    if (!p.waitForFinished(timeout_ms))
        return "timeout";
    return p.readAllStandardOutput() + (p.exitCode() ? "\nstderr: " + p.readAllStandardError() : QByteArray());
}

} // namespace

class TestRecordsDurability : public QObject {
    Q_OBJECT
private slots:
    void killedRecorderLosesNothingCommitted();
    void realFullDiskAndReadOnlyFilesystem();
};

void TestRecordsDurability::killedRecorderLosesNothingCommitted()
{
    const int runs = qEnvironmentVariableIsSet("PARKBOT_DURABILITY_RUNS") ? qEnvironmentVariableIntValue("PARKBOT_DURABILITY_RUNS") : 10;
    const quint32 seed = qEnvironmentVariableIsSet("PARKBOT_DURABILITY_SEED")
                             ? quint32(qEnvironmentVariableIntValue("PARKBOT_DURABILITY_SEED"))
                             : 12u;
    QRandomGenerator rng(seed);
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("records.db")); // one station database, trial after trial
    std::int64_t worstLoss_us = 0;
    for (int run = 0; run < runs; ++run) {
        QProcess p;
        p.start(child(), {QStringLiteral("--db"), db, QStringLiteral("--command-ms"), QStringLiteral("200")});
        QVERIFY2(p.waitForStarted(10000), qPrintable(child()));
        QByteArray out;
        QTRY_VERIFY_WITH_TIMEOUT((out += p.readAllStandardOutput()).contains("trial "), 10000);
        const int delay_ms = 200 + int(rng.bounded(1800u)); // kill at a random moment of the stream
        QTest::qWait(delay_ms);
        out += p.readAllStandardOutput();
        const std::int64_t kill_us = nowUtcMicros();
        ::kill(static_cast<pid_t>(p.processId()), SIGKILL);
        QVERIFY(p.waitForFinished(10000));
        out += p.readAllStandardOutput();
        const ChildLog log = parse(out);
        QVERIFY2(log.trial > 0, out.constData());
        QVERIFY2(log.ticks < 0, "the child ended by itself before the kill");

        const std::string path = db.toStdString();
        QCOMPARE(integrity(path), std::string("ok"));
        SqliteTrialStore store(path); // the next start: finds the killed trial
        const auto row = store.trial(log.trial);
        QVERIFY(row);
        QCOMPARE(row->outcome, std::string("interrupted"));
        const TrialCounts counts = store.counts(log.trial);
        QVERIFY2(counts.poses >= log.committedPoses,
                 qPrintable(QStringLiteral("run %1: %2 poses in the file, the child saw %3 committed")
                                .arg(run).arg(counts.poses).arg(log.committedPoses)));
        const auto span = store.timeSpan(log.trial);
        QVERIFY(span);
        const auto last = store.poseAt(log.trial, kill_us);
        QVERIFY(last);
        const std::int64_t lost_us = kill_us - last->t_us;
        worstLoss_us = std::max(worstLoss_us, lost_us);
        QVERIFY2(lost_us <= 250'000, qPrintable(QStringLiteral("run %1 (kill after %2 ms): the last %3 ms of telemetry lost")
                                                    .arg(run).arg(delay_ms).arg(lost_us / 1000.0)));
        QCOMPARE(row->endedUtc, isoUtcFromMicros(span->second));
        const auto commands = store.commands(log.trial);
        std::vector<std::int64_t> stored;
        for (const auto& c : commands)
            stored.push_back(c.row.t_us);
        for (std::int64_t t : log.commands)
            QVERIFY2(std::find(stored.begin(), stored.end(), t) != stored.end(),
                     qPrintable(QStringLiteral("run %1: a command sent at %2 is missing").arg(run).arg(t)));
    }
    qInfo("%d runs (seed %u): worst telemetry loss %.1f ms", runs, seed, double(worstLoss_us) / 1000.0);
}

void TestRecordsDurability::realFullDiskAndReadOnlyFilesystem()
{
    if (!canUnshare())
        QSKIP("no private mount namespace here (unshare -m): the quota and read-only cases of test_records_store cover it");
    QTemporaryDir dir;
    const QString mnt = dir.filePath(QStringLiteral("mnt"));
    QVERIFY(QDir().mkpath(mnt));
    // Full: a 320 KiB filesystem fills while the child records 1 s of telemetry.
    const QByteArray full = unshared(QStringLiteral("mount -t tmpfs -o size=320k tmpfs '%1' && '%2' --db '%1/r.db' --seconds 2")
                                         .arg(mnt, child()));
    ChildLog log = parse(full);
    QVERIFY2(log.failures.size() == 1 && log.failures[0].contains(QLatin1String("full")), full.constData());
    QVERIFY2(log.ticks >= 80, full.constData()); // the 50 Hz loop kept going for the whole 2 s
    // Read-only: a database written, then its filesystem remounted read-only.
    const QByteArray ro = unshared(QStringLiteral("mount -t tmpfs -o size=4m tmpfs '%1' && '%2' --db '%1/r.db' --seconds 0.3 "
                                                  ">/dev/null && mount -o remount,ro '%1' && '%2' --db '%1/r.db' --seconds 1")
                                       .arg(mnt, child()));
    log = parse(ro);
    QVERIFY2(log.failures.size() == 1 && log.failures[0].contains(QLatin1String("read-only")), ro.constData());
    QVERIFY2(log.trial == 0, ro.constData());
    QVERIFY2(log.ticks >= 40, ro.constData());
}

QTEST_GUILESS_MAIN(TestRecordsDurability)
#include "test_records_durability.moc"
