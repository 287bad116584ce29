// `parkbot trial` as an operator runs it: the real command starting the real parkbot-onboard
// --sim child on loopback UDP, the station side checking the digest and supervising, the trial
// in a real SQLite file; and the ways a trial goes wrong (the robot killed mid-run, no robot,
// bad input), each a clear message and a completed record.
#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/vehicle/field_fence.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "process_run.hpp"
#include "test_data.hpp"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include <sqlite3.h>

#include <csignal>

using namespace parkbot;

namespace {

QJsonObject lastJsonLine(const QByteArray& out)
{
    const QList<QByteArray> lines = out.trimmed().split('\n');
    return QJsonDocument::fromJson(lines.isEmpty() ? QByteArray() : lines.last()).object();
}

struct TrialRow {
    bool found = false;
    QString ended, notes, fieldName;
};

TrialRow readTrialRow(const QString& dbPath, qint64 id)
{
    TrialRow row;
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(dbPath.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        sqlite3_close(db);
        return row;
    }
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "SELECT ended_utc, summary_json, field_name FROM trials WHERE id = ?1", -1, &s, nullptr);
    sqlite3_bind_int64(s, 1, id);
    if (sqlite3_step(s) == SQLITE_ROW) {
        row.found = true;
        const auto text = [s](int i) {
            const auto* t = sqlite3_column_text(s, i);
            return t ? QString::fromUtf8(reinterpret_cast<const char*>(t)) : QString();
        };
        row.ended = text(0);
        row.notes = text(1);
        row.fieldName = text(2);
    }
    sqlite3_finalize(s);
    sqlite3_close(db);
    return row;
}

/// Pids of the direct children of pid (Linux /proc).
QList<qint64> childrenOf(qint64 pid)
{
    QList<qint64> out;
    QFile f(QStringLiteral("/proc/%1/task/%1/children").arg(pid));
    if (f.open(QIODevice::ReadOnly))
        for (const QByteArray& w : f.readAll().split(' '))
            if (!w.trimmed().isEmpty())
                out << w.trimmed().toLongLong();
    return out;
}

/// Starts `parkbot trial` on the paper field in real time (so there is a mission to interrupt) and
/// returns once the mission runs, with the pid of its one child, the simulated robot.
void startTrialUntilRunning(QProcess& trial, const QString& db, QByteArray& err, qint64& robotPid)
{
    trial.start(test::binary(QStringLiteral("parkbot")),
                {QStringLiteral("trial"), test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")),
                 QStringLiteral("--speed-up"), QStringLiteral("1"), QStringLiteral("--db"), db, QStringLiteral("--json")});
    QVERIFY(trial.waitForStarted(10000));
    QTRY_VERIFY_WITH_TIMEOUT((err += trial.readAllStandardError()).contains("\nrunning\n"), 60000);
    const QList<qint64> kids = childrenOf(trial.processId());
    QCOMPARE(kids.size(), 1);
    robotPid = kids.front();
}

} // namespace

class TestCliTrial : public QObject {
    Q_OBJECT
private slots:
    void wholeTrialThroughTheCommand();
    void robotKilledMidTrialEndsTheTrialWithARecord();
    void interruptAbortsTheRobotAndCompletesTheRecord();
    void noRobotOnTheLink();
    void badInputIsRefused();
};

