// Supervising a robot live, against the real `parkbot-onboard --sim` child process on loopback
// UDP: the connection widget opens the link, the command panel uploads (the status panel shows
// the digests agree and the readiness line says Ready), arm and start go through hold-to-confirm
// buttons pressed and held with QTest, poses move, frame verdicts and thumbnails arrive, pause and
// resume, the e-stop (the application-wide F1) is acknowledged and the simulation truth shows the
// wheels at zero, manual drive with the arrow keys moves the wheels and stops them on release and
// on focus loss, and a robot killed with SIGKILL shows Link lost within 3.5 s. Also: the readiness
// reasons, a hold released too early sends nothing, and the one-call demo records its trial.
#include "parkbot/comms/station/demo_controller.hpp"
#include "parkbot/comms/station/live_station.hpp"
#include "parkbot/comms/station/onboard_process.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/vehicle/manual_control.hpp"
#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/mission/mission_state_machine.hpp"
#include "parkbot/records/database.hpp"
#include "parkbot/ui/live/command_panel.hpp"
#include "parkbot/ui/live/connection_widget.hpp"
#include "parkbot/ui/live/hold_button.hpp"
#include "parkbot/ui/live/manual_drive_controller.hpp"
#include "parkbot/ui/live/readiness_bar.hpp"
#include "parkbot/ui/live/status_panel.hpp"
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/ui/live/trial_recording.hpp"
#include "test_data.hpp"

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QShortcut>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QProgressBar>
#include <QTest>
#include <QVBoxLayout>

#include <sqlite3.h>

#include <csignal>
#include <cmath>

using namespace parkbot;
using namespace parkbot::comms::station;
using parkbot::ui::live::CommandPanel;
using parkbot::ui::live::HoldButton;
using MS = parkbot::mission::MissionState;

namespace {

struct Truth {
    double x = 0, y = 0, speed = 0, yawRate = 0;
    int state = -1;
    qint64 monotonic_us = 0;
    int samples = 0;
};

/// Presses a hold-to-confirm button and keeps it down for hold_ms.
void holdButton(QPushButton* b, int hold_ms)
{
    QTest::mousePress(b, Qt::LeftButton);
    QTest::qWait(hold_ms);
    QTest::mouseRelease(b, Qt::LeftButton);
}

bool acknowledged(const CommandPanel& p, const QString& key) { return p.outcomeText(key).startsWith(QStringLiteral("\u2714")); }

} // namespace

class TestStationLive : public QObject {
    Q_OBJECT
private slots:
    void readinessBarKeepsItsHeightWhateverItSays();
    void readinessReasons();
    void regressionStatusPanelDashesCrossTrackNotYetSent();
    void regressionBandwidthOverTheBudgetSaysSo();
    void regressionStatusPanelSaysItsValuesAreOldWhileTheLinkIsLost();
    void regressionTheFixBadgeIsAsTallAsItsLines();
    void regressionAbortIsAHold();
    void regressionEveryCommandFitsASmallScreensDock();
    void connectionRemembersUrlsAndRefusesBadOnes();
    void supervisesTheRealRobot();
    void demoRunsAndRecordsItsTrial();
};

// At 1366 x 768 the fix badge's two lines took 150 px of the Status dock (a word-wrapped label
// in the dock's scroll area), and Mission, Accuracy and Battery were all that showed below it.
void TestStationLive::regressionTheFixBadgeIsAsTallAsItsLines()
{
    QScrollArea dock; // as MainWindow::addPanel puts a panel in its dock
    dock.setWidgetResizable(true);
    auto* panel = new ui::live::StatusPanel;
    dock.setWidget(panel);
    dock.resize(460, 260);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    RobotSnapshot s;
    s.sysid = 1;
    s.linkAlive = true;
    s.fixType = 6;
    s.satellites = 17;
    s.lastHeard_s = 0.1;
    panel->setSnapshot(s);
    auto* badge = panel->findChild<QLabel*>(QStringLiteral("fixBadge"));
    QVERIFY(badge);
    QCoreApplication::processEvents();
    const int lines = int(badge->text().count(QLatin1Char('\n'))) + 1;
    const int enough = lines * QFontMetrics(badge->font()).lineSpacing() + 2 * badge->margin() + 8;
    QVERIFY2(badge->height() <= enough, qPrintable(QStringLiteral("%1 px for %2 lines (%3 px would do)").arg(badge->height()).arg(lines).arg(enough)));
}

// Found in an audit: Abort was a plain click; one stray click ended a trial.
void TestStationLive::regressionAbortIsAHold()
{
    ui::live::CommandPanel panel;
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QSignalSpy aborted(&panel, &ui::live::CommandPanel::abortRequested);
    QPushButton* abort = panel.button(QStringLiteral("abort"));
    QVERIFY(abort);
    QTest::mouseClick(abort, Qt::LeftButton);
    QCOMPARE(aborted.count(), 0);
    holdButton(abort, 1200);
    QCOMPARE(aborted.count(), 1);
}

