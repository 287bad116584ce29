// Reviewing recorded trials (issue 12 "Review"), against real SQLite files written by the test
// through SqliteTrialStore (no mock): the trials table model under QAbstractItemModelTester
// (Fatal) with sorting and filtering by field, robot, outcome and date; a recorded trial (poses at
// 50 Hz for 60 s along a known line, written out of time order and with a 4 s telemetry gap,
// commands, events, a detection and its pickup) opened in ReviewWindow: Space plays and time
// advances, the timeline seeks by click and jumps to an event, jumpTo and the jump field, the
// arrow keys step, and at every stop the robot item sits at the recorded pose for that time
// (latest at or before t, mapped through the map's MapFrame) within 1 cm; delete with the
// confirmation accepted (and cancelled), notes saved and read back from the file, an export.
#include "station.hpp"

#include "parkbot/ui/main_window.hpp"

#include "parkbot/geo/local_frame.hpp"
#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/records/utc_time.hpp"
#include "parkbot/ui/livemap/detection_layer.hpp"
#include "parkbot/ui/livemap/robot_layer.hpp"
#include "parkbot/ui/livemap/trail_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/review/replay_clock.hpp"
#include "parkbot/ui/review/replay_controller.hpp"
#include "parkbot/ui/review/compare_trials_widget.hpp"
#include "parkbot/ui/review/detections_review_list.hpp"
#include "parkbot/ui/review/review_plots_panel.hpp"
#include "parkbot/ui/review/review_window.hpp"
#include "parkbot/ui/review/trial_figures_widget.hpp"
#include "parkbot/ui/review/timeline_widget.hpp"
#include "parkbot/ui/review/trials_filter_bar.hpp"
#include "parkbot/ui/review/trials_filter_proxy.hpp"
#include "parkbot/ui/review/trials_table_model.hpp"
#include "test_data.hpp"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QMenu>
#include <QStandardPaths>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QHeaderView>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimeZone>
#include <QTimer>

#include <cmath>

using namespace parkbot;
using namespace parkbot::ui::review;
using records::SqliteTrialStore;

