// Costs of the onboard loop's parts per call, to size the control and camera rates:
// rendering a simulated frame, classifying it, an EKF cycle, a guidance step, a geofence check.
// Run: build/bin/autonomy_bench [--benchmark_filter=...]
#include "parkbot/field/field_io.hpp"
#include "parkbot/guidance/path_follower.hpp"
#include "parkbot/localization/ekf_localizer.hpp"
#include "parkbot/perception/colour_classifier.hpp"
#include "parkbot/safety/geofence.hpp"
#include "parkbot/sim/camera_renderer.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>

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

} // namespace

BENCHMARK_MAIN();
