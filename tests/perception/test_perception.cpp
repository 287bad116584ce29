// Perception on simulated frames: the decision rule of the paper, and the colour classifier
// scored on frames the camera renders over seeded worlds (never on the ground truth).
#include "parkbot/core/error.hpp"
#include "parkbot/perception/colour_classifier.hpp"
#include "parkbot/perception/decision_rule.hpp"
#include "parkbot/sim/camera_renderer.hpp"
#include "parkbot/sim/rake_model.hpp"

#include <QTest>

#include <opencv2/imgcodecs.hpp>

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
    std::map<ItemKind, std::pair<int, int>> perKind; ///< hits, frames
};

Scores scoreColourClassifier(std::uint64_t seed, const char* dumpDir = nullptr)
{
    WorldParameters wp;
    wp.seed = seed;
    wp.trashCount = 35;
    wp.distractorCount = 30;
    const SimWorld world(lawn(), wp);
    CameraRenderer cam({}, RandomSource(seed, 7));
    ColourClassifier classifier;
    RandomSource random(seed, 8);
    Scores s;
    for (const WorldItem& item : world.items()) {
        // The item somewhere in the patch, the robot at any heading.
        const Point2 jitter{random.uniform(-0.05, 0.05), random.uniform(-0.05, 0.05)};
        const cv::Mat frame = cam.render(world, lookingAt(cam, item.position_m + jitter, random.uniform(-3, 3)));
        const bool trash = classifier.trashProbability(frame) >= 0.5;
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
    void frameOfTheWrongSizeIsRefused();
    void colourClassifierSeesRenderedLitter();
    void worldIsDeterministicAndOnTheLawn();
    void rakeRemovesWhatItPicks();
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
        for (const auto& [k, v] : s.perKind) {
            total.perKind[k].first += v.first;
            total.perKind[k].second += v.second;
        }
    }
    for (const auto& [k, v] : total.perKind)
        qInfo("%-10s %d of %d frames called trash", itemKindName(k).c_str(), v.first, v.second);
    qInfo("trash %d/%d, empty lawn false %d/%d, distractors false %d/%d", total.trashHits, total.trashFrames,
          total.grassFalse, total.grassFrames, total.distractorFalse, total.distractorFrames);
    QVERIFY(total.trashHits >= 0.8 * total.trashFrames);
    QVERIFY(total.grassFalse <= 0.05 * total.grassFrames);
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
