#include "parkbot/sim/camera_renderer.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/sim/item_sprites.hpp"
#include "parkbot/sim/patch_compositor.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace parkbot::sim {

CameraRenderer::CameraRenderer(const CameraParameters& parameters, RandomSource random)
    : p_(parameters)
    , random_(random)
{
    if (!(p_.patchSize_m > 0.0) || p_.renderSize_px < 16 || p_.renderSize_px > 600)
        throw Error("camera: patch size must be positive and render size 16..600 px");
}

Point2 CameraRenderer::patchCentre_m(const RobotTruth& robot) const
{
    return robot.position_m + p_.lookAhead_m * Point2{std::cos(robot.yaw_rad), std::sin(robot.yaw_rad)};
}

const cv::Mat& CameraRenderer::spriteOf(const WorldItem& item)
{
    auto it = sprites_.find(item.id);
    if (it == sprites_.end() || it->second.first != item.lookSeed)
        it = sprites_.insert_or_assign(item.id, std::pair{item.lookSeed, renderItemSprite(appearanceOf(item),
                                                                                          0.5 * p_.patchSize_m / p_.renderSize_px)})
                 .first;
    return it->second.second;
}

cv::Mat CameraRenderer::render(const SimWorld& world, const RobotTruth& robot)
{
    const int n = p_.renderSize_px;
    const Point2 centre = patchCentre_m(robot);
    const Point2 fwd{std::cos(robot.yaw_rad), std::sin(robot.yaw_rad)};
    const Point2 left{-fwd.y, fwd.x};
    const double pixel_m = p_.patchSize_m / n;
    // Image axes of a ground direction: x = the robot's right, y = backwards (image down).
    const auto imageDirection = [&](Point2 d) { return cv::Point2d(-dot(d, left), -dot(d, fwd)); };

    // The lawn, pixel by pixel from the world (the same ground point, the same grass).
    cv::Mat small(n, n, CV_8UC3);
    for (int r = 0; r < n; ++r) {
        auto* row = small.ptr<cv::Vec3b>(r);
        for (int c = 0; c < n; ++c) {
            // Image up = forward, image right = robot's right.
            const double ahead = (0.5 * n - (r + 0.5)) * pixel_m;
            const double right = ((c + 0.5) - 0.5 * n) * pixel_m;
            std::uint8_t bgr[3];
            world.grassColour(centre + ahead * fwd - right * left, bgr);
            row[c] = {bgr[0], bgr[1], bgr[2]};
        }
    }
    // The items that can touch the patch, each with its contact shadow, in the world's order.
    const Point2 sunShadow = world.shadowOffset_m();
    for (const WorldItem& item : world.items()) {
        if (item.pickedUp || distance_m(item.position_m, centre) >= 0.75 * p_.patchSize_m + item.length_m)
            continue;
        ItemPlacement where;
        const cv::Point2d at = imageDirection(item.position_m - centre);
        where.centre_px = {at.x / pixel_m + 0.5 * n - 0.5, at.y / pixel_m + 0.5 * n - 0.5};
        const cv::Point2d axis = imageDirection({std::cos(item.yaw_rad), std::sin(item.yaw_rad)});
        where.yaw_rad = std::atan2(-axis.y, axis.x); // counter-clockwise on screen, image y down
        where.pixel_m = pixel_m;
        where.shadowDirection = imageDirection(sunShadow);
        compositeSprite(small, spriteOf(item), 0.5 * pixel_m, where);
    }
    // Light: the trees' shadows and the robot's own (its footprint displaced by a short sun shadow).
    const Point2 shadowDir = (1.0 / std::max(1e-9, norm(sunShadow))) * sunShadow;
    const Point2 bodyShadowCentre = robot.position_m + 0.5 * shadowDir;
    const double halfL = 0.5 * p_.robotFootprint_m.x, halfW = 0.5 * p_.robotFootprint_m.y;
    for (int r = 0; r < n; ++r) {
        auto* row = small.ptr<cv::Vec3b>(r);
        for (int c = 0; c < n; ++c) {
            const double ahead = (0.5 * n - (r + 0.5)) * pixel_m;
            const double right = ((c + 0.5) - 0.5 * n) * pixel_m;
            const Point2 p = centre + ahead * fwd - right * left;
            double light = world.treeLight(p);
            const Point2 rel = p - bodyShadowCentre;
            if (std::abs(dot(rel, fwd)) <= halfL && std::abs(dot(rel, left)) <= halfW)
                light = std::min(light, 0.5);
            if (light < 1.0)
                for (int k = 0; k < 3; ++k)
                    row[c][k] = static_cast<std::uint8_t>(std::clamp(row[c][k] * light, 0.0, 255.0));
        }
    }
    // Sensor noise at the rendered resolution (a real sensor's noise is also smoothed by the
    // down-scaling its driver does), then up to 300 x 300.
    if (p_.pixelNoise > 0) {
        cv::Mat noise(small.size(), CV_16SC3);
        cv::RNG rng(static_cast<std::uint64_t>(random_.uniform(0, 4294967295.0)));
        rng.fill(noise, cv::RNG::NORMAL, 0, p_.pixelNoise);
        cv::Mat wide;
        small.convertTo(wide, CV_16SC3);
        wide += noise;
        wide.convertTo(small, CV_8UC3); // saturating
    }
    cv::Mat frame;
    cv::resize(small, frame, {300, 300}, 0, 0, cv::INTER_LINEAR);
    return frame;
}

} // namespace parkbot::sim