namespace {

constexpr std::int64_t kT0 = 1'765'000'000'000'000; // 2025-12-06T05:46:40Z
constexpr std::int64_t kPosePeriod_us = 20'000;     // 50 Hz
constexpr int kPoses = 3000;                        // 60 s
constexpr int kGapFirst = 2000, kGapLast = 2199;    // 40.00 s .. 43.98 s: no telemetry
const GeoPoint kOrigin{37.3688, -122.0363, 0};      // the paper field's first vertex

/// The known track: along a line 5 m east and 4 m north over the 60 s, heading ~51 deg.
GeoPoint posePosition(int i)
{
    const double s = double(i) * double(kPosePeriod_us) / 1e6;
    return LocalFrame(kOrigin).toGeo2({0.5 + 5.0 * s / 60.0, 0.5 + 4.0 * s / 60.0});
}
bool recorded(int i) { return i >= 0 && i < kPoses && (i < kGapFirst || i > kGapLast); }

/// The index of the pose the replay must show at t: the latest recorded at or before t.
int expectedPoseIndex(std::int64_t t_us)
{
    int i = static_cast<int>(std::min<std::int64_t>((t_us - kT0) / kPosePeriod_us, kPoses - 1));
    while (i >= 0 && !recorded(i))
        --i;
    return i;
}

QString readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

struct TrialSpec {
    std::string started, field, robot, outcome;
    bool withPoses = true;
};

/// Writes one trial the way the station records it (begin, batches, end) into the store.
records::TrialId writeTrial(SqliteTrialStore& store, const TrialSpec& spec, const std::string& fieldGeoJson)
{
    records::TrialHeader h;
    h.startedUtc = spec.started;
    h.fieldName = spec.field;
    h.fieldGeoJson = fieldGeoJson;
    h.robotName = spec.robot;
    h.robotSysid = 1;
    h.softwareVersion = "test";
    const records::TrialId id = store.beginTrial(h);
    const std::int64_t t0 = records::microsFromIsoUtc(spec.started);
    if (spec.withPoses) {
        // Second half first: the replay must seek by time, never by row order.
        records::RowBatch late, early;
        late.trial = early.trial = id;
        for (int i = 0; i < kPoses; ++i) {
            if (!recorded(i))
                continue;
            records::PoseRow p;
            p.t_us = t0 + i * kPosePeriod_us;
            const GeoPoint g = posePosition(i);
            p.lat_deg = g.lat_deg;
            p.lon_deg = g.lon_deg;
            p.heading_deg = 51.34;
            p.speed_mps = 0.107;
            p.fixType = 6;
            p.hAcc_m = 0.02;
            (i >= kPoses / 2 ? late : early).poses.push_back(p);
        }
        late.commands.push_back({t0 + 500'000, 400, "arm", "[1,0,0,0,0,0,0]", "operator"});
        late.commandResults.push_back({t0 + 620'000, 400, 0, true, 0, 0.12});
        late.events.push_back({t0 + 1'000'000, "state", 5, "robot 1: armed"});
        late.events.push_back({t0 + 2'000'000, "stage", 6, "coverage started"});
        late.events.push_back({t0 + 30'000'000, "geofence", 4, "geofence hold: 0.2 m from the boundary"});
        late.events.push_back({t0 + 30'100'000, "state", 4, "robot 1: holding"});
        late.events.push_back({t0 + 33'000'000, "state", 6, "robot 1: running"});
        late.events.push_back({t0 + 40'000'000, "link", 4, "link lost"});
        const GeoPoint d = posePosition(1000);
        late.detections.push_back({t0 + 20'000'000, 7, d.lat_deg, d.lon_deg, 0.93, {}});
        late.pickups.push_back({t0 + 22'000'000, 7, "picked", 2.0, d.lat_deg, d.lon_deg});
        store.append(late);
        store.append(early);
    }
    records::TrialEnd end;
    end.endedUtc = records::isoUtcFromMicros(t0 + 60'000'000);
    end.outcome = spec.outcome;
    records::TableIv f;
    f.items = 10;
    f.drivenOver = 9;
    f.detected = 8;
    f.pickedOfDetected = 7;
    f.navigation = 0.9;
    f.detection = 8.0 / 9.0;
    f.pickup = 7.0 / 8.0;
    f.total = 0.7;
    end.figures = f;
    end.duration_s = 60;
    store.endTrial(id, end);
    return id;
}

/// Distance in metres between the robot item and where the recorded pose puts it on the map.
double robotOffset_m(ReviewWindow& w, std::int64_t t_us)
{
    const int i = expectedPoseIndex(t_us);
    const QPointF expected = w.mapView()->frame().toScene(posePosition(i));
    const QPointF shown = w.replay()->robotLayer()->robotItem()->scenePos();
    return std::hypot(expected.x() - shown.x(), expected.y() - shown.y()); // scene units are metres
}

/// The trail ends at the pose shown (within the 2 cm it is thinned to) and holds the thinned
/// points up to t; every recorded point up to t is within 2 cm of the trail's points.
void checkTrail(ReviewWindow& w, std::int64_t t_us)
{
    const ReplayController& r = *w.replay();
    QVERIFY(r.trailComplete());
    std::size_t n = 0;
    for (const auto& p : r.trailTrack())
        n += p.t_us <= t_us ? 1 : 0;
    QCOMPARE(r.trailLayer()->pointCount(), n);
    const int i = expectedPoseIndex(t_us);
    const double last_s = r.trailLayer()->lastTime_s();
    const double pose_s = double(i) * double(kPosePeriod_us) / 1e6;
    QVERIFY2(last_s <= pose_s + 1e-6 && last_s >= pose_s - 0.25, qPrintable(QStringLiteral("%1 vs %2").arg(last_s).arg(pose_s)));
    std::size_t k = 0;
    const auto& frame = w.mapView()->frame();
    for (int j = 0; j <= i; ++j) {
        if (!recorded(j))
            continue;
        const std::int64_t tj = kT0 + j * kPosePeriod_us;
        while (k + 1 < r.trailTrack().size() && r.trailTrack()[k + 1].t_us <= tj)
            ++k;
        const QPointF a = frame.toScene(posePosition(j));
        const QPointF b = frame.toScene(GeoPoint{r.trailTrack()[k].lat_deg, r.trailTrack()[k].lon_deg, 0});
        QVERIFY2(std::hypot(a.x() - b.x(), a.y() - b.y()) < 0.0201, qPrintable(QString::number(j)));
    }
}

/// Clicks the first button of the application's modal message box once it shows.
void answerMessageBox(QMessageBox::StandardButton button, bool* answered)
{
    QTimer* poll = new QTimer(qApp);
    poll->setInterval(20);
    QObject::connect(poll, &QTimer::timeout, poll, [poll, button, answered] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box)
            return;
        QAbstractButton* b = box->button(button);
        if (b) {
            *answered = true;
            b->click();
        }
        poll->deleteLater();
    });
    poll->start();
}

/// A review panel as the plots / detections / compare widgets offer it: a time cursor slot
/// and a seek signal, connected by ReviewWindow::addReviewPanel by name.
class CursorPanel : public QWidget {
    Q_OBJECT
public:
    qint64 cursor = -1;
public slots:
    void setCursorTime(qint64 t_us) { cursor = t_us; }
signals:
    void seekRequested(qint64 t_us);
};

} // namespace

class TestReview : public QObject {
    Q_OBJECT
private slots:
    void init();
    void clockAndTimeText();
    void trialsModelPassesTheTesterSortsAndFilters();
    void replaysTheRecordedPoseByTime();
    void deleteAsksAndRemovesTheRow();
    void notesAreSavedInTheFile();
    void regressionTypedNotesAreKeptWhenLeavingTheTrial();
    void exportsTheOpenedTrial();
    void stationOpensReviewOnItsDatabase();

private:
    std::unique_ptr<QTemporaryDir> dir_;
    QString db_;
    std::string field_;
};

void TestReview::init()
{
    dir_ = std::make_unique<QTemporaryDir>();
    QVERIFY(dir_->isValid());
    db_ = dir_->filePath(QStringLiteral("records.db"));
    field_ = readAll(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"))).toStdString();
    QVERIFY(!field_.empty());
}

void TestReview::clockAndTimeText()
{
    QCOMPARE(ReplayClock::formatOffset(3'723'400'000, 1), QStringLiteral("1:02:03.4"));
    QCOMPARE(ReplayClock::formatOffset(65'000'000), QStringLiteral("1:05"));
    QCOMPARE(ReplayClock::parseOffset(QStringLiteral("1:02:03.5")).value_or(-1), qint64(3'723'500'000));
    QCOMPARE(ReplayClock::parseOffset(QStringLiteral("0:30")).value_or(-1), qint64(30'000'000));
    QCOMPARE(ReplayClock::parseOffset(QStringLiteral("42")).value_or(-1), qint64(42'000'000));
    QVERIFY(!ReplayClock::parseOffset(QStringLiteral("1:75")));
    QVERIFY(!ReplayClock::parseOffset(QStringLiteral("abc")));

    ReplayClock c;
    c.setSpan(kT0, kT0 + 60'000'000);
    c.setSpeed(500); // clamped
    QCOMPARE(c.speed(), ReplayClock::kMaxSpeed);
    c.setSpeed(0.01);
    QCOMPARE(c.speed(), ReplayClock::kMinSpeed);
    c.setSpeed(10);
    // Elapsed-time accumulation: the advance is wall time x speed, however many ticks there were.
    QElapsedTimer wall;
    wall.start();
    c.play();
    QTest::qWait(300);
    c.pause();
    const double wall_us = double(wall.nsecsElapsed()) / 1000.0;
    const double advance_us = double(c.time_us() - kT0);
    QVERIFY2(advance_us <= wall_us * 10 + 1, qPrintable(QString::number(advance_us)));
    QVERIFY2(advance_us >= (wall_us - 60'000) * 10, qPrintable(QStringLiteral("%1 of %2").arg(advance_us).arg(wall_us * 10)));
    c.jumpTo(kT0 - 5); // clamped to the span
    QCOMPARE(c.time_us(), kT0);
    c.step(-ReplayClock::kStep_us);
    QCOMPARE(c.time_us(), kT0);
    // Playing to the end stops there.
    c.setSpeed(50);
    c.jumpTo(kT0 + 59'800'000);
    QSignalSpy stopped(&c, &ReplayClock::playingChanged);
    c.play();
    QTRY_VERIFY_WITH_TIMEOUT(!c.isPlaying(), 3000);
    QCOMPARE(c.time_us(), kT0 + 60'000'000);
}

void TestReview::trialsModelPassesTheTesterSortsAndFilters()
{
    {
        SqliteTrialStore w(db_.toStdString());
        writeTrial(w, {"2026-12-13T09:00:00Z", "paper-trial-field", "sim 1", "completed", false}, field_);
        writeTrial(w, {"2026-12-14T10:00:00Z", "demo park", "rover 3", "aborted", false}, field_);
        writeTrial(w, {"2026-12-15T11:00:00Z", "paper-trial-field", "rover 3", "e-stopped", false}, field_);
    }
    SqliteTrialStore store(db_.toStdString(), {true});
    TrialsTableModel model;
    QAbstractItemModelTester modelTester(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);
    TrialsFilterProxy proxy;
    proxy.setSourceModel(&model);
    QAbstractItemModelTester proxyTester(&proxy, QAbstractItemModelTester::FailureReportingMode::Fatal);
    model.setTrials(store.listTrials());
    QCOMPARE(model.rowCount(), 3);
    QCOMPARE(model.columnCount(), int(TrialsTableModel::ColumnCount));
    const int newest = 0; // listTrials: newest first
    QCOMPARE(model.index(newest, TrialsTableModel::Outcome).data().toString(), QStringLiteral("e-stopped"));
    QCOMPARE(model.index(newest, TrialsTableModel::Navigation).data().toString(), QStringLiteral("90 %"));
    QCOMPARE(model.index(newest, TrialsTableModel::Navigation).data(Qt::ToolTipRole).toString(), QStringLiteral("9 of 10 items driven over"));
    QCOMPARE(model.index(newest, TrialsTableModel::Pickup).data(TrialsTableModel::SortKeyRole).toDouble(), 7.0 / 8.0);
    QCOMPARE(model.index(newest, TrialsTableModel::Duration).data().toString(), QStringLiteral("1:00"));
    QCOMPARE(model.index(newest, TrialsTableModel::Started).data(TrialsTableModel::SortKeyRole).toLongLong(),
             records::microsFromIsoUtc("2026-12-15T11:00:00Z"));

    // Sorting by the numeric key: oldest first by started.
    proxy.sort(TrialsTableModel::Started, Qt::AscendingOrder);
    QCOMPARE(proxy.index(0, TrialsTableModel::Field).data().toString(), QStringLiteral("paper-trial-field"));
    QCOMPARE(proxy.index(0, TrialsTableModel::Outcome).data().toString(), QStringLiteral("completed"));
    proxy.sort(TrialsTableModel::Id, Qt::DescendingOrder);
    QCOMPARE(proxy.index(0, 0).data(TrialsTableModel::TrialIdRole).toLongLong(), 3);

    proxy.setFieldFilter(QStringLiteral("paper-trial-field"));
    QCOMPARE(proxy.rowCount(), 2);
    proxy.setRobotFilter(QStringLiteral("ROVER 3")); // case-insensitive
    QCOMPARE(proxy.rowCount(), 1);
    proxy.clearFilters();
    proxy.setOutcomeFilter(QStringLiteral("aborted"));
    QCOMPARE(proxy.rowCount(), 1);
    QCOMPARE(proxy.index(0, TrialsTableModel::Robot).data().toString(), QStringLiteral("rover 3"));
    proxy.clearFilters();
    // Local dates: the middle trial's day (its start in local time) alone.
    const QDate middle = QDateTime::fromMSecsSinceEpoch(records::microsFromIsoUtc("2026-12-14T10:00:00Z") / 1000, QTimeZone::utc()).toLocalTime().date();
    proxy.setDateRange(middle, middle);
    QCOMPARE(proxy.rowCount(), 1);
    proxy.setDateRange(middle, QDate());
    QCOMPARE(proxy.rowCount(), 2);
    proxy.clearFilters();

    // The filter bar drives the proxy with what the trials hold.
    TrialsFilterBar bar(&proxy);
    bar.setChoices(model.trials());
    QCOMPARE(bar.fieldCombo()->count(), 3); // any, demo park, paper-trial-field
    bar.robotCombo()->setCurrentIndex(bar.robotCombo()->findData(QStringLiteral("sim 1")));
    QCOMPARE(proxy.rowCount(), 1);
    bar.clear();
    QCOMPARE(proxy.rowCount(), 3);
    bar.toEdit()->setDate(middle.addDays(-1));
    bar.toCheck()->setChecked(true);
    QCOMPARE(proxy.rowCount(), 1);

    // A re-read after a change keeps the testers happy (reset).
    model.setTrials({});
    QCOMPARE(proxy.rowCount(), 0);
}

void TestReview::replaysTheRecordedPoseByTime()
{
    records::TrialId id = 0;
    {
        SqliteTrialStore w(db_.toStdString());
        id = writeTrial(w, {records::isoUtcFromMicros(kT0), "paper-trial-field", "sim 1", "completed"}, field_);
    }
    SqliteTrialStore store(db_.toStdString(), {false, false, 0, false});
    ReviewWindow w(store);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCOMPARE(w.trialsModel()->rowCount(), 1);

    // Open with Enter in the table.
    QSignalSpy opened(&w, &ReviewWindow::trialOpened);
    w.trialsView()->setFocus();
    w.trialsView()->setCurrentIndex(w.trialsProxy()->index(0, 0));
    QTest::keyClick(w.trialsView(), Qt::Key_Return);
    QCOMPARE(opened.count(), 1);
    QCOMPARE(w.currentTrialId().value_or(0), id);
    ReplayClock* clock = w.clock();
    QCOMPARE(clock->start_us(), kT0);
    QCOMPARE(clock->end_us(), kT0 + 59'980'000);
    QVERIFY(w.replay()->robotLayer()->hasPose());
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);
    QCOMPARE(w.replay()->track().size(), std::size_t(kPoses - (kGapLast - kGapFirst + 1)));
    QVERIFY(w.replay()->trailTrack().size() < w.replay()->track().size() / 5); // 2 mm apart, thinned to 2 cm
    QVERIFY(w.replay()->fieldProblem().isEmpty());

    // Events on the timeline: command, state changes, detection, pickup, geofence hold, link drops
    // (the recorded one and the telemetry gap).
    int kinds[kTimelineEventKindCount] = {};
    for (const TimelineEvent& e : w.timeline()->events())
        ++kinds[static_cast<int>(e.kind)];
    QCOMPARE(kinds[int(TimelineEventKind::Command)], 1);
    QCOMPARE(kinds[int(TimelineEventKind::State)], 3);
    QCOMPARE(kinds[int(TimelineEventKind::Detection)], 1);
    QCOMPARE(kinds[int(TimelineEventKind::Pickup)], 1);
    QCOMPARE(kinds[int(TimelineEventKind::GeofenceHold)], 2);
    QCOMPARE(kinds[int(TimelineEventKind::LinkDrop)], 2);

    // Space plays (the timeline has the focus after opening), time advances; Space pauses.
    QTRY_VERIFY(w.timeline()->hasFocus());
    QTest::keyClick(w.timeline(), Qt::Key_Space);
    QVERIFY(clock->isPlaying());
    QCOMPARE(w.playButton()->text(), ReviewWindow::tr("\u275A\u275A Pause"));
    QTest::qWait(400);
    QTest::keyClick(w.timeline(), Qt::Key_Space);
    QVERIFY(!clock->isPlaying());
    QVERIFY2(clock->time_us() - kT0 >= 300'000, qPrintable(QString::number(clock->time_us() - kT0)));
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);
    QVERIFY(w.timeLabel()->text().startsWith(QStringLiteral("0:00.")));

    // Click on the timeline at a quarter of its track: the time there, the pose of that time.
    const int left = w.timeline()->trackLeft(), right = w.timeline()->trackRight();
    const int x = left + (right - left) / 4;
    const QRect axis(0, w.timeline()->height() - TimelineWidget::kAxis_px, w.timeline()->width(), TimelineWidget::kAxis_px);
    QTest::mouseClick(w.timeline(), Qt::LeftButton, {}, QPoint(x, axis.center().y()));
    const double expected_us = double(kT0) + double(x - left) / double(right - left) * double(clock->end_us() - kT0);
    const double usPerPixel = double(clock->end_us() - kT0) / double(right - left);
    QVERIFY2(std::abs(double(clock->time_us()) - expected_us) <= usPerPixel, qPrintable(QString::number(clock->time_us() - kT0)));
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);
    // The trail holds the poses up to then, the detection (at 20 s) only once it has happened.
    checkTrail(w, clock->time_us());
    QCOMPARE(w.replay()->detectionLayer()->count(), clock->time_us() >= kT0 + 20'000'000 ? 1 : 0);

    // Dragging scrubs: the time follows the pointer to where it is released.
    const int x2 = left + (right - left) * 3 / 5;
    QTest::mousePress(w.timeline(), Qt::LeftButton, {}, QPoint(x, axis.center().y()));
    QTest::mouseMove(w.timeline(), QPoint((x + x2) / 2, axis.center().y()));
    QTest::mouseMove(w.timeline(), QPoint(x2, axis.center().y()));
    QTest::mouseRelease(w.timeline(), Qt::LeftButton, {}, QPoint(x2, axis.center().y()));
    const double expected2_us = double(kT0) + double(x2 - left) / double(right - left) * double(clock->end_us() - kT0);
    QVERIFY2(std::abs(double(clock->time_us()) - expected2_us) <= usPerPixel, qPrintable(QString::number(clock->time_us() - kT0)));
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);

    // A click near an event marker jumps to the event exactly.
    const QRect lane = w.timeline()->laneRect(TimelineEventKind::Detection);
    QTest::mouseClick(w.timeline(), Qt::LeftButton, {}, QPoint(w.timeline()->xForTime(kT0 + 20'000'000) + 3, lane.center().y()));
    QCOMPARE(clock->time_us(), kT0 + 20'000'000);
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);
    QCOMPARE(w.replay()->detectionLayer()->count(), 1);

    // The geofence hold shows on the robot from the hold to the next mode change.
    QVERIFY(!w.replay()->robotLayer()->isHeld());
    clock->jumpTo(kT0 + 31'000'000);
    QVERIFY(w.replay()->robotLayer()->isHeld());
    QVERIFY(!w.replay()->robotLayer()->holdReason().isEmpty());
    clock->jumpTo(kT0 + 34'000'000);
    QVERIFY(!w.replay()->robotLayer()->isHeld());

    // jumpTo into the telemetry gap: the latest pose before it (39.98 s), by time.
    clock->jumpTo(kT0 + 42'000'000);
    QCOMPARE(w.replay()->currentPose()->t_us, kT0 + 39'980'000);
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);
    // Back before the detection: the trail starts afresh, the marker goes.
    clock->jumpTo(kT0 + 10'000'000);
    checkTrail(w, clock->time_us());
    QCOMPARE(w.replay()->detectionLayer()->count(), 0);
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);

    // Step keys on the replay side (the map has the focus: its arrow panning gives way).
    w.mapView()->setFocus();
    QTest::keyClick(w.mapView(), Qt::Key_Right);
    QCOMPARE(clock->time_us(), kT0 + 11'000'000);
    QTest::keyClick(w.mapView(), Qt::Key_Right, Qt::ShiftModifier);
    QCOMPARE(clock->time_us(), kT0 + 21'000'000);
    QTest::keyClick(w.mapView(), Qt::Key_Left);
    QCOMPARE(clock->time_us(), kT0 + 20'000'000);
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);
    QTest::keyClick(w.mapView(), Qt::Key_End);
    QCOMPARE(clock->time_us(), clock->end_us());
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);
    QTest::keyClick(w.mapView(), Qt::Key_Home);
    QCOMPARE(clock->time_us(), kT0);

    // The jump field (m:ss since the start) and the speed combo.
    QTest::keyClicks(w.jumpEdit(), QStringLiteral("0:30.5"));
    QTest::keyClick(w.jumpEdit(), Qt::Key_Return);
    QCOMPARE(clock->time_us(), kT0 + 30'500'000);
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);
    QCOMPARE(w.timeLabel()->text(), QStringLiteral("0:30.5 / 0:59.9"));
    w.speedCombo()->setCurrentIndex(w.speedCombo()->findData(10.0));
    QCOMPARE(clock->speed(), 10.0);

