// The map view: frame round trips, tile arithmetic, zoom under the cursor, panning, limits,
// tools getting the mouse first, the layer list.
#include "parkbot/ui/map/grid_background_layer.hpp"
#include "parkbot/ui/map/layer_list_widget.hpp"
#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/map/map_tool.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/map/tile_math.hpp"

#include <QPainter>
#include <QSignalSpy>
#include <QTest>

#include <cmath>

using namespace parkbot;
using namespace parkbot::ui::map;

namespace {

const GeoPoint kOrigin{48.137, 11.575, 520.0}; // a park in Munich

/// Records what it was given and takes left presses.
class RecordingTool : public MapTool {
public:
    int presses = 0, moves = 0, releases = 0, doubleClicks = 0;
    QPointF lastScene;
    bool mousePress(const MapMouseEvent& e) override
    {
        ++presses;
        lastScene = e.scenePos;
        return e.button == Qt::LeftButton;
    }
    bool mouseMove(const MapMouseEvent& e) override
    {
        ++moves;
        lastScene = e.scenePos;
        return true;
    }
    bool mouseRelease(const MapMouseEvent&) override
    {
        ++releases;
        return true;
    }
    bool mouseDoubleClick(const MapMouseEvent&) override
    {
        ++doubleClicks;
        return true;
    }
};

/// A static layer as the station's field, clearance, cells and path layers are: painted from
/// Qt's device cache, counting how often it really paints.
class CountingCachedLayer : public MapLayer {
public:
    CountingCachedLayer(const QString& id, qreal z)
        : MapLayer(id, id, z)
    {
        setCacheMode(QGraphicsItem::DeviceCoordinateCache);
    }
    QRectF boundingRect() const override { return {-500, -500, 1000, 1000}; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override
    {
        ++paints;
        painter->setPen(QPen(Qt::darkGreen, 0));
        painter->drawEllipse(QPointF(0, 0), 100 + zValue(), 100 + zValue());
    }
    int paints = 0;
};

/// Something that moves and asks for a repaint, as the robot does.
class MovingLayer : public MapLayer {
public:
    MovingLayer()
        : MapLayer(QStringLiteral("moving"), QStringLiteral("moving"), 400)
    {
    }
    QRectF boundingRect() const override { return {-1, -1, 2, 2}; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override { painter->drawRect(boundingRect()); }
};

} // namespace

class TestStationMap : public QObject {
    Q_OBJECT
private slots:
    void cachedLayersAreNotRepaintedWhenSomethingElseMoves();
    void frameRoundTripsAndNorthIsUp();
    void frameConvertsBetweenOrigins();
    void tileArithmeticMatchesKnownTiles();
    void zoomKeepsThePointUnderTheCursor();
    void zoomIsClampedToTheLimits();
    void leftDragPansWithoutATool();
    void toolGetsTheMouseFirst();
    void scaleBarUsesNiceLengths();
    void gridSpacingFollowsZoom();
    void layerListTogglesLayers();
    void originChangeReprojectsLayers();
};

void TestStationMap::frameRoundTripsAndNorthIsUp()
{
    MapFrame f(kOrigin);
    const GeoPoint north{kOrigin.lat_deg + 0.001, kOrigin.lon_deg, kOrigin.height_m};
    const QPointF s = f.toScene(north);
    QVERIFY(std::abs(s.x()) < 1e-6);
    QVERIFY(s.y() < -100.0); // north is up: negative scene y
    const GeoPoint back = f.toGeo(s);
    QVERIFY(std::abs(back.lat_deg - north.lat_deg) < 1e-10);
    QVERIFY(std::abs(back.lon_deg - north.lon_deg) < 1e-10);
    const GeoPoint east{kOrigin.lat_deg, kOrigin.lon_deg + 0.001, kOrigin.height_m};
    QVERIFY(f.toScene(east).x() > 70.0);
}

void TestStationMap::frameConvertsBetweenOrigins()
{
    MapFrame f(kOrigin);
    LocalFrame other(GeoPoint{kOrigin.lat_deg + 0.002, kOrigin.lon_deg - 0.003, kOrigin.height_m});
    const Point2 p{12.5, -7.25};
    const QPointF s = f.toScene(other, p);
    const Point2 back = f.toLocal(other, s);
    QVERIFY(std::abs(back.x - p.x) < 1e-6 && std::abs(back.y - p.y) < 1e-6);
    LocalFrame same(kOrigin);
    QCOMPARE(f.toScene(same, p), QPointF(12.5, 7.25));
}

void TestStationMap::tileArithmeticMatchesKnownTiles()
{
    // Quadrants at zoom 1: NW (0,0), NE (1,0), SW (0,1), SE (1,1); the centre corner is (0, 0).
    double x = 0, y = 0;
    tileCoordinates(GeoPoint{45.0, 90.0, 0}, 1, x, y);
    QCOMPARE(int(x), 1);
    QCOMPARE(int(y), 0);
    tileCoordinates(GeoPoint{-45.0, -90.0, 0}, 1, x, y);
    QCOMPARE(int(x), 0);
    QCOMPARE(int(y), 1);
    const GeoPoint mid = tileCorner(1, 1, 1);
    QVERIFY(std::abs(mid.lat_deg) < 1e-12 && std::abs(mid.lon_deg) < 1e-12);
    QVERIFY(std::abs(tileCorner(0, 0, 0).lat_deg - kMaxMercatorLat_deg) < 1e-9);
    // Munich Marienplatz (48.1374 N, 11.5755 E): tile 17/69750/45487 (worked out by hand from
    // the EPSG:3857 formulas: x = (lon + 180) / 360 * 2^17, y = (1 - asinh(tan lat) / pi) / 2 * 2^17).
    tileCoordinates(GeoPoint{48.1374, 11.5755, 0}, 17, x, y);
    QCOMPARE(int(std::floor(x)), 69750);
    QCOMPARE(int(std::floor(y)), 45487);
    const GeoPoint c = tileCorner(17, 69750, 45487);
    QVERIFY(c.lat_deg > 48.1374 && c.lon_deg < 11.5755);
    double cx = 0, cy = 0;
    tileCoordinates(c, 17, cx, cy);
    QVERIFY(std::abs(cx - 69750) < 1e-6 && std::abs(cy - 45487) < 1e-6);
    QCOMPARE(tmsRow(17, 45487), (1 << 17) - 1 - 45487);
    QCOMPARE(tmsRow(0, 0), 0);
    // 156543 m/px at zoom 0 on the equator.
    QVERIFY(std::abs(tileMetresPerPixel(0, 0.0) - 156543.03) < 0.1);
    // At ~0.6 m/px native (zoom 18 at 48 deg) a view of 1 px/m needs zoom <= 18.
    const int z = zoomForScale(1.0, 48.0, 0, 22);
    QVERIFY(1.0 / tileMetresPerPixel(z, 48.0) >= 0.5);
    QVERIFY(1.0 / tileMetresPerPixel(z - 1, 48.0) < 0.5);
}

void TestStationMap::zoomKeepsThePointUnderTheCursor()
{
    MapView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setPixelsPerMetre(2.0);
    const QPoint cursor(600, 150);
    const QPointF before = view.sceneAt(cursor);
    QSignalSpy changed(&view, &MapView::viewChanged);
    view.zoomAt(3.0, cursor);
    QVERIFY(changed.count() >= 1);
    QVERIFY(std::abs(view.pixelsPerMetre() - 6.0) < 1e-9);
    const QPointF after = view.sceneAt(cursor);
    QVERIFY2(QLineF(before, after).length() < 1.5 / view.pixelsPerMetre(), "point under the cursor moved");
    // The wheel zooms in the same way, anchored where it turns.
    QWheelEvent wheel(QPointF(cursor), view.viewport()->mapToGlobal(QPointF(cursor)), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(view.viewport(), &wheel);
    QVERIFY(view.pixelsPerMetre() > 6.0);
    const double moved = QLineF(before, view.sceneAt(cursor)).length();
    QVERIFY2(moved < 1.5 / view.pixelsPerMetre(), qPrintable(QString::number(moved)));
}

void TestStationMap::zoomIsClampedToTheLimits()
{
    MapView view;
    view.resize(400, 300);
    view.setPixelsPerMetre(1e6);
    QCOMPARE(view.pixelsPerMetre(), MapView::kMaxPixelsPerMetre);
    // The closest zoom shows a 0.3 m cell at least 40 px wide.
    QVERIFY(0.3 * view.pixelsPerMetre() >= 40.0);
    view.setPixelsPerMetre(1e-6);
    QCOMPARE(view.pixelsPerMetre(), MapView::kMinPixelsPerMetre);
    // 1:20 000 on a 96 dpi screen is 1 px = 5.29 m: the farthest zoom shows at least that.
    QVERIFY(1.0 / view.pixelsPerMetre() >= 5.29);
}

void TestStationMap::leftDragPansWithoutATool()
{
    MapView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setPixelsPerMetre(10.0);
    view.centerOn(0, 0);
    const QPointF centreBefore = view.sceneAt(view.viewport()->rect().center());
    QTest::mousePress(view.viewport(), Qt::LeftButton, {}, QPoint(400, 300));
    QTest::mouseMove(view.viewport(), QPoint(300, 250));
    QTest::mouseRelease(view.viewport(), Qt::LeftButton, {}, QPoint(300, 250));
    const QPointF centreAfter = view.sceneAt(view.viewport()->rect().center());
    // Dragged 100 px left and 50 px up at 10 px/m: the map moved with the hand.
    QVERIFY2(std::abs((centreAfter.x() - centreBefore.x()) - 10.0) < 0.2, qPrintable(QString::number(centreAfter.x() - centreBefore.x())));
    QVERIFY(std::abs((centreAfter.y() - centreBefore.y()) - 5.0) < 0.2);
}

void TestStationMap::toolGetsTheMouseFirst()
{
    MapView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setPixelsPerMetre(10.0);
    RecordingTool tool;
    QSignalSpy toolChanged(&view, &MapView::toolChanged);
    view.setTool(&tool);
    QCOMPARE(toolChanged.count(), 1);
    QCOMPARE(tool.view(), &view);
    const QPointF centre = view.sceneAt(view.viewport()->rect().center());
    QTest::mousePress(view.viewport(), Qt::LeftButton, {}, QPoint(400, 300));
    QTest::mouseMove(view.viewport(), QPoint(300, 250));
    QTest::mouseRelease(view.viewport(), Qt::LeftButton, {}, QPoint(300, 250));
    QCOMPARE(tool.presses, 1);
    QVERIFY(tool.moves >= 1);
    QCOMPARE(tool.releases, 1);
    QCOMPARE(view.sceneAt(view.viewport()->rect().center()), centre); // no pan: the tool took it
    QVERIFY(QLineF(tool.lastScene, view.sceneAt(QPoint(300, 250))).length() < 1e-6);
    // A middle drag still pans.
    QTest::mousePress(view.viewport(), Qt::MiddleButton, {}, QPoint(400, 300));
    QTest::mouseMove(view.viewport(), QPoint(350, 300));
    QTest::mouseRelease(view.viewport(), Qt::MiddleButton, {}, QPoint(350, 300));
    QVERIFY(view.sceneAt(view.viewport()->rect().center()).x() > centre.x() + 4.0);
    view.setTool(nullptr);
    QCOMPARE(tool.view(), nullptr);
}

void TestStationMap::scaleBarUsesNiceLengths()
{
    QCOMPARE(MapView::niceLength_m(7.3), 5.0);
    QCOMPARE(MapView::niceLength_m(19.0), 10.0);
    QCOMPARE(MapView::niceLength_m(0.27), 0.2);
    QCOMPARE(MapView::niceLength_m(2500.0), 2000.0);
    MapView view;
    view.resize(800, 600);
    view.setPixelsPerMetre(3.0);
    int px = 0;
    const double len = view.scaleBarLength_m(&px);
    QCOMPARE(len, 50.0);
    QCOMPARE(px, 150);
}

void TestStationMap::gridSpacingFollowsZoom()
{
    QCOMPARE(GridBackgroundLayer::spacingFor(1.0), 100.0);
    QCOMPARE(GridBackgroundLayer::spacingFor(10.0), 10.0);
    QCOMPARE(GridBackgroundLayer::spacingFor(100.0), 1.0);
    QCOMPARE(GridBackgroundLayer::spacingFor(150.0), 0.5);
}

void TestStationMap::layerListTogglesLayers()
{
    MapView view;
    auto* grid = new GridBackgroundLayer;
    auto* top = new MapLayer(QStringLiteral("path"), QStringLiteral("Path"), z::kPath);
    view.addLayer(top);
    view.addLayer(grid);
    QCOMPARE(view.layers().first(), grid); // sorted by z
    LayerListWidget list(&view);
    QCOMPARE(list.count(), 2);
    QCOMPARE(list.item(0)->text(), QStringLiteral("Path")); // top layer first
    list.item(0)->setCheckState(Qt::Unchecked);
    QVERIFY(!top->isVisible());
    QCOMPARE(list.hiddenLayerIds(), QStringList{QStringLiteral("path")});
    list.setHiddenLayerIds({QStringLiteral("grid")});
    QVERIFY(top->isVisible());
    QVERIFY(!grid->isVisible());
    QCOMPARE(list.item(1)->checkState(), Qt::Unchecked);
}

void TestStationMap::originChangeReprojectsLayers()
{
    struct GeoDot : MapLayer {
        GeoDot()
            : MapLayer(QStringLiteral("dot"), QStringLiteral("Dot"), z::kRobot)
        {
        }
        void reproject(const MapFrame& f) override { scene = f.toScene(kOrigin); }
        QPointF scene;
    };
    MapView view;
    view.resize(400, 300);
    auto* dot = new GeoDot;
    view.addLayer(dot);
    QSignalSpy origin(&view, &MapView::originChanged);
    view.setOrigin(kOrigin);
    QCOMPARE(origin.count(), 1);
    QVERIFY(QLineF(dot->scene, QPointF(0, 0)).length() < 1e-6);
    view.centreOnGeo(kOrigin);
    const GeoPoint c = view.centreGeo();
    QVERIFY(geodesicDistance_m(c, kOrigin) < 1.0);
}

// Regression: four device-cached layers over a 1300 x 850 px map need about 18 MB of
// QPixmapCache, over Qt's 10 MB default, so each repaint evicted one cache to fill another and
// every frame repainted all of them (under X11 at 1920 x 1080: 18-36 ms of GUI thread, ten
// times a second while a run streamed). MapView keeps the cache large enough for its layers.
void TestStationMap::cachedLayersAreNotRepaintedWhenSomethingElseMoves()
{
    MapView view;
    view.setOrigin(kOrigin);
    view.resize(1600, 1000);
    std::vector<CountingCachedLayer*> cached;
    for (int i = 0; i < 5; ++i) {
        cached.push_back(new CountingCachedLayer(QStringLiteral("cached%1").arg(i), 100 + i));
        view.addLayer(cached.back());
    }
    auto* moving = new MovingLayer;
    view.addLayer(moving);
    view.setPixelsPerMetre(2.0); // every cached layer covers the whole viewport
    view.centerOn(0, 0);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTest::qWait(20);
    for (const CountingCachedLayer* l : cached)
        QVERIFY(l->paints >= 1);
    std::vector<int> before;
    for (const CountingCachedLayer* l : cached)
        before.push_back(l->paints);
    for (int k = 0; k < 10; ++k) {
        moving->setPos(k * 3.0, 0);
        view.viewport()->repaint(); // a whole frame, as a full-viewport update would
    }
    for (std::size_t i = 0; i < cached.size(); ++i)
        QVERIFY2(cached[i]->paints == before[i],
                 qPrintable(QStringLiteral("layer %1 painted %2 more times").arg(i).arg(cached[i]->paints - before[i])));
}

QTEST_MAIN(TestStationMap)
#include "test_station_map.moc"
