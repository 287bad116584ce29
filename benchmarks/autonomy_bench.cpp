// Costs of the onboard loop's parts per call, to size the control and camera rates:
// rendering a simulated frame, classifying it, an EKF cycle, a guidance step, a geofence check.
// Run: build/bin/autonomy_bench [--benchmark_filter=...]
// Trial mode: build/bin/autonomy_bench --trial [--seeds A-B] [--items] runs the in-process
// simulated trial (tests/autonomy/trial_harness) on the paper field with 10 litter items and 10
// distractors for each seed and prints the paper's stages per seed and their mean (issue 4).
// --items lists every item's fate, detection and rake cycle; --dump DIR writes the thumbnails.
// Debugging aids (environment): PARKBOT_TRIAL_LINES=1 prints the status lines, PARKBOT_TRIAL_PATH=1
// the planned path, PARKBOT_TRIAL_CLOSEST=1 the nearest true patch centre to each item, and
// PARKBOT_TRIAL_WATCH=ID classifies every frame taken with the patch within 0.2 m of item ID.
#include "parkbot/field/field_io.hpp"
#include "parkbot/guidance/path_follower.hpp"
#include "parkbot/localization/ekf_localizer.hpp"
#include "parkbot/perception/colour_classifier.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "parkbot/safety/geofence.hpp"
#include "parkbot/sim/camera_renderer.hpp"

#include <benchmark/benchmark.h>

#include "trial_harness.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace parkbot;

