// The live-run widgets on a real MapView, offscreen: robot pose and heading, the trail's
// level of detail, exact coverage of a known lane, detection hover/click, the camera panel
// against the robot's own decision rule, the messages model, filters and badge (what the map
// paints of them: test_live_map_paint).
#include "parkbot/core/error.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/perception/decision_rule.hpp"
#include "parkbot/planning/coverage_grid.hpp"
#include "parkbot/ui/livemap/camera_panel.hpp"
#include "parkbot/ui/livemap/coverage_layer.hpp"
#include "parkbot/ui/livemap/detection_layer.hpp"
#include "parkbot/ui/livemap/messages_panel.hpp"
#include "parkbot/ui/livemap/robot_layer.hpp"
#include "parkbot/ui/livemap/trail_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "live_map_support.hpp"
#include "test_data.hpp"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QChart>
#include <QComboBox>
#include <QGraphicsEllipseItem>
#include <QGraphicsRectItem>
#include <QHelpEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QPaintEvent>
#include <QPushButton>
#include <QScatterSeries>
#include <QScreen>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>
#include <QToolTip>
#include <QTreeView>
#include <QTreeWidget>
#include <QValueAxis>

#include <cmath>
#include <random>

using namespace parkbot;
using namespace parkbot::ui;
using namespace parkbot::ui::livemap;

using namespace parkbot::test::livemap;

namespace {

// The field's own frame sits ~40 m from the map's origin, so conversions are exercised.
const GeoPoint kFieldOrigin{48.1373, 11.5754, 521.0};
/// A second map origin about 1.1 km away (another field opened).
GeoPoint kOrigin2()
{
    return {48.147, 11.575, 515.0};
}

bool near(QPointF a, QPointF b, double tol)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y()) <= tol;
}

/// Distance of p from segment ab.
double segmentDistance(QPointF p, QPointF a, QPointF b)
{
    const double vx = b.x() - a.x(), vy = b.y() - a.y();
    const double l2 = vx * vx + vy * vy;
    double t = l2 > 0 ? ((p.x() - a.x()) * vx + (p.y() - a.y()) * vy) / l2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(p.x() - (a.x() + t * vx), p.y() - (a.y() + t * vy));
}

QImage realThumbnail()
{
    const QString path = test::sharedData(QStringLiteral("images/grass-objects/images/captured_image_35_png.jpg"));
    QImage img(path);
    return img;
}

} // namespace

class TestLiveLayers : public QObject {
    Q_OBJECT
private slots:
    void robotPoseMovesAndRotatesTheSymbol();
    void robotFollowsAnOriginChangeAndShowsHolds();
    void trailKeepsDrawnPointsBoundedAndAccurate();
    void trailCullsToTheExposedRectWhenZoomedIn();
    void coverageOfAKnownLaneIsExact();
    void coverageJoinsPatchesAndEstimatesTheEta();
    void regressionEtaHoldsThroughPickupsAndPauses();
    void coverageDefaultGridAlignsToTheField();
    void detectionHoverTooltipAndClick();
    void detectionOutcomesAndPickups();
    void cameraPanelBatchesSeriesAndFollowsTheRule();
    void cameraPanelDetectionListCentresTheMap();
    void panelsFitADockWithoutClippedText();
};