    // A review panel shares the time cursor and seeks the replay.
    auto* panel = new CursorPanel;
    QDockWidget* dock = w.addReviewPanel(QStringLiteral("Plots"), panel);
    QVERIFY(dock);
    QCOMPARE(panel->cursor, kT0 + 30'500'000); // told the current time at once
    clock->jumpTo(kT0 + 12'000'000);
    QCOMPARE(panel->cursor, kT0 + 12'000'000);
    emit panel->seekRequested(kT0 + 33'000'000);
    QCOMPARE(clock->time_us(), kT0 + 33'000'000);
    QVERIFY(robotOffset_m(w, clock->time_us()) < 0.01);
}

void TestReview::deleteAsksAndRemovesTheRow()
{
    records::TrialId keep = 0, doomed = 0;
    {
        SqliteTrialStore w(db_.toStdString());
        keep = writeTrial(w, {"2026-12-13T09:00:00Z", "paper-trial-field", "sim 1", "completed", false}, field_);
        doomed = writeTrial(w, {records::isoUtcFromMicros(kT0), "paper-trial-field", "sim 1", "aborted"}, field_);
    }
    SqliteTrialStore store(db_.toStdString(), {false, false, 0, false});
    ReviewWindow w(store);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openTrial(doomed));
    // Regression: the outcome was the sixth column, out of view in the narrow table at 1366 px.
    auto* table = w.findChild<QTableView*>(QStringLiteral("trialsTable"));
    QVERIFY(table);
    const QHeaderView* header = table->horizontalHeader();
    QCOMPARE(header->logicalIndex(0), int(TrialsTableModel::Id));
    QCOMPARE(header->logicalIndex(1), int(TrialsTableModel::Started));
    QCOMPARE(header->logicalIndex(2), int(TrialsTableModel::Outcome));
    QCOMPARE(header->logicalIndex(3), int(TrialsTableModel::Total));
    QVERIFY2(header->sectionViewportPosition(TrialsTableModel::Outcome) + header->sectionSize(TrialsTableModel::Outcome) <=
                 table->viewport()->width(),
             "the outcome is out of view");

    bool answered = false;
    answerMessageBox(QMessageBox::Cancel, &answered);
    QVERIFY(!w.deleteTrial());
    QVERIFY(answered);
    QCOMPARE(w.trialsModel()->rowCount(), 2);

    QSignalSpy deleted(&w, &ReviewWindow::trialDeleted);
    answered = false;
    answerMessageBox(QMessageBox::Yes, &answered);
    w.deleteAction()->trigger();
    QVERIFY(answered);
    QCOMPARE(deleted.count(), 1);
    QCOMPARE(w.trialsModel()->rowCount(), 1);
    QCOMPARE(w.trialsModel()->trialAt(0)->id, keep);
    QVERIFY(!w.currentTrialId());
    SqliteTrialStore reader(db_.toStdString(), {true});
    QVERIFY(!reader.trial(doomed));
    QCOMPARE(reader.counts(doomed).poses, 0);
    QVERIFY(reader.trial(keep));
}

