// The review panels (issue 12) against real trials in a temporary SQLite file, written the
// way the station writes them (RecordWriter on its own thread; SqliteTrialStore::append):
// the plots' series and their values, the cursor, a click on the p(trash) chart, the
// detections list with a real JPEG thumbnail, editing notes and ground truth (read back
// through a second connection), and two trials compared.
#include "parkbot/records/record_writer.hpp"
#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/map/polyline_layer.hpp"
#include "parkbot/ui/review/compare_trials_widget.hpp"
#include "parkbot/ui/review/detections_review_list.hpp"
#include "parkbot/ui/review/review_chart_view.hpp"
#include "parkbot/ui/review/review_panels.hpp"
#include "parkbot/ui/review/review_plots_panel.hpp"
#include "parkbot/ui/review/review_window.hpp"
#include "parkbot/ui/review/review_series.hpp"
#include "parkbot/ui/review/review_truth_editor.hpp"
#include "parkbot/ui/review/trial_figures_widget.hpp"
#include "parkbot/ui/review/replay_clock.hpp"
#include "parkbot/ui/review/timeline_widget.hpp"

#include <QBuffer>
#include <QCategoryAxis>
#include <QChart>
#include <QGraphicsLineItem>
#include <QImage>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>
#include <QValueAxis>
#include <QXYSeries>

#include <cmath>
#include <memory>
#include <random>

using namespace parkbot;
using namespace parkbot::records;
using namespace parkbot::ui::review;

namespace {

constexpr std::int64_t kT0 = 1'765'000'000'000'000; // UNIX microseconds
constexpr std::int64_t kStep_us = 100'000;          // 10 Hz poses and frames
constexpr int kPosesA = 600, kPosesB = 300;
constexpr int kTriggerFrame = 215;                   // the detection's frame
constexpr std::int64_t kDetectionT = kT0 + kTriggerFrame * kStep_us;

double speedOf(int i) { return i < 300 ? 0.5 : 0.25; }
int fixOf(int i) { return i < 100 ? 3 : i < 200 ? 5 : 6; }
double pOf(int i) { return i >= 200 && i < 220 ? 0.95 : 0.1; }

PoseRow pose(int i, double lon0)
{
    PoseRow p;
    p.t_us = kT0 + i * kStep_us;
    p.lat_deg = 52.52 + 1e-6 * i;
    p.lon_deg = lon0;
    p.speed_mps = speedOf(i);
    p.heading_deg = 0;
    p.fixType = fixOf(i);
    p.hAcc_m = fixOf(i) == 6 ? 0.014 : fixOf(i) == 5 ? 0.3 : 2.0;
    p.crossTrack_m = 0.05 * std::sin(i * 0.1);
    return p;
}

std::vector<std::uint8_t> jpegThumbnail()
{
    QImage img(64, 48, QImage::Format_RGB32);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            img.setPixel(x, y, qRgb(x * 4, y * 5, 120));
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!img.save(&buffer, "JPEG", 90))
        return {};
    return {bytes.begin(), bytes.end()};
}

TrialHeader header(const std::string& robot)
{
    TrialHeader h;
    h.startedUtc = "2025-12-06T06:13:20Z";
    h.fieldName = "paper field";
    h.robotName = robot;
    h.operatorName = "Test";
    h.softwareVersion = "0.1.0";
    h.modelVersion = "colour";
    h.thresholdsJson = R"({"frame_p":0.5,"moving_average":0.9,"window":10})";
    return h;
}

/// Trial A through the RecordWriter (as the station records): poses, frames, a detection with
/// a JPEG and its pickup, link statistics with a loss burst, one acknowledged command, figures.
TrialId writeTrialA(const QString& path)
{
    RecordWriter writer(std::make_unique<SqliteTrialStore>(path.toStdString()));
    const TrialId id = writer.beginTrial(header("sim 1"));
    if (id == 0)
        return 0;
    double window[10] = {};
    for (int i = 0; i < kPosesA; ++i) {
        writer.add(pose(i, 13.40));
        ClassificationRow c;
        c.t_us = kT0 + i * kStep_us;
        c.frameIndex = i;
        c.pTrash = pOf(i);
        window[i % 10] = c.pTrash >= 0.5 ? 1.0 : 0.0;
        double sum = 0;
        for (double w : window)
            sum += w;
        c.movingAverage = sum / 10.0;
        c.decision = c.pTrash >= 0.5;
        c.lat_deg = 52.52 + 1e-6 * i;
        c.lon_deg = 13.40;
        writer.add(c);
    }
    DetectionRow d;
    d.t_us = kDetectionT;
    d.detectionId = 1;
    d.lat_deg = 52.52 + 1e-6 * kTriggerFrame;
    d.lon_deg = 13.40;
    d.confidence = 0.95;
    d.thumbnailJpeg = jpegThumbnail();
    writer.add(d);
    PickupRow pk;
    pk.t_us = kDetectionT + 4'000'000;
    pk.detectionId = 1;
    pk.outcome = "picked";
    pk.duration_s = 4;
    writer.add(pk);
    for (int s = 0; s < 60; ++s) {
        LinkStatsRow l;
        l.t_us = kT0 + s * 1'000'000;
        l.loss = s >= 30 && s < 35 ? 0.2 : 0.0;
        writer.add(l);
    }
    CommandRow cmd;
    cmd.t_us = kT0 + 1'000'000;
    cmd.command = 400;
    cmd.name = "arm";
    cmd.source = "operator";
    writer.add(cmd);
    CommandResultRow res;
    res.t_us = kT0 + 1'050'000;
    res.command = 400;
    res.acked = true;
    res.result = 0;
    res.latency_s = 0.05;
    writer.add(res);
    TrialEnd end;
    end.endedUtc = "2025-12-06T06:14:20Z";
    end.outcome = "completed";
    TableIv f;
    f.items = 10;
    f.drivenOver = 9;
    f.detected = 8;
    f.pickedOfDetected = 7;
    f.removedOutsideChain = 1;
    f.navigation = 0.9;
    f.detection = 8.0 / 9.0;
    f.pickup = 7.0 / 8.0;
    f.total = 0.7;
    end.figures = f;
    end.duration_s = 59.9;
    if (!writer.endTrial(end))
        return 0;
    return id;
}