void TestLiveLayers::robotPoseMovesAndRotatesTheSymbol()
{
    map::MapView view;
    view.setOrigin(kOrigin);
    auto* robot = new RobotLayer(view.frame());
    view.addLayer(robot);
    QVERIFY(!robot->robotItem()->isVisible()); // no pose yet: nothing shown

    const GeoPoint at = geoAtLocal(view.frame(), 10.0, 20.0);
    robot->setPose(at, 90.0, 0.5);
    QVERIFY(robot->robotItem()->isVisible());
    QVERIFY(near(robot->robotItem()->scenePos(), QPointF(10.0, -20.0), 1e-6));
    QCOMPARE(robot->robotItem()->rotation(), 90.0);
    // Accuracy circle: 0.5 m radius around the robot.
    QVERIFY(robot->accuracyItem()->isVisible());
    const QRectF acc = robot->accuracyItem()->mapRectToScene(robot->accuracyItem()->rect());
    QVERIFY(near(acc.center(), QPointF(10.0, -20.0), 1e-6));
    QVERIFY(std::abs(acc.width() - 1.0) < 1e-9);
    // Heading east: the patch is 0.35 m east of the robot, 0.3 m square.
    const QRectF patch = robot->patchItem()->mapRectToScene(robot->patchItem()->rect());
    QVERIFY(near(patch.center(), QPointF(10.35, -20.0), 1e-6));
    QVERIFY(std::abs(patch.width() - 0.3) < 1e-6 && std::abs(patch.height() - 0.3) < 1e-6);
    QVERIFY(near(view.frame().toScene(robot->patchCentre()), QPointF(10.35, -20.0), 1e-4));

    // Heading south-west with a custom camera offset; negative headings wrap.
    robot->setPose(at, -135.0, 0.0, 0.5);
    QCOMPARE(robot->robotItem()->rotation(), 225.0);
    QVERIFY(!robot->accuracyItem()->isVisible()); // no accuracy known
    const QPointF expect(10.0 - 0.5 * std::sin(45.0 * kPi / 180.0), -20.0 + 0.5 * std::cos(45.0 * kPi / 180.0));
    QVERIFY(near(view.frame().toScene(robot->patchCentre()), expect, 1e-4));

    // A fix without a position does not move the robot.
    robot->setPose(GeoPoint{std::nan(""), 0, 0}, 10.0, 1.0);
    QCOMPARE(robot->robotItem()->rotation(), 225.0);
    // Hit tests use the drawn arrow, not the zoom-proof bounding rect (hundreds of metres).
    QVERIFY(robot->robotItem()->contains(QPointF(0, 0)));
    QVERIFY(!robot->robotItem()->contains(QPointF(0, -5.0)));
    robot->clearPose();
    QVERIFY(!robot->robotItem()->isVisible());
}

void TestLiveLayers::robotFollowsAnOriginChangeAndShowsHolds()
{
    map::MapView view;
    view.setOrigin(kOrigin);
    auto* robot = new RobotLayer(view.frame());
    view.addLayer(robot);
    const GeoPoint at = geoAtLocal(view.frame(), -5.0, 3.0);
    robot->setPose(at, 30.0, 0.02);
    view.setOrigin(kFieldOrigin);
    QVERIFY(near(robot->robotItem()->scenePos(), view.frame().toScene(at), 1e-6));
    QVERIFY(!near(robot->robotItem()->scenePos(), QPointF(-5.0, -3.0), 1.0));

    robot->setHold(true, QStringLiteral("geofence"));
    QVERIFY(robot->isHeld());
    QCOMPARE(robot->holdReason(), QStringLiteral("geofence"));
    bool labelShown = false;
    for (QGraphicsItem* child : robot->childItems())
        labelShown = labelShown || (child->isVisible() && (child->flags() & QGraphicsItem::ItemIgnoresTransformations));
    QVERIFY(labelShown);
    robot->setHold(false);
    QVERIFY(!robot->isHeld());
    QVERIFY(robot->holdReason().isEmpty());
}

