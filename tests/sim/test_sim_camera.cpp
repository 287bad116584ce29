// The simulated camera sees like a camera: grass from the photo atlas (loaded, the same at the
// same ground point, varying over the field), items drawn and composited so they stand out from
// the grass around them, at their real size, deterministic for a seed; the atlas tool keeps clear
// of every labelled object and makes the same atlas twice; a missing atlas is a clear error.
#include "parkbot/core/error.hpp"
#include "parkbot/sim/atlas_builder.hpp"
#include "parkbot/sim/camera_renderer.hpp"
#include "parkbot/sim/grass_atlas.hpp"
#include "parkbot/sim/grass_ground.hpp"
#include "parkbot/sim/litter_cutouts.hpp"
#include "parkbot/sim/patch_compositor.hpp"

#include "test_data.hpp"

#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace parkbot;
using namespace parkbot::sim;

namespace {

constexpr double kPi = 3.14159265358979323846;

Field openLawn()
{
    Ring boundary{{0, 0}, {30, 0}, {30, 20}, {0, 20}};
    return Field("lawn", LocalFrame({37.0, -122.0, 0.0}), boundary, {});
}

/// A camera without noise and without the robot's body shadow: what remains is the ground.
CameraRenderer quietCamera()
{
    CameraParameters p;
    p.pixelNoise = 0;
    p.robotFootprint_m = {0.001, 0.001};
    return CameraRenderer(p, RandomSource(1, 7));
}

RobotTruth lookingAt(const CameraRenderer& cam, Point2 target, double yaw)
{
    RobotTruth t;
    t.yaw_rad = yaw;
    t.position_m = target - cam.parameters().lookAhead_m * Point2{std::cos(yaw), std::sin(yaw)};
    return t;
}

double meanAbsDiff(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask = {})
{
    cv::Mat d;
    cv::absdiff(a, b, d);
    const cv::Scalar m = cv::mean(d, mask);
    return (m[0] + m[1] + m[2]) / 3.0;
}

/// A small SRC for the tools: every 6th of the shared photos (and its labels), linked into dir
/// (the whole set takes a minute on a busy machine). Returns SRC with a trailing slash.
std::string photoSubset(const QTemporaryDir& dir)
{
    const QString photos = test::sharedData(QStringLiteral("images/grass-objects/images"));
    if (photos.isEmpty())
        return {};
    namespace fs = std::filesystem;
    const fs::path from = fs::path(photos.toStdString()).parent_path(), to = dir.path().toStdString();
    fs::create_directories(to / "images");
    fs::create_directories(to / "labels");
    std::vector<fs::path> all;
    for (const auto& e : fs::directory_iterator(from / "images"))
        all.push_back(e.path());
    std::sort(all.begin(), all.end());
    for (std::size_t i = 0; i < all.size(); i += 6) {
        fs::create_symlink(all[i], to / "images" / all[i].filename());
        const fs::path label = from / "labels" / (all[i].stem().string() + ".txt");
        if (fs::exists(label))
            fs::create_symlink(label, to / "labels" / label.filename());
    }
    return to.string() + "/";
}

std::string errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

} // namespace

class TestSimCamera : public QObject {
    Q_OBJECT
private slots:
    void atlasLoadsAndIsSmall();
    void missingOrBrokenAtlasIsAClearError();
    void sameGroundPointSameGrass();
    void grassVariesOverTheField();
    void everyKindIsVisibleOnTheGrass();
    void capIsThreeCentimetresInTheFrame();
    void framesAndCompositesAreDeterministic();
    void compositorRefusesBadImages();
    void edgeItemsAreCutByTheFrameButNeverASliver();
    void texturesToolAvoidsObjectsAndRepeatsItself();
    void badLabelLineIsNamed();
    void photoCutoutsHaveMasksAndComposite();
};