/// Trial B straight through a store: a shorter track beside A, no truth, no figures.
TrialId writeTrialB(const QString& path)
{
    SqliteTrialStore store(path.toStdString());
    const TrialId id = store.beginTrial(header("rover 3"));
    RowBatch b;
    b.trial = id;
    for (int i = 0; i < kPosesB; ++i) {
        PoseRow p = pose(i, 13.4001);
        p.t_us += 3'600'000'000; // an hour later
        b.poses.push_back(p);
    }
    store.append(b);
    TrialEnd end;
    end.endedUtc = "2025-12-06T07:13:50Z";
    end.outcome = "aborted";
    end.error = "operator stopped it";
    store.endTrial(id, end);
    return id;
}

QPoint viewPointOf(ReviewChartView* view, QXYSeries* series, QPointF value)
{
    const QPointF scene = view->chart()->mapToPosition(value, series);
    return view->mapFromScene(scene);
}

} // namespace

class TestReviewPanels : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void decimationKeepsPeaksAndBounds();
    void plotsHaveTheTrialsSeries();
    void cursorFollowsTheReplayTime();
    void clickOnPTrashAsksForThatTime();
    void detectionsShowThumbnailAndSeek();
    void notesAndGroundTruthAreWritten();
    void readOnlyStoreCannotSave();
    void compareShowsBothTrials();
    void regressionReviewWindowFitsALaptopScreen();
    void regressionATimelineMarkerForSeveralEventsCountsThem();

private:
    QTemporaryDir dir_;
    QString path_;
    TrialId a_ = 0, b_ = 0;
};

void TestReviewPanels::initTestCase()
{
    QVERIFY(dir_.isValid());
    path_ = dir_.filePath(QStringLiteral("records.db"));
    a_ = writeTrialA(path_);
    QVERIFY(a_ != 0);
    b_ = writeTrialB(path_);
    QVERIFY(b_ != 0);
}

void TestReviewPanels::decimationKeepsPeaksAndBounds()
{
    std::mt19937 rng(12);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<QPointF> pts;
    for (int i = 0; i < 360000; ++i)
        pts.emplace_back(i * 0.02, noise(rng));
    pts[123457].setY(50.0);
    pts[250001].setY(-40.0);
    const QList<QPointF> out = decimateMinMax(pts, 0.0, pts.back().x(), 2000);
    QVERIFY(out.size() <= 4000);
    QVERIFY(out.size() >= 2000);
    double hi = -1e9, lo = 1e9;
    for (int k = 0; k < out.size(); ++k) {
        hi = std::max(hi, out[k].y());
        lo = std::min(lo, out[k].y());
        if (k > 0)
            QVERIFY2(out[k].x() >= out[k - 1].x(), "decimated points stay in time order");
    }
    QCOMPARE(hi, 50.0);
    QCOMPARE(lo, -40.0);
    // A zoomed range thins only what it shows.
    const QList<QPointF> part = decimateMinMax(pts, 100.0, 110.0, 2000);
    QCOMPARE(part.size(), 501); // 100.00 .. 110.00 s at 50 Hz, fewer than 2 per bucket: all of them
    QCOMPARE(part.front().x(), 100.0);
    // The fix type's step line: only its changes.
    const std::vector<QPointF> fix{{0, 1}, {1, 1}, {2, 3}, {3, 3}, {4, 4}, {5, 4}};
    const QList<QPointF> step = stepLine(fix, 0, 5);
    QCOMPARE(step, (QList<QPointF>{{0, 1}, {2, 1}, {2, 3}, {4, 3}, {4, 4}, {5, 4}}));
}

