// sim_camera_bench [MODEL...]: the simulated camera as the classifiers see it. For each look of the
// lawn (photo: the grass atlas; flat: the older procedural colours) and each classifier (MODEL: a
// model file, default or colour; default both), over three seeded worlds of 35 litter items and 30
// distractors on a 30 x 20 m lawn with a tree: the share of frames called trash (p >= 0.5) with
// each kind in the patch (centre within 5 cm of the middle, any heading) and on empty lawn (no item
// within 0.4 m), and the render time per frame. Frames only, not the decision rule over 10 frames
// (scripts/camera-rate-trials runs whole trials).
#include "parkbot/core/error.hpp"
#include "parkbot/perception/classifier_factory.hpp"
#include "parkbot/sim/camera_renderer.hpp"

#include <chrono>
#include <ctime>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace parkbot;
using namespace parkbot::sim;

int main(int argc, char** argv)
{
    std::vector<std::string> models;
    for (int i = 1; i < argc; ++i)
        models.emplace_back(argv[i]);
    if (models.empty())
        models = {"colour", "default"};
    const Ring boundary{{0, 0}, {30, 0}, {30, 20}, {0, 20}};
    const Obstacle tree{"oak tree", {{10, 10}, {10, 11}, {11, 11}, {11, 10}}};
    const Field field("lawn", LocalFrame({37.0, -122.0, 0.0}), boundary, {tree});
    try {
        for (const bool photo : {true, false}) {
            // The frames once per look (the same frames for every classifier).
            struct Frame {
                std::string kind;
                cv::Mat image;
            };
            std::vector<Frame> frames;
            double render_ms = 0, renderCpu_ms = 0; // wall and this process's CPU time
            for (std::uint64_t seed = 1; seed <= 3; ++seed) {
                WorldParameters wp;
                wp.seed = seed;
                wp.trashCount = 35;
                wp.distractorCount = 30;
                wp.photoGrass = photo;
                const SimWorld world(field, wp);
                CameraRenderer camera({}, RandomSource(seed, 7));
                RandomSource random(seed, 8);
                const auto take = [&](const std::string& kind, Point2 centre, double yaw) {
                    RobotTruth pose;
                    pose.yaw_rad = yaw;
                    pose.position_m = centre - camera.parameters().lookAhead_m * Point2{std::cos(yaw), std::sin(yaw)};
                    const auto t0 = std::chrono::steady_clock::now();
                    const std::clock_t c0 = std::clock();
                    frames.push_back({kind, camera.render(world, pose)});
                    renderCpu_ms += 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
                    render_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                };
                for (const WorldItem& item : world.items())
                    take(itemKindName(item.kind), item.position_m + Point2{random.uniform(-0.05, 0.05), random.uniform(-0.05, 0.05)},
                         random.uniform(-3, 3));
                for (int i = 0; i < 60; ++i) {
                    const Point2 c{random.uniform(1, 29), random.uniform(1, 19)};
                    const double yaw = random.uniform(-3, 3);
                    if (world.itemsNear(c, 0.4).empty())
                        take("(empty lawn)", c, yaw);
                }
            }
            std::printf("look %s: %zu frames, render %.2f ms wall, %.2f ms CPU per frame (the first sight of an item "
                        "draws its sprite)\n",
                        photo ? "photo" : "flat", frames.size(), render_ms / static_cast<double>(frames.size()),
                        renderCpu_ms / static_cast<double>(frames.size()));
            for (const std::string& spec : models) {
                perception::LoadedClassifier c = perception::makeClassifier(spec);
                std::map<std::string, std::pair<int, int>> calls; // trash calls, frames
                for (const Frame& f : frames) {
                    auto& k = calls[f.kind];
                    k.first += c.classifier->trashProbability(f.image) >= 0.5;
                    ++k.second;
                }
                std::printf("  %-16s", spec.c_str());
                for (const auto& [kind, v] : calls)
                    std::printf(" %s %d/%d", kind.c_str(), v.first, v.second);
                std::printf("\n");
            }
        }
    } catch (const Error& e) {
        std::fprintf(stderr, "sim_camera_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}