void TestSimCamera::atlasLoadsAndIsSmall()
{
    const GrassAtlas& atlas = GrassAtlas::standard();
    QVERIFY(atlas.tileCount() >= 32);
    QCOMPARE(atlas.tileSize_px(), 128);
    QVERIFY(atlas.texel_m() > 0.001 && atlas.texel_m() < 0.01);
    const GrassTile& lushest = atlas.tile(atlas.byDryness().front());
    const GrassTile& driest = atlas.tile(atlas.byDryness().back());
    QVERIFY2(lushest.dryness < 0.3 && driest.dryness > 0.7, "tiles from lush to dry grass");
    int shadowed = 0;
    for (int i = 0; i < atlas.tileCount(); ++i)
        shadowed += atlas.tile(i).shadowEdge;
    QVERIFY2(shadowed >= 1, "some tiles are crossed by a shadow");
    // The committed files (resources/sim) stay within 2 MB.
    namespace fs = std::filesystem;
    std::uintmax_t bytes = 0;
    for (const auto& e : fs::directory_iterator(defaultSimAssetsDirectory()))
        bytes += e.is_regular_file() ? e.file_size() : 0;
    QVERIFY2(bytes <= 2u * 1024 * 1024, qPrintable(QString::number(bytes)));
}

void TestSimCamera::missingOrBrokenAtlasIsAClearError()
{
    const std::string missing = errorOf([] { GrassAtlas::load("/nonexistent/sim-assets"); });
    QVERIFY2(missing.find("/nonexistent/sim-assets/grass-atlas.json") != std::string::npos, missing.c_str());
    QVERIFY2(missing.find("parkbot sim textures") != std::string::npos, missing.c_str());
    WorldParameters wp;
    wp.assetsDirectory = "/nonexistent/sim-assets";
    QVERIFY(errorOf([&] { SimWorld(openLawn(), wp); }).find("grass-atlas.json") != std::string::npos);

    // An index whose tile lies outside its image names the tile.
    QTemporaryDir dir;
    const std::string d = dir.path().toStdString();
    cv::imwrite(d + "/grass-atlas.jpg", cv::Mat(64, 64, CV_8UC3, cv::Scalar(40, 120, 60)));
    std::ofstream(d + "/grass-atlas.json") << R"({"format":"parkbot-grass-atlas/1","image":"grass-atlas.jpg","tile_px":64,)"
                                              R"("texel_m":0.003,"tiles":[{"x":0,"y":0},{"x":64,"y":0}]})";
    const std::string outside = errorOf([&] { GrassAtlas::load(d); });
    QVERIFY2(outside.find("tile 1") != std::string::npos && outside.find("outside") != std::string::npos, outside.c_str());
    std::ofstream(d + "/grass-atlas.json", std::ios::trunc) << "{not json";
    QVERIFY(errorOf([&] { GrassAtlas::load(d); }).find("not JSON") != std::string::npos);
}

void TestSimCamera::sameGroundPointSameGrass()
{
    WorldParameters wp;
    wp.trashCount = wp.distractorCount = 0;
    const SimWorld world(openLawn(), wp);
    CameraRenderer cam = quietCamera();
    // The same patch seen heading east and, later, heading north: turned back by a quarter
    // turn, the second frame is the first (pixel centres map onto pixel centres).
    const Point2 spot{7.3, 4.1};
    const cv::Mat east = cam.render(world, lookingAt(cam, spot, 0.0));
    const cv::Mat north = cam.render(world, lookingAt(cam, spot, 0.5 * kPi));
    cv::Mat turned;
    cv::rotate(north, turned, cv::ROTATE_90_COUNTERCLOCKWISE); // east, on the right of the north frame, goes up
    const double same = meanAbsDiff(east, turned);
    QVERIFY2(same < 1.0, qPrintable(QString::number(same)));
    // Seen again from the same pose: identical.
    QCOMPARE(cv::norm(east, cam.render(world, lookingAt(cam, spot, 0.0)), cv::NORM_INF), 0.0);
    // A patch a metre away is other grass.
    const cv::Mat other = cam.render(world, lookingAt(cam, spot + Point2{1.0, 0.0}, 0.0));
    QVERIFY(meanAbsDiff(east, other) > 10.0);
}