// At 1366 x 768 the station's Commands dock is about 170 px tall: with one command a row (and a
// second e-stop above them) Start, Pause and Abort were below its edge. Three a row, the
// window's e-stop only, and one answers line: all nine and the last two answers fit.
void TestStationLive::regressionEveryCommandFitsASmallScreensDock()
{
    ui::live::CommandPanel panel;
    panel.setEStopInWindow(true);
    panel.resize(460, 170);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(!panel.estopButton()->isVisible());
    QCOMPARE(panel.answersText(), QStringLiteral("No command sent yet."));
    panel.showCommand(QStringLiteral("arm"), int(RunController::CommandState::Acknowledged), 1, 7, QStringLiteral("accepted"));
    panel.showCommand(QStringLiteral("start"), int(RunController::CommandState::Failed), 1, -1, QStringLiteral("no RTK fix"));
    QCoreApplication::processEvents();
    QVERIFY2(panel.answersText().startsWith(QStringLiteral("Start: \u2716 failed: no RTK fix")), qPrintable(panel.answersText()));
    QVERIFY2(panel.answersText().contains(QStringLiteral("\nArm: \u2714 acknowledged in 7 ms")), qPrintable(panel.answersText()));
    QVERIFY(panel.outcomeText(QStringLiteral("start")).startsWith(QStringLiteral("\u2716 failed")));
    QVERIFY(panel.button(QStringLiteral("start"))->toolTip().contains(QStringLiteral("no RTK fix")));
    QCOMPARE(panel.outcomeText(QStringLiteral("pause")), QStringLiteral("\u2014"));
    const QStringList keys{QStringLiteral("upload"), QStringLiteral("arm"),         QStringLiteral("start"),
                           QStringLiteral("pause"),  QStringLiteral("resume"),      QStringLiteral("abort"),
                           QStringLiteral("reset-estop"), QStringLiteral("rake"),   QStringLiteral("brush")};
    const auto check = [&](const char* where) {
        QCoreApplication::processEvents();
        const QRect inside = panel.rect();
        for (const QString& key : keys) {
            const QPushButton* b = panel.button(key);
            QVERIFY(b);
            QVERIFY2(inside.contains(b->geometry()), qPrintable(QStringLiteral("%1: %2 at %3,%4 %5x%6 in %7x%8").arg(where, key)
                                                                    .arg(b->x()).arg(b->y()).arg(b->width()).arg(b->height())
                                                                    .arg(inside.width()).arg(inside.height())));
            // Its words are not clipped (a narrower dock, or longer words, takes fewer columns).
            QVERIFY2(b->width() >= b->fontMetrics().horizontalAdvance(b->text()),
                     qPrintable(QStringLiteral("%1: %2 is %3 px for %4 px of words").arg(where, key).arg(b->width())
                                    .arg(b->fontMetrics().horizontalAdvance(b->text()))));
        }
    };
    check("460 x 170");
    auto* answers = panel.findChild<QLabel*>(QStringLiteral("commandAnswers"));
    QVERIFY(answers);
    QVERIFY2(answers->geometry().bottom() <= panel.rect().bottom(),
             qPrintable(QStringLiteral("answers end at %1 of %2").arg(answers->geometry().bottom()).arg(panel.rect().bottom())));
    panel.resize(380, 400); // two columns
    check("380 x 400");
    QCOMPARE(panel.button(QStringLiteral("arm"))->y(), panel.button(QStringLiteral("upload"))->y());
    QVERIFY(panel.button(QStringLiteral("start"))->y() > panel.button(QStringLiteral("upload"))->y());
    panel.resize(200, 500); // one
    check("200 x 500");
    QVERIFY(panel.button(QStringLiteral("arm"))->y() > panel.button(QStringLiteral("upload"))->y());
    panel.resize(460, 170);
    check("460 x 170 again");
    QCOMPARE(panel.button(QStringLiteral("start"))->y(), panel.button(QStringLiteral("upload"))->y());
}

