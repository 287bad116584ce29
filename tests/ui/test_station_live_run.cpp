// A run supervised from the station against the real `parkbot-onboard --sim` child process on
// loopback UDP, recorded into a real SQLite file:
//  - the rake and brush by hand (MAV_CMD_USER_2): a rake cycle while idle is IN_PROGRESS, then
//    done after the simulated cycle time; refused while the mission drives, accepted when paused,
//    and resume is refused while the rake is down; brush on/off acknowledged and reported back;
//  - the status panel's fix badge shows the satellites and the correction age the robot reports
//    (GPS_RAW_INT satellites_visible, PARKBOT_GNSS_STATUS);
//  - the trial opens at the upload, so upload, arm and start are among its commands
//    (`parkbot trials show ID --json` counts.commands); operator and thresholds are recorded;
//  - a station closing mid-run ends the trial "aborted" with the note "station closed", and the
//    robot is told to abort;
//  - an e-stop pressed while the robot is not heard (SIGSTOP) is owed and delivered when it is
//    heard again; a restarted robot (SIGKILL, a new process) undoes the upload.
#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/station/live_station.hpp"
#include "parkbot/comms/station/onboard_process.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/mission/mission_state_machine.hpp"
#include "parkbot/records/mavlink/link_recorder.hpp"
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/ui/live/status_panel.hpp"
#include "parkbot/ui/live/trial_recording.hpp"
#include "parkbot/ui/livemap/camera_panel.hpp"
#include "process_run.hpp"
#include "test_data.hpp"

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <sqlite3.h>

#include <csignal>

#include <cmath>

using namespace parkbot;
using namespace parkbot::comms::station;
using MS = parkbot::mission::MissionState;

namespace {

struct CommandLog {
    struct Entry {
        int state = 0;
        double latency_ms = -1;
        QString detail;
    };
    QMap<QString, QList<Entry>> byKey;
    const Entry* last(const QString& key) const
    {
        const auto it = byKey.constFind(key);
        return it == byKey.constEnd() || it->isEmpty() ? nullptr : &it->constLast();
    }
    bool lastIs(const QString& key, RunController::CommandState s) const
    {
        const Entry* e = last(key);
        return e && e->state == int(s);
    }
    bool sawDetail(const QString& key, const QString& part) const
    {
        for (const Entry& e : byKey.value(key))
            if (e.detail.contains(part))
                return true;
        return false;
    }
};

/// The station side of one test: the live station, its recorder on a temporary database (with
/// the link recorder the station's window puts on every link), the status panel on the monitor.
struct Desk {
    QTemporaryDir dir;
    records::TrialRecorder recorder;
    LiveStation station;
    ui::live::StatusPanel status;
    CommandLog commands;
    QStringList robotSaid;
    int missionState = -1;
    double truthSpeed = 0;
    QString dbPath() const { return dir.filePath(QStringLiteral("station.db")); }