void TestReview::notesAreSavedInTheFile()
{
    records::TrialId id = 0;
    {
        SqliteTrialStore w(db_.toStdString());
        id = writeTrial(w, {records::isoUtcFromMicros(kT0), "paper-trial-field", "sim 1", "completed"}, field_);
    }
    const QString text = QStringLiteral("Wet grass after rain; the bottle near the oak was missed.\nSecond line: ünïcode ✓");
    {
        SqliteTrialStore store(db_.toStdString(), {false, false, 0, false});
        ReviewWindow w(store);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(!w.notesAction()->isEnabled());
        QVERIFY(w.openTrial(id));
        w.notesAction()->trigger();
        QTRY_VERIFY(w.notesEdit()->hasFocus());
        w.notesEdit()->clear();
        QTest::keyClicks(w.notesEdit(), QStringLiteral("draft"));
        w.notesEdit()->setPlainText(text);
        QSignalSpy saved(&w, &ReviewWindow::notesSaved);
        w.saveNotesAction()->trigger();
        QCOMPARE(saved.count(), 1);
    }
    SqliteTrialStore reader(db_.toStdString(), {true});
    QCOMPARE(QString::fromStdString(reader.trial(id)->notes), text);
}

// Found in an audit: notes typed into a trial were thrown away without a question when another
// trial was opened or the window closed (only Save notes wrote them).
void TestReview::regressionTypedNotesAreKeptWhenLeavingTheTrial()
{
    records::TrialId a = 0, b = 0;
    {
        SqliteTrialStore w(db_.toStdString());
        a = writeTrial(w, {records::isoUtcFromMicros(kT0), "paper-trial-field", "sim 1", "completed"}, field_);
        b = writeTrial(w, {records::isoUtcFromMicros(kT0 + 3600000000LL), "paper-trial-field", "sim 1", "completed"}, field_);
    }
    {
        SqliteTrialStore store(db_.toStdString(), {false, false, 0, false});
        ReviewWindow w(store);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openTrial(a));
        QSignalSpy saved(&w, &ReviewWindow::notesSaved);
        QVERIFY(w.openTrial(b)); // nothing typed: nothing written
        QCOMPARE(saved.count(), 0);
        QVERIFY(w.openTrial(a));
        QTest::keyClicks(w.notesEdit(), QStringLiteral("left for trial b"));
        QVERIFY(w.openTrial(b));
        QCOMPARE(saved.count(), 1);
        QTest::keyClicks(w.notesEdit(), QStringLiteral("typed, then closed"));
        w.close();
        QCOMPARE(saved.count(), 2);
    }
    SqliteTrialStore reader(db_.toStdString(), {true});
    QCOMPARE(QString::fromStdString(reader.trial(a)->notes), QStringLiteral("left for trial b"));
    QCOMPARE(QString::fromStdString(reader.trial(b)->notes), QStringLiteral("typed, then closed"));
}

