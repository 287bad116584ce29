#pragma once
// The robot's downward camera: a 300 x 300 image of the 0.3 m x 0.3 m patch of lawn ahead of
// the robot, rendered from the world with sensor noise: the lawn from tiles of real grass photos
// (grass_ground.hpp), the items as drawn top views with contact shadows (item_sprites.hpp,
// patch_compositor.hpp), then the trees' shadows and the robot's own. Image up is the robot's
// forward direction.

#include "parkbot/sim/random_source.hpp"
#include "parkbot/sim/sim_world.hpp"
#include "parkbot/sim/skid_steer_robot.hpp"

#include <opencv2/core/mat.hpp>

#include <map>

namespace parkbot::sim {

struct CameraParameters {
    double patchSize_m = 0.3;        ///< side of the square patch seen
    double lookAhead_m = 0.45;       ///< patch centre ahead of the robot's reference point
    int renderSize_px = 100;         ///< rendered at this size (3 mm pixels), then scaled to 300 (speed)
    double pixelNoise = 6.0;         ///< sensor noise, grey levels (1 sigma)
    Point2 robotFootprint_m{0.6, 0.5}; ///< length and width of the body (for its shadow)
};

class CameraRenderer {
public:
    CameraRenderer(const CameraParameters& parameters, RandomSource random);
    /// The frame for the robot's true pose.
    cv::Mat render(const SimWorld& world, const RobotTruth& robot);
    /// Where the patch centre is for a pose.
    Point2 patchCentre_m(const RobotTruth& robot) const;
    const CameraParameters& parameters() const { return p_; }

private:
    /// The item's sprite at half the rendered pixel size, drawn once per item.
    const cv::Mat& spriteOf(const WorldItem& item);

    CameraParameters p_;
    RandomSource random_;
    std::map<int, std::pair<std::uint64_t, cv::Mat>> sprites_; ///< by item id: look seed, BGRA sprite
};

} // namespace parkbot::sim