void TestLiveLayers::trailKeepsDrawnPointsBoundedAndAccurate()
{
    map::MapView view;
    view.setOrigin(kOrigin);
    view.resize(800, 600);
    auto* trail = new TrailLayer(view.frame());
    view.addLayer(trail);

    // A boustrophedon over 60 m x 40 m, lanes 0.3 m apart, 100 000 fixes with +-1 cm noise.
    constexpr int kPoints = 100000;
    const int lanes = static_cast<int>(40.0 / 0.3);
    const double pathLength = lanes * 60.0 + (lanes - 1) * 0.3;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> noise(-0.01, 0.01);
    std::vector<QPointF> raw;
    raw.reserve(kPoints);
    for (int k = 0; k < kPoints; ++k) {
        double s = pathLength * k / (kPoints - 1);
        const int lane = std::min(lanes - 1, static_cast<int>(s / 60.3));
        s -= lane * 60.3;
        double east = s <= 60.0 ? s : 60.0;
        double north = lane * 0.3 + (s > 60.0 ? s - 60.0 : 0.0);
        if (lane % 2 == 1)
            east = 60.0 - east;
        const GeoPoint g = geoAtLocal(view.frame(), east + noise(rng), north + noise(rng));
        const std::size_t before = trail->lod().keptCount(5);
        trail->append(g, k * 0.2);
        // Incremental: one fix adds at most one kept point to a level.
        QVERIFY(trail->lod().keptCount(5) - before <= 1);
        raw.push_back(view.frame().toScene(g));
    }
    QCOMPARE(trail->pointCount(), std::size_t(kPoints));

    view.fitSceneRect(trail->trackBounds(), 10);
    view.grab(); // paints
    const std::size_t wholeField = trail->lastPaintedPoints();
    qInfo("whole field at %.1f px/m: %zu of %d points drawn (level %d, tolerance %.3f m)", view.pixelsPerMetre(), wholeField, kPoints,
          trail->levelForScale(view.pixelsPerMetre()), trail->lod().tolerance(trail->levelForScale(view.pixelsPerMetre())));
    QVERIFY(wholeField > 2 * static_cast<std::size_t>(lanes)); // every lane is there
    // Each lane is about straight at this scale: a few points per lane, not thousands.
    QVERIFY2(wholeField <= 12 * static_cast<std::size_t>(lanes), qPrintable(QString::number(wholeField)));

    // Every fix lies within tolerance * sqrt(2) of the drawn polyline of its level.
    for (int level : {0, 3, trail->levelForScale(view.pixelsPerMetre())}) {
        std::vector<QPointF> kept;
        trail->lod().visit(level, QRectF(-1e6, -1e6, 2e6, 2e6), [&](const QPointF* p, int n) {
            for (int i = 0; i < n; ++i)
                if (kept.empty() || kept.back() != p[i])
                    kept.push_back(p[i]);
        });
        const double tol = trail->lod().tolerance(level) * std::sqrt(2.0) + 1e-9;
        std::size_t k = 0;
        double worst = 0;
        for (const QPointF& p : raw) {
            if (k + 1 < kept.size() && p == kept[k + 1])
                ++k;
            const double d = k + 1 < kept.size() ? segmentDistance(p, kept[k], kept[k + 1]) : std::hypot(p.x() - kept[k].x(), p.y() - kept[k].y());
            worst = std::max(worst, d);
        }
        QCOMPARE(k + 1, kept.size()); // walked the whole kept polyline in order
        QVERIFY2(worst <= tol, qPrintable(QStringLiteral("level %1: %2 m > %3 m").arg(level).arg(worst).arg(tol)));
    }
}

void TestLiveLayers::trailCullsToTheExposedRectWhenZoomedIn()
{
    map::MapView view;
    view.setOrigin(kOrigin);
    view.resize(800, 600);
    auto* trail = new TrailLayer(view.frame());
    view.addLayer(trail);
    // A 2 km straight-ish line with a wiggle every metre: 20 000 fixes.
    for (int k = 0; k < 20000; ++k)
        trail->append(geoAtLocal(view.frame(), k * 0.1, 0.2 * std::sin(k * 0.1 * 2 * kPi)), k * 0.1);
    view.setPixelsPerMetre(map::MapView::kMaxPixelsPerMetre);
    view.centerOn(QPointF(1000.0, 0.0));
    view.grab();
    const std::size_t zoomed = trail->lastPaintedPoints();
    // 4 m of line is visible; chunks of 128 kept points bound what is handed out.
    QVERIFY(zoomed > 0);
    QVERIFY2(zoomed <= 3 * IncrementalPolylineLod::kChunkPoints + 2, qPrintable(QString::number(zoomed)));
    // An origin change recomputes the scene positions from the stored fixes.
    const GeoPoint lastFix = view.frame().toGeo(trail->lod().last());
    view.setOrigin(kOrigin2());
    QVERIFY(near(trail->lod().last(), view.frame().toScene(lastFix), 1e-6));
    QCOMPARE(trail->pointCount(), std::size_t(20000));
    // Appending and clearing: a fix older than the newest restarts the trail.
    trail->append(geoAtLocal(view.frame(), 0, 0), 1.0);
    QCOMPARE(trail->pointCount(), std::size_t(1));
}

