// The whole station window as parkbot-station builds it (app/station Station): a field file
// opened from the command line, by the File menu or dropped on the window is checked and
// planned with the same library as `parkbot plan`; settings persist; German is loaded.
#include "station.hpp"
#include "station_test_setup.hpp"
#include "station_live.hpp"

#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/station/demo_controller.hpp"
#include "parkbot/comms/station/live_station.hpp"
#include "parkbot/comms/station/readiness.hpp"
#include "parkbot/comms/station/run_controller.hpp"
#include "parkbot/mission/mission_state_machine.hpp"
#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/ui/live/readiness_bar.hpp"
#include "parkbot/ui/live/status_panel.hpp"
#include "parkbot/ui/livemap/camera_panel.hpp"
#include "parkbot/ui/livemap/coverage_layer.hpp"
#include "parkbot/ui/livemap/message_log_model.hpp"
#include "parkbot/ui/livemap/messages_panel.hpp"
#include "parkbot/ui/map/background_factory.hpp"
#include "parkbot/ui/livemap/robot_layer.hpp"

#include "parkbot/ui/main_window.hpp"
#include "parkbot/ui/map/layer_list_widget.hpp"
#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/planning/plan_layers.hpp"
#include "parkbot/ui/planning/planning_panel.hpp"
#include "parkbot/ui/rtk/rtk_panel.hpp"
#include "parkbot/ui/tools/field_editor_controller.hpp"
#include "parkbot/ui/models/field_draft.hpp"
#include "parkbot/ui/local_number.hpp"
#include "parkbot/ui/units.hpp"
#include "process_run.hpp"
#include "test_data.hpp"

#include <csignal>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTabBar>
#include <QLabel>
#include <QProgressBar>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QTimer>
#include <QMessageBox>
#include <QComboBox>
#include <QWheelEvent>
#include <QPushButton>
#include <QScreen>
#include <QTest>
#include <QTranslator>

using namespace parkbot;

class TestStationWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void fieldFromCommandLineIsPlannedLikeTheCli();
    void droppedFieldOpens();
    void badFieldFileGivesAVisibleMessage();
    void settingsPersistRecentFilesUnitsAndLayers();
    void germanInterface();
    void regressionGermanNumbersFollowTheLocale();
    void stationHelpListsTheOptions();
    void demoRunsTheRealRobotOnTheMapAndRecordsIt();
    void regressionStationDestroyedWithoutStart();
    void regressionLiveCameraJudgesByTheRobotsRule();
    void regressionOpeningAnotherFieldDropsTheOldPlan();
    void regressionWheelOverAPanelDoesNotChangeItsNumbers();
    void regressionToolbarEStopActsOnPress();
    void regressionF1StopsTheRobotWhileADialogIsOpen();
    void regressionQuitAsksBeforeLosingFieldEdits();
    void regressionRedoKeyRedoes();
    void regressionADrawnFieldPlansAsItsSavedFile();
    void regressionARestoredWindowIsWhollyOnTheScreen();
    void regressionSupervisingShowsTheStatusTab();
    void regressionSupervisingGivesTheCameraTheLeftColumn();
    void resetPanelLayoutBringsEveryPanelBack();

private:
    QTemporaryDir dir_;
    station::StationOptions options() const { return test::stationOptions(dir_); }
    station::StationOptions demoOptions(const QString& dbName) const { return test::demoStationOptions(dir_, dbName); }
    /// `parkbot plan` options for the planning desk's cell and clearance (its other values are the CLI's defaults).
    static QStringList cliPlanOptions(const station::Station& s)
    {
        const planning::PlannerParams p = s.planning()->params();
        return {QStringLiteral("--cell"), QString::number(p.cell_m, 'g', 10), QStringLiteral("--clearance"),
                QString::number(p.clearance_m, 'g', 10)};
    }
    /// The one trial an e-stopped demo recorded: its row (thresholds, outcome) and counts.
    static std::pair<records::TrialRow, records::TrialCounts> onlyTrial(const QString& dbPath)
    {
        records::SqliteStoreOptions readOnly;
        readOnly.readOnly = true;
        records::SqliteTrialStore store(dbPath.toStdString(), readOnly);
        const auto trials = store.listTrials({});
        if (trials.size() != 1)
            return {};
        return {store.trial(trials.front().id).value_or(records::TrialRow{}), store.counts(trials.front().id)};
    }
};

void TestStationWindow::initTestCase()
{
    test::prepareStationTest(QStringLiteral("test_station_window"));
    QVERIFY(dir_.isValid());
}

