// The map's backgrounds, each against real parts: an MBTiles file written here with SQLite and
// real PNG/JPEG tiles, drawn on a MapView and checked pixel by pixel at known geographic
// positions (TMS row flip, tile orientation, fallback to a lower zoom); georeferenced images
// with world files in WGS84 and UTM (PNG and TIFF), with the operator's offset and the
// pyramid levels; the XYZ fetcher against a real HTTP server on 127.0.0.1 (disk cache hit on
// a second run, retried failures, 404, concurrency limit, cancel, User-Agent); and the
// simulator's world image lining up with the world it was rendered from.
#include "test_station_backgrounds.hpp"

#include "background_checks.hpp"
#include "mbtiles_fixture.hpp"
#include "process_run.hpp"
#include "test_data.hpp"
#include "tile_colours.hpp"
#include "tile_http_server.hpp"

#include "parkbot/comms/tiles/tile_url_template.hpp"
#include "parkbot/comms/tiles/xyz_tile_fetcher.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/records/mbtiles_reader.hpp"
#include "parkbot/sim/world_image.hpp"
#include "parkbot/ui/map/background_factory.hpp"
#include "parkbot/ui/map/geo_image_layer.hpp"
#include "parkbot/ui/map/grid_background_layer.hpp"
#include "parkbot/ui/map/image_offset_widget.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/map/mbtiles_tile_source.hpp"
#include "parkbot/ui/map/tile_layer.hpp"
#include "parkbot/ui/map/world_file.hpp"

#include <GeographicLib/UTMUPS.hpp>

#include <QFile>
#include <opencv2/core.hpp>
#include <QDoubleSpinBox>
#include <QImageWriter>
#include <QPushButton>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QThread>
#include <QTest>

#include <cmath>
#include <functional>
#include <optional>

using namespace parkbot;
using namespace parkbot::ui::map;

using namespace parkbot::test;

void TestStationBackgrounds::initTestCase()
{
    QVERIFY(dir_.isValid());
    mbtilesPath_ = dir_.filePath(QStringLiteral("park.mbtiles"));
    // Zooms 15..17 around the origin; one z17 tile is left out (the fallback test).
    QList<test::FixtureTile> tiles;
    for (const auto& [z, r] : {std::pair{15, 1}, std::pair{16, 2}, std::pair{17, 3}}) {
        const TileBlock b = blockAround(kOrigin, z, r);
        for (int y = b.y0; y <= b.y1; ++y)
            for (int x = b.x0; x <= b.x1; ++x)
                if (!(z == 17 && x == b.x0 + 5 && y == b.y0 + 3))
                    tiles.append({z, x, y});
    }
    const QString err = test::writeMbtiles(mbtilesPath_,
                                           {{"name", "Test park"},
                                            {"format", "png"},
                                            {"bounds", "11.55,48.12,11.60,48.15"},
                                            {"minzoom", "15"},
                                            {"maxzoom", "17"},
                                            {"attribution", "Test tiles (CC0)"}},
                                           tiles);
    QVERIFY2(err.isEmpty(), qPrintable(err));
}

void TestStationBackgrounds::mbtilesReaderReadsMetadataAndFlipsRows()
{
    records::MbtilesReader reader(mbtilesPath_.toStdString());
    const auto& m = reader.metadata();
    QCOMPARE(QString::fromStdString(m.name), QStringLiteral("Test park"));
    QCOMPARE(QString::fromStdString(m.format), QStringLiteral("png"));
    QCOMPARE(m.minZoom, 15);
    QCOMPARE(m.maxZoom, 17);
    QCOMPARE(QString::fromStdString(m.attribution), QStringLiteral("Test tiles (CC0)"));
    QVERIFY(m.bounds_deg.has_value());
    QCOMPARE((*m.bounds_deg)[0], 11.55);
    QCOMPARE((*m.bounds_deg)[3], 48.15);

    const TileBlock b = blockAround(kOrigin, 17, 3);
    const int x = b.x0 + 1, y = b.y0 + 2;
    const auto bytes = reader.tileXyz(17, x, y);
    QVERIFY(!bytes.empty());
    QVERIFY(bytes == reader.tileTms(17, x, (1 << 17) - 1 - y)); // stored under the TMS row
    QImage img;
    QVERIFY(img.loadFromData(bytes.data(), static_cast<int>(bytes.size())));
    QCOMPARE(img.pixelColor(10, 10), QColor(12 * 17, x & 0xff, y & 0xff));
    QCOMPARE(img.pixelColor(10, 200), QColor(12 * 17 + 6, x & 0xff, y & 0xff));
    // The XYZ row itself is not a stored TMS row here: asking without the flip finds nothing.
    QVERIFY(reader.tileTms(17, x, y).empty());
    QVERIFY(reader.tileXyz(17, b.x1 + 5, y).empty());
    QVERIFY(reader.tileXyz(17, -1, y).empty());
}