void TestSimCamera::grassVariesOverTheField()
{
    WorldParameters wp;
    wp.trashCount = wp.distractorCount = 0;
    const SimWorld world(openLawn(), wp);
    // Dry and lush parts of the lawn: the dryness spans most of 0..1, and the grass there looks
    // different (more red over green where dry).
    double lo = 1, hi = 0;
    Point2 lush, dry;
    for (double x = 0.5; x < 30; x += 0.5)
        for (double y = 0.5; y < 20; y += 0.5) {
            const double d = world.dryness({x, y});
            if (d < lo)
                lo = d, lush = {x, y};
            if (d > hi)
                hi = d, dry = {x, y};
        }
    QVERIFY2(lo < 0.15 && hi > 0.85, qPrintable(QStringLiteral("%1 .. %2").arg(lo).arg(hi)));
    CameraRenderer cam = quietCamera();
    const cv::Scalar a = cv::mean(cam.render(world, lookingAt(cam, lush, 0.0)));
    const cv::Scalar b = cv::mean(cam.render(world, lookingAt(cam, dry, 0.0)));
    QVERIFY2(b[2] / b[1] > a[2] / a[1] + 0.05, qPrintable(QStringLiteral("r/g lush %1 dry %2").arg(a[2] / a[1]).arg(b[2] / b[1])));
}

void TestSimCamera::everyKindIsVisibleOnTheGrass()
{
    // Each kind alone in the patch centre: inside its footprint the frame differs strongly from
    // the bare grass; a few centimetres outside it (beyond the contact shadow) not at all.
    for (const ItemKind kind : {ItemKind::Bottle, ItemKind::Can, ItemKind::Wrapper, ItemKind::Cup, ItemKind::PaperBag,
                                ItemKind::BottleCap, ItemKind::Napkin, ItemKind::Leaf, ItemKind::Twig, ItemKind::Flower}) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            WorldParameters wp;
            wp.seed = seed;
            wp.trashCount = 1;
            wp.distractorCount = 0;
            SimWorld world(openLawn(), wp);
            // Move the one item to a known place and kind (its look stays seeded).
            WorldItem& item = const_cast<WorldItem&>(world.items().front());
            const KindLook& look = kindLook(kind);
            item.kind = kind;
            item.length_m = look.length_m;
            item.width_m = look.width_m;
            std::copy(look.palette[seed % 3], look.palette[seed % 3] + 3, item.bgr);
            item.position_m = {12.0 + seed, 8.0};
            item.yaw_rad = 0.0;
            CameraRenderer cam = quietCamera();
            const RobotTruth pose = lookingAt(cam, item.position_m, 0.0);
            const cv::Mat with = cam.render(world, pose);
            world.pickUp(item.id, 0.0);
            const cv::Mat without = cam.render(world, pose);
            // Footprint in the 300 px frame (image up = forward = east = the item's long axis).
            const double pxPerM = 300 / 0.3;
            cv::Mat inside(300, 300, CV_8UC1, cv::Scalar(0)), outside(300, 300, CV_8UC1, cv::Scalar(255));
            const cv::Point2f c(149.5f, 149.5f);
            const auto box = [&](double along_m, double across_m) {
                return cv::RotatedRect(c, cv::Size2f(float(across_m * pxPerM), float(along_m * pxPerM)), 0.0f);
            };
            const auto fill = [](cv::Mat& m, const cv::RotatedRect& r, int v) {
                cv::Point2f p[4];
                r.points(p);
                std::vector<cv::Point> q(p, p + 4);
                cv::fillConvexPoly(m, q, cv::Scalar(v));
            };
            fill(inside, box(0.5 * item.length_m, 0.5 * item.width_m), 255);
            fill(outside, box(item.length_m + 0.05, item.width_m + 0.05), 0);
            const double in = meanAbsDiff(with, without, inside), out = meanAbsDiff(with, without, outside);
            const QString what = QStringLiteral("%1 seed %2: inside %3, outside %4")
                                     .arg(QString::fromStdString(itemKindName(kind)))
                                     .arg(seed)
                                     .arg(in)
                                     .arg(out);
            QVERIFY2(in > 20.0, qPrintable(what));
            QVERIFY2(out < 0.5, qPrintable(what));
        }
    }
}