void TestStationWindow::init()
{
    QSettings().clear();
}

void TestStationWindow::regressionStationDestroyedWithoutStart()
{
    // Regression: a Station built and destroyed without start() crashed in
    // PlanningPanel::updateControls while the MapView was being destroyed.
    {
        station::Station s(options());
        QVERIFY(s.window());
    } // the destructor is the check: it crashed here
}

void TestStationWindow::fieldFromCommandLineIsPlannedLikeTheCli()
{
    const QString field = test::sharedData(QStringLiteral("fields/demo-park.geojson"));
    station::StationOptions o = options();
    o.fieldPath = field;
    station::Station s(o);
    QSignalSpy planned(s.planning(), &ui::planning::PlanningPanel::planReady);
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    QVERIFY(planned.wait(60000));
    const QString digest = s.planning()->digest();
    QVERIFY(!digest.isEmpty());

    // The desk starts at the robot's mission values (0.27 m lanes), which `parkbot plan` is told.
    QVERIFY(s.planning()->params().cell_m < 0.29);
    const test::ProcessResult cli = test::runParkbot(QStringList{QStringLiteral("plan"), field, QStringLiteral("--json")} + cliPlanOptions(s), 120000);
    QCOMPARE(cli.exitCode, 0);
    const QJsonObject json = QJsonDocument::fromJson(cli.out).object();
    QCOMPARE(digest, json.value(QStringLiteral("digest")).toString());

    // The plan's layers are on the map and listed.
    ui::map::MapView* map = s.window()->mapView();
    for (const char* id : {"field", "path", "grid"})
        QVERIFY2(map->layer(QString::fromLatin1(id)), id);
    auto* list = s.window()->findChild<ui::map::LayerListWidget*>(QStringLiteral("layerList"));
    QVERIFY(list);
    QCOMPARE(list->count(), map->layers().size());
    // The field fills the view (fit on open).
    const QRectF fieldRect = s.editor()->fieldSceneRect();
    QVERIFY(map->mapToScene(map->viewport()->rect()).boundingRect().contains(fieldRect));

    // Regression: six tabbed docks on the right were elided to "S..." and "Pla...": every dock
    // tab shows its whole title (the bar scrolls instead), the Dataset capture tab among them.
    QStringList titles;
    for (QTabBar* bar : s.window()->findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly)) {
        QCOMPARE(bar->elideMode(), Qt::ElideNone);
        QVERIFY(bar->usesScrollButtons());
        for (int i = 0; i < bar->count(); ++i)
            titles << bar->tabText(i);
    }
    for (const QString& t : {QStringLiteral("Status"), QStringLiteral("Planning"), QStringLiteral("Dataset capture")})
        QVERIFY2(titles.contains(t), qPrintable(titles.join(QLatin1String(", "))));
}