void TestLiveLayers::coverageOfAKnownLaneIsExact()
{
    map::MapView view;
    view.setOrigin(kOrigin);
    auto* coverage = new CoverageLayer(view.frame());
    view.addLayer(coverage);
    planning::CoverageGrid grid = makeGrid(20, 10);
    grid.cells[static_cast<std::size_t>(4 * 20 + 5)] = planning::CellState::Blocked;
    grid.cells[static_cast<std::size_t>(4 * 20 + 6)] = planning::CellState::Blocked;
    const LocalFrame field(kFieldOrigin);
    QSignalSpy changed(coverage, &CoverageLayer::coverageChanged);
    coverage->setGrid(grid, field);
    QCOMPARE(coverage->freeCells(), std::size_t(198));
    QCOMPARE(coverage->coveredCells(), std::size_t(0));

    // Drive row j = 4 along the lanes from the centre of cell 2 to the centre of cell 15,
    // a patch every 5 cm (heading = lane direction: 30 deg ccw from east = 60 deg cw from north).
    const double heading_deg = 60.0;
    const Point2 start = grid.toGridFrame(grid.cellCentre(2, 4));
    const Point2 end = grid.toGridFrame(grid.cellCentre(15, 4));
    int steps = 0;
    for (double u = start.x; u <= end.x + 1e-9; u += 0.05, ++steps)
        coverage->sweepPatch(field.toGeo2(grid.toLocal({u, start.y})), heading_deg, steps * 0.1);
    // Cells 2..15 of row 4 minus the blocked 5 and 6: 12 cells, nothing else.
    QCOMPARE(coverage->coveredCells(), std::size_t(12));
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i)
            QCOMPARE(coverage->isCovered(i, j), j == 4 && i >= 2 && i <= 15 && i != 5 && i != 6);
    QCOMPARE(coverage->fraction(), 12.0 / 198.0);
    QVERIFY(std::abs(coverage->remaining_m2() - 186 * 0.09) < 1e-9);
    QVERIFY(!changed.isEmpty());
    const QList<QVariant> last = changed.last();
    QCOMPARE(last.at(0).toDouble(), 12.0 / 198.0);
    QVERIFY(std::abs(last.at(1).toDouble() - 186 * 0.09) < 1e-9);

    QVERIFY(coverageProgressText(12.0 / 198.0, 16.74, -1).contains(QStringLiteral("6.1 %")));
    QVERIFY(coverageProgressText(0.5, 16.74, 200).contains(QStringLiteral("3 min 20 s")));
    QVERIFY(coverageProgressText(0.5, 16.74, -1).contains(QStringLiteral("unknown")));

    // An origin change moves the painted grid with the field.
    const auto gridCentre = [&] {
        return view.frame().toScene(field, grid.toLocal({grid.u0_m + grid.nx * 0.15, grid.v0_m + grid.ny * 0.15}));
    };
    QVERIFY(near(coverage->boundingRect().center(), gridCentre(), 1e-3));
    view.setOrigin(kOrigin2());
    QVERIFY(near(coverage->boundingRect().center(), gridCentre(), 1e-3));
    QCOMPARE(coverage->coveredCells(), std::size_t(12)); // coverage kept

    coverage->resetCoverage();
    QCOMPARE(coverage->coveredCells(), std::size_t(0));
    QCOMPARE(changed.last().at(0).toDouble(), 0.0);
}

void TestLiveLayers::coverageJoinsPatchesAndEstimatesTheEta()
{
    map::MapView view;
    view.setOrigin(kOrigin);
    auto* coverage = new CoverageLayer(view.frame());
    view.addLayer(coverage);
    const planning::CoverageGrid grid = makeGrid(40, 6);
    const LocalFrame field(kFieldOrigin);
    coverage->setGrid(grid, field);
    const double heading_deg = 60.0;
    // Pose updates 0.585 m apart (about twice the patch): the hull joins them, no cell is skipped.
    const Point2 a = grid.toGridFrame(grid.cellCentre(0, 2));
    double t = 0;
    for (int k = 0; k <= 20; ++k, t += 2.0)
        coverage->sweepPatch(field.toGeo2(grid.toLocal({a.x + k * 0.585, a.y})), heading_deg, t);
    for (int i = 0; i < 40; ++i)
        QVERIFY2(coverage->isCovered(i, 2), qPrintable(QString::number(i)));
    QCOMPARE(coverage->coveredCells(), std::size_t(40));
    // 40 cells in ~38 s of robot time, 200 left: ETA ~ 190 s.
    QVERIFY2(std::abs(coverage->eta_s() - 200.0 * (t - 2.0) / 40.0) < 15.0, qPrintable(QString::number(coverage->eta_s())));

    // After breakSweep, patches 2 m apart are not joined: gaps remain.
    coverage->breakSweep();
    const Point2 b = grid.toGridFrame(grid.cellCentre(0, 4));
    for (int k = 0; k < 5; ++k)
        coverage->sweepPatch(field.toGeo2(grid.toLocal({b.x + k * 2.4, b.y})), heading_deg, t + k);
    int row4 = 0;
    for (int i = 0; i < 40; ++i)
        row4 += coverage->isCovered(i, 4) ? 1 : 0;
    QCOMPARE(row4, 5);
}