// Found in an audit: through a 100 s outage the panel kept a green "RTK FIXED 16 sats", "running
// (armed)" and "0.0 % lost", all presented as current; before any robot it said "0.0 % lost".
void TestStationLive::regressionStatusPanelSaysItsValuesAreOldWhileTheLinkIsLost()
{
    ui::live::StatusPanel panel;
    panel.resize(460, 700);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    RobotSnapshot s;
    panel.setSnapshot(s);
    QCOMPARE(panel.valueText(QStringLiteral("link")), QStringLiteral("\u2014"));
    // The mission's value in lines of its font.
    const auto modeLines = [&panel] {
        for (const QLabel* l : panel.findChildren<QLabel*>())
            if (l->text() == panel.valueText(QStringLiteral("mode")))
                return double(l->height()) / QFontMetrics(l->font()).lineSpacing();
        return -1.0;
    };
    s.sysid = 1;
    s.linkAlive = true;
    s.fixType = 6;
    s.satellites = 16;
    s.missionState = int(MS::Running);
    s.armed = true;
    s.lastHeard_s = 0.2;
    panel.setSnapshot(s);
    QVERIFY(panel.valueText(QStringLiteral("fix")).startsWith(QStringLiteral("RTK FIXED")));
    QCOMPARE(panel.valueText(QStringLiteral("mode")), QStringLiteral("running (armed)"));
    QVERIFY(panel.valueText(QStringLiteral("link")).contains(QStringLiteral("lost")));
    QTRY_VERIFY(modeLines() > 0 && modeLines() < 1.5);
    s.linkAlive = false;
    s.lastHeard_s = 42.3;
    panel.setSnapshot(s);
    QVERIFY2(panel.valueText(QStringLiteral("fix")).startsWith(QStringLiteral("LAST KNOWN (42 s ago):\nRTK FIXED")),
             qPrintable(panel.valueText(QStringLiteral("fix"))));
    QCOMPARE(panel.valueText(QStringLiteral("mode")), QStringLiteral("running (armed) (last known, 42 s ago)"));
    QCOMPARE(panel.valueText(QStringLiteral("link")), QStringLiteral("NOTHING HEARD for 42 s"));
    QTRY_VERIFY2(modeLines() > 1.5, "the last-known mission wraps onto a second line at 460 px");
    // Heard again: current values, current words, and (seen on the demo) the mission on one line
    // again: it had kept the outage's two-line height, a blank line above Link.
    s.linkAlive = true;
    s.lastHeard_s = 0.1;
    panel.setSnapshot(s);
    QVERIFY(panel.valueText(QStringLiteral("fix")).startsWith(QStringLiteral("RTK FIXED")));
    QCOMPARE(panel.valueText(QStringLiteral("mode")), QStringLiteral("running (armed)"));
    QTRY_VERIFY2(modeLines() < 1.5, qPrintable(QString::number(modeLines())));
}

// Regression: with no robot (or none that had sent NAV_CONTROLLER_OUTPUT) the status panel read
// "Cross-track 0.0 cm", a figure nobody had measured, beside dashes for everything else.
void TestStationLive::regressionStatusPanelDashesCrossTrackNotYetSent()
{
    ui::live::StatusPanel panel;
    RobotSnapshot s;
    panel.setSnapshot(s);
    QCOMPARE(panel.valueText(QStringLiteral("crosstrack")), QStringLiteral("\u2014"));
    QCOMPARE(panel.valueText(QStringLiteral("speed")), QStringLiteral("\u2014"));
    s.hasCrossTrack = true;
    s.crossTrack_m = -0.012;
    panel.setSnapshot(s);
    QCOMPARE(panel.valueText(QStringLiteral("crosstrack")), QStringLiteral("-1.2 cm"));
    // Regression (found in an audit): after the robot's mission ended the panel kept "0.21 m/s"
    // (no position came any more) and "99 % (leg 81 of 82)" under a mission that read "done".
    s.hasPose = true;
    s.speed_mps = 0.21;
    s.poseAge_s = 0.4;
    panel.setSnapshot(s);
    QCOMPARE(panel.valueText(QStringLiteral("speed")), QStringLiteral("0.21 m/s"));
    s.poseAge_s = 12.2;
    panel.setSnapshot(s);
    QCOMPARE(panel.valueText(QStringLiteral("speed")), QStringLiteral("0.21 m/s (12 s old)"));
    s.missionSeq = 81;
    s.missionTotal = 82;
    s.missionState = int(MS::Running);
    panel.setSnapshot(s);
    QCOMPARE(panel.valueText(QStringLiteral("progress")), QStringLiteral("99 % (leg 81 of 82)"));
    s.missionState = int(MS::Done);
    panel.setSnapshot(s);
    QCOMPARE(panel.valueText(QStringLiteral("progress")), QStringLiteral("100 % (all 82 legs)"));
}

// Found looking at the demo: "7.83 of 5.0 KB/s" (157 %) showed as a plain full bar reading
// "100 % of the radio budget".
void TestStationLive::regressionBandwidthOverTheBudgetSaysSo()
{
    ui::live::StatusPanel panel;
    auto* bar = panel.findChild<QProgressBar*>();
    QVERIFY(bar);
    RobotSnapshot s;
    s.budget_Bps = 5000;
    s.in_Bps = 2000;
    s.out_Bps = 500;
    panel.setSnapshot(s);
    QCOMPARE(bar->text(), QStringLiteral("50 % of the radio budget"));
    s.in_Bps = 7810;
    s.out_Bps = 20;
    panel.setSnapshot(s);
    QVERIFY2(bar->text().contains(QStringLiteral("OVER the radio budget: 157 %")), qPrintable(bar->text()));
    s.in_Bps = 1000;
    panel.setSnapshot(s);
    QVERIFY2(!bar->text().contains(QStringLiteral("OVER")), qPrintable(bar->text()));
}