void TestStationWindow::droppedFieldOpens()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    QSignalSpy planned(s.planning(), &ui::planning::PlanningPanel::planReady);
    const QString field = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(field)});
    QDragEnterEvent enter(QPoint(300, 300), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(s.window(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(300, 300), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(s.window(), &drop);
    QVERIFY(planned.wait(30000));
    QVERIFY(s.editor()->validField().has_value());
    QCOMPARE(QString::fromStdString(s.editor()->validField()->name()).isEmpty(), false);
    QCOMPARE(s.window()->recentFiles().value(0), QFileInfo(field).absoluteFilePath());

    // Something that is not a field is refused at the door.
    QMimeData text;
    text.setUrls({QUrl::fromLocalFile(dir_.filePath(QStringLiteral("notes.txt")))});
    QDragEnterEvent refuse(QPoint(300, 300), Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    refuse.setAccepted(false);
    QCoreApplication::sendEvent(s.window(), &refuse);
    QVERIFY(!refuse.isAccepted());
}

void TestStationWindow::badFieldFileGivesAVisibleMessage()
{
    station::Station s(options());
    QVERIFY(s.start());
    QSignalSpy events(&s, &station::Station::stationEvent);
    const QString bad = dir_.filePath(QStringLiteral("broken.geojson"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"type\": \"FeatureCollection\", \"features\": [");
    f.close();
    QVERIFY(!s.openField(bad));
    QVERIFY(!events.isEmpty());
    const QString text = events.last().at(1).toString();
    QVERIFY2(text.contains(QStringLiteral("broken.geojson")), qPrintable(text));
    QVERIFY(!s.planning()->canPlan());

    // From the command line the reason reaches standard error too (it said only "Could not open").
    station::StationOptions o = options();
    o.fieldPath = dir_.filePath(QStringLiteral("not-there.geojson"));
    station::Station fromCommandLine(o);
    QString error;
    QVERIFY(fromCommandLine.start(&error));
    QVERIFY2(error.contains(QStringLiteral("not-there.geojson")) && error.contains(QStringLiteral("No such file")), qPrintable(error));
}

// Found looking at the station as an operator: after opening a malformed field over a planned
// one, the Result box still showed the old field's coverage, length, time and digest (unmarked)
// and the progress bar 100 %, under "Cannot plan".
void TestStationWindow::regressionOpeningAnotherFieldDropsTheOldPlan()
{
    station::Station s(options());
    QVERIFY(s.start());
    QSignalSpy planned(s.planning(), &ui::planning::PlanningPanel::planReady);
    QSignalSpy events(&s, &station::Station::stationEvent);
    QVERIFY(s.openField(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"))));
    QVERIFY(planned.wait(30000));
    auto* coverage = s.planning()->findChild<QLabel*>(QStringLiteral("coverageValue"));
    auto* progress = s.planning()->findChild<QProgressBar*>(QStringLiteral("progressBar"));
    QVERIFY(coverage && progress);
    QVERIFY(coverage->text().contains(QStringLiteral("%")));
    QCOMPARE(progress->value(), progress->maximum());

    QVERIFY(s.openField(test::sharedData(QStringLiteral("fields/f2c-strips.geojson")))); // opens, with problems
    QVERIFY(!s.planning()->canPlan());
    QVERIFY(!s.planning()->plan());
    QCOMPARE(coverage->text(), QStringLiteral("–"));
    QVERIFY(s.planning()->digest().isEmpty());
    QCOMPARE(progress->value(), 0);
    QVERIFY(!s.planning()->pathLayer()->isVisible() || s.planning()->pathLayer()->boundingRect().isEmpty());
    // The message log says the file has problems, as a warning (it used to be a plain "Opened").
    bool warned = false;
    for (const QList<QVariant>& e : events)
        warned = warned || (e.at(1).toString().contains(QStringLiteral("f2c-strips.geojson: it has problems")) && e.at(0).toInt() <= 4); // MAV_SEVERITY_WARNING or worse
    QVERIFY(warned);
}

// Found looking at the station as an operator: turning the wheel to scroll the Planning dock
// changed the speed box that came under the pointer (0.50 -> 0.30 -> 0.05 m/s).
void TestStationWindow::regressionWheelOverAPanelDoesNotChangeItsNumbers()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    auto* speed = s.planning()->findChild<QDoubleSpinBox*>(QStringLiteral("speedSpin"));
    auto* pattern = s.planning()->findChild<QComboBox*>(QStringLiteral("patternCombo"));
    QVERIFY(speed && pattern);
    QCOMPARE(speed->focusPolicy(), Qt::StrongFocus); // the wheel does not hand it the focus
    const auto wheel = [](QWidget* w) {
        const QPointF at(w->width() / 2.0, w->height() / 2.0);
        QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(w, &e);
    };
    s.planning()->setFocus();
    const double before = speed->value();
    const int patternBefore = pattern->currentIndex();
    wheel(speed);
    wheel(pattern);
    QCOMPARE(speed->value(), before);
    QCOMPARE(pattern->currentIndex(), patternBefore);
    // With the focus in it (clicked or tabbed to), the wheel sets it as usual.
    speed->setFocus();
    QTRY_VERIFY(speed->hasFocus());
    wheel(speed);
    QVERIFY(speed->value() < before);
}

// The always-visible e-stop beside the readiness line sent its command on release (clicked),
// the Commands panel's on press: a hand that presses and slides off never stopped the robot.
// It acts on press now, and the window is never taller than the screen.
void TestStationWindow::regressionToolbarEStopActsOnPress()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    if (const QScreen* screen = s.window()->screen())
        QVERIFY(s.window()->height() <= screen->availableGeometry().height());
    auto* estop = s.window()->findChild<QPushButton*>(QStringLiteral("estopToolbarButton"));
    QVERIFY(estop);
    QSignalSpy sent(&s.live()->live().run(), &comms::station::RunController::commandChanged);
    QTest::mousePress(estop, Qt::LeftButton);
    QVERIFY(!sent.isEmpty()); // no robot: the command fails at once, but it was sent on the press
    QCOMPARE(sent.first().at(0).toString(), QStringLiteral("estop"));
    QTest::mouseRelease(estop, Qt::LeftButton);
    QCOMPARE(sent.size(), 1); // and not a second time on the release
}

// Found in an audit: F1 over the Open field dialog (modal) did nothing while the robot ran; the
// window's shortcut was blocked by the dialog.
void TestStationWindow::regressionF1StopsTheRobotWhileADialogIsOpen()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    QSignalSpy sent(&s.live()->live().run(), &comms::station::RunController::commandChanged);
    QMessageBox box(QMessageBox::Question, QStringLiteral("A dialog"), QStringLiteral("Modal"), QMessageBox::Cancel, s.window());
    bool sawModal = false;
    QTimer::singleShot(200, &box, [&] {
        QWidget* modal = QApplication::activeModalWidget();
        sawModal = modal == &box;
        QTest::keyClick(modal ? modal : &box, Qt::Key_F1);
        box.reject();
    });
    box.exec();
    QVERIFY(sawModal);
    QVERIFY(!sent.isEmpty()); // no robot: the command fails at once, but F1 sent it
    QCOMPARE(sent.first().at(0).toString(), QStringLiteral("estop"));
    // One press, one e-stop (the key's shortcut override is not a second).
    QCOMPARE(sent.size(), 1);
    QTest::keyClick(s.window()->mapView(), Qt::Key_F1);
    QCOMPARE(sent.size(), 2);
}

// Found in an audit: File > Quit closed the station at once over a field with unsaved edits (Open
// asked; Quit did not), and over a running mission (which it aborts).
void TestStationWindow::regressionQuitAsksBeforeLosingFieldEdits()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    QVERIFY(s.openField(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"))));
    QVERIFY(s.window()->close()); // nothing unsaved: closes without a question
    s.window()->show();
    s.editor()->beginEdit();
    QVERIFY(s.editor()->renameField(QStringLiteral("Renamed lawn")));
    QStringList asked;
    bool answer = false;
    s.editor()->setDiscardConfirmation([&](const QString& q) {
        asked << q;
        return answer;
    });
    QVERIFY(!s.window()->close());
    QVERIFY(s.window()->isVisible());
    QCOMPARE(asked.size(), 1);
    QVERIFY2(asked.first().contains(QStringLiteral("unsaved")), qPrintable(asked.first()));
    answer = true;
    QVERIFY(s.window()->close());
    QCOMPARE(asked.size(), 2);
}

// Found in an audit under X11: Ctrl+Shift+Z (shown beside Redo in the menu) did nothing, and Qt
// logged "Ambiguous shortcut overload": the action held the sequence twice (X11's platform Redo
// list holds Ctrl+Shift+Z; the offscreen platform's does not, so here this guards the keys).
void TestStationWindow::regressionRedoKeyRedoes()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    const QList<QKeySequence> keys = s.editor()->redoAction()->shortcuts();
    for (qsizetype i = 0; i < keys.size(); ++i)
        QVERIFY2(keys.indexOf(keys[i]) == i, qPrintable(keys[i].toString()));
    QVERIFY(s.openField(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"))));
    s.editor()->beginEdit();
    const std::string before = s.editor()->draft()->name();
    QVERIFY(s.editor()->renameField(QStringLiteral("Renamed lawn")));
    s.window()->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(s.window()));
    QTest::keyClick(s.window()->mapView(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(s.editor()->draft()->name(), before);
    QTest::keyClick(s.window()->mapView(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(s.editor()->draft()->name(), std::string("Renamed lawn"));
}

// Found in an audit: a field drawn in the station planned to one digest (328 434 cells, digest
// 94ffd1f8...) and, once saved and reopened, to another (328 291, aac72620...), the one `parkbot
// plan` gives for the file: the drawn field lived around the map's origin, the file's around its
// own centre. A drawn field is planned as its saved file reads back now.
void TestStationWindow::regressionADrawnFieldPlansAsItsSavedFile()
{
    station::Station s(options());
    QSignalSpy planned(s.planning(), &ui::planning::PlanningPanel::planReady);
    QVERIFY(s.start());
    QVERIFY(s.editor()->newField());
    // About 40 x 25 m, off the map's origin and not square to it.
    s.editor()->draft()->setRing(ui::models::RingRef::boundary(),
                                 {{31.7, -12.2}, {70.9, -4.1}, {66.3, 21.8}, {27.4, 14.9}});
    QTRY_VERIFY(s.planning()->canPlan());
    s.planning()->startPlanning();
    QVERIFY(planned.wait(60000));
    const QString drawn = s.planning()->digest();
    QVERIFY(!drawn.isEmpty());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("drawn.geojson"));
    QVERIFY(s.editor()->saveFile(path, FieldFormat::GeoJson));
    const test::ProcessResult cli = test::runParkbot(QStringList{QStringLiteral("plan"), path, QStringLiteral("--json")} + cliPlanOptions(s), 120000);
    QCOMPARE(cli.exitCode, 0);
    QCOMPARE(drawn, QJsonDocument::fromJson(cli.out).object().value(QStringLiteral("digest")).toString());
    // Saved (no longer dirty, still drawn around the map's origin): planned again, the same.
    planned.clear();
    QTRY_VERIFY(s.planning()->canPlan());
    s.planning()->startPlanning();
    QVERIFY(planned.wait(60000));
    QCOMPARE(s.planning()->digest(), drawn);

    // Regression (audit): with a ring crossing itself the Field check said "Area undefined" and
    // the status bar "Area 0.0 m²" (or, after a drag, some number).
    QVERIFY(s.openField(path)); // editing vertices, not drawing a new ring
    s.editor()->beginEdit();
    Ring crossed = s.editor()->draft()->ring(ui::models::RingRef::boundary());
    QCOMPARE(crossed.size(), std::size_t(4));
    std::swap(crossed[1], crossed[2]);
    s.editor()->draft()->setRing(ui::models::RingRef::boundary(), crossed);
    auto* stats = s.window()->findChild<QLabel*>(QStringLiteral("fieldStatsLabel"));
    QVERIFY(stats);
    QTRY_VERIFY2(stats->text().contains(QStringLiteral("undefined")), qPrintable(stats->text()));
}

// Restored from the settings the window came back lower than it was saved (X11 without a window
// manager: 20 px), its status bar below the screen's edge; any saved place partly off the screen
// did the same. It is moved onto the screen now.
void TestStationWindow::regressionARestoredWindowIsWhollyOnTheScreen()
{
    QRect available;
    {
        station::Station s(options());
        QVERIFY(s.start());
        QVERIFY(QTest::qWaitForWindowExposed(s.window()));
        QVERIFY(s.window()->screen());
        available = s.window()->screen()->availableGeometry();
        s.window()->setGeometry(available.translated(0, 100)); // its lower 100 px off the screen
        QVERIFY(s.window()->close()); // saves the layout
    }
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    const QRect g = s.window()->frameGeometry();
    QVERIFY2(available.contains(g), qPrintable(QStringLiteral("%1,%2 %3x%4 on %5,%6 %7x%8")
                                                   .arg(g.x()).arg(g.y()).arg(g.width()).arg(g.height())
                                                   .arg(available.x()).arg(available.y()).arg(available.width()).arg(available.height())));
}

// The station opened on a robot's link (or the demo) kept whichever tab the last session left in
// front: the docs' live picture showed the planning desk instead of the robot's status.
void TestStationWindow::regressionSupervisingShowsTheStatusTab()
{
    {
        station::Station s(options());
        QVERIFY(s.start());
        auto* planning = s.window()->findChild<QDockWidget*>(QStringLiteral("dockPlanning"));
        QVERIFY(planning);
        planning->raise();
        QTRY_VERIFY(planning->isVisible());
        QVERIFY(s.window()->close()); // saves the layout with the planning tab in front
    }
    station::StationOptions o = options();
    o.linkUrl = QStringLiteral("udp://:%1").arg(comms::link::UdpTransport::freeLoopbackPort());
    station::Station s(o);
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    auto* status = s.window()->findChild<QDockWidget*>(QStringLiteral("dockStatus"));
    QVERIFY(status);
    auto* planning = s.window()->findChild<QDockWidget*>(QStringLiteral("dockPlanning"));
    QVERIFY2(s.window()->tabifiedDockWidgets(status).contains(planning), "status and planning are not tabs of one dock area");
    QTRY_VERIFY(status->isVisible());
    QVERIFY(planning->visibleRegion().isEmpty());
}

// At 768 px the camera's chart was cut under a field check mostly empty while the robot ran.
// Supervising, the default layout gives the camera most of the left column.
void TestStationWindow::regressionSupervisingGivesTheCameraTheLeftColumn()
{
    station::StationOptions o = options();
    o.linkUrl = QStringLiteral("udp://:%1").arg(comms::link::UdpTransport::freeLoopbackPort());
    station::Station s(o);
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    auto* camera = s.window()->findChild<QDockWidget*>(QStringLiteral("dockCamera"));
    auto* problems = s.window()->findChild<QDockWidget*>(QStringLiteral("dockProblems"));
    QVERIFY(camera && problems);
    QTRY_VERIFY2(camera->height() > 2 * problems->height(),
                 qPrintable(QStringLiteral("camera %1 px, field check %2 px").arg(camera->height()).arg(problems->height())));
}

// Found in an audit: eight quick clicks on docks' close buttons closed every panel on the right,
// and bringing them back took seven ticks in View > Panels. One action restores the layout.
void TestStationWindow::resetPanelLayoutBringsEveryPanelBack()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    const QList<QDockWidget*> docks = s.window()->findChildren<QDockWidget*>();
    QVERIFY(docks.size() >= 8);
    for (QDockWidget* d : docks)
        d->close();
    docks.first()->show();
    docks.first()->setFloating(true);
    auto* reset = s.window()->findChild<QAction*>(QStringLiteral("actionResetPanelLayout"));
    QVERIFY(reset);
    QVERIFY(s.window()->panelsMenu()->actions().contains(reset));
    reset->trigger();
    for (QDockWidget* d : docks) {
        QVERIFY2(!d->isHidden(), qPrintable(d->objectName()));
        QVERIFY2(!d->isFloating(), qPrintable(d->objectName()));
    }
    QCOMPARE(s.window()->dockWidgetArea(s.window()->findChild<QDockWidget*>(QStringLiteral("dockCommands"))), Qt::RightDockWidgetArea);
}

void TestStationWindow::settingsPersistRecentFilesUnitsAndLayers()
{
    const QString field = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    {
        station::Station s(options());
        QVERIFY(s.start());
        QVERIFY(s.openField(field));
        auto* dms = s.window()->findChild<QAction*>(QStringLiteral("actionUnitsDms"));
        QVERIFY(dms);
        dms->trigger();
        QCOMPARE(s.window()->units().coordinates, ui::CoordinateFormat::DegreesMinutesSeconds);
        s.window()->mapView()->layer(QStringLiteral("grid"))->setVisible(false);
        s.window()->close(); // saves the layout
    }
    station::Station again(options());
    QVERIFY(again.start());
    QCOMPARE(again.window()->recentFiles().value(0), QFileInfo(field).absoluteFilePath());
    QCOMPARE(again.window()->units().coordinates, ui::CoordinateFormat::DegreesMinutesSeconds);
    QVERIFY(!again.window()->mapView()->layer(QStringLiteral("grid"))->isVisible());
}

void TestStationWindow::germanInterface()
{
    QTranslator german;
    QVERIFY(german.load(QStringLiteral(":/i18n/parkbot_de.qm")));
    QCoreApplication::installTranslator(&german);
    {
        station::Station s(options());
        QVERIFY(s.start());
        QStringList menus;
        for (QAction* a : s.window()->menuBar()->actions())
            menus << a->text();
        QVERIFY2(menus.contains(QStringLiteral("&Datei")), qPrintable(menus.join(QLatin1Char(','))));
        QVERIFY(menus.contains(QStringLiteral("&Bearbeiten")));
        QVERIFY(menus.contains(QStringLiteral("&Ansicht")));
        QVERIFY(menus.contains(QStringLiteral("&Hilfe")));
        QStringList docks;
        for (QDockWidget* d : s.window()->findChildren<QDockWidget*>())
            docks << d->windowTitle();
        QVERIFY2(docks.contains(QStringLiteral("Planung")), qPrintable(docks.join(QLatin1Char(','))));
        QVERIFY(docks.contains(QStringLiteral("Ebenen")));
        // Regression: strings looked up in a context lupdate had not filed them under stayed English
        // (the readiness bar's state, the background names, the undo steps' names).
        auto* readiness = s.window()->findChild<ui::live::ReadinessBar*>(QStringLiteral("readinessBar"));
        QVERIFY(readiness);
        QVERIFY2(readiness->stateText().contains(QStringLiteral("NICHT VERBUNDEN")), qPrintable(readiness->stateText()));
        QCOMPARE(ui::map::describeBackground(ui::map::BackgroundSpec{}), QStringLiteral("Raster (keine Luftbilder)"));
        ui::tools::FieldEditorController* editor = s.editor();
        QVERIFY(editor->newField());
        QVERIFY(editor->renameField(QStringLiteral("Wiese")));
        QCOMPARE(editor->undoAction()->text(), QStringLiteral("Feld umbenennen &rückgängig machen"));
        // The mission row's word, which came straight from the core's English.
        QCOMPARE(ui::live::StatusPanel::missionStateText(int(mission::MissionState::Running)), QStringLiteral("läuft"));
    }
    QCoreApplication::removeTranslator(&german);
}

// In German the spin boxes wrote "0,50 m/s" and every label "0.50": labels follow the locale now
// (parkbot-station --language de sets it); coordinates keep their decimal points.
void TestStationWindow::regressionGermanNumbersFollowTheLocale()
{
    const QLocale systemLocale;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    {
        station::Station s(options());
        QVERIFY(s.start());
        QVERIFY(s.openField(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"))));
        QVERIFY2(s.editor()->statsText().contains(QStringLiteral("44,4 m²")), qPrintable(s.editor()->statsText()));
        bool speedShown = false;
        for (const QDoubleSpinBox* box : s.window()->findChildren<QDoubleSpinBox*>())
            if (box->objectName() == QLatin1String("speedSpin"))
                speedShown = box->text().startsWith(QStringLiteral("0,40")); // the mission's 0.4 m/s
        QVERIFY(speedShown);
        QVERIFY2(ui::livemap::coverageProgressText(0.423, 12.4, 200).contains(QStringLiteral("42,3 %")),
                 qPrintable(ui::livemap::coverageProgressText(0.423, 12.4, 200)));
        QCOMPARE(ui::Units{}.length(1234.5), QStringLiteral("1,23 km"));
        QCOMPARE(ui::decimal(2014.0, 0), QStringLiteral("2014")); // never "2.014" (two, in German)
        QVERIFY2(ui::Units{}.latLon({48.1370012, 11.5750034, 0}).startsWith(QStringLiteral("48.1370012° N")),
                 qPrintable(ui::Units{}.latLon({48.1370012, 11.5750034, 0})));
    }
    QLocale::setDefault(systemLocale);
}

void TestStationWindow::stationHelpListsTheOptions()
{
    const test::ProcessResult r = test::runProcess(test::binary(QStringLiteral("parkbot-station")), {QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    for (const char* o : {"--db", "--link", "--background", "--demo", "--field", "--speed-up", "--signing-key", "FIELD"})
        QVERIFY2(r.out.contains(o), o);
    const test::ProcessResult bad = test::runProcess(test::binary(QStringLiteral("parkbot-station")), {QStringLiteral("--speed-up"), QStringLiteral("5")});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY(bad.err.contains("--demo"));
    // Qt's own GUI options stay QApplication's: "-style Fusion" is not an unknown option.
    const test::ProcessResult styled = test::runProcess(test::binary(QStringLiteral("parkbot-station")),
                                                        {QStringLiteral("-style"), QStringLiteral("Fusion"), QStringLiteral("--speed-up"), QStringLiteral("5")});
    QCOMPARE(styled.exitCode, 2);
    QVERIFY2(styled.err.contains("--demo") && !styled.err.contains("Unknown"), styled.err.constData());
    // Regression (audit): --review on a mistyped --db made a new, empty database and showed it.
    QTemporaryDir dir;
    const QString missing = dir.filePath(QStringLiteral("typo.db"));
    const test::ProcessResult typo = test::runProcess(test::binary(QStringLiteral("parkbot-station")),
                                                      {QStringLiteral("--review"), QStringLiteral("--db"), missing});
    QCOMPARE(typo.exitCode, 2);
    QVERIFY2(typo.err.contains("no such file"), typo.err.constData());
    QVERIFY(!QFileInfo::exists(missing));
}

// parkbot-station --demo as wired: the real parkbot-onboard --sim child, its poses move the robot
// on the map, its frame verdicts and thumbnails reach the camera panel, F1 e-stops it, and the
// run is a trial in the records database with its streams.
void TestStationWindow::demoRunsTheRealRobotOnTheMapAndRecordsIt()
{
    const station::StationOptions o = demoOptions(QStringLiteral("demo.sqlite"));
    station::Station s(o);
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    station::StationLive* live = s.live();
    ui::livemap::RobotLayer* robot = live->robotLayer();
    QTRY_VERIFY_WITH_TIMEOUT(robot->hasPose(), 60000);
    const QPointF first = robot->robotItem()->scenePos();
    QTRY_VERIFY_WITH_TIMEOUT(QLineF(first, robot->robotItem()->scenePos()).length() > 0.5, 60000);
    QTRY_VERIFY_WITH_TIMEOUT(live->cameraPanel()->frameCount() > 20, 30000);
    QTRY_VERIFY_WITH_TIMEOUT(live->cameraPanel()->detectionCount() > 0, 90000);
    QCOMPARE(int(live->live().readiness().report().state), int(comms::station::ReadinessState::Running));
    // Regression (audit): the RTK panel said "Robot position: unknown" while the robot reported
    // an RTK fix: the position went to the corrections session, never to the panel.
    auto* rtk = s.window()->findChild<ui::rtk::RtkPanel*>();
    QVERIFY(rtk);
    const auto roverText = [rtk] {
        for (const QLabel* l : rtk->findChildren<QLabel*>())
            if (l->text().startsWith(QStringLiteral("Robot position:")))
                return l->text();
        return QString();
    };
    QTRY_VERIFY2(!roverText().contains(QStringLiteral("unknown")), qPrintable(roverText()));
    // Closing the window during the run asks first (it would abort the run); "no" keeps it going.
    QString asked;
    s.setCloseConfirmation([&](const QString& q) {
        asked = q;
        return false;
    });
    QVERIFY(!s.window()->close());
    QVERIFY2(asked.contains(QStringLiteral("run is under way")), qPrintable(asked));
    QCOMPARE(int(live->live().readiness().report().state), int(comms::station::ReadinessState::Running));
    QSignalSpy ended(&live->live().run(), &comms::station::RunController::trialEnded);
    QTest::keyClick(s.window()->mapView(), Qt::Key_F1); // the application-wide e-stop
    QVERIFY(ended.wait(15000));
    QCOMPARE(ended.first().at(1).toString(), QStringLiteral("e-stopped"));
    // Regression (audit): the demo's robot dying was one INFO line among the progress.
    const qint64 robotPid = live->demo()->robotProcessId();
    QVERIFY(robotPid > 0);
    QCOMPARE(::kill(static_cast<pid_t>(robotPid), SIGKILL), 0);
    const auto saidStopped = [&] {
        const ui::livemap::MessageLogModel* log = s.messages()->model();
        for (int r = 0; r < log->rowCount(); ++r)
            if (log->message(r).text.contains(QStringLiteral("simulated robot has stopped")))
                return log->message(r).severity <= 3; // an error
        return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(saidStopped(), 5000);
    // Regression (audit): the operator's commands were not in the messages, only the answers.
    bool armLogged = false;
    for (int r = 0; r < s.messages()->model()->rowCount(); ++r)
        armLogged = armLogged || s.messages()->model()->message(r).text == QStringLiteral("Operator: arm sent");
    QVERIFY(armLogged);

    const auto [row, counts] = onlyTrial(o.databasePath);
    QVERIFY2(row.id > 0, "not exactly one trial recorded");
    QCOMPARE(row.outcome, std::string("e-stopped"));
    QCOMPARE(row.robotName, std::string("simulated robot")); // it was "udp://:PORT"
    QVERIFY(counts.poses > 10);
    QVERIFY(counts.classifications > 100);
    QVERIFY(counts.frames > 100);
    // The rule the robot reported is the one recorded: the shipped model's card threshold, not 0.5.
    const QJsonObject thresholds = QJsonDocument::fromJson(QByteArray::fromStdString(row.thresholdsJson)).object();
    QVERIFY2(thresholds.value(QStringLiteral("frame_p")).toDouble() > 0.5, row.thresholdsJson.c_str());
}

// Regression: the live camera panel kept the paper's 0.5 after the robot had named its rule (the
// default model's card threshold), so its TRASH captions and its triggers were not the robot's.
void TestStationWindow::regressionLiveCameraJudgesByTheRobotsRule()
{
    const station::StationOptions o = demoOptions(QStringLiteral("rule.sqlite"));
    station::Station s(o);
    QVERIFY(s.start());
    ui::livemap::CameraPanel* camera = s.live()->cameraPanel();
    QTRY_VERIFY_WITH_TIMEOUT(camera->frameCount() > 20, 60000);
    QSignalSpy ended(&s.live()->live().run(), &comms::station::RunController::trialEnded);
    QTest::keyClick(s.window()->mapView(), Qt::Key_F1);
    QVERIFY(ended.wait(15000));

    const auto [row, counts] = onlyTrial(o.databasePath);
    QVERIFY2(row.id > 0, "not exactly one trial recorded");
    const QJsonObject recorded = QJsonDocument::fromJson(QByteArray::fromStdString(row.thresholdsJson)).object();
    const double robotFrameP = recorded.value(QStringLiteral("frame_p")).toDouble();
    QVERIFY2(robotFrameP > 0.5, row.thresholdsJson.c_str()); // the learned default's, so 0.5 cannot pass
    QCOMPARE(camera->decisionParameters().frameThreshold, robotFrameP);
    QCOMPARE(camera->decisionParameters().triggerAbove, recorded.value(QStringLiteral("moving_average")).toDouble());
    QCOMPARE(camera->decisionParameters().window, recorded.value(QStringLiteral("window")).toInt());
}

QTEST_MAIN(TestStationWindow)
#include "test_station_window.moc"