// The ETA came from the covering rate over the last 60 s of robot time: a 20 s pickup made it
// jump by half (and back a minute later), a pause by as much as the pause lasted.
void TestLiveLayers::regressionEtaHoldsThroughPickupsAndPauses()
{
    map::MapView view;
    view.setOrigin(kOrigin);
    auto* coverage = new CoverageLayer(view.frame());
    view.addLayer(coverage);
    const planning::CoverageGrid grid = makeGrid(40, 6); // 240 free cells
    const LocalFrame field(kFieldOrigin);
    coverage->setGrid(grid, field);
    // One cell a second, as a sweep over its centre.
    auto cover = [&](int k, double t) {
        const Point2 c = grid.cellCentre(k % 40, k / 40);
        coverage->sweepPolygon({{c.x - 0.05, c.y - 0.05}, {c.x + 0.05, c.y - 0.05}, {c.x + 0.05, c.y + 0.05}, {c.x - 0.05, c.y + 0.05}}, t);
    };
    double t = 0;
    int k = 0;
    for (; k < 120; ++k, t += 1.0)
        cover(k, t);
    const double steady = coverage->eta_s();
    QVERIFY2(std::abs(steady - 120.0 * 119.0 / 119.0) < 5.0, qPrintable(QString::number(steady)));

    // A pickup: 20 s of poses over cells already covered. Its share of the covering time (20 of
    // 139 s) goes into the rate, not a third of a minute's window.
    for (int s = 0; s < 20; ++s, t += 1.0)
        cover(k - 1, t);
    const double afterPickup = coverage->eta_s();
    QVERIFY2(afterPickup > steady, qPrintable(QString::number(afterPickup)));
    QVERIFY2(afterPickup < 1.25 * steady, qPrintable(QStringLiteral("%1 against %2").arg(afterPickup).arg(steady)));
    QVERIFY2(std::abs(afterPickup - 120.0 * (t - 1.0) / 120.0) < 5.0, qPrintable(QString::number(afterPickup)));

    // Found in an audit: "ETA 1 s" stayed under a mission that was done.
    QVERIFY(coverageProgressText(0.998, 0.1, kMissionDoneEta).endsWith(QStringLiteral("mission done")));
    QVERIFY(!coverageProgressText(0.998, 0.1, kMissionDoneEta).contains(QStringLiteral("ETA")));
    // A 5-minute pause (the station breaks the sweep): the rate after it is the rate before it.
    coverage->breakSweep();
    t += 300.0;
    cover(k++, t);
    const double afterPause = coverage->eta_s();
    QVERIFY2(std::abs(afterPause - afterPickup) < 0.05 * afterPickup, qPrintable(QStringLiteral("%1 against %2").arg(afterPause).arg(afterPickup)));
    // A pause the station did not see (no break, poses stopped): counted as 5 s at most.
    t += 300.0;
    cover(k++, t);
    QVERIFY2(std::abs(coverage->eta_s() - afterPause) < 0.1 * afterPause, qPrintable(QString::number(coverage->eta_s())));
}