    bool open()
    {
        if (!recorder.open(dbPath()))
            return false;
        station.run().setRecordHooks(ui::live::recordTrialsIn(recorder, QStringLiteral("test"), {}, &station.run()));
        QObject::connect(&station.connection(), &ConnectionManager::linkCreated, &recorder, [this](comms::link::MavlinkLink* l) {
            new records::mavlink_rows::LinkRecorder(*l, recorder, l);
        }, Qt::DirectConnection);
        QObject::connect(&station, &LiveStation::monitorChanged, &status, [this](RobotMonitor* m) {
            if (!m)
                return;
            QObject::connect(m, &RobotMonitor::snapshotChanged, &status, &ui::live::StatusPanel::setSnapshot);
            QObject::connect(m, &RobotMonitor::statusText, &status, [this](int, const QString& t) { robotSaid << t; });
            QObject::connect(m, &RobotMonitor::simTruth, &status,
                             [this](double, double, double v, double, int state, qint64, bool live) {
                                 if (live) {
                                     missionState = state;
                                     truthSpeed = v;
                                 }
                             });
        });
        QObject::connect(&station.run(), &RunController::commandChanged, &status,
                         [this](const QString& key, int state, int, double ms, const QString& detail) {
                             commands.byKey[key].append({state, ms, detail});
                         });
        return true;
    }
    bool robotSaidSomething(const QString& part) const
    {
        for (const QString& t : robotSaid)
            if (t.contains(part))
                return true;
        return false;
    }
};

OnboardSimOptions simOptions(double speedUp)
{
    OnboardSimOptions sim;
    sim.fieldPath = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    sim.speedUp = speedUp;
    sim.exitWhenDone = false;
    sim.executable = test::binary(QStringLiteral("parkbot-onboard"));
    sim.extraArguments << QStringLiteral("--truth-rate") << QStringLiteral("10");
    return sim;
}

QJsonObject trialShown(const QString& db, qint64 id)
{
    const test::ProcessResult r = test::runParkbot(
        {QStringLiteral("trials"), QStringLiteral("show"), QString::number(id), QStringLiteral("--db"), db, QStringLiteral("--json")});
    if (r.exitCode != 0)
        qWarning("parkbot trials show: %s", r.err.constData());
    return QJsonDocument::fromJson(r.out).object();
}

/// The desk listens on a free loopback port (*port, for a restarted robot) and the robot starts
/// talking to it. Check QTest::currentTestFailed() after it.
void connectRobot(Desk& desk, OnboardProcess& robot, quint16* port = nullptr)
{
    const quint16 p = comms::link::UdpTransport::freeLoopbackPort();
    if (port)
        *port = p;
    QVERIFY(desk.station.connection().connectTo(QStringLiteral("udp://:%1").arg(p)));
    robot.start(p);
    QTRY_VERIFY_WITH_TIMEOUT(desk.station.connection().activeVehicle() != nullptr, 10000);
}

/// The paper field on a real robot (speed-up 5) brought to Running from the desk: connect, RTK
/// fixed, upload, arm, start. Check QTest::currentTestFailed() after it.
void runPaperFieldToRunning(Desk& desk, OnboardProcess& robot)
{
    const auto loaded = loadFieldFile(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")).toStdString());
    QVERIFY(desk.station.setField(loaded.fields.front(), autonomy::defaultMissionPlanner()));
    connectRobot(desk, robot);
    if (QTest::currentTestFailed())
        return;
    RunController& run = desk.station.run();
    QTRY_VERIFY_WITH_TIMEOUT(desk.status.valueText(QStringLiteral("fix")).contains(QStringLiteral("RTK FIXED")), 15000);
    run.upload();
    QVERIFY(run.currentTrial() > 0);
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("upload"), RunController::CommandState::Acknowledged), 30000);
    run.arm();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("arm"), RunController::CommandState::Acknowledged), 5000);
    run.start();
    QTRY_VERIFY_WITH_TIMEOUT(desk.missionState == int(MS::Running), 20000);
}

} // namespace

class TestStationLiveRun : public QObject {
    Q_OBJECT
private slots:
    void thumbnailCaptionHasItsFramesVerdict();
    void rakeBrushGnssAndTheTrialsCommands();
    void closingTheStationEndsTheTrial();
    void regressionEStopDuringAnOutageIsDeliveredWhenTheLinkReturns();
    void regressionARestartedRobotIsNotReadyForTheOldUpload();
    void regressionRefusalsSayTheRobotsReason();
};

void TestStationLiveRun::thumbnailCaptionHasItsFramesVerdict()
{
    // At a speed-up the detection's image completes after many more frames: its own frame has
    // left the chart's buffer by then, and the caption still gives that frame's p(trash).
    ui::livemap::CameraPanel panel;
    for (int i = 0; i <= 100; ++i) // 10 s of frames, the detection's at t = 10 s
        panel.addFrameVerdict(i * 0.1, i == 100 ? 0.97 : 0.3);
    panel.addDetection(7, 10.0, GeoPoint{48.0, 11.0, 0}, 0.92);
    for (int i = 101; i <= 600; ++i) // 50 s more: past the 30 s window and its 5 s margin
        panel.addFrameVerdict(i * 0.1, 0.1);
    QImage image(96, 96, QImage::Format_RGB32);
    image.fill(Qt::darkGreen);
    panel.setThumbnail(image, 10.0);
    QVERIFY2(panel.captionText().contains(QStringLiteral("p(trash) 0.97")), qPrintable(panel.captionText()));
    QVERIFY(panel.captionText().contains(QStringLiteral("TRASH")));
    panel.setThumbnail(image, 55.0); // an image of a recent frame: that frame's verdict
    QVERIFY2(panel.captionText().contains(QStringLiteral("p(trash) 0.10")), qPrintable(panel.captionText()));
}

