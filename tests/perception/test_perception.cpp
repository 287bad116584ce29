// Perception on simulated frames: the decision rule of the paper, and the colour classifier
// scored on frames the camera renders over seeded worlds (never on the ground truth).
#include "parkbot/core/error.hpp"
#include "parkbot/perception/colour_classifier.hpp"
#include "parkbot/perception/decision_rule.hpp"
#include "parkbot/sim/camera_renderer.hpp"
#include "parkbot/sim/rake_model.hpp"

#include <QTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <map>

using namespace parkbot;
using namespace parkbot::perception;
using namespace parkbot::sim;

namespace {

Field lawn()
{
    Ring boundary{{0, 0}, {30, 0}, {30, 20}, {0, 20}};
    Obstacle tree{"oak tree", {{10, 10}, {10, 11}, {11, 11}, {11, 10}}};
    return Field("lawn", LocalFrame({37.0, -122.0, 0.0}), boundary, {tree});
}

RobotTruth lookingAt(const CameraRenderer& cam, Point2 target, double yaw)
{
    RobotTruth t;
    t.yaw_rad = yaw;
    t.position_m = target - cam.parameters().lookAhead_m * Point2{std::cos(yaw), std::sin(yaw)};
    return t;
}

struct Scores {
    int trashFrames = 0, trashHits = 0, grassFrames = 0, grassFalse = 0, distractorFrames = 0, distractorFalse = 0;
    int located = 0;              ///< trash frames with a location
    double locationError2 = 0.0;  ///< sum of squared errors of the located item's position, m^2
    std::map<ItemKind, std::pair<int, int>> perKind; ///< hits, frames
};

Scores scoreColourClassifier(std::uint64_t seed, const char* dumpDir = nullptr)
{
    WorldParameters wp;
    wp.seed = seed;
    wp.trashCount = 35;
    wp.distractorCount = 30;
    wp.photoGrass = false; // the flat lawn it was tuned on (photo grass: tests/sim, docs/benchmarks.md)
    const SimWorld world(lawn(), wp);
    CameraRenderer cam({}, RandomSource(seed, 7));
    ColourClassifier classifier;
    RandomSource random(seed, 8);
    Scores s;
    for (const WorldItem& item : world.items()) {
        // The item somewhere in the patch, the robot at any heading.
        const Point2 jitter{random.uniform(-0.05, 0.05), random.uniform(-0.05, 0.05)};
        const double yaw = random.uniform(-3, 3);
        const cv::Mat frame = cam.render(world, lookingAt(cam, item.position_m + jitter, yaw));
        const bool trash = classifier.trashProbability(frame) >= 0.5;
        if (trash && isTrash(item.kind) && classifier.lastTrashOffset()) {
            // Where the blob says the item is, from the frame's centre (image up = forward).
            const Point2 fwd{std::cos(yaw), std::sin(yaw)}, right{fwd.y, -fwd.x};
            const cv::Point2d o = *classifier.lastTrashOffset();
            const Point2 at = item.position_m + jitter + (0.3 * o.y) * fwd + (0.3 * o.x) * right;
            ++s.located;
            s.locationError2 += std::pow(distance_m(at, item.position_m), 2);
        }
        if (dumpDir)
            cv::imwrite(std::string(dumpDir) + "/" + itemKindName(item.kind) + "-" + std::to_string(item.id) + ".png", frame);
        if (isTrash(item.kind)) {
            ++s.trashFrames;
            s.trashHits += trash;
        } else {
            ++s.distractorFrames;
            s.distractorFalse += trash;
        }
        s.perKind[item.kind].first += trash;
        s.perKind[item.kind].second += 1;
    }
    // Empty lawn, in sun and in the tree's shadow.
    for (int i = 0; i < 60; ++i) {
        Point2 p{random.uniform(1, 29), random.uniform(1, 19)};
        if (i % 3 == 0)
            p = world.trees().at(0).centre_m + world.shadowOffset_m() + Point2{random.uniform(-1, 1), random.uniform(-1, 1)};
        if (!world.itemsNear(p, 0.4).empty())
            continue;
        const cv::Mat frame = cam.render(world, lookingAt(cam, p, random.uniform(-3, 3)));
        ++s.grassFrames;
        s.grassFalse += classifier.trashProbability(frame) >= 0.5;
        if (dumpDir && i < 6)
            cv::imwrite(std::string(dumpDir) + "/grass-" + std::to_string(i) + ".png", frame);
    }
    return s;
}

} // namespace

