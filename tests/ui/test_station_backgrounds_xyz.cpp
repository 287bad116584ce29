// The background tests, part 2: XYZ tiles over a real local HTTP server, the factory's
// specs, and the simulator's world image (see test_station_backgrounds.cpp).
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
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/map/mbtiles_tile_source.hpp"
#include "parkbot/ui/map/tile_layer.hpp"
#include "parkbot/ui/map/world_file.hpp"

#include <GeographicLib/UTMUPS.hpp>

#include <QDir>
#include <QFile>
#include <opencv2/core.hpp>
#include <QImageWriter>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <functional>
#include <optional>

using namespace parkbot;
using namespace parkbot::ui::map;

using namespace parkbot::test;
void TestStationBackgrounds::urlTemplatesExpand()
{
    using comms::tiles::TileUrlTemplate;
    QString error;
    auto t = TileUrlTemplate::parse(QStringLiteral("https://{s}.tile.example.org/{z}/{x}/{y}.png"), &error);
    QVERIFY2(t, qPrintable(error));
    // {s} from (x + y) mod 3: one tile always comes from the same host.
    QCOMPARE(t->url(17, 69730, 45000).toString(), QStringLiteral("https://b.tile.example.org/17/69730/45000.png"));
    QCOMPARE(t->url(17, 69731, 45000).toString(), QStringLiteral("https://c.tile.example.org/17/69731/45000.png"));
    QCOMPARE(t->url(17, 69732, 45000).toString(), QStringLiteral("https://a.tile.example.org/17/69732/45000.png"));
    t = TileUrlTemplate::parse(QStringLiteral("http://tms.example.org/{z}/{x}/{-y}.jpg?key=1"), &error);
    QVERIFY2(t, qPrintable(error));
    QCOMPARE(t->url(3, 2, 1).toString(), QStringLiteral("http://tms.example.org/3/2/6.jpg?key=1"));
    t = TileUrlTemplate::parse(QStringLiteral("https://{s:xyz}.example.org/{z}/{x}/{y}"), &error);
    QCOMPARE(t->url(1, 1, 1).host(), QStringLiteral("z.example.org"));
    QVERIFY(!TileUrlTemplate::parse(QStringLiteral("https://example.org/{z}/{x}.png"), &error));
    QVERIFY2(error.contains(QLatin1String("{y}")), qPrintable(error));
    QVERIFY(!TileUrlTemplate::parse(QStringLiteral("ftp://example.org/{z}/{x}/{y}.png"), &error));
    QVERIFY2(error.contains(QLatin1String("scheme")), qPrintable(error));
}