void TestStationLiveRun::rakeBrushGnssAndTheTrialsCommands()
{
    Desk desk;
    QVERIFY(desk.open());
    const auto loaded = loadFieldFile(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")).toStdString());
    QVERIFY(loaded.ok());
    QVERIFY(desk.station.setField(loaded.fields.front(), autonomy::defaultMissionPlanner()));
    OnboardProcess robot(simOptions(5));
    connectRobot(desk, robot);
    if (QTest::currentTestFailed())
        return;
    RunController& run = desk.station.run();

    // The fix badge: fix, satellites and correction age as the robot reports them.
    QTRY_VERIFY_WITH_TIMEOUT(desk.status.valueText(QStringLiteral("fix")).contains(QStringLiteral("RTK FIXED")), 15000);
    QTRY_VERIFY_WITH_TIMEOUT(desk.status.valueText(QStringLiteral("correction")).contains(QStringLiteral("corr ")) &&
                                 !desk.status.valueText(QStringLiteral("correction")).contains(QStringLiteral("n/a")),
                             5000);
    const QString badge = desk.status.valueText(QStringLiteral("fix"));
    qInfo("fix badge: %s", qPrintable(QString(badge).replace(QLatin1Char('\n'), QStringLiteral(" | "))));
    const QRegularExpression line(QStringLiteral("RTK FIXED\\n(\\d+) sats \\x{00B7} corr (\\d+\\.\\d) s"));
    const auto match = line.match(badge);
    QVERIFY2(match.hasMatch(), qPrintable(badge));
    const int sats = match.captured(1).toInt();
    const double age = match.captured(2).toDouble();
    QVERIFY2(sats >= 14 && sats <= 22, qPrintable(badge));
    // The simulator's base station sends corrections once a (robot) second: never older than that
    // plus the 1 Hz report's own lag.
    QVERIFY2(age >= 0.0 && age <= 2.1, qPrintable(badge));
    QCOMPARE(desk.station.monitor()->snapshot().correctionSource, 2); // the robot's own corrections

    // A rake cycle by hand while the robot stands idle: in progress, then done after the cycle.
    QElapsedTimer rakeClock;
    rakeClock.start();
    run.rakeCycle();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.sawDetail(QStringLiteral("rake"), QStringLiteral("in progress")), 3000);
    QVERIFY(desk.commands.lastIs(QStringLiteral("rake"), RunController::CommandState::Pending));
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("rake"), RunController::CommandState::Acknowledged), 15000);
    const qint64 rake_ms = rakeClock.elapsed();
    qInfo("rake cycle while idle: %s after %lld ms", qPrintable(desk.commands.last(QStringLiteral("rake"))->detail), rake_ms);
    QVERIFY2(desk.commands.last(QStringLiteral("rake"))->detail.contains(QStringLiteral("cycle done")),
             qPrintable(desk.commands.last(QStringLiteral("rake"))->detail));
    QVERIFY2(rake_ms >= 5000, "an idle robot lives in real time: the 6 s cycle cannot end sooner");
    QTRY_VERIFY_WITH_TIMEOUT(desk.robotSaidSomething(QStringLiteral("rake done in 6.0 s")), 3000);

    // Brush on and off: acknowledged, and the robot says its new state.
    run.setBrush(true);
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("brush"), RunController::CommandState::Acknowledged), 3000);
    QCOMPARE(desk.commands.last(QStringLiteral("brush"))->detail, QStringLiteral("brush on"));
    QTRY_VERIFY_WITH_TIMEOUT(desk.robotSaidSomething(QStringLiteral("brush on")), 3000);
    run.setBrush(false);
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.last(QStringLiteral("brush"))->detail == QStringLiteral("brush off"), 3000);

    // The run: upload opens the trial, arm and start go into it.
    QSignalSpy trialStarted(&run, &RunController::trialStarted);
    run.upload();
    QCOMPARE(trialStarted.count(), 1); // at once, before anything is sent
    const qint64 trial = trialStarted.first().at(0).toLongLong();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("upload"), RunController::CommandState::Acknowledged), 30000);
    run.arm();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("arm"), RunController::CommandState::Acknowledged), 5000);
    run.start();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("start"), RunController::CommandState::Acknowledged), 5000);
    QCOMPARE(run.currentTrial(), trial);
    QTRY_VERIFY_WITH_TIMEOUT(desk.missionState == int(MS::Running) && desk.truthSpeed != 0.0, 20000);

    // Refused while the mission drives, with the reason from the robot.
    const int rakesBefore = desk.commands.byKey.value(QStringLiteral("rake")).size();
    run.rakeCycle();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.byKey.value(QStringLiteral("rake")).size() > rakesBefore &&
                                 desk.commands.lastIs(QStringLiteral("rake"), RunController::CommandState::Failed),
                             3000);
    // The outcome line carries the robot's reason (whichever of its answer and its text came first).
    QTRY_VERIFY2_WITH_TIMEOUT(desk.commands.last(QStringLiteral("rake"))->detail.contains(QStringLiteral("(pause first)")),
                              qPrintable(desk.commands.last(QStringLiteral("rake"))->detail), 3000);
    QTRY_VERIFY_WITH_TIMEOUT(desk.robotSaidSomething(QStringLiteral("rake refused: running (pause first)")) ||
                                 desk.robotSaidSomething(QStringLiteral("rake refused: picking (pause first)")),
                             3000);

    // Paused: the rake works; the mission cannot resume while the rake is down. Not paused during
    // a pickup: one can begin between seeing the robot run and the pause reaching it, and then the
    // pause is sent again once it runs.
    for (int attempt = 0; attempt < 5; ++attempt) {
        QTRY_VERIFY_WITH_TIMEOUT(desk.missionState == int(MS::Running), 30000);
        const int pausesBefore = desk.commands.byKey.value(QStringLiteral("pause")).size();
        run.pause();
        QTRY_VERIFY_WITH_TIMEOUT(desk.commands.byKey.value(QStringLiteral("pause")).size() > pausesBefore &&
                                     !desk.commands.lastIs(QStringLiteral("pause"), RunController::CommandState::Pending),
                                 5000);
        if (!desk.commands.last(QStringLiteral("pause"))->detail.contains(QStringLiteral("picking")))
            break;
    }
    QTRY_VERIFY_WITH_TIMEOUT(desk.missionState == int(MS::Paused) && desk.truthSpeed == 0.0, 3000);
    run.rakeCycle();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.sawDetail(QStringLiteral("rake"), QStringLiteral("in progress")) &&
                                 desk.commands.lastIs(QStringLiteral("rake"), RunController::CommandState::Pending),
                             3000);
    run.resume();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("resume"), RunController::CommandState::Failed), 3000);
    QTRY_VERIFY_WITH_TIMEOUT(desk.robotSaidSomething(QStringLiteral("resume refused: the rake is down")), 3000);
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("rake"), RunController::CommandState::Acknowledged), 10000);
    QTest::qWait(300); // past the sender's settling time for a second command with number 193
    run.resume();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("resume"), RunController::CommandState::Acknowledged), 3000);
    QTRY_VERIFY_WITH_TIMEOUT(desk.missionState == int(MS::Running) || desk.missionState == int(MS::Picking), 3000);

    // Abort: the trial ends; its commands from the upload on are recorded.
    QSignalSpy ended(&run, &RunController::trialEnded);
    run.abort();
    QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 5000);
    QCOMPARE(ended.first().at(1).toString(), QStringLiteral("aborted"));
    const QJsonObject shown = trialShown(desk.dbPath(), trial);
    const int recordedCommands = shown.value(QStringLiteral("counts")).toObject().value(QStringLiteral("commands")).toInt();
    qInfo("trial %lld: %d commands recorded, operator '%s', thresholds %s", trial, recordedCommands,
          qPrintable(shown.value(QStringLiteral("operator")).toString()),
          QJsonDocument(shown.value(QStringLiteral("thresholds")).toObject()).toJson(QJsonDocument::Compact).constData());
    // arm, start, rake (refused), pause, rake, resume (refused), resume, abort, and the upload's own
    QVERIFY2(recordedCommands >= 8, qPrintable(QString::number(recordedCommands)));
    QCOMPARE(shown.value(QStringLiteral("outcome")).toString(), QStringLiteral("aborted"));
    QVERIFY(!ui::live::operatorUserName().isEmpty()); // the login name, from the environment or the user database
    QCOMPARE(shown.value(QStringLiteral("operator")).toString(), ui::live::operatorUserName());
    QCOMPARE(shown.value(QStringLiteral("thresholds")).toObject().value(QStringLiteral("moving_average")).toDouble(), 0.9);
    // The plan it ran, in the plans table: the station's digest, the one the robot agreed to.
    QVERIFY(shown.value(QStringLiteral("plan_id")).toInteger() > 0);
    QVERIFY(shown.value(QStringLiteral("field_version_id")).toInteger() > 0);
    {
        sqlite3* raw = nullptr;
        QCOMPARE(sqlite3_open_v2(desk.dbPath().toUtf8().constData(), &raw, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
        sqlite3_stmt* st = nullptr;
        QCOMPARE(sqlite3_prepare_v2(raw, "SELECT digest, json_extract(parameters_json, '$.cell_m'), "
                                         "json_extract(metrics_json, '$.waypoints'), length(path_geojson) FROM plans WHERE id = ?",
                                    -1, &st, nullptr),
                 SQLITE_OK);
        sqlite3_bind_int64(st, 1, shown.value(QStringLiteral("plan_id")).toInteger());
        QCOMPARE(sqlite3_step(st), SQLITE_ROW);
        QCOMPARE(QString::fromUtf8(reinterpret_cast<const char*>(sqlite3_column_text(st, 0))), run.stationDigest());
        QVERIFY(std::abs(sqlite3_column_double(st, 1) - 0.27) < 1e-6); // the mission's lanes (float32 trip)
        QCOMPARE(sqlite3_column_int(st, 2), int(run.stationPlan()->waypoints_local.size()));
        QVERIFY(sqlite3_column_int(st, 3) > 1000);
        sqlite3_finalize(st);
        sqlite3_close(raw);
    }
    robot.stop(1000);
}

void TestStationLiveRun::closingTheStationEndsTheTrial()
{
    Desk desk;
    QVERIFY(desk.open());
    OnboardProcess robot(simOptions(5));
    runPaperFieldToRunning(desk, robot);
    if (QTest::currentTestFailed())
        return;
    RunController& run = desk.station.run();
    const qint64 trial = run.currentTrial();

    // The station closes (as StationLive's destructor does): the trial ends, the robot aborts.
    run.stationClosing(QStringLiteral("station closed"));
    QCOMPARE(run.currentTrial(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(desk.missionState == int(MS::Idle), 3000);
    desk.station.connection().disconnectLink();
    const QJsonObject shown = trialShown(desk.dbPath(), trial);
    QCOMPARE(shown.value(QStringLiteral("outcome")).toString(), QStringLiteral("aborted"));
    QCOMPARE(shown.value(QStringLiteral("error")).toString(), QStringLiteral("station closed"));
    QVERIFY(!shown.value(QStringLiteral("ended_utc")).toString().isEmpty());
    robot.stop(1000);
}

// An e-stop pressed while the robot was not heard (its process stopped: a dead radio) failed
// after its 60 copies, was logged as a warning, and the robot drove on when it was heard again.
void TestStationLiveRun::regressionEStopDuringAnOutageIsDeliveredWhenTheLinkReturns()
{
    Desk desk;
    QVERIFY(desk.open());
    OnboardProcess robot(simOptions(5));
    runPaperFieldToRunning(desk, robot);
    if (QTest::currentTestFailed())
        return;
    RunController& run = desk.station.run();

    const pid_t pid = static_cast<pid_t>(robot.processId());
    QVERIFY(pid > 0);
    QCOMPARE(::kill(pid, SIGSTOP), 0);
    Readiness& readiness = desk.station.readiness();
    QTRY_COMPARE_WITH_TIMEOUT(int(readiness.report().state), int(ReadinessState::LinkLost), 6000);
    run.estop();
    QVERIFY(run.estopOwed());
    QCOMPARE(int(readiness.report().state), int(ReadinessState::EStopNotDelivered));
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.sawDetail(QStringLiteral("estop"), QStringLiteral("NOT DELIVERED")), 8000);
    QVERIFY(run.estopOwed());
    QCOMPARE(int(readiness.report().state), int(ReadinessState::EStopNotDelivered));
    // The outage counts on in the line (it said "for 3 s" throughout).
    QTRY_VERIFY_WITH_TIMEOUT(readiness.report().reasons.join(QLatin1Char(' ')).contains(QRegularExpression(QStringLiteral("for ([6-9]|\\d\\d) s"))), 8000);

    QCOMPARE(::kill(pid, SIGCONT), 0);
    QTRY_VERIFY_WITH_TIMEOUT(desk.missionState == int(MS::EStopped), 10000);
    QTRY_VERIFY_WITH_TIMEOUT(!run.estopOwed(), 5000);
    QTRY_COMPARE_WITH_TIMEOUT(int(readiness.report().state), int(ReadinessState::EStopLatched), 5000);
    desk.station.connection().disconnectLink();
    robot.stop(1000);
}

// After the robot process restarted (it plans its own field again), the readiness line said
// READY and Upload still "plan digests agree": arm and start ran a plan the station had not sent.
void TestStationLiveRun::regressionARestartedRobotIsNotReadyForTheOldUpload()
{
    Desk desk;
    QVERIFY(desk.open());
    const auto loaded = loadFieldFile(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")).toStdString());
    planning::PlannerParams params = autonomy::defaultMissionPlanner();
    params.angle_deg = 30.0; // not the robot's own plan of its file
    QVERIFY(desk.station.setField(loaded.fields.front(), params));
    auto robot = std::make_unique<OnboardProcess>(simOptions(5));
    quint16 port = 0;
    connectRobot(desk, *robot, &port);
    if (QTest::currentTestFailed())
        return;
    RunController& run = desk.station.run();
    Readiness& readiness = desk.station.readiness();
    QTRY_VERIFY_WITH_TIMEOUT(desk.status.valueText(QStringLiteral("fix")).contains(QStringLiteral("RTK FIXED")), 15000);
    run.upload();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("upload"), RunController::CommandState::Acknowledged), 30000);
    QTRY_COMPARE_WITH_TIMEOUT(int(readiness.report().state), int(ReadinessState::Ready), 10000);

    QCOMPARE(::kill(static_cast<pid_t>(robot->processId()), SIGKILL), 0);
    QTRY_VERIFY_WITH_TIMEOUT(!robot->running(), 5000);
    robot = std::make_unique<OnboardProcess>(simOptions(5));
    robot->start(port);
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("upload"), RunController::CommandState::Failed), 20000);
    QVERIFY2(desk.commands.last(QStringLiteral("upload"))->detail.contains(QStringLiteral("upload the field again")),
             qPrintable(desk.commands.last(QStringLiteral("upload"))->detail));
    QVERIFY(!run.fieldUploaded());
    QTRY_VERIFY_WITH_TIMEOUT(readiness.report().state != ReadinessState::LinkLost, 10000);
    QCOMPARE(int(readiness.report().state), int(ReadinessState::NotReady));
    QVERIFY2(readiness.report().reasons.contains(QStringLiteral("field not uploaded")), qPrintable(readiness.report().reasons.join(QLatin1Char('|'))));
    // Uploading again makes it ready.
    run.upload();
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("upload"), RunController::CommandState::Acknowledged), 30000);
    QTRY_COMPARE_WITH_TIMEOUT(int(readiness.report().state), int(ReadinessState::Ready), 10000);
    desk.station.connection().disconnectLink();
    robot->stop(1000);
}