class TestPerception : public QObject {
    Q_OBJECT
private slots:
    void ruleNeedsTenOfTenFrames();
    void ruleCoolsDownAfterATrigger();
    void ruleRefusesBadParameters();
    void ruleStatusTextRoundTrips();
    void frameOfTheWrongSizeIsRefused();
    void colourClassifierSeesRenderedLitter();
    void regressionWhiteLitterInShadeIsTrash();
    void blobCutBySideEdgeOffCentreIsTheNextLanes();
    void worldIsDeterministicAndOnTheLawn();
    void rakeRemovesWhatItPicks();
    void regressionTreesAreKnownByTheirSpecies();
};

void TestPerception::ruleNeedsTenOfTenFrames()
{
    TrashDecisionRule rule;
    for (int i = 0; i < 9; ++i)
        QVERIFY(!rule.addFrame(i * 0.1, 0.8).trigger);
    const FrameDecision d = rule.addFrame(0.9, 0.7);
    QVERIFY(d.trigger); // 10 of 10 > 0.9
    TrashDecisionRule other;
    for (int i = 0; i < 30; ++i)
        QVERIFY(!other.addFrame(i * 0.1, i % 10 == 5 ? 0.2 : 0.9).trigger); // 9 of 10 is not > 0.9
    QCOMPARE(other.addFrame(3.1, 0.49).frameIsTrash, false);
}

void TestPerception::ruleCoolsDownAfterATrigger()
{
    TrashDecisionRule rule({0.5, 10, 0.9, 3.0});
    int triggers = 0;
    for (int i = 0; i < 100; ++i) // 10 s of trash at 10 frames/s
        triggers += rule.addFrame(i * 0.1, 0.99).trigger;
    QCOMPARE(triggers, 4); // at 0.9 s, then every 3 s after it
}

void TestPerception::ruleStatusTextRoundTrips()
{
    DecisionParameters p;
    p.frameThreshold = 0.62;
    const std::string text = ruleStatusText(p);
    QCOMPARE(text, std::string("rule p>=0.620 avg>0.90 of 10"));
    QVERIFY(text.size() <= 50); // one STATUSTEXT
    const auto back = parseRuleStatusText(text);
    QVERIFY(back.has_value());
    QCOMPARE(back->frameThreshold, 0.62);
    QCOMPARE(back->triggerAbove, 0.9);
    QCOMPARE(back->window, 10);
    for (const char* other : {"model parkbot-default sha256:0123456789abcdef", "rule p>=0.620 avg>0.90 of 10 extra",
                              "rule p>=1.5 avg>0.90 of 10", "rule p>=0.5 avg>0.90 of 0", ""})
        QVERIFY2(!parseRuleStatusText(other), other);
}

void TestPerception::ruleRefusesBadParameters()
{
    QVERIFY_THROWS_EXCEPTION(Error, TrashDecisionRule({0.5, 0, 0.9, 3.0}));
    QVERIFY_THROWS_EXCEPTION(Error, TrashDecisionRule({1.5, 10, 0.9, 3.0}));
    QVERIFY_THROWS_EXCEPTION(Error, TrashDecisionRule({0.5, 10, 1.0, 3.0}));
}

void TestPerception::frameOfTheWrongSizeIsRefused()
{
    ColourClassifier c;
    try {
        c.trashProbability(cv::Mat(200, 300, CV_8UC3));
        QFAIL("accepted a 300x200 frame");
    } catch (const Error& e) {
        QVERIFY(std::string(e.what()).find("got 300x200") != std::string::npos);
    }
}