void TestStationBackgrounds::fetcherRetriesCachesAndSendsUserAgent()
{
    using comms::tiles::XyzTileFetcher;
    test::TileHttpServer server;
    QVERIFY(server.start());
    server.failFirst.insert(QStringLiteral("/17/100/200.png"), 1);
    server.alwaysFail.insert(QStringLiteral("/17/100/202.png"));
    server.missing.insert(QStringLiteral("/17/100/203.png"));
    QTemporaryDir cache;
    comms::tiles::XyzFetcherOptions options;
    options.cacheFolder = cache.path();
    options.firstRetryDelay_ms = 40;
    options.maxRetries = 2;
    {
        XyzTileFetcher fetcher(server.urlTemplate(), options);
        QSignalSpy fetched(&fetcher, &XyzTileFetcher::tileFetched);
        QSignalSpy failed(&fetcher, &XyzTileFetcher::tileFailed);
        QSignalSpy retrying(&fetcher, &XyzTileFetcher::tileRetrying);
        fetcher.request(17, 100, 200);
        fetcher.request(17, 100, 201);
        fetcher.request(17, 100, 202);
        fetcher.request(17, 100, 203);
        QTRY_VERIFY_WITH_TIMEOUT(fetched.count() == 2 && failed.count() == 2, 10000);
        for (const auto& args : fetched) {
            QCOMPARE(args.at(4).toBool(), false); // from the server
            QImage img;
            QVERIFY(img.loadFromData(args.at(3).toByteArray()));
            QCOMPARE(img.pixelColor(5, 5), QColor(12 * 17, 100, args.at(2).toInt()));
        }
        // 200: failed once (503), retried after the delay and served: two requests.
        QCOMPARE(server.requests(QStringLiteral("/17/100/200.png")), 2);
        QCOMPARE(server.requests(QStringLiteral("/17/100/201.png")), 1);
        // 202: three tries (first + 2 retries), then given up with the reason.
        QCOMPARE(server.requests(QStringLiteral("/17/100/202.png")), 3);
        // 203: 404 means no such tile: not retried.
        QCOMPARE(server.requests(QStringLiteral("/17/100/203.png")), 1);
        QString reason202, reason203;
        for (const auto& args : failed)
            (args.at(2).toInt() == 202 ? reason202 : reason203) = args.at(3).toString();
        QVERIFY2(reason202.contains(QLatin1String("HTTP 500")) && reason202.contains(QLatin1String("after 3 tries")),
                 qPrintable(reason202));
        QVERIFY2(reason203.contains(QLatin1String("404")), qPrintable(reason203));
        QCOMPARE(retrying.count(), 1 + 2);
        QVERIFY2(server.lastUserAgent().startsWith(QLatin1String("Parkbot")), qPrintable(server.lastUserAgent()));
        QVERIFY(QFile::exists(cache.filePath(QStringLiteral("17/100/200.tile"))));
    }
    // A second run (a new fetcher, as after a restart) is served from the disk cache.
    const int before = server.totalRequests();
    XyzTileFetcher again(server.urlTemplate(), options);
    QSignalSpy fetched(&again, &XyzTileFetcher::tileFetched);
    again.request(17, 100, 200);
    again.request(17, 100, 201);
    QTRY_COMPARE_WITH_TIMEOUT(fetched.count(), 2, 5000);
    for (const auto& args : fetched)
        QCOMPARE(args.at(4).toBool(), true);
    QCOMPARE(server.totalRequests(), before);
    // Expired entries are fetched again; with the server failing, the stale copy still shows.
    options.cacheMaxAge_s = -1;
    server.alwaysFail.insert(QStringLiteral("/17/100/201.png"));
    XyzTileFetcher stale(server.urlTemplate(), options);
    QSignalSpy staleFetched(&stale, &XyzTileFetcher::tileFetched);
    stale.request(17, 100, 201);
    QTRY_COMPARE_WITH_TIMEOUT(staleFetched.count(), 1, 5000);
    QCOMPARE(staleFetched.first().at(4).toBool(), true);
    QCOMPARE(server.requests(QStringLiteral("/17/100/201.png")), 1 + 3);
}

void TestStationBackgrounds::fetcherHonoursConcurrencyAndCancel()
{
    using comms::tiles::XyzTileFetcher;
    test::TileHttpServer server;
    QVERIFY(server.start());
    server.replyDelay_ms = 150;
    QTemporaryDir cache;
    comms::tiles::XyzFetcherOptions options;
    options.cacheFolder = cache.path();
    options.maxConcurrent = 2;
    XyzTileFetcher fetcher(server.urlTemplate(), options);
    QSignalSpy fetched(&fetcher, &XyzTileFetcher::tileFetched);
    for (int y = 0; y < 6; ++y)
        fetcher.request(15, 7, y);
    fetcher.cancel(15, 7, 5); // still queued: never requested
    QTRY_COMPARE_WITH_TIMEOUT(fetched.count(), 5, 10000);
    QTest::qWait(400);
    QCOMPARE(fetched.count(), 5);
    QCOMPARE(server.requests(QStringLiteral("/15/7/5.png")), 0);
    QVERIFY2(server.maxInFlight() <= 2, qPrintable(QString::number(server.maxInFlight())));
    QCOMPARE(server.maxInFlight(), 2);
}

void TestStationBackgrounds::fileTemplateServesATileFolder()
{
    // A folder of z/x/y.png tiles (as tile tools export them), no server at all.
    using comms::tiles::XyzTileFetcher;
    QTemporaryDir tilesDir, cache;
    QVERIFY(QDir().mkpath(tilesDir.filePath(QStringLiteral("16/35"))));
    QFile png(tilesDir.filePath(QStringLiteral("16/35/22.png")));
    QVERIFY(png.open(QIODevice::WriteOnly));
    png.write(test::encodedTile(16, 35, 22));
    png.close();
    comms::tiles::XyzFetcherOptions options;
    options.cacheFolder = cache.path();
    options.firstRetryDelay_ms = 20;
    XyzTileFetcher fetcher(QUrl::fromLocalFile(tilesDir.path()).toString() + QStringLiteral("/{z}/{x}/{y}.png"), options);
    QSignalSpy fetched(&fetcher, &XyzTileFetcher::tileFetched);
    QSignalSpy failed(&fetcher, &XyzTileFetcher::tileFailed);
    QSignalSpy retrying(&fetcher, &XyzTileFetcher::tileRetrying);
    fetcher.request(16, 35, 22);
    fetcher.request(16, 35, 23);
    QTRY_VERIFY_WITH_TIMEOUT(fetched.count() == 1 && failed.count() == 1, 5000);
    QImage img;
    QVERIFY(img.loadFromData(fetched.first().at(3).toByteArray()));
    QCOMPARE(img.pixelColor(3, 3), QColor(12 * 16, 35, 22));
    QVERIFY2(failed.first().at(3).toString().contains(QLatin1String("no such tile")), qPrintable(failed.first().at(3).toString()));
    QCOMPARE(retrying.count(), 0); // a missing file is not retried
}