void TestReviewPanels::plotsHaveTheTrialsSeries()
{
    SqliteTrialStore store(path_.toStdString(), SqliteStoreOptions{.readOnly = true});
    ReviewPlotsPanel panel;
    QSignalSpy failed(&panel, &ReviewPlotsPanel::loadFailed);
    panel.showTrial(store, a_);
    QCOMPARE(failed.count(), 0);
    QCOMPARE(panel.originUs(), kT0);
    QCOMPARE(panel.series(QStringLiteral("speed"))->count(), kPosesA);
    QCOMPARE(panel.series(QStringLiteral("speed"))->at(0), QPointF(0.0, 0.5));
    QCOMPARE(panel.series(QStringLiteral("speed"))->at(400).y(), 0.25);
    QVERIFY(std::abs(panel.series(QStringLiteral("speed"))->at(400).x() - 40.0) < 1e-9);
    // Fix: single (level 1) to 10 s, RTK float (3) to 20 s, RTK fixed (4) after.
    const QList<QPointF> fix = panel.series(QStringLiteral("fixLevel"))->points();
    QCOMPARE(fix.size(), 6);
    QCOMPARE(fix[0], QPointF(0.0, 1.0));
    QCOMPARE(fix[2].y(), 3.0);
    QVERIFY(std::abs(fix[2].x() - 10.0) < 1e-9);
    QCOMPARE(fix[4].y(), 4.0);
    auto* levels = qobject_cast<QCategoryAxis*>(panel.series(QStringLiteral("fixLevel"))->attachedAxes().back());
    QVERIFY(levels);
    QCOMPARE(levels->categoriesLabels(), (QStringList{QStringLiteral("none"), QStringLiteral("single"), QStringLiteral("DGPS"),
                                                      QStringLiteral("float"), QStringLiteral("fixed")}));
    QCOMPARE(panel.series(QStringLiteral("hAcc"))->count(), kPosesA);
    QCOMPARE(panel.series(QStringLiteral("hAcc"))->at(kPosesA - 1).y(), 0.014);
    QCOMPARE(panel.series(QStringLiteral("crossTrack"))->count(), kPosesA);
    QCOMPARE(panel.series(QStringLiteral("pFrame"))->count(), kPosesA);
    QCOMPARE(panel.series(QStringLiteral("pFrame"))->at(205).y(), 0.95);
    QCOMPARE(panel.series(QStringLiteral("pAverage"))->count(), kPosesA);
    QCOMPARE(panel.series(QStringLiteral("pAverage"))->at(219).y(), 1.0);
    // The trigger: the detection's time on the moving average (frames 206..215 all trash: 1.0).
    QCOMPARE(panel.series(QStringLiteral("triggers"))->count(), 1);
    QVERIFY(std::abs(panel.series(QStringLiteral("triggers"))->at(0).x() - 21.5) < 1e-9);
    QCOMPARE(panel.series(QStringLiteral("triggers"))->at(0).y(), 1.0);
    QCOMPARE(panel.series(QStringLiteral("frameThreshold"))->at(0).y(), 0.5);
    QCOMPARE(panel.series(QStringLiteral("triggerThreshold"))->at(1).y(), 0.9);
    QCOMPARE(panel.series(QStringLiteral("loss"))->count(), 60);
    QCOMPARE(panel.series(QStringLiteral("loss"))->at(31).y(), 20.0);
    QCOMPARE(panel.series(QStringLiteral("roundTrip"))->count(), 1);
    QCOMPARE(panel.series(QStringLiteral("roundTrip"))->at(0), QPointF(1.0, 50.0));
    // Zoom: the same samples, only the range shown.
    panel.setVisibleRange(10.0, 20.0);
    QCOMPARE(panel.series(QStringLiteral("speed"))->count(), 101);
    QCOMPARE(panel.chartView(ReviewPlotsPanel::Chart::Link)->timeAxis()->min(), 10.0);
    panel.showWholeTrial();
    QCOMPARE(panel.series(QStringLiteral("speed"))->count(), kPosesA);

    // A missing trial: a message, not a crash.
    panel.showTrial(store, 9999);
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.first().first().toString().contains(QStringLiteral("9999")));
    QCOMPARE(panel.series(QStringLiteral("speed"))->count(), 0);
}