void TestLiveLayers::coverageDefaultGridAlignsToTheField()
{
    map::MapView view;
    view.setOrigin(kOrigin);
    auto* coverage = new CoverageLayer(view.frame());
    view.addLayer(coverage);
    // A 3 m x 3 m square turned by 20 degrees: the default grid follows its edges exactly.
    const double a = 20.0 * kPi / 180.0;
    const Point2 o{5.0, 7.0};
    const Point2 ex{3 * std::cos(a), 3 * std::sin(a)};
    const Point2 ey{-3 * std::sin(a), 3 * std::cos(a)};
    PolygonSet region{PolygonWithHoles{Ring{o, o + ex, o + ex + ey, o + ey}, {}}};
    coverage->setFieldGrid(region, LocalFrame(kFieldOrigin));
    QCOMPARE(coverage->freeCells(), std::size_t(100));
    QVERIFY(std::abs(coverage->remaining_m2() - 9.0) < 1e-9);

    bool threw = false;
    try {
        coverage->setFieldGrid(PolygonSet{}, LocalFrame(kFieldOrigin));
    } catch (const parkbot::Error& e) {
        threw = QString::fromStdString(e.what()).contains(QStringLiteral("coverage layer"));
    }
    QVERIFY(threw);
    QCOMPARE(coverage->freeCells(), std::size_t(100)); // the old grid stays
    planning::CoverageGrid broken = makeGrid(4, 4);
    broken.cells.pop_back();
    threw = false;
    try {
        coverage->setGrid(broken, LocalFrame(kFieldOrigin));
    } catch (const parkbot::Error& e) {
        threw = QString::fromStdString(e.what()).contains(QStringLiteral("15 cell states"));
    }
    QVERIFY(threw);
    QCOMPARE(coverage->freeCells(), std::size_t(100));
}

void TestLiveLayers::detectionHoverTooltipAndClick()
{
    map::MapView view;
    view.setOrigin(kOrigin);
    view.resize(600, 400);
    auto* detections = new DetectionLayer(view.frame());
    view.addLayer(detections);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));

    const GeoPoint at = geoAtLocal(view.frame(), 3.0, 4.0);
    const QImage thumb = realThumbnail();
    QVERIFY(!thumb.isNull());
    detections->addDetection(7, 12.5, at, 0.93, thumb);
    view.setPixelsPerMetre(40.0);
    view.centreOnGeo(at);
    const QPoint pos = view.mapFromScene(view.frame().toScene(at));

    QSignalSpy hovered(detections, &DetectionLayer::detectionHovered);
    QSignalSpy ended(detections, &DetectionLayer::hoverEnded);
    QSignalSpy clicked(detections, &DetectionLayer::detectionClicked);
    QTest::mouseMove(view.viewport(), pos + QPoint(150, 80));
    QTest::mouseMove(view.viewport(), pos + QPoint(3, -2));
    QTRY_COMPARE(hovered.count(), 1);
    QCOMPARE(hovered.first().at(0).toUInt(), 7u);

    QHelpEvent help(QEvent::ToolTip, pos, view.viewport()->mapToGlobal(pos));
    QApplication::sendEvent(view.viewport(), &help);
    QTRY_VERIFY(QToolTip::isVisible());
    QVERIFY(QToolTip::text().contains(QStringLiteral("p(trash) 0.93")));
    QVERIFY(QToolTip::text().contains(QStringLiteral("data:image/png;base64,")));
    QVERIFY(QToolTip::text().contains(outcomeText(DetectionOutcome::Pending)));
    QToolTip::hideText();

    QTest::mouseMove(view.viewport(), pos + QPoint(200, 100));
    QTRY_COMPARE(ended.count(), 1);

    QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, pos);
    QCOMPARE(clicked.count(), 1);
    QCOMPARE(clicked.first().at(0).toUInt(), 7u);
    // A click beside the marker, or a drag starting on it (a pan), is not a click on it.
    QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, pos + QPoint(60, 0));
    QTest::mousePress(view.viewport(), Qt::LeftButton, {}, pos);
    QTest::mouseMove(view.viewport(), pos + QPoint(40, 0));
    QTest::mouseRelease(view.viewport(), Qt::LeftButton, {}, pos + QPoint(40, 0));
    QCOMPARE(clicked.count(), 1);
}