void TestStationLive::readinessReasons()
{
    ReadinessInputs in;
    QCOMPARE(evaluateReadiness(in).state, ReadinessState::NotConnected);
    in.linkOpen = in.robotKnown = true;
    in.robot.linkAlive = true;
    in.robot.missionState = int(MS::EStopped);
    in.robot.fixType = 5;
    in.robot.battery_pct = 12;
    in.fieldLoaded = true;
    in.fieldUploaded = true;
    const ReadinessReport r = evaluateReadiness(in);
    // Regression (found looking at the German demo after F1): a latched e-stop read "NOT READY",
    // the latch one small reason among others. It is the state.
    QCOMPARE(r.state, ReadinessState::EStopLatched);
    const QString all = r.reasons.join(QLatin1Char('|'));
    QVERIFY2(all.contains(QStringLiteral("hold Clear e-stop to continue")) && all.contains(QStringLiteral("RTK float")) &&
                 all.contains(QStringLiteral("plan digests differ")) && all.contains(QStringLiteral("battery low (12 %)")),
             qPrintable(all));
    in.robot.missionState = int(MS::Idle);
    in.robot.fixType = 6;
    in.robot.battery_pct = 80;
    in.digestsAgree = true;
    QCOMPARE(evaluateReadiness(in).state, ReadinessState::Ready);
    in.robot.linkAlive = false;
    QCOMPARE(evaluateReadiness(in).state, ReadinessState::LinkLost);

    // Holding says what the robot holds for, from its own STATUSTEXT (the heading creep at every
    // start read "a failsafe stopped the robot" before).
    QCOMPARE(holdReasonFromStatusText(QStringLiteral("holding: holding: localisation lost")), QStringLiteral("localisation lost"));
    QCOMPARE(holdReasonFromStatusText(QStringLiteral("holding: started, holding: geofence, low battery")),
             QStringLiteral("geofence, low battery"));
    QCOMPARE(holdReasonFromStatusText(QStringLiteral("paused: paused (still holding: geofence)")), QString()); // not holding
    QCOMPARE(holdReasonFromStatusText(QStringLiteral("running: pickup done")), QString());
    in.robot.linkAlive = true;
    in.robot.missionState = int(MS::Holding);
    QCOMPARE(evaluateReadiness(in).reasons, QStringList{QStringLiteral("holding: a failsafe stopped the robot (see messages)")});
    in.robot.holdReason = QStringLiteral("localisation lost");
    QCOMPARE(evaluateReadiness(in).state, ReadinessState::Running);
    QCOMPARE(evaluateReadiness(in).reasons, QStringList{QStringLiteral("holding: localisation lost")});

    // The bar says it in words and a symbol, not only in colour.
    ui::live::ReadinessBar bar;
    bar.setReadiness(int(r.state), readinessName(r.state), r.reasons);
    QVERIFY(bar.stateText().contains(QStringLiteral("E-STOP LATCHED")));
    QVERIFY(bar.reasonsText().contains(QStringLiteral("hold Clear e-stop to continue")));
    in.robot.missionState = int(MS::Idle);
    in.digestsAgree = false;
    const ReadinessReport notReady = evaluateReadiness(in);
    bar.setReadiness(int(notReady.state), readinessName(notReady.state), notReady.reasons);
    QVERIFY(bar.stateText().contains(QStringLiteral("NOT READY")));
    // Regression (audit): with manual drive on, the arrow keys drove a robot the line called
    // only "PAUSED". The line says MANUAL DRIVE until it is switched off.
    bar.setManualDrive(true);
    QVERIFY(bar.reasonsText().startsWith(QStringLiteral("MANUAL DRIVE")));
    bar.setReadiness(int(ReadinessState::Paused), readinessName(ReadinessState::Paused), {});
    QVERIFY(bar.reasonsText().contains(QStringLiteral("MANUAL DRIVE")));
    bar.setManualDrive(false);
    QVERIFY(!bar.reasonsText().contains(QStringLiteral("MANUAL DRIVE")));
}