void TestStationBackgrounds::xyzTilesShowOnTheMapAndLeftTilesAreCancelled()
{
    test::TileHttpServer server;
    QVERIFY(server.start());
    QTemporaryDir cache;
    BackgroundOptions options;
    options.xyz.cacheFolder = cache.path();
    QString error, attribution;
    auto owned = makeBackgroundLayer(server.urlTemplate(), &error, &attribution, options);
    QVERIFY2(owned, qPrintable(error));
    auto* tiles = qobject_cast<TileLayer*>(owned.get());
    QVERIFY(tiles);
    MapView view;
    showView(view);
    view.addLayer(owned.release());
    view.setPixelsPerMetre(scaleForZoom(18));
    view.centreOnGeo(kOrigin);
    QTRY_VERIFY_WITH_TIMEOUT(tiles->pendingRequestCount() == 0 && tiles->cachedTileCount() >= 2, 10000);
    const QImage shot = view.grab().toImage();
    int checked = 0;
    QString first;
    const int bad = mismatches(
        shot, samplePoints(view), [&](QPoint p) { return expectedTileColour(view.geoAt(p), 18); }, 2, &checked, &first);
    QVERIFY(checked > 100);
    QVERIFY2(bad == 0, qPrintable(QStringLiteral("%1 of %2 wrong, first %3").arg(bad).arg(checked).arg(first)));

    // Slow server: pan far away while tiles are pending; those requests are dropped.
    server.replyDelay_ms = 400;
    view.centreOnGeo(GeoPoint{48.20, 11.70, 520});
    const QList<TileId> away = tiles->tilesFor(view.mapToScene(view.viewport()->rect()).boundingRect(), view.pixelsPerMetre());
    QVERIFY(!away.isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(tiles->isPending(away.first()), 2000);
    view.centreOnGeo(kOrigin);
    QVERIFY(!tiles->isPending(away.first()));
    for (TileId t : away)
        QVERIFY(!tiles->isPending(t));
    QTest::qWait(600);
    QVERIFY(!tiles->isCached(away.first()));
}

void TestStationBackgrounds::backgroundSpecsRoundTrip()
{
    for (const QString& text : {QStringLiteral("grid"), QStringLiteral("/maps/park.mbtiles"),
                                QStringLiteral("https://tile.openstreetmap.org/{z}/{x}/{y}.png"),
                                QStringLiteral("/maps/ortho.tif"), QStringLiteral("/maps/ortho.tif#crs=EPSG:32632"),
                                QStringLiteral("/maps/ortho.tif#crs=EPSG:32632&offset=0.400,-1.200")}) {
        const BackgroundSpec s = BackgroundSpec::parse(text);
        QCOMPARE(s.toString(), text);
        QVERIFY(BackgroundSpec::parse(s.toString()) == s);
        QVERIFY(!describeBackground(s).isEmpty());
    }
    QCOMPARE(BackgroundSpec::parse(QString()).kind, BackgroundSpec::Kind::Grid);
    QCOMPARE(BackgroundSpec::parse(QStringLiteral("/a/B.MBTILES")).kind, BackgroundSpec::Kind::MbTiles);
    const BackgroundSpec img = BackgroundSpec::parse(QStringLiteral("/maps/my#1.png"));
    QCOMPARE(img.location, QStringLiteral("/maps/my#1.png")); // a '#' in a name is not options
    const BackgroundSpec off = BackgroundSpec::parse(QStringLiteral("/maps/o.png#offset=0.4,-1.2&crs=UTM 32N"));
    QCOMPARE(off.crs, QStringLiteral("UTM 32N"));
    QCOMPARE(off.offsetNorth_m, -1.2);
    QString error, attribution;
    auto grid = makeBackgroundLayer(QStringLiteral("grid"), &error, &attribution);
    QVERIFY(qobject_cast<GridBackgroundLayer*>(grid.get()));
    QVERIFY(attribution.isEmpty());
    QVERIFY(!makeBackgroundLayer(QStringLiteral("https://example.org/{z}/{x}.png"), &error));
    QVERIFY2(error.contains(QLatin1String("{y}")), qPrintable(error));
    QCOMPARE(comms::tiles::TileUrlTemplate::parse(QStringLiteral("https://tile.openstreetmap.org/{z}/{x}/{y}.png"), &error)
                 .has_value(),
             true);
}

void TestStationBackgrounds::simWorldImageLinesUpWithTheWorld()
{
    // A 40 m x 30 m lawn with a tree and a bench, in local metres around a park origin.
    const LocalFrame frame(GeoPoint{48.1372, 11.5755, 520.0});
    const Point2 treeCentre{8.0, 4.0};
    Ring tree;
    for (int i = 7; i >= 0; --i) // clockwise
        tree.push_back(treeCentre + 0.5 * Point2{std::cos(i * 0.785398), std::sin(i * 0.785398)});
    const Field field("test-lawn", frame, Ring{{-20, -15}, {20, -15}, {20, 15}, {-20, 15}},
                      {Obstacle{"tree-oak", tree}, Obstacle{"bench", Ring{{-10, -5}, {-10, -4.4}, {-8, -4.4}, {-8, -5}}}});
    const QString fieldPath = dir_.filePath(QStringLiteral("lawn.geojson"));
    QVERIFY(writeText(fieldPath, QString::fromStdString(writeGeoJson({field}))));
    const QString png = dir_.filePath(QStringLiteral("world.png"));
    const test::ProcessResult r = test::runParkbot(
        {QStringLiteral("sim"), QStringLiteral("world-image"), fieldPath, QStringLiteral("--seed"), QStringLiteral("7"),
         QStringLiteral("--resolution"), QStringLiteral("0.1"), QStringLiteral("--out"), png, QStringLiteral("--json")});
    QVERIFY2(r.finished && r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json.value(QStringLiteral("crs")).toString(), QStringLiteral("EPSG:4326"));
    QVERIFY(QFile::exists(dir_.filePath(QStringLiteral("world.pgw"))));

    // The world the robot drives in, for the same field (as read back from the file) and seed.
    const FieldBuildResult loaded = loadFieldFile(fieldPath.toStdString());
    QVERIFY(loaded.ok());
    sim::WorldParameters wp;
    wp.seed = 7;
    const sim::SimWorld world(loaded.fields.front(), wp);
    QCOMPARE(world.trees().size(), std::size_t(1));
    const sim::WorldImage expected = sim::renderWorldImage(world, {});
    const QImage written(png);
    QCOMPARE(written.width(), expected.bgr.cols);
    QCOMPARE(json.value(QStringLiteral("width_px")).toInt(), written.width());
    // The command wrote what the library renders (PNG is lossless).
    for (int i = 0; i < 200; ++i) {
        const int c = (i * 37) % written.width(), row = (i * 53) % written.height();
        const cv::Vec3b v = expected.bgr.at<cv::Vec3b>(row, c);
        QCOMPARE(written.pixelColor(c, row), QColor(v[2], v[1], v[0]));
    }
    // The litter is never drawn: the image is the same with or without items.
    sim::WorldParameters withItems = wp;
    withItems.trashCount = 40;
    const sim::WorldImage littered = sim::renderWorldImage(sim::SimWorld(loaded.fields.front(), withItems), {});
    QVERIFY(cv::norm(littered.bgr, expected.bgr, cv::NORM_INF) == 0);

    // On the map: the canopy's centre shows canopy, its edge is where the world has it, and
    // the shadow lies where the world casts it.
    QString error;
    auto owned = makeBackgroundLayer(png, &error);
    QVERIFY2(owned, qPrintable(error));
    MapView view;
    showView(view); // the map's origin is not the field's: the image is reprojected
    view.addLayer(owned.release());
    view.setPixelsPerMetre(40.0);
    const LocalFrame& ff = world.field().frame();
    // Field-frame metres at the centre of a view pixel.
    const auto localAt = [&](QPoint px) { return ff.toLocal2(view.frame().toGeo(view.viewportTransform().inverted().map(QPointF(px) + QPointF(0.5, 0.5)))); };
    const auto viewPos = [&](Point2 local) { return view.mapFromScene(view.frame().toScene(ff.toGeo2(local))); };
    // The rendered world at a field point, bilinear between pixel centres (as the map smooths).
    const auto expectedAt = [&](Point2 local) {
        const double u = (local.x - expected.upperLeft_m.x) / expected.resolution_m - 0.5;
        const double v = (expected.upperLeft_m.y - local.y) / expected.resolution_m - 0.5;
        const int c0 = static_cast<int>(std::floor(u)), r0 = static_cast<int>(std::floor(v));
        const double fu = u - c0, fv = v - r0;
        double ch[3] = {0, 0, 0};
        for (int k = 0; k < 4; ++k) {
            const int cc = std::clamp(c0 + (k & 1), 0, expected.bgr.cols - 1), rr = std::clamp(r0 + (k >> 1), 0, expected.bgr.rows - 1);
            const double wgt = ((k & 1) ? fu : 1 - fu) * ((k >> 1) ? fv : 1 - fv);
            const cv::Vec3b px = expected.bgr.at<cv::Vec3b>(rr, cc);
            for (int n = 0; n < 3; ++n)
                ch[n] += wgt * px[n];
        }
        return QColor(int(std::lround(ch[2])), int(std::lround(ch[1])), int(std::lround(ch[0])));
    };
    const auto near = [](QColor a, QColor b, int tol) {
        return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol
            && std::abs(a.blue() - b.blue()) <= tol;
    };
    const sim::Tree& t = world.trees().front();
    view.centreOnGeo(ff.toGeo2(t.centre_m));
    QImage shot = view.grab().toImage();
    int checked = 0, bad = 0;
    QString first;
    for (int i = 0; i < 16; ++i) {
        const double a = i * 0.3927;
        for (double rad : {0.0, 0.7, t.canopyRadius_m - 0.25, t.canopyRadius_m + 0.25, t.canopyRadius_m + 0.8}) {
            const QPoint px = viewPos(t.centre_m + rad * Point2{std::cos(a), std::sin(a)});
            const QColor got = shot.pixelColor(px), want = expectedAt(localAt(px));
            ++checked;
            if (!near(got, want, 6) && bad++ == 0)
                first = QStringLiteral("r %1 angle %2: got %3 want %4").arg(rad).arg(a).arg(got.name(), want.name());
        }
    }
    QVERIFY2(bad == 0, qPrintable(QStringLiteral("%1 of %2 wrong, first %3").arg(bad).arg(checked).arg(first)));
    // Inside and outside the canopy really differ (the check above can tell a shift).
    QVERIFY(!near(expectedAt(t.centre_m + Point2{t.canopyRadius_m - 0.25, 0}),
                  expectedAt(t.centre_m + Point2{t.canopyRadius_m + 0.25, 0}), 12));
    // A whole-view comparison: every sampled pixel is the world at that point.
    int all = 0, allBad = 0;
    for (const QPoint& px : samplePoints(view)) {
        ++all;
        if (!near(shot.pixelColor(px), expectedAt(localAt(px)), 6) && allBad++ == 0)
            first = QStringLiteral("view (%1,%2): got %3 want %4")
                        .arg(px.x())
                        .arg(px.y())
                        .arg(shot.pixelColor(px).name(), expectedAt(localAt(px)).name());
    }
    QVERIFY2(allBad <= all / 50, qPrintable(QStringLiteral("%1 of %2 wrong, first %3").arg(allBad).arg(all).arg(first)));
    // The shadow: darker than the sunlit lawn beside it, on the map as in the world.
    const Point2 shadow = t.centre_m + world.shadowOffset_m();
    QVERIFY(world.treeLight(shadow) < 0.5);
    const Point2 sunny = shadow + Point2{0, -4.0};
    QCOMPARE(world.treeLight(sunny), 1.0);
    view.centreOnGeo(ff.toGeo2(shadow));
    shot = view.grab().toImage();
    const QColor dark = shot.pixelColor(viewPos(shadow)), lit = shot.pixelColor(viewPos(sunny));
    QVERIFY2(dark.green() < 0.7 * lit.green(), qPrintable(dark.name() + QLatin1String(" vs ") + lit.name()));
    // The gravel path 1 m outside the lawn is light, not green.
    const QColor path = expectedAt(Point2{0.0, -16.0});
    QVERIFY2(path.red() > 130 && path.green() > 150 && path.blue() > 120 && path.green() - path.red() < 40,
             qPrintable(path.name()));
}
