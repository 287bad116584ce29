// The planning desk and the robot's run (app/station Station, the real parkbot-onboard --sim for
// the demo): Upload sends the desk's parameters and the robot plans the desk's very field (the
// fence's sub-degE7 params); a change during a run reaches the upload after it; parameters the
// robot cannot plan with leave nothing to run.
#include "station.hpp"
#include "station_test_setup.hpp"
#include "station_live.hpp"

#include "parkbot/comms/station/live_station.hpp"
#include "parkbot/comms/station/readiness.hpp"
#include "parkbot/comms/station/robot_copy_planner.hpp"
#include "parkbot/comms/station/run_controller.hpp"
#include "parkbot/ui/livemap/coverage_layer.hpp"
#include "parkbot/ui/livemap/message_log_model.hpp"
#include "parkbot/ui/livemap/messages_panel.hpp"
#include "parkbot/ui/main_window.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/planning/planning_panel.hpp"
#include "parkbot/ui/tools/field_editor_controller.hpp"
#include "test_data.hpp"

#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QTest>

#include <cmath>

using namespace parkbot;

class TestStationUpload : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init() { QSettings().clear(); }
    void regressionUploadSendsWhatTheDeskPlanned();
    void regressionParametersChangedDuringARunReachTheNextUpload();
    void regressionParametersTheRobotCannotRunLeaveNothingToRun();
    void regressionTheRobotsCopyIsPlannedOffTheGuiThread();

private:
    QTemporaryDir dir_;
    station::StationOptions options() const { return test::stationOptions(dir_); }
    station::StationOptions demoOptions(const QString& dbName) const { return test::demoStationOptions(dir_, dbName); }
};

void TestStationUpload::initTestCase()
{
    test::prepareStationTest(QStringLiteral("test_station_upload"));
    QVERIFY(dir_.isValid());
}

namespace {

/// Whether the robot's plan (of the field as the fence items carry it) is the desk's: the same
/// cells and tour, waypoints within 1 cm.
QString robotPlanDiffers(const planning::CoveragePlan& desk, const planning::CoveragePlan& robot)
{
    if (desk.report.free_cells != robot.report.free_cells || desk.report.turns != robot.report.turns ||
        desk.waypoints_geo.size() != robot.waypoints_geo.size())
        return QStringLiteral("free cells %1/%2, turns %3/%4, waypoints %5/%6")
            .arg(desk.report.free_cells).arg(robot.report.free_cells).arg(desk.report.turns).arg(robot.report.turns)
            .arg(desk.waypoints_geo.size()).arg(robot.waypoints_geo.size());
    for (std::size_t i = 0; i < desk.waypoints_geo.size(); ++i) {
        const GeoPoint& a = desk.waypoints_geo[i];
        const GeoPoint& b = robot.waypoints_geo[i];
        const double north_m = (a.lat_deg - b.lat_deg) * 111320.0;
        const double east_m = (a.lon_deg - b.lon_deg) * 111320.0 * std::cos(a.lat_deg * M_PI / 180.0);
        if (std::hypot(north_m, east_m) > 0.01)
            return QStringLiteral("waypoint %1 is %2 m apart").arg(i).arg(std::hypot(north_m, east_m));
    }
    return {};
}

} // namespace

