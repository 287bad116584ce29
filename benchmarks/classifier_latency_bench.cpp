// Latency of a trash classifier per 300 x 300 frame, as the robot runs it: one core
// (cv::setNumThreads(1)), one frame at a time; median, p95 and mean over the frames (the first
// few are warm-up and not counted). The target: <= 5 ms per frame on one core.
// Run:
//   build/bin/classifier_latency_bench [--frames 200] [--threads 1] [--images DIR] [MODEL...]
// MODEL: a model file, "default" or "colour" (default: colour and, where installed, default).
// Frames: the simulated camera over a seeded demo park (litter, leaves, shadows), or the images
// under DIR (recursively) resized to 300 x 300.
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/perception/classifier_factory.hpp"
#include "parkbot/perception/evaluation.hpp"
#include "parkbot/sim/camera_renderer.hpp"

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace parkbot;

namespace {

constexpr int kWarmUp = 5;

std::vector<cv::Mat> simulatedFrames(int n)
{
    const char* data = std::getenv("PARKBOT_SHARED_DATA");
    const std::string dir = data ? data : PARKBOT_DEFAULT_SHARED_DATA;
    const Field field = loadFieldFile(dir + "/fields/demo-park.geojson").fields.at(0);
    sim::WorldParameters wp;
    wp.trashCount = 50;
    wp.distractorCount = 50;
    const sim::SimWorld world(field, wp);
    sim::CameraRenderer camera({}, sim::RandomSource(1, 7));
    std::vector<cv::Mat> frames;
    for (int i = 0; i < n; ++i) {
        sim::RobotTruth pose;
        // Half the frames over an item, half over whatever lies 1 m beside it.
        const auto& item = world.items().at(static_cast<std::size_t>(i) % world.items().size());
        pose.position_m = item.position_m + Point2{i % 2 ? 1.0 : 0.0, 0.0} - Point2{camera.parameters().lookAhead_m, 0.0};
        frames.push_back(camera.render(world, pose).clone());
    }
    return frames;
}

std::vector<cv::Mat> imageFrames(const std::string& dir, int n)
{
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
        const std::string ext = e.path().extension().string();
        if (e.is_regular_file() && (ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".JPG"))
            files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty())
        throw Error(dir + ": no images");
    std::vector<cv::Mat> frames;
    for (int i = 0; i < n; ++i)
        frames.push_back(perception::readFrame(files[static_cast<std::size_t>(i) % files.size()]));
    return frames;
}

double percentile(std::vector<double> v, double q)
{
    std::sort(v.begin(), v.end());
    const double pos = q * double(v.size() - 1);
    const auto lo = static_cast<std::size_t>(pos);
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
}

} // namespace

int main(int argc, char** argv)
{
    int frames = 200, threads = 1;
    std::string images;
    std::vector<std::string> models;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--frames" && i + 1 < argc)
            frames = std::max(1, std::atoi(argv[++i]));
        else if (a == "--threads" && i + 1 < argc)
            threads = std::max(1, std::atoi(argv[++i]));
        else if (a == "--images" && i + 1 < argc)
            images = argv[++i];
        else if (a == "--help" || a == "-h") {
            std::printf("usage: classifier_latency_bench [--frames N] [--threads N] [--images DIR] [MODEL...]\n");
            return 0;
        } else
            models.push_back(a);
    }
    if (models.empty()) {
        models.push_back("colour");
        try {
            models.push_back(perception::defaultModelPath());
        } catch (const Error&) {
            std::fprintf(stderr, "(no default model installed: colour only)\n");
        }
    }
    try {
        cv::setNumThreads(threads);
        const std::vector<cv::Mat> input = images.empty() ? simulatedFrames(frames + kWarmUp) : imageFrames(images, frames + kWarmUp);
        std::printf("%d frames of 300x300 (%s), %d OpenCV thread(s)\n", frames,
                    images.empty() ? "simulated camera, demo park" : images.c_str(), threads);
        std::printf("%-44s %9s %9s %9s %9s\n", "model", "median_ms", "p95_ms", "mean_ms", "max_ms");
        for (const std::string& spec : models) {
            perception::LoadedClassifier c = perception::makeClassifier(spec);
            std::vector<double> ms;
            double sink = 0;
            for (std::size_t i = 0; i < input.size(); ++i) {
                const auto t0 = std::chrono::steady_clock::now();
                sink += c.classifier->trashProbability(input[i]);
                const double dt = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                if (static_cast<int>(i) >= kWarmUp)
                    ms.push_back(dt);
            }
            double mean = 0;
            for (double v : ms)
                mean += v / double(ms.size());
            const std::string name = c.identity.describe().substr(0, 44);
            std::printf("%-44s %9.3f %9.3f %9.3f %9.3f   (mean p %.3f)\n", name.c_str(), percentile(ms, 0.5),
                        percentile(ms, 0.95), mean, *std::max_element(ms.begin(), ms.end()), sink / double(input.size()));
        }
    } catch (const Error& e) {
        std::fprintf(stderr, "classifier_latency_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}