void TestReviewPanels::cursorFollowsTheReplayTime()
{
    SqliteTrialStore store(path_.toStdString(), SqliteStoreOptions{.readOnly = true});
    ReviewPlotsPanel panel;
    panel.resize(1200, 1300);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.showTrial(store, a_);
    panel.setCursorTime(kT0 + 30'000'000);
    for (int c = 0; c < ReviewPlotsPanel::kChartCount; ++c) {
        ReviewChartView* view = panel.chartView(static_cast<ReviewPlotsPanel::Chart>(c));
        QVERIFY(view->cursorLine()->isVisible());
        QXYSeries* any = qobject_cast<QXYSeries*>(view->chart()->series().front());
        const double expected = view->chart()->mapToPosition(QPointF(30.0, 0.0), any).x();
        QVERIFY2(std::abs(view->cursorLine()->line().x1() - expected) < 1.0, qPrintable(QString::number(c)));
    }
    // Every chart puts the same time at the same pixel (one shared time axis).
    const double x0 = panel.chartView(ReviewPlotsPanel::Chart::Speed)->cursorLine()->line().x1();
    QCOMPARE(panel.chartView(ReviewPlotsPanel::Chart::Link)->cursorLine()->line().x1(), x0);
    QVERIFY2(panel.readoutText().contains(QStringLiteral("0.25 m/s")), qPrintable(panel.readoutText()));
    QVERIFY(panel.readoutText().contains(QStringLiteral("RTK fixed")));
    QVERIFY(panel.readoutText().contains(QStringLiteral("20.0 %")));
    panel.setCursorTime(kT0 + 45'000'000);
    QVERIFY(panel.chartView(ReviewPlotsPanel::Chart::Speed)->cursorLine()->line().x1() > x0 + 50);
    panel.setCursorTime(kT0 - 5'000'000); // before the trial: no line
    QVERIFY(!panel.chartView(ReviewPlotsPanel::Chart::Speed)->cursorLine()->isVisible());
    // The time axis labels as many ticks as its width holds (a narrow dock once ran "0 s13 25 38").
    QCOMPARE(panel.chartView(ReviewPlotsPanel::Chart::Speed)->timeAxis()->tickCount(), 7);
    panel.resize(300, 1300);
    QTRY_COMPARE(panel.chartView(ReviewPlotsPanel::Chart::Speed)->timeAxis()->tickCount(), 3);
}

void TestReviewPanels::clickOnPTrashAsksForThatTime()
{
    SqliteTrialStore store(path_.toStdString(), SqliteStoreOptions{.readOnly = true});
    ReviewPlotsPanel panel;
    panel.resize(1200, 1300);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.showTrial(store, a_);
    QSignalSpy seek(&panel, &ReviewPlotsPanel::seekRequested);
    ReviewChartView* view = panel.chartView(ReviewPlotsPanel::Chart::PTrash);
    QXYSeries* p = panel.series(QStringLiteral("pFrame"));
    for (int frame : {kTriggerFrame, 37, 512}) {
        const double t = double(frame) * 0.1;
        const QPoint at = viewPointOf(view, p, QPointF(t, 0.5));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at);
        QCOMPARE(seek.count(), 1);
        const qint64 asked = seek.takeFirst().first().toLongLong();
        QVERIFY2(std::llabs(asked - (kT0 + frame * kStep_us)) <= kStep_us, qPrintable(QString::number(asked - kT0)));
    }
    // Outside the plot (the axis labels): nothing.
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, QPoint(5, 5));
    QCOMPARE(seek.count(), 0);

    // The wheel zooms every chart around the time under the pointer (30 s here).
    const QPoint at30 = viewPointOf(view, p, QPointF(30.0, 0.5));
    QWheelEvent wheel(QPointF(at30), view->viewport()->mapToGlobal(QPointF(at30)), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(view->viewport(), &wheel);
    const QPointF range = panel.visibleRange_s();
    QVERIFY2(std::abs((range.y() - range.x()) - 0.8 * panel.duration_s()) < 0.01, qPrintable(QString::number(range.y() - range.x())));
    QVERIFY(range.x() > 0 && range.x() < 30.0 && range.y() > 30.0);
    for (int c = 0; c < ReviewPlotsPanel::kChartCount; ++c)
        QCOMPARE(panel.chartView(static_cast<ReviewPlotsPanel::Chart>(c))->timeAxis()->min(), range.x());
    // 30 s stays under the pointer.
    QVERIFY(std::abs(view->timeAtSceneX(view->mapToScene(at30).x()) - 30.0) < 0.2);
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("plotsWholeTrial")), Qt::LeftButton);
    QCOMPARE(panel.visibleRange_s(), QPointF(0.0, panel.duration_s()));
}

