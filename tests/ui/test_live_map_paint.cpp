// What the map paints of a live run, offscreen on a real MapView: a grab shows the robot, its
// trail and the covered cells, and a pose repaints only around the robot, with no stale pixel.
#include "live_map_support.hpp"

#include "parkbot/geo/local_frame.hpp"
#include "parkbot/ui/livemap/coverage_layer.hpp"
#include "parkbot/ui/livemap/robot_layer.hpp"
#include "parkbot/ui/livemap/trail_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"

#include <QApplication>
#include <QPaintEvent>
#include <QScreen>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace parkbot;
using namespace parkbot::ui;
using namespace parkbot::ui::livemap;
using namespace parkbot::test::livemap;

namespace {

/// A map view with the live layers over a hand-made coverage grid of nx x ny cells.
struct LiveMap {
    LiveMap(int widthPx, int heightPx, int nx, int ny)
        : grid(makeGrid(nx, ny))
    {
        view.setOrigin(kOrigin);
        view.resize(widthPx, heightPx);
        coverage = new CoverageLayer(view.frame());
        trail = new TrailLayer(view.frame());
        robot = new RobotLayer(view.frame());
        view.addLayer(coverage);
        view.addLayer(trail);
        view.addLayer(robot);
        coverage->setGrid(grid, field);
    }
    map::MapView view;
    LocalFrame field{kOrigin};
    planning::CoverageGrid grid;
    CoverageLayer* coverage = nullptr;
    TrailLayer* trail = nullptr;
    RobotLayer* robot = nullptr;
};

/// Records the region of every paint event its widget receives.
class PaintRegionSpy : public QObject {
public:
    explicit PaintRegionSpy(QWidget* w) { w->installEventFilter(this); }
    bool eventFilter(QObject* o, QEvent* e) override
    {
        if (e->type() == QEvent::Paint)
            regions.push_back(static_cast<QPaintEvent*>(e)->region());
        return QObject::eventFilter(o, e);
    }
    std::vector<QRegion> regions;
};

/// Pixels of the region's rects, summed.
long regionArea(const QRegion& r)
{
    long a = 0;
    for (const QRect& rect : r)
        a += long(rect.width()) * rect.height();
    return a;
}

} // namespace

class TestLiveMapPaint : public QObject {
    Q_OBJECT
private slots:
    void grabShowsRobotTrailAndCoverage();
    void aPoseUpdateRepaintsOnlyAroundTheRobot();
};

void TestLiveMapPaint::grabShowsRobotTrailAndCoverage()
{
    LiveMap live(400, 300, 40, 20);
    map::MapView& view = live.view;
    CoverageLayer* coverage = live.coverage;
    TrailLayer* trail = live.trail;
    RobotLayer* robot = live.robot;
    const LocalFrame& field = live.field;
    const planning::CoverageGrid& grid = live.grid;
    for (int i = 0; i < 40; ++i)
        coverage->sweepPatch(field.toGeo2(grid.cellCentre(i, 10)), 60.0, i);
    for (int k = 0; k <= 20; ++k)
        trail->append(geoAtLocal(view.frame(), -6.0 + k * 0.3, -3.0), k);
    const GeoPoint at = geoAtLocal(view.frame(), 0.0, 0.0);
    robot->setPose(at, 45.0, 0.3);
    view.setPixelsPerMetre(20.0);
    view.centreOnGeo(at);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QImage img = view.grab().toImage();
    QVERIFY(!img.isNull());
    const QPoint c = view.mapFromScene(view.frame().toScene(at));
    const qreal dpr = img.devicePixelRatio();
    auto pixel = [&](QPoint p) { return img.pixel(static_cast<int>(p.x() * dpr), static_cast<int>(p.y() * dpr)); };
    int robotPixels = 0;
    for (int dy = -12; dy <= 12; ++dy)
        for (int dx = -12; dx <= 12; ++dx)
            robotPixels += drawn(pixel(c + QPoint(dx, dy))) ? 1 : 0;
    QVERIFY2(robotPixels > 150, qPrintable(QString::number(robotPixels)));
    // The body is dark blue at its centre-ish (the arrow's middle).
    const QRgb body = pixel(c + QPoint(2, -2));
    QVERIFY2(qBlue(body) > qRed(body) + 40, qPrintable(QColor(body).name()));
    // Trail (north of nothing else): dark line at its middle; coverage cells green.
    const QPoint tp = view.mapFromScene(view.frame().toScene(geoAtLocal(view.frame(), -4.5, -3.0)));
    QVERIFY(drawn(pixel(tp)));
    const QPoint cp = view.mapFromScene(view.frame().toScene(field.toGeo2(grid.cellCentre(30, 10))));
    const QRgb cov = pixel(cp);
    QVERIFY2(qGreen(cov) > qRed(cov) + 30 && qGreen(cov) > qBlue(cov) + 30, qPrintable(QColor(cov).name()));
    // Far from everything: the plain background.
    QVERIFY(!drawn(pixel(QPoint(10, 10))));
}