// Regression: the bar grew by 6 px whenever a reason wrapped to a second line or a state's
// symbol came from a taller fallback font (the 1 s "holding" at every run's start did both),
// which resized the map below it and repainted every cached layer from scratch (9-17 ms on the
// GUI thread, twice per start). Its height must not depend on what it says.
void TestStationLive::readinessBarKeepsItsHeightWhateverItSays()
{
    QWidget window;
    auto* layout = new QVBoxLayout(&window);
    auto* bar = new ui::live::ReadinessBar;
    layout->addWidget(bar);
    layout->addStretch(1);
    window.resize(900, 300);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const int height = bar->height();
    QVERIFY(height > 0);
    const QStringList longReasons{QStringLiteral("holding: a failsafe stopped the robot (see messages)"),
                                  QStringLiteral("no RTK fix (RTK float)"), QStringLiteral("battery low (12 %)")};
    for (ReadinessState s : comms::station::kAllReadinessStates) {
        for (const QStringList& reasons : {QStringList{}, QStringList{QStringLiteral("picking up")}, longReasons}) {
            bar->setReadiness(int(s), readinessName(s), reasons);
            QCoreApplication::processEvents();
            layout->activate();
            QCOMPARE(bar->height(), height);
        }
    }
}

void TestStationLive::connectionRemembersUrlsAndRefusesBadOnes()
{
    QTemporaryDir dir;
    const QString ini = dir.filePath(QStringLiteral("station.ini"));
    const quint16 a = comms::link::UdpTransport::freeLoopbackPort();
    {
        QSettings settings(ini, QSettings::IniFormat);
        ConnectionManager manager(&settings);
        QSignalSpy problems(&manager, &ConnectionManager::problem);
        QVERIFY(!manager.connectTo(QStringLiteral("udp://:notaport")));
        QCOMPARE(problems.count(), 1);
        QVERIFY2(problems.first().at(0).toString().contains(QStringLiteral("udp://:notaport")), qPrintable(problems.first().at(0).toString()));
        QVERIFY(!manager.isOpen());
        QVERIFY(manager.recentUrls().isEmpty()); // a bad URL is not remembered
        // A valid URL: accepted (a missing device is reported later by the link, as problem()).
        QVERIFY(manager.connectTo(QStringLiteral("serial:///dev/ttyUSB0?baud=57600")));
        QVERIFY(manager.connectTo(QStringLiteral("udp://:%1").arg(a)));
        QCOMPARE(manager.url(), QStringLiteral("udp://:%1").arg(a));
        QCOMPARE(manager.robots(), QList<int>{});
        QCOMPARE(manager.recentUrls(), (QStringList{QStringLiteral("udp://:%1").arg(a), QStringLiteral("serial:///dev/ttyUSB0?baud=57600")}));
        manager.disconnectLink();
        QVERIFY(!manager.isOpen());
    }
    QSettings settings(ini, QSettings::IniFormat);
    ConnectionManager again(&settings);
    QCOMPARE(again.recentUrls().value(0), QStringLiteral("udp://:%1").arg(a));
    ui::live::ConnectionWidget widget(again);
    QCOMPARE(widget.urlBox()->count(), 2); // the recent URLs offered
    // Regression (found in an audit of the demo): a link opened elsewhere than through the box
    // (the demo's own port) left the box showing another URL (udp://:14550).
    const quint16 b = comms::link::UdpTransport::freeLoopbackPort();
    QVERIFY(again.connectTo(QStringLiteral("udp://:%1").arg(b)));
    QCOMPARE(widget.urlBox()->currentText(), QStringLiteral("udp://:%1").arg(b));
    again.disconnectLink();
}