void TestReviewPanels::detectionsShowThumbnailAndSeek()
{
    SqliteTrialStore store(path_.toStdString(), SqliteStoreOptions{.readOnly = true});
    DetectionsReviewList list;
    list.resize(900, 400);
    list.show();
    QVERIFY(QTest::qWaitForWindowExposed(&list));
    list.showTrial(store, a_);
    QCOMPARE(list.count(), 1);
    QTableWidget* t = list.table();
    const QImage img = t->item(0, DetectionsReviewList::ColImage)->data(Qt::UserRole).value<QImage>();
    QCOMPARE(img.size(), QSize(64, 48));
    QVERIFY(!t->item(0, DetectionsReviewList::ColImage)->icon().isNull());
    QCOMPARE(t->item(0, DetectionsReviewList::ColTime)->text(), QStringLiteral("21.5"));
    QCOMPARE(t->item(0, DetectionsReviewList::ColP)->text(), QStringLiteral("0.95"));
    QCOMPARE(t->item(0, DetectionsReviewList::ColOutcome)->text(), QStringLiteral("picked"));
    QVERIFY(!t->item(0, DetectionsReviewList::ColOutcome)->icon().isNull());
    QVERIFY(t->item(0, DetectionsReviewList::ColPosition)->text().contains(QStringLiteral("52.520215")));

    QSignalSpy seek(&list, &DetectionsReviewList::seekRequested);
    const QRect cell = t->visualItemRect(t->item(0, DetectionsReviewList::ColTime));
    QTest::mouseClick(t->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(seek.count(), 1);
    QCOMPARE(seek.takeFirst().first().toLongLong(), kDetectionT);
    // The keyboard: Enter on the current row.
    t->setFocus();
    t->setCurrentCell(0, DetectionsReviewList::ColP);
    QTest::keyClick(t, Qt::Key_Return);
    QCOMPARE(seek.count(), 1);
    QCOMPARE(seek.takeFirst().first().toLongLong(), kDetectionT);
    // The replay's time selects the latest detection at or before it, without seeking.
    t->clearSelection();
    list.setCursorTime(kDetectionT - 1);
    QVERIFY(t->selectedItems().isEmpty());
    list.setCursorTime(kDetectionT + 5'000'000);
    QVERIFY(!t->selectedItems().isEmpty());
    QCOMPARE(seek.count(), 0);
}

void TestReviewPanels::notesAndGroundTruthAreWritten()
{
    SqliteTrialStore reader(path_.toStdString(), SqliteStoreOptions{.readOnly = true});
    SqliteTrialStore writer(path_.toStdString());
    TrialFiguresWidget w;
    w.setWritableStore(&writer);
    w.resize(800, 1200);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.showTrial(reader, a_);
    QTableWidget* f = w.figuresTable();
    QCOMPARE(f->item(TrialFiguresWidget::RowNavigation, TrialFiguresWidget::ColFraction)->text(), QStringLiteral("9/10"));
    QCOMPARE(f->item(TrialFiguresWidget::RowNavigation, TrialFiguresWidget::ColPercent)->text(), QStringLiteral("90 %"));
    QCOMPARE(f->item(TrialFiguresWidget::RowDetection, TrialFiguresWidget::ColFraction)->text(), QStringLiteral("8/9"));
    QCOMPARE(f->item(TrialFiguresWidget::RowPickup, TrialFiguresWidget::ColPercent)->text(), QStringLiteral("88 %"));
    QCOMPARE(f->item(TrialFiguresWidget::RowTotal, TrialFiguresWidget::ColFraction)->text(), QStringLiteral("7/10"));
    QCOMPARE(w.factText(QStringLiteral("outcome")), QStringLiteral("completed"));
    QVERIFY(w.factText(QStringLiteral("chain")).startsWith(QStringLiteral("1 removed outside the chain")));
    QVERIFY(w.factText(QStringLiteral("duration")).contains(QStringLiteral("59.9 s")));
    QCOMPARE(w.factText(QStringLiteral("robot")), QStringLiteral("sim 1"));
    QVERIFY(w.factText(QStringLiteral("thresholds")).contains(QStringLiteral("frame_p")));

    // Notes: typed, saved, read back through a new connection.
    QSignalSpy notesSaved(&w, &TrialFiguresWidget::notesSaved);
    w.notesEdit()->setFocus();
    w.notesEdit()->selectAll();
    QTest::keyClicks(w.notesEdit(), QStringLiteral("Wet grass, 3 bottles by the bench"));
    QTest::mouseClick(w.saveNotesButton(), Qt::LeftButton);
    QCOMPARE(notesSaved.count(), 1);
    QCOMPARE(SqliteTrialStore(path_.toStdString(), SqliteStoreOptions{.readOnly = true}).trial(a_)->notes,
             std::string("Wet grass, 3 bottles by the bench"));

    // Ground truth: a count that does not nest cannot be saved, and says why.
    ReviewTruthEditor* e = w.truthEditor();
    QCOMPARE(e->placedBox()->value(), 10); // prefilled from the recorded figures
    e->placedBox()->setValue(2);
    e->drivenOverBox()->setValue(2);
    e->detectedBox()->setValue(3);
    QVERIFY(!e->saveButton()->isEnabled());
    QVERIFY2(e->problemsText().contains(QStringLiteral("Detected (3) cannot exceed driven over (2)")), qPrintable(e->problemsText()));
    e->detectedBox()->setValue(2);
    e->pickedBox()->setValue(1);
    e->collectedBox()->setValue(2);
    e->falseDetectionsBox()->setValue(0);
    e->distractorsBox()->setValue(0);
    QVERIFY2(e->saveButton()->isEnabled(), qPrintable(e->problemsText()));
    // Items one by one: the list must agree with the count.
    QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("truthAddItem")), Qt::LeftButton);
    QVERIFY(!e->saveButton()->isEnabled()); // 1 item listed, 2 placed
    QVERIFY(e->problemsText().contains(QStringLiteral("1 items but 2 were placed")));
    QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("truthAddItem")), Qt::LeftButton);
    QTableWidget* items = e->itemsTable();
    items->item(0, ReviewTruthEditor::ItemLat)->setText(QStringLiteral("52.5201"));
    items->item(0, ReviewTruthEditor::ItemLon)->setText(QStringLiteral("abc"));
    QVERIFY(e->problemsText().contains(QStringLiteral("\u201cabc\u201d is not a number")));
    items->item(0, ReviewTruthEditor::ItemLon)->setText(QStringLiteral("13.4001"));
    items->item(1, ReviewTruthEditor::ItemKind)->setText(QStringLiteral("can"));
    items->item(0, ReviewTruthEditor::ItemCollected)->setCheckState(Qt::Checked);
    items->item(1, ReviewTruthEditor::ItemCollected)->setCheckState(Qt::Checked);
    QVERIFY2(e->saveButton()->isEnabled(), qPrintable(e->problemsText()));
    QSignalSpy truthSaved(&w, &TrialFiguresWidget::groundTruthSaved);
    QTest::mouseClick(e->saveButton(), Qt::LeftButton);
    QCOMPARE(truthSaved.count(), 1);
    QVERIFY2(e->statusText().contains(QStringLiteral("saved")), qPrintable(e->statusText()));

    SqliteTrialStore again(path_.toStdString(), SqliteStoreOptions{.readOnly = true});
    std::optional<GroundTruthRow> op;
    for (const GroundTruthRow& g : again.groundTruth(a_))
        if (g.source == "operator")
            op = g;
    QVERIFY(op.has_value());
    QCOMPARE(op->itemsTotal, 2);
    QCOMPARE(op->drivenOver, 2);
    QCOMPARE(op->detected, 2);
    QCOMPARE(op->pickedOfDetected, 1);
    QCOMPARE(op->itemsCollected, 2);
    const std::vector<GroundTruthItemRow> back = again.groundTruthItems(a_);
    QCOMPARE(back.size(), std::size_t(2));
    QCOMPARE(back[0].kind, std::string("bottle"));
    QVERIFY(back[0].lat_deg && std::abs(*back[0].lat_deg - 52.5201) < 1e-9);
    QCOMPARE(back[1].kind, std::string("can"));
    QVERIFY(!back[1].lat_deg);
    QVERIFY(back[1].collected);
    // The figures now come from the operator's count.
    QCOMPARE(f->item(TrialFiguresWidget::RowNavigation, TrialFiguresWidget::ColFraction)->text(), QStringLiteral("2/2"));
    QCOMPARE(f->item(TrialFiguresWidget::RowTotal, TrialFiguresWidget::ColPercent)->text(), QStringLiteral("50 %"));
    QVERIFY(w.factText(QStringLiteral("source")).contains(QStringLiteral("operator")));
    // Opening the trial again shows the operator's count in the editor.
    w.showTrial(again, a_);
    QCOMPARE(w.truthEditor()->placedBox()->value(), 2);
    QCOMPARE(w.truthEditor()->itemsTable()->rowCount(), 2);
    QCOMPARE(w.notesEdit()->toPlainText(), QStringLiteral("Wet grass, 3 bottles by the bench"));
}

