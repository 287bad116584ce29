#include "parkbot/sim/sim_rig.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::sim {

SimRig::SimRig(const SimWorld& world, const RigParameters& parameters, Point2 start_m, double startYaw_rad)
    : p_(parameters)
    , world_(world)
    , robot_(parameters.body, RandomSource(parameters.seed, 1), start_m, startYaw_rad)
    , gyro_(parameters.gyro, RandomSource(parameters.seed, 2))
    , encoders_(parameters.encoders, RandomSource(parameters.seed, 3))
    , gnss_(parameters.gnss, RandomSource(parameters.seed, 4))
    , camera_(parameters.camera, RandomSource(parameters.seed, 5))
    , rake_(parameters.rake, RandomSource(parameters.seed, 6))
{
}

double SimRig::itemReach_m(const WorldItem& item) { return 0.5 * std::max(item.length_m, item.width_m); }

bool SimRig::patchCovers(const RobotTruth& pose, Point2 p, double margin_m) const
{
    const Point2 d = p - camera_.patchCentre_m(pose);
    const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
    const double half = 0.5 * p_.camera.patchSize_m + margin_m;
    return std::abs(c * d.x + s * d.y) <= half && std::abs(-s * d.x + c * d.y) <= half;
}

RigSamples SimRig::step(double speed_mps, double yawRate_radps)
{
    if (rakeDone_s_)
        speed_mps = yawRate_radps = 0.0; // the rake is down: the robot does not move
    robot_.step(p_.step_s, speed_mps, yawRate_radps);
    const RobotTruth& t = robot_.truth();
    RigSamples out;
    if (corrections_ && t.t_s + 1e-9 >= nextRtcm_s_) {
        gnss_.correctionsReceived(t.t_s);
        nextRtcm_s_ = t.t_s + p_.rtcmInterval_s;
    }
    out.gyro = gyro_.read(t, p_.step_s);
    out.odometry = encoders_.read(t, p_.step_s);
    out.gnss = gnss_.poll(t);
    if (t.t_s + 1e-9 >= nextFrame_s_) {
        nextFrame_s_ += 1.0 / p_.cameraRate_hz;
        out.frameDue = true;
        for (const WorldItem& item : world_.items())
            // One criterion for every stage (Table IV nests): any part of the item under the
            // patch, as for a detection below; the centre alone missed items seen at an edge.
            if (isTrash(item.kind) && !item.pickedUp && patchCovers(t, item.position_m, itemReach_m(item)))
                drivenOver_.insert(item.id);
    }
    out.battery_percent = std::max(0.0, 100.0 - p_.batteryDrain_percentPerHour * t.t_s / 3600.0);
    return out;
}

cv::Mat SimRig::renderFrame() { return camera_.render(world_, robot_.truth()); }

void SimRig::noteDetection(double)
{
    bool any = false;
    for (const WorldItem& item : world_.items())
        // Any part of the item in view counts: the camera saw it, even if its centre had left.
        if (isTrash(item.kind) && !item.pickedUp &&
            patchCovers(robot_.truth(), item.position_m, itemReach_m(item))) {
            detected_.insert(item.id);
            drivenOver_.insert(item.id); // in view now, so the patch is over it (between frames too)
            any = true;
        }
    falseDetections_ += any ? 0 : 1;
}

void SimRig::start(double t_s, Point2)
{
    // Where the autonomy believes the litter is does not move the rake: it acts under the patch.
    rakeDone_s_ = t_s + p_.rake.cycle_s;
}

std::optional<autonomy::PickupOutcome> SimRig::poll(double t_s)
{
    if (!rakeDone_s_ || t_s + 1e-9 < *rakeDone_s_)
        return std::nullopt;
    rakeDone_s_.reset();
    const RakeResult r = rake_.cycle(world_, camera_.patchCentre_m(robot_.truth()), t_s);
    autonomy::PickupOutcome o;
    o.success = r.success;
    if (!r.itemId)
        o.detail = "nothing under the rake";
    else {
        const WorldItem& item = world_.items()[static_cast<std::size_t>(*r.itemId)];
        o.detail = (r.success ? "bin sensor: " : "missed: ") + itemKindName(item.kind);
        if (r.success && !isTrash(item.kind))
            ++distractorsPicked_;
    }
    return o;
}

TrialScore SimRig::score() const
{
    TrialScore s;
    s.trash = world_.trashCount();
    s.drivenOver = static_cast<int>(drivenOver_.size());
    for (int id : detected_)
        s.detected += drivenOver_.count(id) ? 1 : 0;
    for (const WorldItem& item : world_.items()) {
        if (!isTrash(item.kind) || !item.pickedUp)
            continue;
        ++s.picked;
        s.pickedOfDetected += detected_.count(item.id) && drivenOver_.count(item.id) ? 1 : 0;
    }
    s.distractorsPicked = distractorsPicked_;
    s.falseDetections = falseDetections_;
    return s;
}

} // namespace parkbot::sim