void TestSimCamera::capIsThreeCentimetresInTheFrame()
{
    // A 3 cm cap (x 0.85..1.15) is a tenth of the 0.3 m patch: 25..35 px of the 300 px frame.
    const cv::Mat grass(300, 300, CV_8UC3, cv::Scalar(60, 120, 80));
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const SyntheticItem cap = compositeItem(grass, ItemKind::BottleCap, seed);
        cv::Mat solid;
        cv::threshold(cap.mask, solid, 127, 255, cv::THRESH_BINARY);
        const cv::Rect r = cv::boundingRect(solid);
        const double expected_px = cap.appearance.length_m * 1000.0;
        QVERIFY2(std::abs(r.width - expected_px) <= 2.5 && std::abs(r.height - expected_px) <= 2.5,
                 qPrintable(QStringLiteral("seed %1: %2 x %3 px, expected %4").arg(seed).arg(r.width).arg(r.height).arg(expected_px)));
        QVERIFY(r.width >= 24 && r.width <= 36);
    }
    // The camera renders it as big: the changed pixels span about 30 px.
    WorldParameters wp;
    wp.trashCount = 1;
    wp.distractorCount = 0;
    wp.capsOnly = true;
    SimWorld world(openLawn(), wp);
    QCOMPARE(world.items().front().kind, ItemKind::BottleCap);
    CameraRenderer cam = quietCamera();
    const RobotTruth pose = lookingAt(cam, world.items().front().position_m, 0.3);
    const cv::Mat with = cam.render(world, pose);
    world.pickUp(0, 0);
    cv::Mat diff, grey, changed;
    cv::absdiff(with, cam.render(world, pose), diff);
    cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
    cv::threshold(grey, changed, 25, 255, cv::THRESH_BINARY);
    const cv::Rect r = cv::boundingRect(changed);
    const double size_px = world.items().front().length_m * 1000.0;
    QVERIFY2(r.width >= size_px - 8 && r.width <= size_px + 8, qPrintable(QString::number(r.width)));
}

void TestSimCamera::framesAndCompositesAreDeterministic()
{
    WorldParameters wp;
    wp.seed = 9;
    const SimWorld a(openLawn(), wp), b(openLawn(), wp);
    CameraRenderer ca({}, RandomSource(9, 5)), cb({}, RandomSource(9, 5));
    for (const WorldItem& item : a.items()) {
        const RobotTruth pose = lookingAt(ca, item.position_m, 1.0);
        QCOMPARE(cv::norm(ca.render(a, pose), cb.render(b, pose), cv::NORM_INF), 0.0);
    }
    const cv::Mat grass = GrassAtlas::standard().tileImage(3).clone();
    const SyntheticItem x = compositeItem(grass, ItemKind::Wrapper, 42), y = compositeItem(grass, ItemKind::Wrapper, 42);
    QCOMPARE(cv::norm(x.bgr, y.bgr, cv::NORM_INF), 0.0);
    QVERIFY(cv::norm(x.bgr, compositeItem(grass, ItemKind::Wrapper, 43).bgr, cv::NORM_INF) > 0.0);
    QVERIFY(cv::countNonZero(x.mask) > 0);
    // Another seed, another lawn.
    WorldParameters other = wp;
    other.seed = 10;
    const SimWorld c(openLawn(), other);
    CameraRenderer cc({}, RandomSource(9, 5)), cd({}, RandomSource(9, 5));
    const RobotTruth pose = lookingAt(cc, {5, 5}, 0);
    QVERIFY(meanAbsDiff(cc.render(a, pose), cd.render(c, pose)) > 5.0);
}

void TestSimCamera::compositorRefusesBadImages()
{
    QVERIFY(errorOf([] { compositeItem(cv::Mat(), ItemKind::Can, 1); }).find("non-empty") != std::string::npos);
    QVERIFY(errorOf([] { compositeItem(cv::Mat(10, 10, CV_8UC1), ItemKind::Can, 1); }).find("BGR") != std::string::npos);
    ItemAppearance look;
    QVERIFY(errorOf([&] { renderItemSprite(look, 0.5); }).find("pixel size") != std::string::npos);
}