void TestReview::exportsTheOpenedTrial()
{
    records::TrialId id = 0;
    {
        SqliteTrialStore w(db_.toStdString());
        id = writeTrial(w, {records::isoUtcFromMicros(kT0), "paper-trial-field", "sim 1", "completed"}, field_);
    }
    SqliteTrialStore store(db_.toStdString(), {false, false, 0, false});
    ReviewWindow w(store);
    QVERIFY(!w.exportAction(ExportFormat::GeoJson)->isEnabled());
    QVERIFY(w.openTrial(id));
    QVERIFY(w.exportAction(ExportFormat::GeoJson)->isEnabled());
    const QString path = dir_->filePath(QStringLiteral("trial.geojson"));
    QVERIFY(w.exportTrial(ExportFormat::GeoJson, path));
    const QString geojson = readAll(path);
    QVERIFY(geojson.contains(QStringLiteral("LineString")));
    QVERIFY(geojson.contains(QStringLiteral("Point")));
    // A path that cannot be written is a visible error, not a crash.
    QSignalSpy errors(&w, &ReviewWindow::errorOccurred);
    bool answered = false;
    answerMessageBox(QMessageBox::Ok, &answered);
    QVERIFY(!w.exportTrial(ExportFormat::Mcap, dir_->filePath(QStringLiteral("no/such/folder/trial.mcap"))));
    QVERIFY(answered);
    QCOMPARE(errors.count(), 1);
}