void TestPerception::colourClassifierSeesRenderedLitter()
{
    Scores total;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Scores s = scoreColourClassifier(seed, qEnvironmentVariable("PARKBOT_DUMP_FRAMES").isEmpty()
                                                         ? nullptr
                                                         : qPrintable(qEnvironmentVariable("PARKBOT_DUMP_FRAMES")));
        total.trashFrames += s.trashFrames;
        total.trashHits += s.trashHits;
        total.grassFrames += s.grassFrames;
        total.grassFalse += s.grassFalse;
        total.distractorFrames += s.distractorFrames;
        total.distractorFalse += s.distractorFalse;
        total.located += s.located;
        total.locationError2 += s.locationError2;
        for (const auto& [k, v] : s.perKind) {
            total.perKind[k].first += v.first;
            total.perKind[k].second += v.second;
        }
    }
    for (const auto& [k, v] : total.perKind)
        qInfo("%-10s %d of %d frames called trash", itemKindName(k).c_str(), v.first, v.second);
    qInfo("trash %d/%d, empty lawn false %d/%d, distractors false %d/%d", total.trashHits, total.trashFrames,
          total.grassFalse, total.grassFrames, total.distractorFalse, total.distractorFrames);
    const double locationRms_m = std::sqrt(total.locationError2 / std::max(1, total.located));
    qInfo("located %d trash frames, position RMS %.4f m", total.located, locationRms_m);
    QVERIFY(total.trashHits >= 0.9 * total.trashFrames);
    QVERIFY(total.grassFalse <= 0.05 * total.grassFrames);
    // Leaves and twigs have tell-tale colours and shapes; a white flower is a bottle cap to it.
    QVERIFY(total.perKind[ItemKind::Leaf].first + total.perKind[ItemKind::Twig].first <= 3);
    // Drawn flowers (petals round a yellow disc, item_sprites.cpp) are trash to it in 23 of 30
    // frames (measured): 23 of the 90 distractor frames.
    QVERIFY(total.distractorFalse <= 0.3 * total.distractorFrames);
    QCOMPARE(total.located, total.trashHits);
    QVERIFY(locationRms_m < 0.02);
}

void TestPerception::regressionWhiteLitterInShadeIsTrash()
{
    // Bug: "pale" needed a brightness above 140, so a white cup in tree shade (45 % light, about
    // 110) was not seen at all. Now paleness is judged on saturation, whatever the light.
    WorldParameters wp;
    wp.trashCount = 0;
    wp.distractorCount = 0;
    wp.photoGrass = false; // the colour classifier's flat lawn
    const SimWorld world(lawn(), wp);
    CameraRenderer cam({}, RandomSource(3, 7));
    const Point2 shade = world.trees().at(0).centre_m + world.shadowOffset_m();
    QVERIFY(world.treeLight(shade) < 0.5);
    cv::Mat frame = cam.render(world, lookingAt(cam, shade, 0.4));
    ColourClassifier c;
    QVERIFY(c.trashProbability(frame) < 0.5); // shaded lawn alone is not trash
    cv::circle(frame, {150, 150}, 45, cv::Scalar(110, 110, 112), cv::FILLED); // a 9 cm white cup in shade
    QVERIFY(c.trashProbability(frame) > 0.5);
    QVERIFY(c.lastTrashOffset());
    QVERIFY(std::abs(c.lastTrashOffset()->x) < 0.02 && std::abs(c.lastTrashOffset()->y) < 0.02);
}

void TestPerception::blobCutBySideEdgeOffCentreIsTheNextLanes()
{
    // A patch that shows only the edge of an item whose centre lies beyond the rake's reach must
    // not trigger here (regression: it made the rake find nothing, three times); the lane next
    // to it passes over the item.
    WorldParameters wp;
    wp.trashCount = 0;
    wp.distractorCount = 0;
    wp.photoGrass = false; // the colour classifier's flat lawn
    const SimWorld world(lawn(), wp);
    CameraRenderer cam({}, RandomSource(4, 7));
    const cv::Mat lawnFrame = cam.render(world, lookingAt(cam, {20, 5}, 1.0));
    ColourClassifier c;
    cv::Mat edge = lawnFrame.clone();
    cv::rectangle(edge, {262, 100}, {299, 200}, cv::Scalar(235, 235, 235), cv::FILLED); // napkin's edge
    QVERIFY(c.trashProbability(edge) < 0.5);
    QVERIFY(c.lastReport().offLane >= 1);
    cv::Mat centred = lawnFrame.clone();
    cv::rectangle(centred, {200, 100}, {299, 200}, cv::Scalar(235, 235, 235), cv::FILLED); // mostly in view
    QVERIFY(c.trashProbability(centred) > 0.5);
    QVERIFY(c.lastTrashOffset() && c.lastTrashOffset()->x > 0.2);
}

