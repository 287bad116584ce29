// sim_pass_bench [MODEL...]: does the paper's rule fire for an item the camera's patch passes at
// a lateral offset? For each of three seeded worlds' litter items (35 each, the photo look), at
// a random heading, the patch drives straight over the item's line at 0.4 m/s and 20 frames/s
// (2 cm a frame) from 0.2 m before to 0.2 m after it, offset sideways by d; every frame goes
// through the classifier and TrashDecisionRule at the classifier's frame threshold, as the robot
// runs it (a model's card threshold, 0.5 for colour; a trigger when more than 0.9 of the last 10
// frames are trash). Prints, per offset, the items triggered and the frames called trash.
// The mission's lanes are 0.27 m apart, so an item between two lanes passes one of them at
// 0.135 m at worst (plus cross-track error). Frames only, no autonomy: scripts/camera-rate-trials
// runs whole trials.
#include "parkbot/core/error.hpp"
#include "parkbot/perception/classifier_factory.hpp"
#include "parkbot/perception/decision_rule.hpp"
#include "parkbot/sim/camera_renderer.hpp"

#include <cmath>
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
        models = {"default"};
    const std::vector<double> offsets_m{0.0, 0.05, 0.09, 0.11, 0.125, 0.135, 0.145, 0.16};
    const Ring boundary{{0, 0}, {30, 0}, {30, 20}, {0, 20}};
    const Field field("lawn", LocalFrame({37.0, -122.0, 0.0}), boundary, {});
    try {
        for (const std::string& spec : models) {
            perception::LoadedClassifier c = perception::makeClassifier(spec);
            perception::DecisionParameters rule;
            rule.frameThreshold = c.frameThreshold;
            std::printf("model %s, frame threshold %.2f\n  offset_m  triggered  trash_frames  (by kind: triggered/items)\n", spec.c_str(),
                        rule.frameThreshold);
            for (const double d : offsets_m) {
                int items = 0, triggered = 0, trashFrames = 0, frames = 0;
                std::map<std::string, std::pair<int, int>> byKind;
                for (std::uint64_t seed = 1; seed <= 3; ++seed) {
                    WorldParameters wp;
                    wp.seed = seed;
                    wp.trashCount = 35;
                    wp.distractorCount = 0;
                    wp.photoGrass = true;
                    const SimWorld world(field, wp);
                    CameraRenderer camera({}, RandomSource(seed, 7));
                    RandomSource random(seed, 9);
                    for (const WorldItem& item : world.items()) {
                        if (!isTrash(item.kind))
                            continue;
                        const double yaw = random.uniform(-M_PI, M_PI);
                        const Point2 along{std::cos(yaw), std::sin(yaw)}, left{-std::sin(yaw), std::cos(yaw)};
                        const double side = random.uniform(0, 1) < 0.5 ? -1 : 1; // either side of the patch
                        perception::TrashDecisionRule decide(rule);
                        bool fired = false;
                        for (int k = 0; k <= 20; ++k) {
                            const double s = -0.2 + 0.02 * k; // the item relative to the patch centre, along
                            const Point2 centre = item.position_m - s * along + side * d * left;
                            RobotTruth pose;
                            pose.yaw_rad = yaw;
                            pose.position_m = centre - camera.parameters().lookAhead_m * along;
                            const double p = c.classifier->trashProbability(camera.render(world, pose));
                            trashFrames += p >= rule.frameThreshold;
                            ++frames;
                            fired = decide.addFrame(0.05 * k, p).trigger || fired;
                        }
                        ++items;
                        triggered += fired;
                        auto& kind = byKind[itemKindName(item.kind)];
                        kind.first += fired;
                        ++kind.second;
                    }
                }
                std::printf("  %6.3f    %3d/%-3d    %5.1f %%     ", d, triggered, items, 100.0 * trashFrames / frames);
                for (const auto& [kind, v] : byKind)
                    std::printf(" %s %d/%d", kind.c_str(), v.first, v.second);
                std::printf("\n");
            }
        }
    } catch (const Error& e) {
        std::fprintf(stderr, "sim_pass_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}