void TestStationBackgrounds::mbtilesTilesShowWhereTheyBelongOnTheMap()
{
    MapView view;
    showView(view);
    QString error, attribution;
    auto layer = makeBackgroundLayer(mbtilesPath_, &error, &attribution);
    QVERIFY2(layer, qPrintable(error));
    QCOMPARE(layer->id(), QStringLiteral("background"));
    QCOMPARE(attribution, QStringLiteral("Test tiles (CC0)"));
    auto* tiles = qobject_cast<TileLayer*>(layer.get());
    QVERIFY(tiles);
    view.addLayer(layer.release());
    view.setAttribution(attribution);

    for (int z : {15, 16, 17}) {
        view.setPixelsPerMetre(scaleForZoom(z));
        view.centreOnGeo(kOrigin);
        QCOMPARE(tiles->zoomFor(view.pixelsPerMetre()), z);
        QTRY_VERIFY_WITH_TIMEOUT(tiles->pendingRequestCount() == 0 && tiles->isCached(tiles->tilesFor(
                                     view.mapToScene(view.viewport()->rect()).boundingRect(), view.pixelsPerMetre())[0]),
                                 5000);
        const QImage shot = view.grab().toImage();
        int checked = 0;
        QString first;
        const int bad = mismatches(
            shot, samplePoints(view), [&](QPoint p) { return expectedTileColour(view.geoAt(p), z); }, 2, &checked, &first);
        QVERIFY2(checked > 100, qPrintable(QString::number(checked)));
        QVERIFY2(bad == 0, qPrintable(QStringLiteral("zoom %1: %2 of %3 wrong, first %4").arg(z).arg(bad).arg(checked).arg(first)));
    }
    // Beyond maxzoom the z17 tiles are enlarged.
    view.setPixelsPerMetre(scaleForZoom(17) * 6);
    QCOMPARE(tiles->zoomFor(view.pixelsPerMetre()), 17);
    QTRY_VERIFY_WITH_TIMEOUT(tiles->pendingRequestCount() == 0, 5000);
    const QImage shot = view.grab().toImage();
    int checked = 0;
    QString first;
    QCOMPARE(mismatches(shot, samplePoints(view), [&](QPoint p) { return expectedTileColour(view.geoAt(p), 17); }, 2,
                        &checked, &first),
             0);
    QVERIFY(checked > 100);
    QVERIFY(tiles->cachedTileCount() <= TileLayer::kDefaultCacheTiles);
}