// Found in an audit: Pause during a pickup read "refused by the robot (denied)"; the robot's
// reason ("pause refused: picking") was only in Messages. The outcome line carries it now.
void TestStationLiveRun::regressionRefusalsSayTheRobotsReason()
{
    Desk desk;
    QVERIFY(desk.open());
    OnboardProcess robot(simOptions(5));
    connectRobot(desk, robot);
    if (QTest::currentTestFailed())
        return;
    RunController& run = desk.station.run();
    run.start(); // not armed
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("start"), RunController::CommandState::Failed), 5000);
    QTRY_VERIFY2_WITH_TIMEOUT(desk.commands.last(QStringLiteral("start"))->detail.contains(QStringLiteral("refused by the robot: idle")),
                              qPrintable(desk.commands.last(QStringLiteral("start"))->detail), 3000);
    run.resume(); // not paused
    QTRY_VERIFY_WITH_TIMEOUT(desk.commands.lastIs(QStringLiteral("resume"), RunController::CommandState::Failed), 5000);
    QTRY_VERIFY2_WITH_TIMEOUT(desk.commands.last(QStringLiteral("resume"))->detail.contains(QStringLiteral("refused by the robot: ")),
                              qPrintable(desk.commands.last(QStringLiteral("resume"))->detail), 3000);
    desk.station.connection().disconnectLink();
    robot.stop(1000);
}

QTEST_MAIN(TestStationLiveRun)
#include "test_station_live_run.moc"