// What the camera shows of an item passed at the side of the lane: the dataset's edge crops.
void TestSimCamera::edgeItemsAreCutByTheFrameButNeverASliver()
{
    const cv::Mat grass = GrassAtlas::standard().tileImage(4).clone();
    SyntheticItemOptions edge;
    edge.acrossEdge = true;
    int cut = 0;
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        const ItemKind kind = seed % 3 == 0 ? ItemKind::BottleCap : seed % 3 == 1 ? ItemKind::Wrapper : ItemKind::Leaf;
        const SyntheticItem item = compositeItem(grass, kind, seed, edge);
        // The centre lies in the band 0.3..0.5 of the side from the middle, on one axis at least.
        const double ox = std::abs((item.placement.centre_px.x + 0.5) / grass.cols - 0.5);
        const double oy = std::abs((item.placement.centre_px.y + 0.5) / grass.rows - 0.5);
        QVERIFY2(std::max(ox, oy) >= 0.3 - 1e-9 && std::max(ox, oy) <= 0.5 + 1e-9, qPrintable(QString::number(seed)));
        // Never less than 40 % of the item inside (16 tries allow that to fail, not for these seeds).
        QVERIFY2(item.visibleShare >= 0.4, qPrintable(QStringLiteral("seed %1 share %2").arg(seed).arg(item.visibleShare)));
        QVERIFY(cv::countNonZero(item.mask) > 0);
        cut += item.visibleShare < 0.9 ? 1 : 0;
        // Same seed, same crop.
        QCOMPARE(cv::norm(item.bgr, compositeItem(grass, kind, seed, edge).bgr, cv::NORM_INF), 0.0);
    }
    // Many are really cut by the edge, not merely near it (29 of 60 when written).
    QVERIFY2(cut >= 20, qPrintable(QString::number(cut)));
    // The usual placement keeps its draws: the same crop as before edges existed for that seed.
    const SyntheticItem centred = compositeItem(grass, ItemKind::Wrapper, 42);
    QCOMPARE(centred.visibleShare, 1.0);
    const double cx = std::abs((centred.placement.centre_px.x + 0.5) / grass.cols - 0.5);
    QVERIFY(cx <= 0.3 + 1e-9);
}