void TestStationLive::supervisesTheRealRobot()
{
    const QString fieldPath = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    const auto loaded = loadFieldFile(fieldPath.toStdString());
    QVERIFY(loaded.ok());

    LiveStation station;
    QVERIFY(station.setField(loaded.fields.front(), autonomy::defaultMissionPlanner()));

    // The widgets, wired as the main window wires them.
    QWidget window;
    auto* column = new QVBoxLayout(&window);
    auto* connection = new ui::live::ConnectionWidget(station.connection());
    auto* readiness = new ui::live::ReadinessBar;
    auto* status = new ui::live::StatusPanel;
    auto* commands = new CommandPanel;
    auto* driveArea = new QLabel(QStringLiteral("manual drive"));
    driveArea->setFocusPolicy(Qt::StrongFocus);
    column->addWidget(readiness);
    column->addWidget(connection);
    column->addWidget(status);
    column->addWidget(commands);
    column->addWidget(driveArea);
    commands->attach(&station.run());
    ui::live::ManualDriveController drive(driveArea);
    QObject::connect(&station.readiness(), &Readiness::changed, readiness, &ui::live::ReadinessBar::setReadiness);
    status->setStationDigest(station.run().stationDigest());
    Truth truth;
    QObject::connect(&station, &LiveStation::monitorChanged, &window, [&](RobotMonitor* m) {
        if (!m)
            return;
        QObject::connect(m, &RobotMonitor::snapshotChanged, status, &ui::live::StatusPanel::setSnapshot);
        QObject::connect(m, &RobotMonitor::snapshotChanged, commands,
                         [commands](const RobotSnapshot& s) { commands->setMissionState(s.missionState); });
        QObject::connect(m, &RobotMonitor::simTruth, &window,
                         [&truth](double x, double y, double v, double w, int state, qint64 mono, bool live) {
                             if (!live)
                                 return;
                             truth = {x, y, v, w, state, mono, truth.samples + 1};
                         });
    });
    QObject::connect(&station.connection(), &ConnectionManager::activeVehicleChanged, &window,
                     [&](comms::vehicle::VehicleSession* v) { drive.setVehicle(station.connection().link(), v ? v->sysid() : 0); });
    window.resize(700, 1100);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));

    // Connect through the widget, then start the robot sending to that port.
    const quint16 port = comms::link::UdpTransport::freeLoopbackPort();
    connection->urlBox()->setEditText(QStringLiteral("udp://:%1").arg(port));
    QTest::mouseClick(connection->connectButton(), Qt::LeftButton);
    QVERIFY(station.connection().isOpen());
    QCOMPARE(station.connection().recentUrls().value(0), QStringLiteral("udp://:%1").arg(port));
    QCOMPARE(readiness->stateText(), QStringLiteral("\u25CB NOT CONNECTED"));

    OnboardSimOptions sim;
    sim.fieldPath = fieldPath;
    sim.speedUp = 25;
    sim.exitWhenDone = false;
    sim.executable = test::binary(QStringLiteral("parkbot-onboard"));
    sim.extraArguments << QStringLiteral("--truth-rate") << QStringLiteral("10");
    OnboardProcess robot(sim);
    robot.start(port);
    QTRY_VERIFY_WITH_TIMEOUT(station.connection().activeVehicle() != nullptr, 10000);
    QTRY_COMPARE_WITH_TIMEOUT(connection->robotList()->count(), 1, 2000);
    QVERIFY(connection->robotList()->item(0)->text().contains(QStringLiteral("Robot 1")));
    QTRY_VERIFY_WITH_TIMEOUT(readiness->reasonsText().contains(QStringLiteral("field not uploaded")), 5000);

    // Upload: parameters, fence, digest check; the status panel shows the agreement.
    QTest::mouseClick(commands->button(QStringLiteral("upload")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(acknowledged(*commands, QStringLiteral("upload")), 30000);
    QTRY_VERIFY_WITH_TIMEOUT(status->valueText(QStringLiteral("digest")).contains(QStringLiteral("digests agree")), 5000);
    QVERIFY(status->valueText(QStringLiteral("digest")).contains(station.run().stationDigest()));
    QTRY_COMPARE_WITH_TIMEOUT(readiness->stateText(), QStringLiteral("\u2714 READY"), 15000); // RTK fixed, field up
    QVERIFY2(status->valueText(QStringLiteral("fix")).contains(QStringLiteral("RTK FIXED")), qPrintable(status->valueText("fix")));

    // A hold released after 0.3 s sends nothing.
    auto* arm = qobject_cast<HoldButton*>(commands->button(QStringLiteral("arm")));
    QVERIFY(arm);
    QSignalSpy cancelled(arm, &HoldButton::cancelled);
    holdButton(arm, 300);
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(commands->outcomeText(QStringLiteral("arm")), QStringLiteral("\u2014"));

    // Arm and start, each held for 1.2 s.
    holdButton(arm, 1200);
    QTRY_VERIFY_WITH_TIMEOUT(acknowledged(*commands, QStringLiteral("arm")), 5000);
    QVERIFY2(commands->outcomeText(QStringLiteral("arm")).contains(QStringLiteral(" ms")), qPrintable(commands->outcomeText("arm")));
    // Regression (audit): outcomes carried no time, so an old one read as the answer to a new press.
    QVERIFY2(commands->outcomeText(QStringLiteral("arm")).contains(QRegularExpression(QStringLiteral("\\(\\d\\d:\\d\\d:\\d\\d\\)$"))),
             qPrintable(commands->outcomeText("arm")));
    QSignalSpy poses(station.monitor(), &RobotMonitor::pose);
    QSignalSpy verdicts(station.monitor(), &RobotMonitor::frameVerdict);
    QSignalSpy thumbnails(station.monitor(), &RobotMonitor::thumbnail);
    QSignalSpy detections(station.monitor(), &RobotMonitor::detection);
    holdButton(commands->button(QStringLiteral("start")), 1200);
    QTRY_VERIFY_WITH_TIMEOUT(acknowledged(*commands, QStringLiteral("start")), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(readiness->stateText().contains(QStringLiteral("RUNNING")), 5000);

    // Poses move; verdicts and a detection's thumbnail arrive.
    QTRY_VERIFY_WITH_TIMEOUT(poses.count() >= 2, 5000);
    const double lat0 = poses.first().at(0).toDouble(), lon0 = poses.first().at(1).toDouble();
    const auto movedFromStart = [&] {
        const auto& p = poses.last();
        const double dn = (p.at(0).toDouble() - lat0) * 111320.0;
        const double de = (p.at(1).toDouble() - lon0) * 111320.0 * std::cos(lat0 * M_PI / 180.0);
        return std::hypot(dn, de);
    };
    QTRY_VERIFY_WITH_TIMEOUT(movedFromStart() > 0.5, 15000);
    QTRY_VERIFY_WITH_TIMEOUT(verdicts.count() > 20, 10000);
    const double p0 = verdicts.first().at(2).toDouble();
    QVERIFY(p0 >= 0.0 && p0 <= 1.0);
    QTRY_VERIFY_WITH_TIMEOUT(thumbnails.count() >= 1, 60000);
    QVERIFY(detections.count() >= 1);
    QCOMPARE(thumbnails.first().at(0).toInt(), detections.first().at(0).toInt()); // the detection's own image
    const QByteArray jpeg = thumbnails.first().at(1).toByteArray();
    QVERIFY(jpeg.startsWith("\xFF\xD8")); // a JPEG
    QVERIFY(QImage::fromData(jpeg, "JPG").width() > 0);
    QVERIFY(status->valueText(QStringLiteral("bandwidth")).contains(QStringLiteral("of 5.0 KB/s")));

    // Pause (a plain click) and resume (held); not while a pickup is under way (the robot refuses).
    // A pickup can begin between seeing the robot run and the click reaching it (seen once in a
    // full run: "refused by the robot: picking"): then the operator clicks again once it runs.
    QSignalSpy answers(&station.run(), &RunController::commandChanged);
    const auto pauseAnswered = [&answers] {
        for (const QList<QVariant>& a : answers)
            if (a.at(0).toString() == QLatin1String("pause") && a.at(1).toInt() != int(RunController::CommandState::Pending))
                return true;
        return false;
    };
    for (int attempt = 0; attempt < 5; ++attempt) {
        QTRY_VERIFY_WITH_TIMEOUT(truth.state == int(MS::Running), 30000);
        answers.clear();
        QTest::mouseClick(commands->button(QStringLiteral("pause")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(pauseAnswered(), 5000);
        if (!commands->outcomeText(QStringLiteral("pause")).contains(QStringLiteral("refused by the robot: picking")))
            break;
    }
    QTRY_VERIFY2_WITH_TIMEOUT(readiness->stateText().contains(QStringLiteral("PAUSED")),
                              qPrintable(commands->outcomeText(QStringLiteral("pause"))), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(truth.state == int(MS::Paused) && truth.speed == 0.0, 3000);
    holdButton(commands->button(QStringLiteral("resume")), 1200);
    QTRY_VERIFY_WITH_TIMEOUT(readiness->stateText().contains(QStringLiteral("RUNNING")), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(truth.speed != 0.0 || truth.yawRate != 0.0, 5000);

    // E-stop from the application-wide shortcut (F1) while another widget has the focus.
    QVERIFY(commands->estopButton()->isEnabled() && commands->estopButton()->isVisible());
    window.activateWindow();
    const bool active = QTest::qWaitForWindowActive(&window);
    if (active) {
        driveArea->setFocus();
        QTest::keyClick(driveArea, Qt::Key_F1);
    } else { // a platform that never activates windows: the button itself
        QTest::mousePress(commands->estopButton(), Qt::LeftButton);
        QTest::mouseRelease(commands->estopButton(), Qt::LeftButton);
    }
    QTRY_VERIFY_WITH_TIMEOUT(acknowledged(*commands, QStringLiteral("estop")), 3000);
    QTRY_VERIFY_WITH_TIMEOUT(truth.state == int(MS::EStopped), 3000);
    QCOMPARE(truth.speed, 0.0); // the wheels at zero, from the simulation truth
    QCOMPARE(truth.yawRate, 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(commands->estopLatchedShown(), 2000);
    QTRY_VERIFY_WITH_TIMEOUT(readiness->stateText().contains(QStringLiteral("E-STOP LATCHED")), 2000);
    qInfo("e-stop by %s: %s", active ? "F1" : "button", qPrintable(commands->outcomeText(QStringLiteral("estop"))));

    // Clear the e-stop, arm, and drive by hand: the wheels move while Up is held, stop on release
    // and on focus loss.
    holdButton(commands->button(QStringLiteral("reset-estop")), 1200);
    QTRY_VERIFY_WITH_TIMEOUT(truth.state == int(MS::Idle), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(!commands->estopLatchedShown(), 2000);
    holdButton(arm, 1200);
    QTRY_VERIFY_WITH_TIMEOUT(truth.state == int(MS::Armed), 5000);
    drive.setEnabled(true);
    driveArea->setFocus();
    QTest::keyPress(driveArea, Qt::Key_Up);
    QTRY_VERIFY_WITH_TIMEOUT(truth.speed > 0.0, 3000);
    QTest::qWait(500); // held: the 10 Hz stream keeps the robot's deadman satisfied
    QVERIFY(truth.speed > 0.0);
    QVERIFY(drive.sender()->framesSent() >= 5);
    QTest::keyRelease(driveArea, Qt::Key_Up);
    QElapsedTimer released;
    released.start();
    QTRY_VERIFY_WITH_TIMEOUT(truth.speed == 0.0, 2000);
    qInfo("manual drive: wheels at zero %lld ms after the key was released", released.elapsed());
    QTest::keyPress(driveArea, Qt::Key_Left);
    QTRY_VERIFY_WITH_TIMEOUT(truth.yawRate > 0.0, 3000); // left: counter-clockwise
    QFocusEvent focusOut(QEvent::FocusOut, Qt::ActiveWindowFocusReason);
    QCoreApplication::sendEvent(driveArea, &focusOut);
    QCOMPARE(drive.turnRight(), 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(truth.yawRate == 0.0, 2000);

    // The robot process dies: Link lost within 3.5 s.
    QElapsedTimer sinceKill;
    QVERIFY(robot.processId() > 0);
    ::kill(static_cast<pid_t>(robot.processId()), SIGKILL);
    sinceKill.start();
    QTRY_VERIFY_WITH_TIMEOUT(readiness->stateText().contains(QStringLiteral("LINK LOST")), 5000);
    const qint64 lost_ms = sinceKill.elapsed();
    qInfo("link lost shown %lld ms after SIGKILL", lost_ms);
    QVERIFY2(lost_ms <= 3500, qPrintable(QString::number(lost_ms)));
}

void TestStationLive::demoRunsAndRecordsItsTrial()
{
    QTemporaryDir dir;
    const QString dbPath = dir.filePath(QStringLiteral("station.db"));
    records::TrialRecorder recorder;
    QVERIFY(recorder.open(dbPath));
    LiveStation station;
    station.run().setRecordHooks(ui::live::recordTrialsIn(recorder, QStringLiteral("test")));
    DemoOptions options;
    options.fieldPath = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    options.onboardExecutable = test::binary(QStringLiteral("parkbot-onboard"));
    DemoController demo(station.connection(), station.run(), options);
    QSignalSpy running(&demo, &DemoController::running);
    QSignalSpy failed(&demo, &DemoController::failed);
    QSignalSpy started(&station.run(), &RunController::trialStarted);
    QSignalSpy ended(&station.run(), &RunController::trialEnded);
    demo.start();
    QTRY_VERIFY_WITH_TIMEOUT(!running.isEmpty() || !failed.isEmpty(), 40000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().at(0).toString()));
    // A speed-up that ends the paper field in about two minutes.
    qInfo("demo speed-up %.0f for a %.0f m path", demo.speedUp(), station.run().stationPlan()->report.length_m);
    QVERIFY(demo.speedUp() >= 5 && demo.speedUp() <= 30);
    // Regression: the demo's loopback port (drawn afresh each run) became the Connection
    // panel's first recent URL, where nothing listens the next time.
    QVERIFY2(station.connection().recentUrls().isEmpty(), qPrintable(station.connection().recentUrls().join(QLatin1Char(' '))));
    QCOMPARE(started.count(), 1);
    const qint64 trial = started.first().at(0).toLongLong();
    QVERIFY(trial > 0);
    QTRY_VERIFY_WITH_TIMEOUT(station.readiness().report().state == ReadinessState::Running, 5000);
    // The operator takes over: e-stop ends the trial, recorded as e-stopped.
    station.run().estop();
    QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 5000);
    QCOMPARE(ended.first().at(1).toString(), QStringLiteral("e-stopped"));
    sqlite3* raw = nullptr;
    QCOMPARE(sqlite3_open_v2(dbPath.toUtf8().constData(), &raw, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    sqlite3_stmt* st = nullptr;
    QCOMPARE(sqlite3_prepare_v2(raw, "SELECT ended_utc, outcome FROM trials WHERE id = ?", -1, &st, nullptr), SQLITE_OK);
    sqlite3_bind_int64(st, 1, trial);
    QCOMPARE(sqlite3_step(st), SQLITE_ROW);
    QVERIFY(sqlite3_column_type(st, 0) != SQLITE_NULL);
    QCOMPARE(QString::fromUtf8(reinterpret_cast<const char*>(sqlite3_column_text(st, 1))), QStringLiteral("e-stopped"));
    sqlite3_finalize(st);
    sqlite3_close(raw);
    demo.stop();
}

QTEST_MAIN(TestStationLive)
#include "test_station_live.moc"