void TestCliTrial::wholeTrialThroughTheCommand()
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("records.db"));
    const QString field = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    const auto r = test::runParkbot({QStringLiteral("trial"), field, QStringLiteral("--seed"), QStringLiteral("2"),
                                     QStringLiteral("--db"), db, QStringLiteral("--json")},
                                    240000);
    QVERIFY2(r.finished && r.exitCode == 0, r.err.right(3000).constData());
    const QJsonObject o = lastJsonLine(r.out);
    for (const char* key : {"trial_id", "navigation", "detection", "pickup", "total", "duration_s", "position_rms_m",
                            "crosstrack_rms_m"})
        QVERIFY2(o.contains(QLatin1String(key)), key);
    QVERIFY(o.value(QLatin1String("ok")).toBool());
    QVERIFY(o.value(QLatin1String("has_truth")).toBool());
    // The classifier it ran with, as the robot reported it (docs/protocol.md "Model report"): by
    // default the shipped learned model, named with the hash of its bytes.
    QCOMPARE(o.value(QLatin1String("model")).toObject().value(QLatin1String("name")).toString(), QStringLiteral("parkbot-default"));
    QVERIFY(o.value(QLatin1String("model")).toObject().value(QLatin1String("hash")).toString().startsWith(QLatin1String("sha256:")));
    QVERIFY(o.value(QLatin1String("model")).toObject().value(QLatin1String("reported")).toBool());
    // And the rule it ran, as the robot reported it: the paper's rule at the model card's threshold
    // (regression: the robot ran every model at 0.5, not at the threshold its figures were measured at).
    QFile cardFile(test::sourceFile(QStringLiteral("resources/models/parkbot-default.card.json")));
    QVERIFY(cardFile.open(QIODevice::ReadOnly));
    const double cardThreshold = QJsonDocument::fromJson(cardFile.readAll()).object().value(QLatin1String("threshold")).toDouble();
    QVERIFY(cardThreshold > 0.5);
    const QJsonObject rule = o.value(QLatin1String("rule")).toObject();
    QVERIFY(rule.value(QLatin1String("reported")).toBool());
    QVERIFY2(std::abs(rule.value(QLatin1String("frame_p")).toDouble() - cardThreshold) < 1e-3,
             QJsonDocument(rule).toJson(QJsonDocument::Compact).constData());
    QCOMPARE(rule.value(QLatin1String("moving_average")).toDouble(), 0.9);
    QCOMPARE(rule.value(QLatin1String("window")).toInt(), 10);
    // The stages nest and come from the robot's truth: 10 items, ratios in [0, 1].
    QCOMPARE(o.value(QLatin1String("items")).toInt(), 10);
    const int driven = o.value(QLatin1String("driven_over")).toInt(), detected = o.value(QLatin1String("detected")).toInt();
    QVERIFY(driven >= detected && detected >= o.value(QLatin1String("picked_of_detected")).toInt());
    QCOMPARE(o.value(QLatin1String("navigation")).toDouble(), driven / 10.0);
    QVERIFY(o.value(QLatin1String("duration_s")).toDouble() > 300); // a 44 m^2 lawn at 0.2 m/s
    QVERIFY(o.value(QLatin1String("position_rms_m")).toDouble() > 0);
    QVERIFY(o.value(QLatin1String("position_rms_m")).toDouble() < 0.05);
    QVERIFY(o.value(QLatin1String("crosstrack_rms_m")).toDouble() < 0.05);
    // Regression: the robot was put down at the start of its --field plan, the fence's plan (rounded
    // to degE7) started a cell away, and the true robot was 0.2 m off its first leg.
    QVERIFY(o.value(QLatin1String("crosstrack_max_m")).toDouble() < 0.10);
    // Regression: at --speed-up 0 the second until the station's first heartbeat reached the robot
    // was 740 s of link-loss hold in robot time (1990 s in all instead of about 1250).
    QVERIFY2(o.value(QLatin1String("duration_s")).toDouble() < 1600,
             qPrintable(QString::number(o.value(QLatin1String("duration_s")).toDouble())));
    QVERIFY(o.value(QLatin1String("frame_verdicts")).toInt() > 1000);
    // The digest the robot reported (the trial refuses to start otherwise) is the station's plan
    // of the field as the fence carries it.
    const auto loaded = loadFieldFile(field.toStdString());
    const auto plan = planning::planCoverage(comms::vehicle::fieldAsTheRobotSeesIt(loaded.fields.front()),
                                             comms::vehicle::asSentOverMavlink(autonomy::defaultMissionPlanner()));
    QCOMPARE(o.value(QLatin1String("plan_digest")).toString(), QString::fromStdString(plan.report.digest));
    QVERIFY(r.err.contains("plan digests agree"));
    // The record: a row with the end time and the same summary.
    const TrialRow row = readTrialRow(db, o.value(QLatin1String("trial_id")).toInteger());
    QVERIFY(row.found);
    QVERIFY(!row.ended.isEmpty());
    QCOMPARE(QJsonDocument::fromJson(row.notes.toUtf8()).object(), o);
}

void TestCliTrial::robotKilledMidTrialEndsTheTrialWithARecord()
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("records.db"));
    QProcess trial;
    QByteArray err;
    qint64 robot = 0;
    startTrialUntilRunning(trial, db, err, robot);
    if (QTest::currentTestFailed())
        return;
    // Kill the robot the way a crash would.
    const QList<qint64> kids = {robot};
    QCOMPARE(::kill(static_cast<pid_t>(kids.front()), SIGKILL), 0);
    QVERIFY(trial.waitForFinished(30000));
    err += trial.readAllStandardError();
    QCOMPARE(trial.exitCode(), 3);
    QVERIFY2(err.contains("the simulated robot ended before the trial did: parkbot-onboard crashed"), err.right(2000).constData());
    const QJsonObject o = lastJsonLine(trial.readAllStandardOutput());
    QCOMPARE(o.value(QLatin1String("ok")).toBool(true), false);
    const TrialRow row = readTrialRow(db, o.value(QLatin1String("trial_id")).toInteger());
    QVERIFY(row.found && !row.ended.isEmpty());
    QVERIFY(row.notes.contains(QLatin1String("ended before the trial did")));
}