void TestLiveLayers::detectionOutcomesAndPickups()
{
    map::MapView view;
    view.setOrigin(kOrigin);
    auto* detections = new DetectionLayer(view.frame());
    view.addLayer(detections);
    const GeoPoint at = geoAtLocal(view.frame(), 1.0, 1.0);
    detections->addDetection(1, 1.0, at, 0.97);
    QCOMPARE(detections->outcome(1), DetectionOutcome::Pending);
    QVERIFY(detections->setOutcome(1, DetectionOutcome::False));
    QCOMPARE(detections->outcome(1), DetectionOutcome::False);
    QVERIFY(!detections->setOutcome(42, DetectionOutcome::Picked)); // unknown id: nothing made up
    QCOMPARE(detections->count(), 1);
    QVERIFY(detections->toolTipHtml(1).contains(QStringLiteral("no thumbnail")));

    // A pickup result sets the outcome and puts its own marker where the cycle ended.
    const GeoPoint pickedAt = geoAtLocal(view.frame(), 1.2, 1.1);
    detections->addPickupResult(1, 5.0, pickedAt, true);
    QCOMPARE(detections->outcome(1), DetectionOutcome::Picked);
    QVERIFY(detections->pickupItem(1));
    QVERIFY(near(detections->pickupItem(1)->scenePos(), view.frame().toScene(pickedAt), 1e-6));
    // A result whose detection message was lost still shows up, as missed.
    detections->addPickupResult(9, 6.0, geoAtLocal(view.frame(), 4.0, 1.0), false);
    QCOMPARE(detections->count(), 2);
    QCOMPARE(detections->outcome(9), DetectionOutcome::Missed);
    QVERIFY(detections->toolTipHtml(9).contains(QStringLiteral("unknown")));
    QCOMPARE(outcomeFromPickupResult(2), DetectionOutcome::Missed); // aborted
    QCOMPARE(outcomeFromPickupResult(0), DetectionOutcome::Picked);

    // Markers follow an origin change.
    view.setOrigin(kFieldOrigin);
    QVERIFY(near(detections->markerItem(1)->scenePos(), view.frame().toScene(at), 1e-6));
    detections->clear();
    QCOMPARE(detections->count(), 0);
}

void TestLiveLayers::cameraPanelBatchesSeriesAndFollowsTheRule()
{
    CameraPanel panel;
    panel.resize(360, 700);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    perception::TrashDecisionRule reference;
    std::vector<double> expectedTriggers;
    std::vector<perception::FrameDecision> decisions;

    // 40 s at 20 frames/s: grass with noise, and three stretches of litter.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int frames = 800;
    double t = 0;
    for (int k = 0; k < frames; ++k) {
        t = 100.0 + k * 0.05;
        const bool litter = (k >= 150 && k < 190) || (k >= 420 && k < 432) || (k >= 700 && k < 708);
        const double p = litter ? 0.6 + 0.4 * u(rng) : 0.45 * u(rng) + (u(rng) < 0.05 ? 0.5 : 0.0);
        panel.addFrameVerdict(t, p);
        const perception::FrameDecision d = reference.addFrame(t, p);
        if (d.trigger)
            expectedTriggers.push_back(t);
        decisions.push_back(d);
        if (k == 0)
            QCOMPARE(panel.frameSeries()->count(), 0); // nothing drawn per frame: batched
    }
    QCOMPARE(panel.frameCount(), std::size_t(frames));
    QCOMPARE(panel.triggerTimes(), expectedTriggers);
    QVERIFY(expectedTriggers.size() >= 2); // the 40-frame and 12-frame stretches fire
    QCOMPARE(panel.latestDecision().movingAverage, decisions.back().movingAverage);

    // The timer replaces the series in one batch within a flush interval or two.
    int inWindow = 0, triggersInWindow = 0;
    for (int k = 0; k < frames; ++k)
        inWindow += 100.0 + k * 0.05 >= t - panel.window_s() ? 1 : 0;
    for (double tt : expectedTriggers)
        triggersInWindow += tt >= t - panel.window_s() ? 1 : 0;
    QTRY_COMPARE_WITH_TIMEOUT(panel.frameSeries()->count(), inWindow, 1000);
    QCOMPARE(panel.movingAverageSeries()->count(), inWindow);
    QCOMPARE(panel.triggerSeries()->count(), triggersInWindow);
    QCOMPARE(panel.timeAxis()->max(), t);
    QCOMPARE(panel.timeAxis()->min(), t - panel.window_s());
    // The moving-average series carries the rule's values, frame by frame.
    const QList<QPointF> ma = panel.movingAverageSeries()->points();
    for (int i = 0; i < ma.size(); ++i)
        QCOMPARE(ma[i].y(), decisions[static_cast<std::size_t>(frames - inWindow + i)].movingAverage);
    // Threshold lines at 0.5 and 0.9, labelled.
    bool have05 = false, have09 = false;
    for (QAbstractSeries* s : panel.frameSeries()->chart()->series()) {
        auto* line = qobject_cast<QLineSeries*>(s);
        if (!line || line->count() != 2)
            continue;
        have05 = have05 || (line->at(0).y() == 0.5 && line->at(1).y() == 0.5);
        have09 = have09 || (line->at(0).y() == 0.9 && line->at(1).y() == 0.9);
    }
    QVERIFY(have05 && have09);
    int labels = 0;
    for (QGraphicsItem* item : panel.frameSeries()->chart()->childItems())
        if (auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item))
            labels += text->text().contains(QStringLiteral("0.5")) || text->text().contains(QStringLiteral("0.9")) ? 1 : 0;
    QCOMPARE(labels, 2);

    // The thumbnail's caption carries its time and the p of that frame.
    panel.setThumbnail(realThumbnail(), 100.0 + 160 * 0.05);
    QVERIFY(panel.captionText().contains(QStringLiteral("108.0")));
    QVERIFY(panel.captionText().contains(QStringLiteral("TRASH")));
    // Time jumping back (a replay seek) restarts the chart and the rule.
    panel.addFrameVerdict(50.0, 0.1);
    QCOMPARE(panel.frameCount(), std::size_t(1));
    QVERIFY(panel.triggerTimes().empty());
}