// Regression: the map repainted its whole viewport at every pose (FullViewportUpdate, and the
// robot's and trail's bounding rects were sized for the widest zoom, hundreds of metres), which
// under X11 at 1920 x 1080 blocked the GUI thread 8-10 ms ten times a second. A pose, a trail
// fix and a coverage sweep now repaint the few pixels around the robot, and what is painted
// there stays right: the picture after many small updates equals a fresh full paint.
void TestLiveMapPaint::aPoseUpdateRepaintsOnlyAroundTheRobot()
{
    LiveMap live(800, 600, 60, 40);
    live.view.setPixelsPerMetre(40.0);
    live.view.centreOnGeo(geoAtLocal(live.view.frame(), 0.0, 0.0));
    live.view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&live.view));
    const long viewportArea = long(live.view.viewport()->width()) * live.view.viewport()->height();

    // The robot drives east at 0.5 m/s, 10 poses a second, sweeping and leaving a trail.
    PaintRegionSpy spy(live.view.viewport());
    auto step = [&](int k) {
        const double east = -4.0 + k * 0.05;
        const GeoPoint at = geoAtLocal(live.view.frame(), east, 0.5);
        live.robot->setPose(at, 90.0, 0.02);
        live.trail->append(at, k * 0.1);
        live.coverage->sweepPatch(live.robot->patchCentre(), 90.0, k * 0.1);
    };
    for (int k = 0; k < 20; ++k)
        step(k); // warm-up: the first fix gives the trail its bounding rect (a whole repaint)
    QTest::qWait(50);
    spy.regions.clear();
    long largest = 0;
    for (int k = 20; k < 120; ++k) {
        step(k);
        QCoreApplication::processEvents(); // one paint per pose, as on a live link
        for (const QRegion& r : spy.regions)
            largest = std::max(largest, regionArea(r));
        spy.regions.clear();
    }
    QVERIFY2(largest > 0, "the map was never repainted");
    // The robot symbol (34 px at least, plus its patch and accuracy circle) and the trail's
    // tail: a few percent of the viewport, not all of it.
    QVERIFY2(largest < viewportArea / 10, qPrintable(QStringLiteral("largest repaint %1 of %2 px").arg(largest).arg(viewportArea)));

    // No stale pixels, layer by layer (together, the patch's repaint would hide a layer that
    // repaints too little): what the window shows after many small repaints (read back from its
    // backing store: the offscreen platform's grabWindow) equals a fresh full paint. A few
    // isolated pixels may differ: the rotated coverage tiles' edge pixels are rasterised a little
    // differently under a smaller clip (6 of 480 000 when this was written); a trail piece or
    // cells left unpainted are hundreds.
    for (int layer = 0; layer < 3; ++layer) {
        LiveMap one(800, 600, 60, 40);
        one.view.setPixelsPerMetre(40.0);
        one.view.centreOnGeo(geoAtLocal(one.view.frame(), 0.0, 0.0));
        one.view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&one.view));
        for (int k = 0; k < 150; ++k) {
            // A zig-zag with turns (a straight line would hide a tail left unrepainted).
            const double east = -4.0 + k * 0.05, north = 0.5 + 0.6 * std::sin(k * 0.2);
            const GeoPoint at = geoAtLocal(one.view.frame(), east, north);
            const double heading = 90.0 - 30.0 * std::cos(k * 0.2);
            if (layer == 0)
                one.robot->setPose(at, heading, 0.05);
            else if (layer == 1)
                one.trail->append(at, k * 0.1);
            else
                one.coverage->sweepPatch(at, heading, k * 0.1);
            QCoreApplication::processEvents();
        }
        QTest::qWait(50);
        QWidget* vp = one.view.viewport();
        const QPoint origin = vp->mapTo(&one.view, QPoint(0, 0));
        const QImage shown = one.view.screen()->grabWindow(one.view.winId(), origin.x(), origin.y(), vp->width(), vp->height()).toImage();
        const QImage fresh = vp->grab().toImage().convertToFormat(shown.format());
        QCOMPARE(shown.size(), fresh.size());
        long differing = 0;
        for (int y = 0; y < shown.height(); ++y)
            for (int x = 0; x < shown.width(); ++x)
                if (shown.pixel(x, y) != fresh.pixel(x, y)) { ++differing; if (differing < 50) qInfo("DIFF %d %d %s %s", x, y, qPrintable(QColor(shown.pixel(x, y)).name()), qPrintable(QColor(fresh.pixel(x, y)).name())); }
        QVERIFY2(differing <= 20, qPrintable(QStringLiteral("layer %1: %2 pixels differ from a full repaint").arg(layer).arg(differing)));
    }
}

QTEST_MAIN(TestLiveMapPaint)
#include "test_live_map_paint.moc"