void TestReview::stationOpensReviewOnItsDatabase()
{
    // The station's File > Review trials... opens the review window on the station's own
    // records file, through a second connection, while a writing connection stays open.
    records::TrialId id = 0;
    SqliteTrialStore recorder(db_.toStdString());
    id = writeTrial(recorder, {records::isoUtcFromMicros(kT0), "paper-trial-field", "sim 1", "completed"}, field_);
    QStandardPaths::setTestModeEnabled(true); // the station's settings in a test folder
    station::StationOptions options;
    options.databasePath = db_;
    station::Station station(options);
    QString why;
    QVERIFY2(station.start(&why), qPrintable(why));
    QAction* action = nullptr;
    for (QAction* a : station.window()->fileMenu()->actions())
        if (a->objectName() == QStringLiteral("actionReviewTrials"))
            action = a;
    QVERIFY(action);
    QCOMPARE(action->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
    action->trigger();
    auto* review = station.window()->findChild<ReviewWindow*>();
    QVERIFY(review);
    QVERIFY(review->isVisible());
    QCOMPARE(review->trialsModel()->rowCount(), 1);
    QVERIFY(review->openTrial(id));
    review->clock()->jumpTo(kT0 + 25'000'000);
    QVERIFY(robotOffset_m(*review, review->clock()->time_us()) < 0.01);
    // A trial recorded meanwhile shows when the action is used again.
    writeTrial(recorder, {"2026-12-13T09:00:00Z", "paper-trial-field", "sim 1", "aborted", false}, field_);
    action->trigger();
    QCOMPARE(review->trialsModel()->rowCount(), 2);

    // The standard panels are docked and follow the opened trial; Compare takes the table's
    // selection as B through its button.
    auto* plots = review->findChild<parkbot::ui::review::ReviewPlotsPanel*>();
    auto* figures = review->findChild<parkbot::ui::review::TrialFiguresWidget*>();
    auto* compare = review->findChild<parkbot::ui::review::CompareTrialsWidget*>();
    QVERIFY(plots && figures && compare);
    QVERIFY(review->findChild<parkbot::ui::review::DetectionsReviewList*>());
    QVERIFY(review->openTrial(id));
    QCOMPARE(figures->trialId(), qint64(id));
    QVERIFY(plots->duration_s() > 50.0);
    const records::TrialId other = writeTrial(recorder, {"2026-12-14T09:00:00Z", "paper-trial-field", "sim 1", "completed"}, field_);
    review->refresh();
    const int row = review->trialsModel()->rowOf(other);
    QVERIFY(row >= 0);
    review->trialsView()->setCurrentIndex(review->trialsProxy()->mapFromSource(review->trialsModel()->index(row, 0)));
    auto* button = review->findChild<QPushButton*>(QStringLiteral("compareWithSelected"));
    QVERIFY(button);
    QTest::mouseClick(button, Qt::LeftButton);
    QCOMPARE(compare->trialA(), qint64(id));
    QCOMPARE(compare->trialB(), qint64(other));
}

QTEST_MAIN(TestReview)
#include "test_review.moc"