void TestLiveLayers::cameraPanelDetectionListCentresTheMap()
{
    CameraPanel panel;
    panel.resize(360, 700);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.addDetection(3, 12.0, GeoPoint{48.1, 11.5, 500}, 0.95);
    panel.addDetection(4, 20.0, GeoPoint{48.2, 11.6, 501}, 0.92);
    panel.setDetectionOutcome(4, DetectionOutcome::Missed);
    QCOMPARE(panel.detectionCount(), 2);
    QTreeWidget* list = panel.detectionList();
    QCOMPARE(list->topLevelItem(1)->text(2), outcomeText(DetectionOutcome::Missed));
    QCOMPARE(list->topLevelItem(1)->text(1), QStringLiteral("0.92"));

    QSignalSpy centre(&panel, &CameraPanel::centreRequested);
    QSignalSpy selected(&panel, &CameraPanel::detectionSelected);
    const QRect r = list->visualItemRect(list->topLevelItem(1));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, r.center());
    QCOMPARE(centre.count(), 1);
    const auto p = centre.first().at(0).value<GeoPoint>();
    QCOMPARE(p.lat_deg, 48.2);
    QCOMPARE(p.lon_deg, 11.6);
    QCOMPARE(selected.first().at(0).toUInt(), 4u);
    // Keyboard: Enter on the current item does the same.
    list->setFocus();
    list->setCurrentItem(list->topLevelItem(0));
    QTest::keyClick(list, Qt::Key_Return);
    QCOMPARE(centre.count(), 2);
    QCOMPARE(centre.last().at(0).value<GeoPoint>().lat_deg, 48.1);
    // A marker clicked on the map selects its row without asking to centre again.
    panel.selectDetection(4);
    QCOMPARE(list->currentItem(), list->topLevelItem(1));
    QCOMPARE(centre.count(), 2);
}

void TestLiveLayers::panelsFitADockWithoutClippedText()
{
    // A dock on a 1366 x 768 screen: about 340 px wide beside the map.
    for (int which = 0; which < 2; ++which) {
        std::unique_ptr<QWidget> w;
        if (which == 0) {
            auto* cam = new CameraPanel;
            cam->addFrameVerdict(1234.5, 0.97);
            cam->setThumbnail(realThumbnail(), 1234.5);
            cam->addDetection(1, 1234.5, GeoPoint{48.1, 11.5, 0}, 0.97);
            cam->flushSeries();
            w.reset(cam);
        } else {
            auto* msg = new MessagesPanel;
            msg->addRobotStatusText(1, QStringLiteral("Geofence breach, holding"));
            w.reset(msg);
        }
        QVERIFY2(w->minimumSizeHint().width() <= 340, qPrintable(QString::number(w->minimumSizeHint().width())));
        w->resize(340, 650);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        QTest::qWait(20);
        for (QLabel* label : w->findChildren<QLabel*>()) {
            if (!label->isVisible() || label->text().isEmpty())
                continue;
            if (label->wordWrap())
                QVERIFY2(label->heightForWidth(label->width()) <= label->height(), qPrintable(label->text()));
            else
                QVERIFY2(label->sizeHint().width() <= label->width(), qPrintable(label->text()));
        }
    }
}

QTEST_MAIN(TestLiveLayers)
#include "test_live_layers.moc"