void TestPerception::worldIsDeterministicAndOnTheLawn()
{
    WorldParameters wp;
    wp.seed = 5;
    const SimWorld a(lawn(), wp), b(lawn(), wp);
    QCOMPARE(a.items().size(), std::size_t(20));
    QCOMPARE(a.trashCount(), 10);
    for (std::size_t i = 0; i < a.items().size(); ++i) {
        QCOMPARE(a.items()[i].position_m.x, b.items()[i].position_m.x);
        QVERIFY(containsPoint(lawn().boundary(), a.items()[i].position_m));
        QVERIFY(!containsPoint(lawn().obstacles()[0].ring, a.items()[i].position_m));
    }
    QCOMPARE(a.trees().size(), std::size_t(1));
    // A frame is the same for the same seed and pose.
    CameraRenderer c1({}, RandomSource(1, 7)), c2({}, RandomSource(1, 7));
    RobotTruth pose;
    pose.position_m = {5, 5};
    QVERIFY(cv::norm(c1.render(a, pose), c2.render(b, pose), cv::NORM_INF) == 0);
}

// The demo park names its trees "oak" and "maple": they had no canopy or shade because only
// names containing "tree" counted.
void TestPerception::regressionTreesAreKnownByTheirSpecies()
{
    const Ring trunk{{10, 10}, {10, 11}, {11, 11}, {11, 10}};
    const Ring bench{{20, 5}, {20, 6}, {22, 6}, {22, 5}};
    const auto treesOf = [&](std::vector<std::string> names) {
        std::vector<Obstacle> obstacles;
        for (std::size_t i = 0; i < names.size(); ++i) {
            Ring r = i == 0 ? trunk : bench;
            obstacles.push_back({names[i], r});
        }
        const Field f("lawn", LocalFrame({37.0, -122.0, 0.0}), {{0, 0}, {30, 0}, {30, 20}, {0, 20}}, obstacles);
        return SimWorld(f, WorldParameters{}).trees().size();
    };
    QCOMPARE(treesOf({"oak"}), std::size_t(1));
    QCOMPARE(treesOf({"Old-Maple"}), std::size_t(1));
    QCOMPARE(treesOf({"Tree 3"}), std::size_t(1));
    QCOMPARE(treesOf({"oak", "bench"}), std::size_t(1));
    QCOMPARE(treesOf({"trash-bin"}), std::size_t(0)); // "ash" is a tree only as a whole word
    QCOMPARE(treesOf({"flower-bed"}), std::size_t(0));
}

void TestPerception::rakeRemovesWhatItPicks()
{
    WorldParameters wp;
    wp.seed = 9;
    wp.trashCount = 200;
    wp.distractorCount = 0;
    SimWorld world(lawn(), wp);
    RakeModel rake({}, RandomSource(9, 9));
    int tries = 0, successes = 0, bagTries = 0, bagSuccesses = 0;
    for (const WorldItem& item : std::vector<WorldItem>(world.items())) {
        const RakeResult r = rake.cycle(world, item.position_m, 10.0);
        if (!r.itemId)
            continue;
        ++tries;
        successes += r.success;
        const WorldItem& raked = world.items()[std::size_t(*r.itemId)];
        QCOMPARE(raked.pickedUp, r.success);
        if (raked.kind == ItemKind::PaperBag) {
            ++bagTries;
            bagSuccesses += r.success;
        }
    }
    qInfo("rake: %d of %d cycles picked an item; paper bags %d of %d", successes, tries, bagSuccesses, bagTries);
    QVERIFY(successes > 0.7 * tries && successes < 0.95 * tries);
    QVERIFY(bagSuccesses < 0.4 * bagTries);
    QVERIFY(!rake.cycle(world, {-50, -50}, 0).itemId); // nothing in reach: nothing picked
}

QTEST_GUILESS_MAIN(TestPerception)
#include "test_perception.moc"