void TestStationBackgrounds::missingTileShowsTheLowerZoomEnlarged()
{
    MapView view;
    showView(view);
    QString error;
    auto owned = makeBackgroundLayer(mbtilesPath_, &error);
    QVERIFY2(owned, qPrintable(error));
    auto* tiles = qobject_cast<TileLayer*>(owned.get());
    view.addLayer(owned.release());
    const TileBlock b = blockAround(kOrigin, 17, 3);
    const TileId gap{17, b.x0 + 5, b.y0 + 3};
    QSignalSpy failed(tiles, &TileLayer::tileFailed);
    // First the z16 tiles, so the parent is cached, then the z17 view over the gap.
    view.setPixelsPerMetre(scaleForZoom(16));
    view.centreOnGeo(tileCorner(17, gap.x + 0.5, gap.y + 0.5));
    QTRY_VERIFY_WITH_TIMEOUT(tiles->pendingRequestCount() == 0 && tiles->cachedTileCount() > 0, 5000);
    view.setPixelsPerMetre(scaleForZoom(17));
    view.centreOnGeo(tileCorner(17, gap.x + 0.5, gap.y + 0.5));
    QTRY_VERIFY_WITH_TIMEOUT(failed.count() >= 1, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(tiles->pendingRequestCount() == 0, 5000);
    QStringList failures;
    for (const auto& args : failed)
        failures << args.at(1).toString();
    QVERIFY2(failed.count() == 1 && failed.first().at(0).value<TileId>() == gap, qPrintable(failures.join(QLatin1String("; "))));
    QVERIFY2(failures.first().contains(QLatin1String("has no tile 17/")), qPrintable(failures.first()));
    const QImage shot = view.grab().toImage();
    int checked = 0;
    QString first;
    const int bad = mismatches(
        shot, samplePoints(view),
        [&](QPoint p) -> std::optional<QColor> {
            const GeoPoint g = view.geoAt(p);
            double fx = 0, fy = 0;
            tileCoordinates(g, 17, fx, fy);
            const bool inGap = static_cast<int>(std::floor(fx)) == gap.x && static_cast<int>(std::floor(fy)) == gap.y;
            return expectedTileColour(g, inGap ? 16 : 17); // the parent's quarter, enlarged
        },
        2, &checked, &first);
    QVERIFY(checked > 100);
    QVERIFY2(bad == 0, qPrintable(QStringLiteral("%1 of %2 wrong, first %3").arg(bad).arg(checked).arg(first)));
}

void TestStationBackgrounds::jpegTilesAreDecoded()
{
    const QString path = dir_.filePath(QStringLiteral("jpeg.mbtiles"));
    const TileBlock b = blockAround(kOrigin, 16, 0);
    const QString err = test::writeMbtiles(path, {{"name", "jpeg"}, {"format", "jpg"}}, {{16, b.x0, b.y0, "JPG"}});
    QVERIFY2(err.isEmpty(), qPrintable(err));
    QString error;
    auto source = MbtilesTileSource::open(path, &error);
    QVERIFY2(source, qPrintable(error));
    QCOMPARE(QString::fromStdString(source->metadata().format), QStringLiteral("jpg"));
    // No minzoom/maxzoom rows: taken from the tiles.
    QCOMPARE(source->minZoom(), 16);
    QCOMPARE(source->maxZoom(), 16);
    QSignalSpy ready(source.get(), &TileSource::tileReady);
    source->request(TileId{16, b.x0, b.y0});
    QTRY_COMPARE_WITH_TIMEOUT(ready.count(), 1, 5000);
    const QImage img = ready.first().at(1).value<QImage>();
    const QColor c = img.pixelColor(30, 30), want(12 * 16, b.x0 & 0xff, b.y0 & 0xff);
    QVERIFY2(std::abs(c.red() - want.red()) < 10 && std::abs(c.green() - want.green()) < 10
                 && std::abs(c.blue() - want.blue()) < 10,
             qPrintable(c.name() + QLatin1String(" vs ") + want.name()));
    // A cancelled request is not served.
    source->cancel(TileId{16, b.x0, b.y0});
    source->request(TileId{16, b.x0, b.y0});
    source->cancel(TileId{16, b.x0, b.y0});
    QTest::qWait(200);
    QCOMPARE(ready.count(), 1);
}

// Regression: a cancel that came after the worker thread had already read the tile still let it
// through (jpegTilesAreDecoded failed once under the full suite's load: 2 tiles served, not 1).
// Made certain here: the GUI thread sleeps, without handling events, while the worker reads.
void TestStationBackgrounds::tileCancelledAfterTheWorkerReadItIsNotServed()
{
    const QString path = dir_.filePath(QStringLiteral("cancel.mbtiles"));
    const TileBlock b = blockAround(kOrigin, 16, 0);
    const QString err = test::writeMbtiles(path, {{"name", "cancel"}, {"format", "png"}}, {{16, b.x0, b.y0, "PNG"}});
    QVERIFY2(err.isEmpty(), qPrintable(err));
    QString error;
    auto source = MbtilesTileSource::open(path, &error);
    QVERIFY2(source, qPrintable(error));
    QSignalSpy ready(source.get(), &TileSource::tileReady);
    const TileId tile{16, b.x0, b.y0};
    source->request(tile);
    QThread::msleep(300); // the worker reads and decodes it; its delivery waits in our event queue
    source->cancel(tile);
    QTest::qWait(200);
    QCOMPARE(ready.count(), 0);
    // Asked for again, it is served once.
    source->request(tile);
    QTRY_COMPARE_WITH_TIMEOUT(ready.count(), 1, 5000);
    QTest::qWait(200);
    QCOMPARE(ready.count(), 1);
}

void TestStationBackgrounds::nonMbtilesFilesGiveClearErrors()
{
    const QString text = dir_.filePath(QStringLiteral("notes.mbtiles"));
    QVERIFY(writeText(text, QStringLiteral("these are my notes, not a tile set\n").repeated(20)));
    QString error;
    QVERIFY(!makeBackgroundLayer(text, &error));
    QVERIFY2(error.contains(text) && error.contains(QLatin1String("not an MBTiles file")), qPrintable(error));

    const QString db = dir_.filePath(QStringLiteral("trials.mbtiles"));
    QCOMPARE(test::writeNonMbtilesDatabase(db), QString());
    QVERIFY(!makeBackgroundLayer(db, &error));
    QVERIFY2(error.contains(db) && error.contains(QLatin1String("no 'metadata' table")), qPrintable(error));

    const QString none = dir_.filePath(QStringLiteral("absent.mbtiles"));
    QVERIFY(!makeBackgroundLayer(none, &error));
    QVERIFY2(error.contains(none) && error.contains(QLatin1String("no such file")), qPrintable(error));

    const QString vector = dir_.filePath(QStringLiteral("vector.mbtiles"));
    QCOMPARE(test::writeMbtiles(vector, {{"name", "v"}, {"format", "pbf"}}, {}), QString());
    QVERIFY(!makeBackgroundLayer(vector, &error));
    QVERIFY2(error.contains(QLatin1String("vector tiles")), qPrintable(error));
    // The reader itself throws parkbot::Error.
    QVERIFY_THROWS_EXCEPTION(Error, records::MbtilesReader(text.toStdString()));
}

void TestStationBackgrounds::worldFileParserNamesTheLine()
{
    const WorldFile w = parseWorldFile(QStringLiteral("0.5\n0\n0\n-0.5\n 690000.25 \n5334000.75\n\n"), QStringLiteral("a.pgw"));
    QCOMPARE(w.a, 0.5);
    QCOMPARE(w.e, -0.5);
    QCOMPARE(w.c, 690000.25);
    QCOMPARE(w.f, 5334000.75);
    const auto message = [](const QString& text) {
        try {
            parseWorldFile(text, QStringLiteral("ortho.tfw"));
        } catch (const Error& e) {
            return QString::fromUtf8(e.what());
        }
        return QString();
    };
    QString m = message(QStringLiteral("0.5\n0\nzero\n-0.5\n1\n2\n"));
    QVERIFY2(m.contains(QLatin1String("ortho.tfw line 3")) && m.contains(QLatin1String("'zero'")), qPrintable(m));
    m = message(QStringLiteral("0.5\n0\n0\n-0.5\n"));
    QVERIFY2(m.contains(QLatin1String("ends after 4 numbers")) && m.contains(QLatin1String("C (x")), qPrintable(m));
    m = message(QStringLiteral("1\n2\n3\n4\n5\n6\n7\n"));
    QVERIFY2(m.contains(QLatin1String("line 7")), qPrintable(m));
    m = message(QStringLiteral("0\n0\n0\n0\n1\n2\n"));
    QVERIFY2(m.contains(QLatin1String("degenerate")), qPrintable(m));
}

void TestStationBackgrounds::crsTextIsUnderstood()
{
    QString error;
    auto c = ImageCrs::parse(QStringLiteral("EPSG:32632"), &error);
    QVERIFY(c && c->kind == ImageCrs::Kind::Utm && c->zone == 32 && c->north);
    c = ImageCrs::parse(QStringLiteral("32733"), &error);
    QVERIFY(c && c->zone == 33 && !c->north);
    QCOMPARE(c->epsg(), QStringLiteral("EPSG:32733"));
    c = ImageCrs::parse(QStringLiteral("UTM 32N"), &error);
    QVERIFY(c && c->zone == 32 && c->north);
    c = ImageCrs::parse(QStringLiteral("utm zone 5s"), &error);
    QVERIFY(c && c->zone == 5 && !c->north);
    c = ImageCrs::parse(QStringLiteral("EPSG:4326"), &error);
    QVERIFY(c && c->kind == ImageCrs::Kind::Wgs84);
    QVERIFY(!ImageCrs::parse(QStringLiteral("EPSG:3857"), &error));
    QVERIFY2(error.contains(QLatin1String("EPSG:3857")), qPrintable(error));
    QVERIFY(!ImageCrs::parse(QStringLiteral("UTM 61N"), &error));
}

void TestStationBackgrounds::wgs84ImageLinesUpAndTheOffsetMovesIt()
{
    // 1200 x 800 px at 5 cm: 60 m x 40 m, upper-left corner 30 m west and 20 m north of the
    // origin, in WGS84 degrees.
    const int w = 1200, h = 800, cell = 50;
    const double px_m = 0.05;
    const LocalFrame frame(kOrigin);
    const GeoPoint c0 = frame.toGeo2({-30 + px_m / 2, 20 - px_m / 2});
    const GeoPoint cx = frame.toGeo2({-30 + px_m / 2 + 1000 * px_m, 20 - px_m / 2});
    const GeoPoint cy = frame.toGeo2({-30 + px_m / 2, 20 - px_m / 2 - 1000 * px_m});
    const WorldFile wf{(cx.lon_deg - c0.lon_deg) / 1000, (cx.lat_deg - c0.lat_deg) / 1000, (cy.lon_deg - c0.lon_deg) / 1000,
                       (cy.lat_deg - c0.lat_deg) / 1000, c0.lon_deg, c0.lat_deg};
    const QString png = dir_.filePath(QStringLiteral("ortho84.png"));
    QVERIFY(checkerImage(w, h, cell).save(png));
    QVERIFY(writeText(dir_.filePath(QStringLiteral("ortho84.pgw")),
                      QStringLiteral("%1\n%2\n%3\n%4\n%5\n%6\n")
                          .arg(wf.a, 0, 'g', 17)
                          .arg(wf.d, 0, 'g', 17)
                          .arg(wf.b, 0, 'g', 17)
                          .arg(wf.e, 0, 'g', 17)
                          .arg(wf.c, 0, 'g', 17)
                          .arg(wf.f, 0, 'g', 17)));
    QString error;
    auto owned = makeBackgroundLayer(png, &error); // CRS guessed: the numbers are degrees
    QVERIFY2(owned, qPrintable(error));
    auto* layer = qobject_cast<GeoImageLayer*>(owned.get());
    QVERIFY(layer);
    QCOMPARE(layer->georeference().crs().kind, ImageCrs::Kind::Wgs84);
    QCOMPARE(layer->levelCount(), 3); // 1200, 600, 300 px wide
    QVERIFY(std::abs(layer->groundResolution_m() - px_m) < 1e-4);
    MapView view;
    showView(view);
    view.addLayer(owned.release());
    // The world file names pixel centres: the image's outer corners lie half a pixel beyond.
    for (const auto& [pixel, local] : {std::pair{QPointF(0, 0), QPointF(-30, 20)}, std::pair{QPointF(w, h), QPointF(30, -20)}}) {
        const QPointF scene = layer->sceneOfPixel(pixel.x(), pixel.y());
        QVERIFY2(std::hypot(scene.x() - local.x(), scene.y() + local.y()) < 0.002,
                 qPrintable(QStringLiteral("corner (%1,%2) at scene (%3,%4)").arg(pixel.x()).arg(pixel.y()).arg(scene.x()).arg(scene.y())));
    }

    // Image pixel (edge coordinates) of a WGS84 point: the world file inverted.
    const auto imagePixel = [&](GeoPoint g) {
        const double det = wf.a * wf.e - wf.b * wf.d;
        const double dx = g.lon_deg - wf.c, dy = g.lat_deg - wf.f;
        return QPointF((wf.e * dx - wf.b * dy) / det + 0.5, (-wf.d * dx + wf.a * dy) / det + 0.5);
    };
    const auto check = [&](double ppm, QPointF offsetScene, int level, const char* what) {
        view.setPixelsPerMetre(ppm);
        view.centreOnGeo(kOrigin);
        QCOMPARE(layer->levelFor(ppm), level);
        const QImage shot = view.grab().toImage();
        const double margin = 1.5 * (1 << level) + 1.0 / (ppm * px_m); // image px blended at an edge
        int checked = 0;
        QString first;
        const int bad = mismatches(
            shot, samplePoints(view),
            [&](QPoint p) -> std::optional<QColor> {
                const QPointF ip = imagePixel(view.frame().toGeo(view.mapToScene(p) - offsetScene));
                const double uc = std::fmod(ip.x(), cell), ur = std::fmod(ip.y(), cell);
                if (ip.x() < 0 || ip.y() < 0 || ip.x() >= w || ip.y() >= h || uc < margin || uc > cell - margin
                    || ur < margin || ur > cell - margin)
                    return std::nullopt;
                return checkerColour(static_cast<int>(ip.x()), static_cast<int>(ip.y()), cell);
            },
            3, &checked, &first);
        QVERIFY2(checked > (level == 0 ? 40 : 8), qPrintable(QStringLiteral("%1: %2 checked").arg(what).arg(checked)));
        QVERIFY2(bad == 0, qPrintable(QStringLiteral("%1: %2 of %3 wrong, first %4").arg(what).arg(bad).arg(checked).arg(first)));
    };
    check(20.0, {}, 0, "full size");
    check(4.0, {}, 2, "quarter-size level");
    // The operator shifts it 2.5 m east and 1.5 m south: what was there is now there.
    QSignalSpy moved(layer, &GeoImageLayer::offsetChanged);
    layer->setOffset_m(2.5, -1.5);
    QCOMPARE(moved.count(), 1);
    QCOMPARE(layer->offsetEast_m(), 2.5);
    QCOMPARE(layer->offsetNorth_m(), -1.5);
    check(20.0, QPointF(2.5, 1.5), 0, "offset");
    // The spec text carries the offset too.
    auto fromSpec = makeBackgroundLayer(png + QStringLiteral("#offset=2.5,-1.5"), &error);
    QVERIFY2(fromSpec, qPrintable(error));
    QCOMPARE(static_cast<GeoImageLayer*>(fromSpec.get())->offsetEast_m(), 2.5);
}


void TestStationBackgrounds::utmImageLinesUp()
{
    const QString jpg = dir_.filePath(QStringLiteral("orthoutm.png"));
    const QPointF ul = writeUtmImage(jpg, dir_.filePath(QStringLiteral("orthoutm.pgw")), "PNG");
    QString error;
    // Metres without a zone: a clear request for one.
    QVERIFY(!makeBackgroundLayer(jpg, &error));
    QVERIFY2(error.contains(QLatin1String("UTM zone")) && error.contains(QLatin1String("orthoutm.pgw")), qPrintable(error));
    auto owned = makeBackgroundLayer(jpg + QStringLiteral("#crs=EPSG:32632"), &error);
    QVERIFY2(owned, qPrintable(error));
    auto* layer = static_cast<GeoImageLayer*>(owned.get());
    QCOMPARE(layer->georeference().crs().zone, 32);
    MapView view;
    showView(view);
    view.addLayer(owned.release());
    checkUtmImage(view, ul, 20.0);
    checkUtmImage(view, ul, 6.0);
    // The hemisphere matters: the same numbers south of the equator are in the South Atlantic.
    auto south = makeBackgroundLayer(jpg + QStringLiteral("#crs=EPSG:32732"), &error);
    QVERIFY2(south, qPrintable(error));
    QVERIFY(static_cast<GeoImageLayer*>(south.get())->georeference().toGeo(0, 0).lat_deg < -40);
}

void TestStationBackgrounds::tiffImageWithTfwLinesUp()
{
    QVERIFY2(QImageWriter::supportedImageFormats().contains("tiff"),
             "Qt has no TIFF plugin: install qt6-image-formats-plugins (scripts/bootstrap does)");
    const QString tif = dir_.filePath(QStringLiteral("ortho.tif"));
    const QPointF ul = writeUtmImage(tif, dir_.filePath(QStringLiteral("ortho.tfw")), "TIFF");
    QString error;
    auto owned = makeBackgroundLayer(tif + QStringLiteral("#crs=UTM 32N"), &error);
    QVERIFY2(owned, qPrintable(error));
    MapView view;
    showView(view);
    view.addLayer(owned.release());
    checkUtmImage(view, ul, 12.0);
}

void TestStationBackgrounds::offsetWidgetMovesTheImage()
{
    const QString png = dir_.filePath(QStringLiteral("nudge.png"));
    QVERIFY(checkerImage(40, 40, 10).save(png));
    QVERIFY(writeText(dir_.filePath(QStringLiteral("nudge.pgw")), QStringLiteral("1e-6\n0\n0\n-1e-6\n11.575\n48.137\n")));
    QString error;
    auto owned = makeBackgroundLayer(png, &error);
    QVERIFY2(owned, qPrintable(error));
    auto* layer = static_cast<GeoImageLayer*>(owned.get());
    MapView view;
    showView(view);
    view.addLayer(owned.release());
    const QPointF before = layer->sceneOutline().first();
    ImageOffsetWidget widget(layer);
    widget.show();
    QVERIFY(QTest::qWaitForWindowExposed(&widget));
    // Arrow up: one 5 cm step east.
    widget.eastBox()->setFocus();
    QTest::keyClick(widget.eastBox(), Qt::Key_Up);
    QCOMPARE(layer->offsetEast_m(), 0.05);
    // Typed value, applied on Enter.
    widget.northBox()->setFocus();
    widget.northBox()->selectAll();
    QTest::keyClicks(widget.northBox(), QStringLiteral("-1.5"));
    QCOMPARE(layer->offsetNorth_m(), 0.0);
    QTest::keyClick(widget.northBox(), Qt::Key_Return);
    QCOMPARE(layer->offsetNorth_m(), -1.5);
    const QPointF after = layer->sceneOutline().first();
    QVERIFY(std::abs(after.x() - before.x() - 0.05) < 1e-9 && std::abs(after.y() - before.y() - 1.5) < 1e-9);
    // The layer set from elsewhere (the settings): the boxes follow.
    layer->setOffset_m(3.0, 4.0);
    QCOMPARE(widget.eastBox()->value(), 3.0);
    QCOMPARE(widget.northBox()->value(), 4.0);
    QTest::mouseClick(widget.findChild<QPushButton*>(QStringLiteral("imageOffsetReset")), Qt::LeftButton);
    QCOMPARE(layer->offsetEast_m(), 0.0);
    QCOMPARE(widget.northBox()->value(), 0.0);
}

void TestStationBackgrounds::imageErrorsAreClear()
{
    QString error;
    const QString lone = dir_.filePath(QStringLiteral("lonely.png"));
    QVERIFY(checkerImage(20, 20, 5).save(lone));
    QVERIFY(!makeBackgroundLayer(lone, &error));
    QVERIFY2(error.contains(lone) && error.contains(QLatin1String("no world file")), qPrintable(error));

    const QString bad = dir_.filePath(QStringLiteral("badworld.png"));
    QVERIFY(checkerImage(20, 20, 5).save(bad));
    QVERIFY(writeText(dir_.filePath(QStringLiteral("badworld.pgw")), QStringLiteral("0.1\n0\n0\n-0.1\n11.5\n")));
    QVERIFY(!makeBackgroundLayer(bad, &error));
    QVERIFY2(error.contains(QLatin1String("badworld.pgw line")), qPrintable(error));

    const QString broken = dir_.filePath(QStringLiteral("broken.png"));
    QVERIFY(writeText(broken, QStringLiteral("not a png")));
    QVERIFY(writeText(dir_.filePath(QStringLiteral("broken.pgw")), QStringLiteral("1e-6\n0\n0\n-1e-6\n11.5\n48.1\n")));
    QVERIFY(!makeBackgroundLayer(broken, &error));
    QVERIFY2(error.contains(broken) && error.contains(QLatin1String("cannot read")), qPrintable(error));

    QVERIFY(!makeBackgroundLayer(dir_.filePath(QStringLiteral("nothing.png")), &error));
    QVERIFY2(error.contains(QLatin1String("no such file")), qPrintable(error));
    const QString good = dir_.filePath(QStringLiteral("crsimg.png"));
    QVERIFY(checkerImage(20, 20, 5).save(good));
    QVERIFY(writeText(dir_.filePath(QStringLiteral("crsimg.pgw")), QStringLiteral("0.1\n0\n0\n-0.1\n690000\n5334000\n")));
    QVERIFY(!makeBackgroundLayer(good + QStringLiteral("#crs=EPSG:9999"), &error));
    QVERIFY2(error.contains(QLatin1String("EPSG:9999")), qPrintable(error));
}

QTEST_MAIN(TestStationBackgrounds)
