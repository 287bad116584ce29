// The live camera panel's chart of p(trash) per frame (ui/livemap CameraPanel): runs of frames
// apart by more than CameraPanel::kGap_s of robot time are drawn as separate segments.
#include "parkbot/ui/livemap/camera_panel.hpp"

#include <QChartView>
#include <QLabel>
#include <QLayout>
#include <QLineSeries>
#include <QScrollArea>
#include <QScrollBar>
#include <QTreeWidget>
#include <QTest>

#include <random>

using namespace parkbot;
using parkbot::ui::livemap::CameraPanel;

class TestCameraPanel : public QObject {
    Q_OBJECT
private slots:
    void regressionAGapInTheFramesIsNotJoinedByALine();
    void manyGapsKeepTheNewestRunsApart();
    void regressionADockTallEnoughShowsEveryPartWithoutScrolling();
};

// Regression: the chart joined the frame before a link outage to the first one after it with a
// straight line (Qt 6.4's QLineSeries draws no gaps), which read as frames seen in between.
void TestCameraPanel::regressionAGapInTheFramesIsNotJoinedByALine()
{
    CameraPanel panel;
    panel.resize(360, 700);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 0.4);
    // 5 s at 20 frames/s, 4 s of nothing (frames lost), 5 s more; then the same with gaps a
    // lossy radio leaves (0.3 s), which stay joined.
    for (int k = 0; k < 100; ++k)
        panel.addFrameVerdict(200.0 + k * 0.05, u(rng));
    for (int k = 0; k < 100; ++k)
        panel.addFrameVerdict(209.0 + k * 0.05, u(rng));
    for (int k = 0; k < 10; ++k)
        panel.addFrameVerdict(214.3 + k * 0.3, u(rng));
    panel.flushSeries();
    QCOMPARE(panel.frameSegmentCount(), std::size_t(2));
    const QLineSeries* before = panel.frameSegment(0);
    const QLineSeries* after = panel.frameSegment(1);
    QVERIFY(before && after);
    QCOMPARE(before->count(), 100);
    QCOMPARE(after->count(), 110);
    QVERIFY(before->points().constLast().x() < 205.0);
    QVERIFY(after->points().constFirst().x() >= 209.0);
    QCOMPARE(panel.movingAverageSegment(1)->count(), 110);
    QVERIFY(!before->pointsVisible()); // lines, not dots
    QCOMPARE(before->pen(), panel.frameSeries()->pen());
    QCOMPARE(after->pen(), panel.frameSeries()->pen());
    // No gap in the window any more: one segment, the other one emptied.
    for (int k = 0; k < 1400; ++k)
        panel.addFrameVerdict(218.0 + k * 0.05, u(rng));
    panel.flushSeries();
    QCOMPARE(panel.frameSegmentCount(), std::size_t(1));
    QCOMPARE(panel.frameSegment(1)->count(), 0);
    QVERIFY(panel.frameSeries()->count() > 0);
}

void TestCameraPanel::manyGapsKeepTheNewestRunsApart()
{
    CameraPanel panel;
    // 20 runs of 5 frames, 1.05 s apart, all in the 30 s window: beyond the 16 segments the
    // oldest runs are joined, the newest stay apart.
    const double start = 1000.0;
    for (int run = 0; run < 20; ++run)
        for (int k = 0; k < 5; ++k)
            panel.addFrameVerdict(start + run * 1.25 + k * 0.05, 0.2);
    panel.flushSeries();
    QCOMPARE(panel.frameSegmentCount(), std::size_t(16));
    std::size_t points = 0;
    for (std::size_t s = 0; s < panel.frameSegmentCount(); ++s)
        points += static_cast<std::size_t>(panel.frameSegment(s)->count());
    QCOMPARE(points, std::size_t(100));
    QCOMPARE(panel.frameSegment(0)->count(), 25); // the five oldest runs
    const QLineSeries* newest = panel.frameSegment(15);
    QCOMPARE(newest->count(), 5);
    QVERIFY(newest->points().constFirst().x() >= start + 19 * 1.25);
    // A lone frame between two gaps is drawn as a point (a line of one point draws nothing).
    panel.addFrameVerdict(start + 19 * 1.25 + 1.5, 0.3);
    panel.addFrameVerdict(start + 19 * 1.25 + 3.0, 0.3);
    panel.flushSeries();
    const QLineSeries* lone = panel.frameSegment(panel.frameSegmentCount() - 2);
    QCOMPARE(lone->count(), 1);
    QVERIFY(lone->pointsVisible());
    QVERIFY(!panel.frameSegment(panel.frameSegmentCount() - 3)->pointsVisible());
}

QTEST_MAIN(TestCameraPanel)
#include "test_camera_panel.moc"

// Regression: at 1920 x 1080 the camera dock (300 x 480 px) scrolled to show the detections list,
// with room for every part at its minimum height: the scroll area gave its word-wrapped content
// the preferred height for its width. A shorter dock scrolls, never squeezes one part into another.
void TestCameraPanel::regressionADockTallEnoughShowsEveryPartWithoutScrolling()
{
    CameraPanel panel;
    panel.resize(300, 480);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QImage frame(96, 96, QImage::Format_RGB32);
    frame.fill(Qt::darkGreen);
    panel.setThumbnail(frame, 120.0);
    for (int k = 0; k < 200; ++k)
        panel.addFrameVerdict(110.0 + k * 0.05, k % 20 == 0 ? 0.9 : 0.1);
    panel.addDetection(1, 115.0, parkbot::GeoPoint{47.0, 8.0, 0}, 0.97, frame);
    panel.flushSeries();
    auto* scroll = panel.findChild<QScrollArea*>(QStringLiteral("cameraScroll"));
    QVERIFY(scroll);
    const auto parts = [&panel] {
        return QList<QWidget*>{panel.findChild<QWidget*>(QStringLiteral("cameraThumbnail")), panel.findChild<QChartView*>(QStringLiteral("cameraChart")),
                               panel.findChild<QLabel*>(QStringLiteral("cameraChartKey")), panel.findChild<QLabel*>(QStringLiteral("cameraReadout")),
                               panel.findChild<QTreeWidget*>(QStringLiteral("detectionList"))};
    };
    for (QWidget* w : parts())
        QVERIFY(w);
    QTRY_COMPARE(scroll->verticalScrollBar()->maximum(), 0);
    // Short: it scrolls, and the parts stand one under the other at their minimum heights or more.
    panel.resize(300, 330);
    QTRY_VERIFY(scroll->verticalScrollBar()->maximum() > 0);
    const QList<QWidget*> p = parts();
    for (int i = 0; i < p.size(); ++i) {
        QVERIFY2(p[i]->height() >= p[i]->minimumHeight(), qPrintable(p[i]->objectName()));
        if (i > 0)
            QVERIFY2(p[i - 1]->geometry().bottom() < p[i]->geometry().top(),
                     qPrintable(QStringLiteral("%1 (bottom %2) over %3 (top %4)").arg(p[i - 1]->objectName()).arg(p[i - 1]->geometry().bottom())
                                    .arg(p[i]->objectName()).arg(p[i]->geometry().top())));
    }
}