void TestReviewPanels::readOnlyStoreCannotSave()
{
    SqliteTrialStore reader(path_.toStdString(), SqliteStoreOptions{.readOnly = true});
    TrialFiguresWidget w;
    w.showTrial(reader, b_);
    QVERIFY(!w.saveNotesButton()->isEnabled());
    QVERIFY(!w.truthEditor()->saveButton()->isEnabled());
    QVERIFY(w.truthEditor()->statusText().contains(QStringLiteral("read-only")));
    QCOMPARE(w.factText(QStringLiteral("outcome")), QStringLiteral("aborted: operator stopped it"));
    QCOMPARE(w.figuresTable()->item(TrialFiguresWidget::RowTotal, TrialFiguresWidget::ColPercent)->text(), QStringLiteral("\u2013"));
    // A read-only store handed over as the writable one: the store's refusal is shown, nothing crashes.
    w.setWritableStore(&reader);
    QSignalSpy failed(&w, &TrialFiguresWidget::saveFailed);
    w.notesEdit()->setPlainText(QStringLiteral("x"));
    QTest::mouseClick(w.saveNotesButton(), Qt::LeftButton);
    QCOMPARE(failed.count(), 1);
    QVERIFY(w.notesStatusText().contains(QStringLiteral("not saved")));
}