// The desk planned 0.30 m lanes while Upload sent the mission's 0.27 m and said nothing: the
// robot ran another path than the one on the map. The desk starts at the robot's values now,
// and Upload sends the desk's values: the robot's plan is the desk's.
void TestStationUpload::regressionUploadSendsWhatTheDeskPlanned()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    QSignalSpy planned(s.planning(), &ui::planning::PlanningPanel::planReady);
    QVERIFY(s.openField(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"))));
    comms::station::RunController& run = s.live()->live().run();
    QTRY_VERIFY(run.hasField());
    const auto desk = [&s] { return s.planning()->params(); };
    QVERIFY(std::abs(desk().cell_m - 0.27) < 1e-9);
    QVERIFY(std::abs(run.plannedParams().cell_m - 0.27) < 1e-6);
    QTRY_VERIFY(s.planning()->canPlan());
    s.planning()->startPlanning();
    QVERIFY(planned.wait(60000));
    const QString atDefaults = run.stationDigest();
    QVERIFY(run.stationPlan());
    QString differs = robotPlanDiffers(*s.planning()->plan(), *run.stationPlan());
    QVERIFY2(differs.isEmpty(), qPrintable(differs));
    QVERIFY2(s.planning()->robotPlanText().startsWith(QStringLiteral("This plan")), qPrintable(s.planning()->robotPlanText()));
    QCOMPARE(run.stationDigest(), s.planning()->digest());
    auto* note = s.window()->findChild<QLabel*>(QStringLiteral("uploadNote"));
    QVERIFY(note && note->isVisible());
    QVERIFY2(note->text().contains(QStringLiteral("Upload sends")), qPrintable(note->text()));
    auto* robotValues = s.window()->findChild<QPushButton*>(QStringLiteral("robotValuesButton"));
    QVERIFY(robotValues && !robotValues->isEnabled());

    // The operator widens the lanes: the robot will be sent 0.32 m.
    auto* cell = s.window()->findChild<QDoubleSpinBox*>(QStringLiteral("cellSpin"));
    QVERIFY(cell);
    cell->setFocus();
    QTest::keyClick(cell, Qt::Key_Up);
    QVERIFY(std::abs(desk().cell_m - 0.32) < 1e-9);
    QTRY_VERIFY(std::abs(run.plannedParams().cell_m - 0.32) < 1e-6);
    planned.clear();
    QTRY_VERIFY(s.planning()->canPlan());
    s.planning()->startPlanning();
    QVERIFY(planned.wait(60000));
    QVERIFY(run.stationDigest() != atDefaults);
    differs = robotPlanDiffers(*s.planning()->plan(), *run.stationPlan());
    QVERIFY2(differs.isEmpty(), qPrintable(differs));
    QVERIFY2(s.planning()->robotPlanText().startsWith(QStringLiteral("This plan")), qPrintable(s.planning()->robotPlanText()));
    QCOMPARE(run.stationDigest(), s.planning()->digest());

    // "Robot's values" puts the mission's back, and the robot is sent them again.
    QVERIFY(robotValues->isEnabled());
    QTest::mouseClick(robotValues, Qt::LeftButton);
    QVERIFY(std::abs(desk().cell_m - 0.27) < 1e-9);
    QTRY_VERIFY(std::abs(run.plannedParams().cell_m - 0.27) < 1e-6);
    QCOMPARE(run.stationDigest(), atDefaults);
    QVERIFY(!robotValues->isEnabled());

    // A start picked on the desk is not sent: the panel says why the robot's tour is another.
    s.planning()->setStartPoint(run.stationPlan()->waypoints_geo.at(run.stationPlan()->waypoints_geo.size() / 2));
    planned.clear();
    QTRY_VERIFY(s.planning()->canPlan());
    s.planning()->startPlanning();
    QVERIFY(planned.wait(60000));
    QVERIFY(s.planning()->digest() != run.stationDigest());
    QVERIFY2(s.planning()->robotPlanText().contains(QStringLiteral("not sent the start point")), qPrintable(s.planning()->robotPlanText()));
}

// A field or parameter changed during a run was dropped ("changes apply after the run" never
// happened): the upload after the run sent the old field and its digest agreed. It is given to
// the run when the mission ends (here: the demo e-stopped by F1).
void TestStationUpload::regressionParametersChangedDuringARunReachTheNextUpload()
{
    const station::StationOptions o = demoOptions(QStringLiteral("pending.sqlite"));
    station::Station s(o);
    QVERIFY(s.start());
    QVERIFY(QTest::qWaitForWindowExposed(s.window()));
    comms::station::LiveStation& live = s.live()->live();
    QTRY_VERIFY_WITH_TIMEOUT(live.readiness().report().state == comms::station::ReadinessState::Running, 60000);
    const QString running = live.run().stationDigest();
    auto* cell = s.window()->findChild<QDoubleSpinBox*>(QStringLiteral("cellSpin"));
    QVERIFY(cell);
    cell->setFocus();
    QTest::keyClick(cell, Qt::Key_Up); // 0.27 -> 0.32 m while the robot drives 0.27 m lanes
    QCOMPARE(live.run().stationDigest(), running);
    QVERIFY(s.planning()->robotPlanText().isEmpty()); // the robot's plan is not this one yet
    ui::livemap::CoverageLayer* coverage = s.live()->coverageLayer();
    QTRY_VERIFY_WITH_TIMEOUT(coverage->coveredCells() > 0, 30000);
    QTest::keyClick(s.window()->mapView(), Qt::Key_F1);
    QTRY_VERIFY_WITH_TIMEOUT(live.readiness().report().state == comms::station::ReadinessState::EStopLatched, 15000);
    QTRY_VERIFY(std::abs(live.run().plannedParams().cell_m - 0.32) < 1e-6);
    QVERIFY(live.run().stationDigest() != running);
    QVERIFY(!live.run().fieldUploaded());
    QVERIFY2(!s.planning()->robotPlanText().isEmpty(), "the desk does not show the robot's next plan");
    // The finished run's coverage stays on the map (the new plan emptied it).
    QVERIFY(coverage->coveredCells() > 0);
    // Cleared e-stop, upload: the robot agrees to the 0.32 m plan, the coverage starts afresh.
    live.run().resetEStop();
    QTRY_VERIFY_WITH_TIMEOUT(live.readiness().report().state != comms::station::ReadinessState::EStopLatched, 15000);
    live.run().upload();
    QTRY_VERIFY_WITH_TIMEOUT(live.run().fieldUploaded(), 30000);
    QCOMPARE(coverage->coveredCells(), std::size_t(0));
    QVERIFY(std::abs(live.run().plannedParams().cell_m - 0.32) < 1e-6);

    // Upload pressed while the robot's copy of a change is still being planned waits for it,
    // and sends the new plan (not the one the run held when the button was pressed).
    QSignalSpy commands(&live.run(), &comms::station::RunController::commandChanged);
    QTest::keyClick(cell, Qt::Key_Up); // 0.32 -> 0.37 m
    QVERIFY(live.run().planningField());
    live.run().upload();
    QVERIFY(!commands.isEmpty());
    QCOMPARE(commands.first().at(0).toString(), QStringLiteral("upload"));
    QCOMPARE(commands.first().at(1).toInt(), int(comms::station::RunController::CommandState::Pending));
    QCOMPARE(commands.first().at(4).toString(), QStringLiteral("planning the field first"));
    QTRY_VERIFY_WITH_TIMEOUT(live.run().fieldUploaded(), 30000);
    QVERIFY(std::abs(live.run().plannedParams().cell_m - 0.37) < 1e-6);
    QCOMPARE(commands.last().at(1).toInt(), int(comms::station::RunController::CommandState::Acknowledged));

    // A step undone before its plan is made: the robot still holds the uploaded plan, and the
    // run says so again (it stayed "not uploaded", with no message why).
    QTest::keyClick(cell, Qt::Key_Up); // 0.42 m
    QVERIFY(live.run().planningField());
    QVERIFY(!live.run().fieldUploaded());
    QTest::keyClick(cell, Qt::Key_Down); // 0.37 m again
    QVERIFY(!live.run().planningField());
    QVERIFY(live.run().fieldUploaded());
    QVERIFY(std::abs(live.run().plannedParams().cell_m - 0.37) < 1e-6);
}

// Parameters the robot cannot plan with left the run holding the old plan (and an upload of it
// Ready), while the desk showed the new values: arm and start would have run the old plan.
void TestStationUpload::regressionParametersTheRobotCannotRunLeaveNothingToRun()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(s.openField(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"))));
    comms::station::RunController& run = s.live()->live().run();
    QTRY_VERIFY(run.hasField());
    auto* clearance = s.window()->findChild<QDoubleSpinBox*>(QStringLiteral("clearanceSpin"));
    QVERIFY(clearance);
    clearance->setFocus();
    clearance->selectAll();
    QTest::keyClicks(clearance, QStringLiteral("2"));
    QTest::keyClick(clearance, Qt::Key_Enter); // 2 m from every edge of a 7 m lawn: nothing to cover
    QTRY_VERIFY(!run.hasField());
    QVERIFY(run.stationDigest().isEmpty());
    bool said = false;
    for (int r = 0; r < s.messages()->model()->rowCount(); ++r)
        said = said || s.messages()->model()->message(r).text.contains(QStringLiteral("cannot plan this field with these parameters"));
    QVERIFY(said);
    // Back to the robot's values: the run holds the field again.
    QTest::mouseClick(s.window()->findChild<QPushButton*>(QStringLiteral("robotValuesButton")), Qt::LeftButton);
    QTRY_VERIFY(run.hasField());

    // Regression: an edit back to refused values while another edit's plan was being made let
    // that plan land, and Upload would have sent values the desk no longer showed.
    clearance->setValue(2.0);
    QTRY_VERIFY(!run.hasField() && !run.planningField());
    clearance->setValue(0.2); // plannable: its plan is being made...
    QVERIFY(run.planningField());
    clearance->setValue(2.0); // ...and the operator is back at the refused value
    QVERIFY(!run.planningField());
    QTest::qWait(500);
    QVERIFY(!run.hasField());
    QVERIFY(s.planning()->robotPlanText().isEmpty());
}

// The station planned the robot's copy of the field on the GUI thread at every edit and every
// parameter step: seconds of a frozen window on a 50 ha field. It is planned on a thread of its
// own; the window goes on (a timer keeps firing) and the run keeps the copy it had meanwhile.
void TestStationUpload::regressionTheRobotsCopyIsPlannedOffTheGuiThread()
{
    station::Station s(options());
    QVERIFY(s.start());
    QVERIFY(s.openField(test::sharedData(QStringLiteral("fields/f2c-test.json")))); // 3.6 ha, 490 000 cells of 0.27 m
    comms::station::RunController& run = s.live()->live().run();
    QTRY_VERIFY_WITH_TIMEOUT(run.hasField() && !run.planningField(), 60000);
    const QString before = run.stationDigest();
    auto* cell = s.window()->findChild<QDoubleSpinBox*>(QStringLiteral("cellSpin"));
    QVERIFY(cell);
    cell->setFocus();
    QTest::keyClick(cell, Qt::Key_Up); // 0.27 -> 0.32 m
    QVERIFY(run.planningField());
    QCOMPARE(run.stationDigest(), before); // the old copy until the new one is made
    QVERIFY(!run.fieldUploaded());
    int ticks = 0;
    QTimer timer;
    timer.setInterval(1);
    connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
    timer.start();
    QTRY_VERIFY_WITH_TIMEOUT(!run.planningField(), 60000);
    QVERIFY2(ticks > 0, "the event loop did not run while the robot's copy was planned");
    QVERIFY(std::abs(run.plannedParams().cell_m - 0.32) < 1e-6);
    QVERIFY(run.stationDigest() != before);
    // The same plan the robot makes, as planned synchronously.
    const comms::station::RobotCopy copy = comms::station::planRobotCopy(*run.plannedField(), s.planning()->params());
    QCOMPARE(QString::fromStdString(copy.plan->report.digest), run.stationDigest());
    QTRY_VERIFY(!s.planning()->robotPlanText().isEmpty());
    // Steps faster than their plans: only the last one's plan is taken.
    QTest::keyClick(cell, Qt::Key_Up);
    QTest::keyClick(cell, Qt::Key_Up);
    QTest::keyClick(cell, Qt::Key_Down); // 0.37 m
    QTRY_VERIFY_WITH_TIMEOUT(!run.planningField(), 60000);
    QVERIFY(std::abs(run.plannedParams().cell_m - 0.37) < 1e-6);
    // Closed while a copy is being planned: the planner's thread ends before the station goes.
    QTest::keyClick(cell, Qt::Key_Up);
    QVERIFY(run.planningField());
}

QTEST_MAIN(TestStationUpload)
#include "test_station_upload.moc"