void TestCliTrial::interruptAbortsTheRobotAndCompletesTheRecord()
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("records.db"));
    QProcess trial;
    QByteArray err;
    qint64 robot = 0;
    startTrialUntilRunning(trial, db, err, robot);
    if (QTest::currentTestFailed())
        return;
    const QList<qint64> kids = {robot};
    trial.terminate(); // SIGTERM, as a service manager or kill(1) would
    QVERIFY(trial.waitForFinished(30000));
    err += trial.readAllStandardError();
    QCOMPARE(trial.exitCode(), 3);
    QVERIFY2(err.contains("running: interrupted (SIGTERM)"), err.right(2000).constData());
    // The robot heard the abort before it was stopped, and is gone.
    QVERIFY2(err.contains("abort"), err.right(2000).constData());
    QVERIFY(!QFile::exists(QStringLiteral("/proc/%1").arg(kids.front())) || childrenOf(trial.processId()).isEmpty());
    const QJsonObject o = lastJsonLine(trial.readAllStandardOutput());
    const TrialRow row = readTrialRow(db, o.value(QLatin1String("trial_id")).toInteger());
    QVERIFY(row.found && !row.ended.isEmpty());
    QVERIFY(row.notes.contains(QLatin1String("interrupted (SIGTERM)")));
}

void TestCliTrial::noRobotOnTheLink()
{
    QTemporaryDir dir;
    const quint16 port = comms::link::UdpTransport::freeLoopbackPort();
    const auto r = test::runParkbot({QStringLiteral("trial"), test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")),
                                     QStringLiteral("--link"), QStringLiteral("udp://:%1").arg(port), QStringLiteral("--robot-wait"),
                                     QStringLiteral("1"), QStringLiteral("--db"), dir.filePath(QStringLiteral("r.db"))},
                                    30000);
    QCOMPARE(r.exitCode, 3);
    QVERIFY2(r.err.contains(QStringLiteral("waiting for the robot: no robot heartbeat within 1 s on udp://:%1").arg(port).toUtf8()),
             r.err.constData());

    // Found by a bad-input audit: a serial device that does not exist only said "waiting for the
    // robot" until the wait ran out; the failure now names the link's own trouble.
    const auto serial = test::runParkbot({QStringLiteral("trial"), test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")),
                                          QStringLiteral("--link"), QStringLiteral("serial:///dev/parkbot-no-such-radio"),
                                          QStringLiteral("--robot-wait"), QStringLiteral("1"), QStringLiteral("--db"),
                                          dir.filePath(QStringLiteral("s.db"))},
                                         30000);
    QCOMPARE(serial.exitCode, 3);
    QVERIFY2(serial.err.contains("no robot heartbeat within 1 s on serial:///dev/parkbot-no-such-radio")
                 && serial.err.contains("(link: ") && serial.err.contains("cannot open"),
             serial.err.constData());
}

void TestCliTrial::badInputIsRefused()
{
    QTemporaryDir dir;
    const QString field = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    const QString db = dir.filePath(QStringLiteral("r.db"));
    auto r = test::runParkbot({QStringLiteral("trial"), dir.filePath(QStringLiteral("missing.geojson")), QStringLiteral("--db"), db});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("missing.geojson"), r.err.constData());
    r = test::runParkbot({QStringLiteral("trial"), field, QStringLiteral("--trash"), QStringLiteral("many")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--trash: 'many'"), r.err.constData());
    r = test::runParkbot({QStringLiteral("trial"), field, QStringLiteral("--speed-up"), QStringLiteral("-1")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--speed-up: '-1'"), r.err.constData());
    // A file that is not a records database is refused, and left as it was.
    const QString notDb = dir.filePath(QStringLiteral("notes.txt"));
    QFile f(notDb);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("operator notes, not a database\n");
    f.close();
    r = test::runParkbot({QStringLiteral("trial"), field, QStringLiteral("--db"), notDb});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("notes.txt"), r.err.constData());
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray("operator notes, not a database\n"));
}

QTEST_GUILESS_MAIN(TestCliTrial)
#include "test_cli_trial.moc"