void TestReviewPanels::compareShowsBothTrials()
{
    SqliteTrialStore store(path_.toStdString(), SqliteStoreOptions{.readOnly = true});
    CompareTrialsWidget w;
    w.resize(1300, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.showTrials(store, a_, b_);
    QTest::qWait(50); // the map fits both tracks once its size has settled
    QCOMPARE(w.trackLayer(0)->polyline()->points().size(), kPosesA);
    QCOMPARE(w.trackLayer(1)->polyline()->points().size(), kPosesB);
    QTableWidget* t = w.table();
    const auto cell = [&](const char* key, int col) { return t->item(w.rowOf(QLatin1String(key)), col)->text(); };
    QCOMPARE(cell("trial", CompareTrialsWidget::ColA), QString::number(a_));
    QCOMPARE(cell("trial", CompareTrialsWidget::ColB), QString::number(b_));
    QCOMPARE(cell("robot", CompareTrialsWidget::ColDifference), QStringLiteral("differs"));
    QCOMPARE(cell("field", CompareTrialsWidget::ColDifference), QStringLiteral("same"));
    QCOMPARE(cell("outcome", CompareTrialsWidget::ColB), QStringLiteral("aborted"));
    QCOMPARE(cell("poses", CompareTrialsWidget::ColA), QString::number(kPosesA));
    QCOMPARE(cell("poses", CompareTrialsWidget::ColDifference), QStringLiteral("\u2212300"));
    QCOMPARE(cell("recorded", CompareTrialsWidget::ColA), QStringLiteral("59.9 s"));
    QCOMPARE(cell("recorded", CompareTrialsWidget::ColDifference), QStringLiteral("\u221230.0 s"));
    QCOMPARE(cell("navigation", CompareTrialsWidget::ColB), QStringLiteral("no truth"));
    // A's figures: the operator's count written by the test before (2/2), or the recorded 9/10.
    QVERIFY2(cell("navigation", CompareTrialsWidget::ColA).contains(QStringLiteral("/")), qPrintable(cell("navigation", CompareTrialsWidget::ColA)));
    // Track length: 599 steps of 1e-6 degrees of latitude (about 0.111 m each).
    QVERIFY(std::abs(cell("length", CompareTrialsWidget::ColA).chopped(2).toDouble() - 66.6) < 0.3);
    // Regression (audit): the mean speed divided by the recorded span, which a demo at 10x
    // shortens (2.74 m/s for a robot that never exceeded 0.42); it is over robot time now, and
    // a trial without a duration has none.
    QVERIFY2(std::abs(cell("speed", CompareTrialsWidget::ColA).chopped(4).toDouble() - 66.6 / 59.9) < 0.01,
             qPrintable(cell("speed", CompareTrialsWidget::ColA)));
    QCOMPARE(cell("speed", CompareTrialsWidget::ColB), QStringLiteral("\u2013")); // B: recorded 30 s, no duration
    QVERIFY(w.legendText().contains(QStringLiteral("arrows")));
    QVERIFY(w.legendText().contains(QStringLiteral("600 points")));
    // The replay's time: each marker at the same time since its trial's start.
    w.setCursorTime(kT0 + 10'000'000);
    const QPointF ma = w.mapView()->frame().toScene(GeoPoint{52.52 + 1e-6 * 100, 13.40, 0});
    const QPointF mb = w.mapView()->frame().toScene(GeoPoint{52.52 + 1e-6 * 100, 13.4001, 0});
    QVERIFY(QLineF(w.markerScenePos(0), ma).length() < 1e-3);
    QVERIFY(QLineF(w.markerScenePos(1), mb).length() < 1e-3);
    // Regression (audit): opening B for replay made it A and left it B too ("A: trial 2 ... B:
    // trial 2"); B is dropped instead.
    w.showTrial(store, b_);
    QCOMPARE(cell("trial", CompareTrialsWidget::ColA), QString::number(b_));
    QCOMPARE(cell("trial", CompareTrialsWidget::ColB), QStringLiteral("\u2013"));
    w.showTrials(store, a_, b_);
    // A trial that is not there: a message, not a crash.
    CompareTrialsWidget other;
    QSignalSpy otherFailed(&other, &CompareTrialsWidget::loadFailed);
    other.showTrials(store, a_, 4242);
    QCOMPARE(otherFailed.count(), 1);
    QVERIFY(otherFailed.first().first().toString().contains(QStringLiteral("4242")));
    QVERIFY(!other.trackLayer(0)->polyline());
    // A click on track A asks for its nearest point's time.
    QSignalSpy seek(&w, &CompareTrialsWidget::seekRequested);
    const QPointF onA = w.mapView()->frame().toScene(GeoPoint{52.52 + 1e-6 * 450, 13.40, 0});
    QTest::mouseClick(w.mapView()->viewport(), Qt::LeftButton, {}, w.mapView()->mapFromScene(onA));
    QCOMPARE(seek.count(), 1);
    QVERIFY(std::llabs(seek.first().first().toLongLong() - (kT0 + 450 * kStep_us)) <= 3 * kStep_us);
}

// Regression: events closer than a marker's width were drawn as one marker, which read as one
// event (three state changes in the same second looked like one). It carries their count.
void TestReviewPanels::regressionATimelineMarkerForSeveralEventsCountsThem()
{
    ReplayClock clock;
    const qint64 t0 = 1'700'000'000'000'000;
    clock.setSpan(t0, t0 + 600'000'000); // 10 min
    TimelineWidget timeline;
    timeline.resize(700, timeline.sizeHint().height());
    timeline.setClock(&clock);
    using K = TimelineEventKind;
    timeline.setEvents({{t0 + 100'000'000, K::State, QStringLiteral("armed")},
                        {t0 + 100'200'000, K::State, QStringLiteral("running")},
                        {t0 + 100'400'000, K::State, QStringLiteral("picking")},
                        {t0 + 300'000'000, K::State, QStringLiteral("paused")},
                        {t0 + 100'100'000, K::Command, QStringLiteral("start")}});
    const auto states = timeline.markerClusters(K::State);
    QCOMPARE(states.size(), std::size_t(2));
    QCOMPARE(states[0].second, 3);
    QCOMPARE(states[1].second, 1);
    QCOMPARE(timeline.markerClusters(K::Command).size(), std::size_t(1));
    QCOMPARE(timeline.markerClusters(K::Command)[0].second, 1);
    // The count is drawn: the marker of three differs from the same marker standing for one.
    timeline.show();
    QVERIFY(QTest::qWaitForWindowExposed(&timeline));
    const QRect lane = timeline.laneRect(K::State);
    const auto markerImage = [&](int x) {
        return timeline.grab(QRect(x - TimelineWidget::kMarker_px, lane.top(), 2 * TimelineWidget::kMarker_px, lane.height())).toImage();
    };
    QVERIFY(markerImage(states[0].first) != markerImage(states[1].first));
    // Two events alone, far from the cursor and each other: the same picture.
    timeline.setEvents({{t0 + 100'000'000, K::State, QStringLiteral("armed")}, {t0 + 300'000'000, K::State, QStringLiteral("paused")}});
    const auto alone = timeline.markerClusters(K::State);
    QCOMPARE(markerImage(alone[0].first), markerImage(alone[1].first));

    // A count's badge stands right of its marker: the next marker keeps clear of it (a "10" sat
    // over the next message marker on the review screen). Here three events a pixel apart, then
    // one 1.2 marker widths after the first: badge and next marker are one cluster.
    const qint64 perPixel_us = qint64(600'000'000 / (timeline.trackRight() - timeline.trackLeft()));
    const qint64 step_us = qint64(1.2 * TimelineWidget::kMarker_px) * perPixel_us;
    timeline.setEvents({{t0 + 100'000'000, K::Message, QStringLiteral("a")},
                        {t0 + 100'000'000 + perPixel_us, K::Message, QStringLiteral("b")},
                        {t0 + 100'000'000 + 2 * perPixel_us, K::Message, QStringLiteral("c")},
                        {t0 + 100'000'000 + step_us, K::Message, QStringLiteral("d")}});
    const auto crowded = timeline.markerClusters(K::Message);
    QCOMPARE(crowded.size(), std::size_t(1));
    QCOMPARE(crowded[0].second, 4);
    // While two single markers that far apart stay two (no badge between them).
    timeline.setEvents({{t0 + 100'000'000, K::Message, QStringLiteral("a")}, {t0 + 100'000'000 + step_us, K::Message, QStringLiteral("d")}});
    QCOMPARE(timeline.markerClusters(K::Message).size(), std::size_t(2));
}

QTEST_MAIN(TestReviewPanels)
// Found looking at the review on a 1366 x 768 screen: the window's minimum width was 1463 px
// (1568 in German), so the Plots dock was cut off at the right. The replay controls took 880 px
// on one row; the clock time and the jump box are on a second row now.
void TestReviewPanels::regressionReviewWindowFitsALaptopScreen()
{
    SqliteTrialStore store(path_.toStdString(), SqliteStoreOptions{.readOnly = true});
    ReviewWindow w(store);
    addStandardReviewPanels(w, nullptr);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.minimumSizeHint().width() <= 1366 && w.minimumSize().width() <= 1366,
             qPrintable(QStringLiteral("minimum width %1").arg(std::max(w.minimumSizeHint().width(), w.minimumSize().width()))));
    qInfo("review window minimum width %d px", std::max(w.minimumSizeHint().width(), w.minimumSize().width()));
    w.resize(1366, 740);
    QTest::qWait(20);
    QCOMPARE(w.width(), 1366);
}

#include "test_review_panels.moc"