void TestSimCamera::texturesToolAvoidsObjectsAndRepeatsItself()
{
    QTemporaryDir srcDir, one, two;
    const std::string src = photoSubset(srcDir);
    QVERIFY(!src.empty());
    AtlasBuildOptions o;
    o.maxTiles = 12;
    const AtlasBuildReport r = buildGrassAtlas(src, one.path().toStdString(), o);
    QCOMPARE(r.tiles, 12);
    QVERIFY(r.photos >= 50 && r.photosUsed >= 6);
    buildGrassAtlas(src, two.path().toStdString(), o);
    const auto bytes = [](const QString& p) {
        QFile f(p);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    QCOMPARE(bytes(one.filePath("grass-atlas.jpg")), bytes(two.filePath("grass-atlas.jpg")));
    QCOMPARE(bytes(one.filePath("grass-atlas.json")), bytes(two.filePath("grass-atlas.json")));
    // Every tile lies clear of every labelled box of its photo.
    const GrassAtlas atlas = GrassAtlas::load(one.path().toStdString());
    QCOMPARE(atlas.tileCount(), 12);
    for (int i = 0; i < atlas.tileCount(); ++i) {
        const GrassTile& t = atlas.tile(i);
        const cv::Mat photo = cv::imread(src + "images/" + t.source);
        QVERIFY2(!photo.empty(), t.source.c_str());
        const std::string stem = t.source.substr(0, t.source.find_last_of('.'));
        const cv::Rect tile(t.photoOrigin_px, cv::Size(atlas.tileSize_px(), atlas.tileSize_px()));
        for (const cv::Rect& box : readYoloBoxes(src + "labels/" + stem + ".txt", photo.size()))
            QVERIFY2((box & tile).empty(), t.source.c_str());
        // The tile is the photo's pixels there, up to the brightness scaling and JPEG.
        cv::Mat a, b;
        cv::cvtColor(photo(tile), a, cv::COLOR_BGR2GRAY);
        cv::cvtColor(atlas.tileImage(i), b, cv::COLOR_BGR2GRAY);
        cv::Mat corr;
        cv::matchTemplate(a, b, corr, cv::TM_CCOEFF_NORMED);
        QVERIFY2(corr.at<float>(0, 0) > 0.9, t.source.c_str());
    }
}

void TestSimCamera::badLabelLineIsNamed()
{
    QTemporaryDir dir;
    const std::string label = dir.filePath(QStringLiteral("x.txt")).toStdString();
    std::ofstream(label) << "0 0.5 0.5 0.2 0.2\n0 0.5 1.7 0.2 0.2\n";
    const std::string e = errorOf([&] { readYoloBoxes(label, {448, 448}); });
    QVERIFY2(e.find(label + ":2:") != std::string::npos, e.c_str());
    QVERIFY(errorOf([] { buildGrassAtlas("/nonexistent", "/tmp"); }).find("/nonexistent/images") != std::string::npos);
}

void TestSimCamera::photoCutoutsHaveMasksAndComposite()
{
    // The committed cut-outs: each an object with an outline (transparent around it, opaque
    // inside), at a photo's ground scale; composited onto grass they change what they cover only.
    const LitterCutouts& cuts = LitterCutouts::standard();
    QVERIFY(cuts.count() >= 32);
    for (int i = 0; i < cuts.count(); ++i) {
        cv::Mat alpha;
        cv::extractChannel(cuts.sprite(i), alpha, 3);
        const double opaque = cv::countNonZero(alpha > 200) / double(alpha.total());
        QVERIFY2(opaque > 0.1 && opaque < 0.97, qPrintable(QStringLiteral("cut-out %1: %2 opaque").arg(i).arg(opaque)));
        QVERIFY(cv::countNonZero(alpha < 20) > 0);
        QVERIFY(cuts.cutout(i).pixel_m >= 0.003 && cuts.cutout(i).pixel_m < 0.02);
    }
    const cv::Mat grass = GrassAtlas::standard().tileImage(5).clone();
    cv::Mat big;
    cv::resize(grass, big, {300, 300});
    const SyntheticItem a = compositeCutout(big, cuts, 7), b = compositeCutout(big, cuts, 7);
    QCOMPARE(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
    cv::Mat solid = a.mask > 200, clear = a.mask == 0;
    cv::erode(clear, clear, cv::getStructuringElement(cv::MORPH_RECT, {41, 41})); // beyond the contact shadow
    QVERIFY(cv::countNonZero(solid) > 50);
    QVERIFY(meanAbsDiff(a.bgr, big, solid) > 10.0);
    QCOMPARE(meanAbsDiff(a.bgr, big, clear), 0.0);

    // The tool: the same photos, the same cut-outs; each no larger than its box and margin.
    QTemporaryDir srcDir, one, two;
    const std::string src = photoSubset(srcDir);
    QVERIFY(!src.empty());
    CutoutBuildOptions o;
    o.maxCutouts = 8;
    const CutoutBuildReport r = buildLitterCutouts(src, one.path().toStdString(), o);
    QCOMPARE(r.cutouts, 8);
    buildLitterCutouts(src, two.path().toStdString(), o);
    QFile x(one.filePath(QStringLiteral("litter-cutouts.png"))), y(two.filePath(QStringLiteral("litter-cutouts.png")));
    QVERIFY(x.open(QIODevice::ReadOnly) && y.open(QIODevice::ReadOnly));
    QCOMPARE(x.readAll(), y.readAll());
    QCOMPARE(LitterCutouts::load(one.path().toStdString()).count(), 8);
    QVERIFY(errorOf([] { LitterCutouts::load("/nonexistent"); }).find("litter-cutouts.json") != std::string::npos);
}

QTEST_GUILESS_MAIN(TestSimCamera)
#include "test_sim_camera.moc"