namespace {

Field demoPark()
{
    const char* data = std::getenv("PARKBOT_SHARED_DATA");
    const std::string dir = data ? data : PARKBOT_DEFAULT_SHARED_DATA;
    return loadFieldFile(dir + "/fields/demo-park.geojson").fields.at(0);
}

void BM_RenderFrame(benchmark::State& state)
{
    const Field field = demoPark();
    sim::WorldParameters wp;
    wp.trashCount = 50;
    wp.distractorCount = 50;
    const sim::SimWorld world(field, wp);
    sim::CameraRenderer camera({}, sim::RandomSource(1, 7));
    sim::RobotTruth pose;
    pose.position_m = world.items().at(0).position_m;
    for (auto _ : state) {
        pose.yaw_rad += 0.01;
        benchmark::DoNotOptimize(camera.render(world, pose));
    }
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond);

void BM_ColourClassifier(benchmark::State& state)
{
    const Field field = demoPark();
    const sim::SimWorld world(field, {});
    sim::CameraRenderer camera({}, sim::RandomSource(1, 7));
    sim::RobotTruth pose;
    pose.position_m = world.items().at(0).position_m;
    const cv::Mat frame = camera.render(world, pose);
    perception::ColourClassifier classifier;
    for (auto _ : state)
        benchmark::DoNotOptimize(classifier.trashProbability(frame));
}
BENCHMARK(BM_ColourClassifier)->Unit(benchmark::kMillisecond);

void BM_EkfCycle(benchmark::State& state)
{
    // One 50 Hz cycle: a gyro and an odometry update, and a GNSS fix every 50th.
    localization::EkfLocalizer ekf;
    double t = 0;
    long i = 0;
    for (auto _ : state) {
        t += 0.02;
        ekf.addGyro({t, 0.001});
        ekf.addOdometry({t, 0.004, 0.004, 0.02});
        if (++i % 50 == 0)
            ekf.addGnss({t, localization::FixType::RtkFixed, {0.2 * t, 0.0}, 0.01, Point2{0.2, 0.0}, 0.03});
        benchmark::DoNotOptimize(ekf.estimate());
    }
}
BENCHMARK(BM_EkfCycle);

void BM_GuidanceStep(benchmark::State& state)
{
    std::vector<Point2> path;
    for (int i = 0; i < 200; ++i) {
        path.push_back({0.0, 0.3 * i});
        path.push_back({50.0, 0.3 * i});
    }
    guidance::PathFollower follower(path);
    for (auto _ : state)
        benchmark::DoNotOptimize(follower.update({10.0, 0.01}, 0.0));
}
BENCHMARK(BM_GuidanceStep);

void BM_GeofenceCheck(benchmark::State& state)
{
    const safety::Geofence fence(demoPark());
    for (auto _ : state)
        benchmark::DoNotOptimize(fence.check({0.0, 0.0}, 0.3, 0.2));
}
BENCHMARK(BM_GeofenceCheck);

Field paperField()
{
    const char* data = std::getenv("PARKBOT_SHARED_DATA");
    const std::string dir = data ? data : PARKBOT_DEFAULT_SHARED_DATA;
    return loadFieldFile(dir + "/fields/paper-trial-field.geojson").fields.at(0);
}

/// The trial mode: one line per seed, then the mean over the seeds.
int runTrials(std::uint64_t firstSeed, std::uint64_t lastSeed, bool listItems, const char* dumpDir)
{
    const Field field = paperField();
    if (std::getenv("PARKBOT_TRIAL_PATH")) {
        for (const Point2& w : planning::planCoverage(field, test::trialPlanner()).waypoints_local)
            std::printf("wp %.3f %.3f\n", w.x, w.y);
        for (const Obstacle& o : field.obstacles())
            for (const Point2& v : o.ring)
                std::printf("obstacle %.3f %.3f\n", v.x, v.y);
        for (const Point2& v : field.boundary())
            std::printf("boundary %.3f %.3f\n", v.x, v.y);
    }
    std::printf("paper field, 10 litter + 10 distractors, colour classifier, EKF, RTK fixed throughout\n");
    std::printf("%4s %9s %9s %9s %9s %8s %8s %8s %8s %6s %6s %6s %6s %7s %7s\n", "seed", "navig", "detect",
                "pickup", "total", "time_s", "pos_rms", "xt_rms", "xt_max", "false", "distr", "tried", "retry",
                "nothing", "wall_s");
    double sumNav = 0, sumDet = 0, sumPick = 0, sumTot = 0, sumT = 0, sumPos = 0, sumXt = 0, maxXt = 0, sumWall = 0;
    int n = 0, allFinished = 1;
    for (std::uint64_t seed = firstSeed; seed <= lastSeed; ++seed) {
        test::TrialSetup setup;
        setup.seed = seed;
        if (std::getenv("PARKBOT_TRIAL_NO_BACKUP")) // debug: without the back-up before lanes
            setup.config.laneStartBackUp_m = 0.0;
        std::vector<std::pair<double, double>> closest(20, {1e9, 0.0}); // debug: nearest patch centre per item
        if (std::getenv("PARKBOT_TRIAL_CLOSEST"))
            setup.disturb = [&closest](double t, sim::SimRig& rig, bool&) {
                const sim::RobotTruth& tr = rig.truth();
                const Point2 c = tr.position_m + 0.45 * Point2{std::cos(tr.yaw_rad), std::sin(tr.yaw_rad)};
                for (const sim::WorldItem& item : rig.world().items())
                    if (item.id < 20 && distance_m(c, item.position_m) < closest[std::size_t(item.id)].first)
                        closest[std::size_t(item.id)] = {distance_m(c, item.position_m), t};
            };
        if (const char* at = std::getenv("PARKBOT_TRIAL_WHERE")) // debug: the true pose around a time
            setup.disturb = [t0 = std::atof(at)](double t, sim::SimRig& rig, bool&) {
                if (t > t0 - 3 && t < t0 + 1 && std::abs(t * 5 - std::round(t * 5)) < 0.01)
                    std::printf("      where t=%.2f at (%.3f, %.3f) yaw %.3f speed %.3f\n", t, rig.truth().position_m.x,
                                rig.truth().position_m.y, rig.truth().yaw_rad, rig.truth().speed_mps);
            };
        perception::ColourClassifier watcher;
        if (const char* watch = std::getenv("PARKBOT_TRIAL_WATCH")) // debug: classify frames over one item
            setup.disturb = [&watcher, id = std::atoi(watch)](double t, sim::SimRig& rig, bool&) {
                const sim::RobotTruth& tr = rig.truth();
                const Point2 c = tr.position_m + 0.45 * Point2{std::cos(tr.yaw_rad), std::sin(tr.yaw_rad)};
                const sim::WorldItem& item = rig.world().items().at(std::size_t(id));
                if (distance_m(c, item.position_m) > 0.2 || std::fmod(t + 1e-6, 0.1) > 0.02)
                    return;
                const double p = watcher.trashProbability(rig.renderFrame());
                const auto& r = watcher.lastReport();
                std::printf("      watch t=%.2f d=%.3f p=%.2f blobs %d natural %d offlane %d share %.4f\n", t,
                            distance_m(c, item.position_m), p, r.blobs, r.natural, r.offLane, r.share);
            };
        const auto t0 = std::chrono::steady_clock::now();
        const test::TrialOutcome o = test::runTrial(field, setup);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const sim::TrialScore& s = o.score;
        std::printf("%4d %3d/%-2d %3.0f%% %3d/%-2d %3.0f%% %3d/%-2d %3.0f%% %3d/%-2d %3.0f%% %7.0f%s %8.4f %8.4f %8.4f %6d "
                    "%6d %6d %6d %7d %7.1f\n",
                    int(seed), s.drivenOver, s.trash, 100 * s.navigation(), s.detected, s.drivenOver,
                    100 * s.detection(), s.pickedOfDetected, s.detected, 100 * s.pickup(), s.picked, s.trash,
                    100 * s.total(), o.duration_s, o.finished ? " " : "!", o.positionRms_m, o.trueCrossTrackRms_m,
                    o.trueCrossTrackMax_m, s.falseDetections, s.distractorsPicked, o.pickupsTried, o.pickupRetries,
                    o.nothingUnderRake, wall);
        if (listItems) {
            for (const sim::WorldItem& item : o.items)
                std::printf("      item %2d %-10s at (%6.2f, %6.2f) %s%s%s\n", item.id, sim::itemKindName(item.kind).c_str(),
                            item.position_m.x, item.position_m.y, o.drivenOverIds.count(item.id) ? "driven-over " : "",
                            o.detectedIds.count(item.id) ? "detected " : "", item.pickedUp ? "PICKED" : "");
            if (std::getenv("PARKBOT_TRIAL_CLOSEST"))
                for (std::size_t i = 0; i < closest.size(); ++i)
                    std::printf("      closest patch centre to item %zu: %.3f m at t=%.1f\n", i, closest[i].first, closest[i].second);
            for (const autonomy::Detection& d : o.detectionEvents) {
                std::printf("      detection %u t=%7.1f patch (%6.2f, %6.2f) target (%6.2f, %6.2f)%s\n", d.id, d.t_s,
                            d.position_m.x, d.position_m.y, d.target_m.x, d.target_m.y, d.located ? "" : " unlocated");
                if (dumpDir) {
                    const std::string name = std::string(dumpDir) + "/seed" + std::to_string(seed) + "-det" +
                                             std::to_string(d.id) + ".jpg";
                    if (FILE* f = std::fopen(name.c_str(), "wb")) {
                        std::fwrite(d.thumbnailJpeg.data(), 1, d.thumbnailJpeg.size(), f);
                        std::fclose(f);
                    }
                }
            }
            if (std::getenv("PARKBOT_TRIAL_LINES"))
                for (const std::string& line : o.statusLines)
                    std::printf("      | %s\n", line.c_str());
            for (const autonomy::PickupReport& r : o.pickups)
                std::printf("      pickup t=%7.1f det %u %s: %s\n", r.t_s, r.detectionId, r.success ? "ok" : "failed",
                            r.detail.c_str());
        }
        sumNav += s.navigation();
        sumDet += s.detection();
        sumPick += s.pickup();
        sumTot += s.total();
        sumT += o.duration_s;
        sumPos += o.positionRms_m;
        sumXt += o.trueCrossTrackRms_m;
        maxXt = std::max(maxXt, o.trueCrossTrackMax_m);
        sumWall += wall;
        allFinished &= o.finished ? 1 : 0;
        ++n;
    }
    std::printf("mean %9.1f%% %8.1f%% %8.1f%% %8.1f%% %7.0f  %8.4f %8.4f %8.4f (max over seeds)  wall %.1f s in all\n",
                100 * sumNav / n, 100 * sumDet / n, 100 * sumPick / n, 100 * sumTot / n, sumT / n, sumPos / n,
                sumXt / n, maxXt, sumWall);
    std::printf("paper: navigation 100%%, detection 90%%, pickup 89%%, total 80%%, 1007 s (16 min 47 s); mean time "
                "%+.0f s against it%s\n",
                sumT / n - 1007.0, allFinished ? "" : "; a seed marked ! did not finish");
    return allFinished ? 0 : 1;
}

} // namespace

int main(int argc, char** argv)
{
    bool trial = false, listItems = false;
    const char* dumpDir = nullptr;
    std::uint64_t first = 1, last = 3;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--trial"))
            trial = true;
        else if (!std::strcmp(argv[i], "--items"))
            listItems = true;
        else if (!std::strcmp(argv[i], "--dump") && i + 1 < argc)
            dumpDir = argv[++i]; // with --items: each detection's thumbnail as DIR/seedS-detN.jpg
        else if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc) {
            const std::string range = argv[++i];
            const auto dash = range.find('-');
            first = std::stoull(range.substr(0, dash));
            last = dash == std::string::npos ? first : std::stoull(range.substr(dash + 1));
            if (last < first) {
                std::fprintf(stderr, "autonomy_bench: --seeds %s: the last seed is below the first\n", range.c_str());
                return 2;
            }
        }
    }
    if (trial)
        return runTrials(first, last, listItems, dumpDir);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
