#include "parkbot/sim/camera_renderer.hpp"

#include "parkbot/core/error.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace parkbot::sim {

namespace {

bool insideItem(const WorldItem& item, Point2 p)
{
    const Point2 d = p - item.position_m;
    const double c = std::cos(item.yaw_rad), s = std::sin(item.yaw_rad);
    const double u = c * d.x + s * d.y, v = -s * d.x + c * d.y; // item frame
    const double hu = 0.5 * item.length_m, hv = 0.5 * item.width_m;
    if (item.shape == ItemShape::Ellipse)
        return (u * u) / (hu * hu) + (v * v) / (hv * hv) <= 1.0;
    return std::abs(u) <= hu && std::abs(v) <= hv;
}

} // namespace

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

cv::Mat CameraRenderer::render(const SimWorld& world, const RobotTruth& robot)
{
    const int n = p_.renderSize_px;
    const Point2 centre = patchCentre_m(robot);
    const Point2 fwd{std::cos(robot.yaw_rad), std::sin(robot.yaw_rad)};
    const Point2 left{-fwd.y, fwd.x};
    const double pixel_m = p_.patchSize_m / n;

    // Only items that can touch the patch.
    std::vector<const WorldItem*> near;
    for (const WorldItem& item : world.items())
        if (!item.pickedUp && distance_m(item.position_m, centre) < 0.75 * p_.patchSize_m + item.length_m)
            near.push_back(&item);

    // The robot's own shadow: its footprint displaced by a short sun shadow.
    const Point2 shadowDir = (1.0 / std::max(1e-9, norm(world.shadowOffset_m()))) * world.shadowOffset_m();
    const Point2 bodyShadowCentre = robot.position_m + 0.5 * shadowDir;
    const double halfL = 0.5 * p_.robotFootprint_m.x, halfW = 0.5 * p_.robotFootprint_m.y;

    cv::Mat small(n, n, CV_8UC3);
    for (int r = 0; r < n; ++r) {
        auto* row = small.ptr<cv::Vec3b>(r);
        for (int c = 0; c < n; ++c) {
            // Image up = forward, image right = robot's right.
            const double ahead = (0.5 * n - (r + 0.5)) * pixel_m;
            const double right = ((c + 0.5) - 0.5 * n) * pixel_m;
            const Point2 p = centre + ahead * fwd - right * left;
            std::uint8_t bgr[3];
            world.grassColour(p, bgr);
            for (const WorldItem* item : near)
                if (insideItem(*item, p))
                    std::copy(item->bgr, item->bgr + 3, bgr);
            double light = world.treeLight(p);
            const Point2 rel = p - bodyShadowCentre;
            if (std::abs(dot(rel, fwd)) <= halfL && std::abs(dot(rel, left)) <= halfW)
                light = std::min(light, 0.5);
            for (int k = 0; k < 3; ++k)
                row[c][k] = static_cast<std::uint8_t>(std::clamp(bgr[k] * light, 0.0, 255.0));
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
