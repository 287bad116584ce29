#include "parkbot/autonomy/autonomy.hpp"

#include "parkbot/core/error.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace parkbot::autonomy {

using mission::Failsafe;
using mission::MissionState;

PickupActuator::~PickupActuator() = default;

namespace {

std::unique_ptr<localization::PoseEstimator> makeEstimator(const AutonomyConfig& c)
{
    if (c.localizer == Localizer::PaperTwoFix)
        return std::make_unique<localization::TwoFixDeadReckoning>(c.twoFix);
    return std::make_unique<localization::EkfLocalizer>(c.ekf);
}

std::vector<std::uint8_t> thumbnail(const cv::Mat& frame)
{
    cv::Mat small;
    cv::resize(frame, small, {96, 96}, 0, 0, cv::INTER_AREA);
    std::vector<std::uint8_t> jpeg;
    cv::imencode(".jpg", small, jpeg, {cv::IMWRITE_JPEG_QUALITY, 70});
    return jpeg;
}

} // namespace

double missionSpeedFor_mps(double cameraRate_hz)
{
    if (!(cameraRate_hz >= 1.0 && cameraRate_hz <= 60.0))
        throw Error("mission: camera rate " + std::to_string(cameraRate_hz) + " frames/s must be 1..60");
    return std::min(0.6, 0.02 * cameraRate_hz); // 0.6 m/s: the simulated body's (and a rake robot's) limit
}

guidance::FollowerParameters defaultMissionFollower(double cameraRate_hz)
{
    guidance::FollowerParameters p;
    p.cruiseSpeed_mps = missionSpeedFor_mps(cameraRate_hz);
    // The patch centre is 0.45 m out: at 0.5 rad/s it sweeps 0.23 m/s, so at 10 frames/s litter
    // the turn passes over stays in view for the rule's 10 frames (at 1 rad/s it would not);
    // faster cameras allow faster turns in proportion.
    p.pointTurnMaxYawRate_radps = std::min(1.0, 0.5 * cameraRate_hz / 10.0);
    return p;
}

planning::PlannerParams defaultMissionPlanner()
{
    planning::PlannerParams p;
    p.cell_m = 0.27;
    p.clearance_m = planning::kDefaultClearance_m + 0.5 * (0.3 - p.cell_m);
    return p;
}

bool Autonomy::wantsFrames() const
{
    if (mission_.state() == MissionState::Picking)
        return phase_ == PickupPhase::LookAgain; // stopped over the item after a cycle that missed
    // Point turns are looked at too: at a lane's end the patch sweeps lawn near edges and
    // obstacles that no lane passes over.
    return mission_.state() == MissionState::Running && !returningToStart_ && !backingUp_ &&
           (lastGuidance_.mode == guidance::FollowerMode::Following ||
            lastGuidance_.mode == guidance::FollowerMode::PointTurn);
}

Autonomy::Autonomy(const Field& field, std::vector<Point2> path_m, const AutonomyConfig& config,
                   std::unique_ptr<perception::Classifier> classifier, PickupActuator& actuator)
    : config_(config)
    , estimator_(makeEstimator(config))
    , follower_(std::move(path_m), config.follower)
    , classifier_(std::move(classifier))
    , rule_(config.decision)
    , actuator_(actuator)
    , geofence_(field, config.geofence)
    , link_(config.linkLossTimeout_s)
    , rtkGate_(config.rtkGate)
    , battery_(config.lowBattery_percent, config.batteryRecovered_percent)
{
    if (!classifier_)
        throw Error("autonomy: no classifier given");
    classifierName_ = classifier_->name();
    const std::pair<double, const char*> positive[] = {{config.cameraPatch_m, "camera patch"},
                                                       {config.pickupApproachSpeed_mps, "pickup approach speed"},
                                                       {config.pickupApproachGain_per_s, "pickup approach gain"},
                                                       {config.pickupAlignTolerance_m, "pickup alignment tolerance"},
                                                       {config.pickupApproachTimeout_s, "pickup approach timeout"}};
    for (const auto& [value, what] : positive)
        if (!(value > 0.0) || !std::isfinite(value))
            throw Error(std::string("autonomy: ") + what + " " + std::to_string(value) + " must be positive");
    if (!(config.pickupMaxShift_m >= 0.0) || !(config.settledRadius_m >= 0.0))
        throw Error("autonomy: pickup shift and settled radius must be >= 0 m");
    if (config.maxPickupAttempts < 1 || config.maxPickupAttempts > 10)
        throw Error("autonomy: pickup attempts " + std::to_string(config.maxPickupAttempts) + " must be 1..10");
    if (config.lookAgainFrames < 1 || config.lookAgainFrames > 100)
        throw Error("autonomy: look-again frames " + std::to_string(config.lookAgainFrames) + " must be 1..100");
}

Point2 Autonomy::patchCentre(const localization::PoseEstimate& pose) const
{
    return pose.position_m + config_.cameraLookAhead_m * Point2{std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)};
}

std::optional<Point2> Autonomy::locatedItem(const localization::PoseEstimate& pose) const
{
    const std::optional<cv::Point2d> offset = classifier_->lastTrashOffset();
    if (!offset)
        return std::nullopt;
    const Point2 fwd{std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)};
    const Point2 right{fwd.y, -fwd.x};
    return patchCentre(pose) + (offset->y * config_.cameraPatch_m) * fwd + (offset->x * config_.cameraPatch_m) * right;
}

bool Autonomy::isSettled(std::optional<Point2> item, Point2 patch) const
{
    for (const Point2& s : settled_m_) {
        if (item && distance_m(*item, s) <= config_.settledRadius_m)
            return true;
        if (!item && distance_m(patch, s) < config_.cameraPatch_m)
            return true;
    }
    return false;
}

void Autonomy::push(AutonomyEvent e)
{
    events_.push_back(std::move(e));
    if (events_.size() <= config_.maxQueuedEvents)
        return;
    // Nobody is reading: frame verdicts are the least precious, drop the oldest of those.
    auto it = std::find_if(events_.begin(), events_.end(),
                           [](const AutonomyEvent& ev) { return std::holds_alternative<FrameVerdict>(ev); });
    events_.erase(it != events_.end() ? it : events_.begin());
    ++droppedEvents_;
}

void Autonomy::note(double t_s, const mission::Transition& t)
{
    if (t.reason == "no change")
        return;
    push(MissionChange{t_s, t});
}

void Autonomy::addGnss(const localization::GnssFix& fix)
{
    estimator_->addGnss(fix);
    lastFix_ = fix.type;
    lastHAcc_m_ = fix.hAcc_m;
    rtkGate_.update(fix.t_s, fix.type, estimator_->estimate().positionSigma_m);
}

void Autonomy::batteryLevel(double t_s, double remaining_percent)
{
    battery_percent_ = remaining_percent;
    note(t_s, mission_.setFailsafe(Failsafe::LowBattery, battery_.update(remaining_percent)));
}

mission::Transition Autonomy::command(double t_s, mission::Command c)
{
    const mission::Transition t = mission_.command(c);
    push(MissionChange{t_s, t});
    if (t.accepted && (c == mission::Command::Resume || c == mission::Command::Start))
        rule_.reset(); // frames from before the pause say nothing about here
    return t;
}

void Autonomy::updateFailsafes(double t_s)
{
    const localization::PoseEstimate pose = estimator_->estimate();
    note(t_s, mission_.setFailsafe(Failsafe::LinkLost, link_.lost(t_s)));
    note(t_s, mission_.setFailsafe(Failsafe::RtkNotFixed, rtkGate_.hold(t_s)));
    note(t_s, mission_.setFailsafe(Failsafe::Localization, !pose.valid));
    // The fence is judged on the estimate, with its uncertainty; a robot that does not know where
    // it is holds anyway.
    const bool breach = pose.valid && geofence_.check(pose.position_m, pose.yaw_rad, pose.speed_mps, pose.positionSigma_m).breach;
    note(t_s, mission_.setFailsafe(Failsafe::Geofence, breach));
}

void Autonomy::addFrame(double t_s, const cv::Mat& frameBgr)
{
    if (!wantsFrames())
        return; // frames while stopped, turning in place or raking are not evidence of new litter
    FrameVerdict v;
    v.t_s = t_s;
    v.frame = frames_++;
    v.pTrash = classifier_->trashProbability(frameBgr);
    const localization::PoseEstimate pose = estimator_->estimate();
    const Point2 patch = patchCentre(pose);
    v.patch_m = patch;
    const std::optional<Point2> item = locatedItem(pose);
    if (phase_ == PickupPhase::LookAgain) {
        v.isTrash = v.pTrash >= rule_.parameters().frameThreshold;
        push(v);
        if (v.isTrash && item)
            lookLocated_m_ = item;
        lookAgain(t_s, v.pTrash);
        return;
    }
    // An item a finished pickup left behind (rooted, too large) is not new evidence.
    const bool settled = v.pTrash >= rule_.parameters().frameThreshold && isSettled(item, patch);
    const perception::FrameDecision d = rule_.addFrame(t_s, settled ? 0.0 : v.pTrash);
    v.isTrash = d.frameIsTrash;
    v.movingAverage = d.movingAverage;
    push(v);
    windowPatches_m_.push_back(patch);
    while (static_cast<int>(windowPatches_m_.size()) > rule_.parameters().window)
        windowPatches_m_.pop_front();
    if (!d.trigger)
        return;
    Detection det;
    det.t_s = t_s;
    det.id = ++detections_; // from 1, as the operator counts them
    det.position_m = patch;
    det.located = item.has_value();
    if (item) {
        det.target_m = *item;
    } else {
        // The window's frames all saw it: it lies about where their patches were on average.
        Point2 sum{0.0, 0.0};
        for (const Point2& p : windowPatches_m_)
            sum = sum + p;
        det.target_m = (1.0 / double(windowPatches_m_.size())) * sum;
    }
    windowPatches_m_.clear();
    det.pTrash = v.pTrash;
    det.thumbnailJpeg = thumbnail(frameBgr);
    push(det);
    const mission::Transition t = mission_.pickupTriggered();
    note(t_s, t);
    if (t.accepted) {
        attempts_ = 0;
        beginApproach(t_s, det.target_m);
    }
}

double Autonomy::fenceSafeShift(const localization::PoseEstimate& pose, double shift_m, double speed_mps) const
{
    const Point2 dir{std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)};
    const auto clear = [&](double s) {
        const Point2 at = pose.position_m + s * dir;
        const double v = std::copysign(std::abs(speed_mps), s);
        // Judged as the monitor will judge it: moving, and at rest (a tiny speed either way).
        return geofence_.check(at, pose.yaw_rad, v).clearance_m >= config_.laneStartFenceMargin_m &&
               geofence_.check(at, pose.yaw_rad, std::copysign(1e-3, s)).clearance_m >= config_.laneStartFenceMargin_m;
    };
    double s = shift_m;
    while (std::abs(s) > 0.0 && !clear(s))
        s = std::abs(s) <= 0.01 ? 0.0 : s - std::copysign(0.01, s);
    return s;
}

void Autonomy::beginApproach(double t_s, Point2 target_m)
{
    if (phase_ == PickupPhase::None) // first attempt: translate only along a straight leg
        approachMayDrive_ = lastGuidance_.mode == guidance::FollowerMode::Following;
    pickupTarget_m_ = target_m;
    approachStarted_s_ = t_s;
    phase_ = PickupPhase::Approach;
}

DriveCommand Autonomy::stepPickup(double t_s)
{
    DriveCommand cmd;
    const localization::PoseEstimate pose = estimator_->estimate();
    if (phase_ == PickupPhase::Approach) {
        // Face the item, then (only when it triggered on a straight leg) drive until it is the
        // patch centre's distance away: the patch centre, where the rake works, is then on it.
        const Point2 toTarget = pickupTarget_m_ - pose.position_m;
        const double range = norm(toTarget);
        const double bearing = range > 0.1 ? wrapAngle_rad(std::atan2(toTarget.y, toTarget.x) - pose.yaw_rad) : 0.0;
        double along = 0.0;
        if (approachMayDrive_) {
            along = std::clamp(range * std::cos(bearing) - config_.cameraLookAhead_m, -config_.pickupMaxShift_m,
                               config_.pickupMaxShift_m);
            // Never back up past the start of the leg: the leg is inside the fence, behind it may not be.
            const Point2 fwd{std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)};
            const std::size_t leg = std::min(lastGuidance_.leg, follower_.legCount() - 1);
            const double sinceLegStart = dot(pose.position_m - follower_.waypoints()[leg], fwd);
            along = std::max(along, std::min(0.0, -sinceLegStart));
            along = fenceSafeShift(pose, along, config_.pickupApproachSpeed_mps);
        }
        const bool facing = std::abs(bearing) <= 0.04;
        const bool lined = facing && std::abs(along) <= config_.pickupAlignTolerance_m &&
                           std::abs(pose.speed_mps) < 0.02 && std::abs(pose.yawRate_radps) < 0.05;
        const bool timedOut = t_s - approachStarted_s_ >= config_.pickupApproachTimeout_s;
        if (!lined && !timedOut) {
            // A raised failsafe (link, fix, fence) stops the robot where it is until it clears.
            if (mission_.failsafes() == 0 && pose.valid) {
                cmd.yawRate_radps = std::clamp(2.0 * bearing, -0.5, 0.5);
                if (std::abs(bearing) < 0.15 && std::abs(along) > config_.pickupAlignTolerance_m) {
                    const double v = std::clamp(config_.pickupApproachGain_per_s * along,
                                                -config_.pickupApproachSpeed_mps, config_.pickupApproachSpeed_mps);
                    cmd.speed_mps = std::copysign(std::max(std::abs(v), 0.02), along);
                }
            }
            return cmd;
        }
        if (timedOut && !lined)
            push(StatusLine{t_s, StatusLine::Severity::Warning,
                            "pickup: not lined up after " + std::to_string(config_.pickupApproachTimeout_s) +
                                " s, raking where it stands"});
        ++attempts_;
        ++pickupsTried_;
        pickupRetries_ += attempts_ > 1 ? 1 : 0;
        pickupStarted_s_ = t_s;
        phase_ = PickupPhase::Raking;
        actuator_.start(t_s, pickupTarget_m_);
        return cmd;
    }
    if (phase_ == PickupPhase::Raking) {
        if (auto outcome = actuator_.poll(t_s)) {
            pickupsSucceeded_ += outcome->success ? 1 : 0;
            push(PickupReport{t_s, detections_, outcome->success, t_s - pickupStarted_s_, outcome->detail});
            lastCycleSucceeded_ = outcome->success;
            if (attempts_ >= config_.maxPickupAttempts) {
                finishPickup(t_s);
            } else {
                // Look again before going on: a missed item is still there, and under one that
                // went into the bin there may lie another.
                phase_ = PickupPhase::LookAgain;
                lookFrames_ = lookTrash_ = 0;
                lookLocated_m_.reset();
            }
        }
    }
    return cmd; // raking or looking: the robot stands still
}

void Autonomy::lookAgain(double t_s, double pTrash)
{
    ++lookFrames_;
    lookTrash_ += pTrash >= rule_.parameters().frameThreshold ? 1 : 0;
    if (lookFrames_ < config_.lookAgainFrames)
        return;
    if (2 * lookTrash_ > lookFrames_) {
        push(StatusLine{t_s, StatusLine::Severity::Info,
                        "pickup: still trash in view after attempt " + std::to_string(attempts_) + ", raking again"});
        beginApproach(t_s, lookLocated_m_.value_or(pickupTarget_m_));
        return;
    }
    finishPickup(t_s);
}

void Autonomy::finishPickup(double t_s)
{
    // Only an item given up on stays where the rake aimed; one in the bin is gone, and a blob
    // there later is something else.
    if (!lastCycleSucceeded_) {
        settled_m_.push_back(pickupTarget_m_);
        if (settled_m_.size() > 64)
            settled_m_.pop_front();
    }
    phase_ = PickupPhase::None;
    note(t_s, mission_.pickupFinished());
    rule_.reset();
    windowPatches_m_.clear();
}

DriveCommand Autonomy::step(double t_s)
{
    const double dt = lastStep_s_ >= 0.0 ? std::max(0.0, t_s - lastStep_s_) : 0.0;
    lastStep_s_ = t_s;
    t_s_ = t_s;
    updateFailsafes(t_s);
    if (mission_.state() == MissionState::Picking)
        return stepPickup(t_s);
    if (phase_ != PickupPhase::None)
        phase_ = PickupPhase::None; // the pickup was ended from outside (abort, e-stop)
    DriveCommand cmd;
    // Holding only because the heading is unknown, with a position: creep straight ahead.
    const bool onlyHeadingMissing = mission_.state() == MissionState::Holding &&
                                    mission_.failsafes() == static_cast<std::uint32_t>(Failsafe::Localization) &&
                                    estimator_->health().lastGnssAccepted_s >= 0.0;
    if (onlyHeadingMissing) {
        if (alignCreptSoFar_m_ < config_.alignCreep_m) {
            alignCreptSoFar_m_ += config_.alignSpeed_mps * dt;
            cmd.speed_mps = config_.alignSpeed_mps;
            return cmd;
        }
        if (!alignFailedReported_) {
            alignFailedReported_ = true;
            push(StatusLine{t_s, StatusLine::Severity::Critical,
                            "no heading after creeping " + std::to_string(config_.alignCreep_m) + " m: holding"});
        }
    }
    if (!mission_.mayDrive())
        return cmd;
    const localization::PoseEstimate pose = estimator_->estimate();
    if (!returnedToStart_ && alignCreptSoFar_m_ > 0.0 && lastGuidance_.leg == 0) {
        // The heading creep drove onto the first leg while nothing was looked at (holding):
        // back straight to its start, over ground just driven, and then follow it.
        const Point2 a = follower_.waypoints()[0], b = follower_.waypoints()[1];
        const Point2 dir = (1.0 / distance_m(a, b)) * (b - a);
        // Bounded by the distance crept: it only undoes the creep, whatever the estimate says.
        if (dot(pose.position_m - a, dir) > config_.pickupAlignTolerance_m &&
            returnedSoFar_m_ < alignCreptSoFar_m_ + 0.05) {
            returningToStart_ = true;
            returnedSoFar_m_ += config_.alignSpeed_mps * dt;
            cmd.speed_mps = -config_.alignSpeed_mps;
            cmd.yawRate_radps = std::clamp(2.0 * wrapAngle_rad(std::atan2(dir.y, dir.x) - pose.yaw_rad), -0.3, 0.3);
            return cmd;
        }
        returningToStart_ = false;
    }
    returnedToStart_ = true;
    if (backingUp_) {
        const std::size_t leg = lastGuidance_.leg;
        const Point2 a = follower_.waypoints()[leg], b = follower_.waypoints()[leg + 1];
        const Point2 dir = (1.0 / distance_m(a, b)) * (b - a);
        if (dot(pose.position_m - a, dir) > backUpTo_m_ + 0.01) {
            cmd.speed_mps = -follower_.parameters().cruiseSpeed_mps;
            cmd.yawRate_radps = std::clamp(2.0 * wrapAngle_rad(std::atan2(dir.y, dir.x) - pose.yaw_rad), -0.3, 0.3);
            return cmd;
        }
        backingUp_ = false;
        rule_.reset();
    }
    const guidance::FollowerMode modeBefore = lastGuidance_.mode;
    lastGuidance_ = follower_.update(pose.position_m, pose.yaw_rad);
    if (modeBefore == guidance::FollowerMode::PointTurn && lastGuidance_.mode == guidance::FollowerMode::Following &&
        lastGuidance_.leg != backedUpLeg_ && config_.laneStartBackUp_m > 0.0) {
        backedUpLeg_ = lastGuidance_.leg;
        const Point2 a = follower_.waypoints()[backedUpLeg_], b = follower_.waypoints()[backedUpLeg_ + 1];
        const Point2 dir = (1.0 / distance_m(a, b)) * (b - a);
        const double yaw = std::atan2(dir.y, dir.x);
        if (distance_m(a, b) >= config_.laneStartMinLeg_m && distance_m(pose.position_m, a) < 0.1) {
            // As far back as the fence allows with a margin (judged where the robot would stop).
            localization::PoseEstimate atStart = pose;
            atStart.position_m = a;
            atStart.yaw_rad = yaw;
            const double back = -fenceSafeShift(atStart, -config_.laneStartBackUp_m, follower_.parameters().cruiseSpeed_mps);
            if (back > 0.02) {
                backingUp_ = true;
                backUpTo_m_ = -back;
                cmd.speed_mps = -follower_.parameters().cruiseSpeed_mps;
                return cmd;
            }
        }
    }
    if (follower_.done()) {
        note(t_s, mission_.pathComplete());
        push(StatusLine{t_s, StatusLine::Severity::Info, "coverage path complete"});
        return cmd;
    }
    cmd.speed_mps = lastGuidance_.speed_mps;
    cmd.yawRate_radps = lastGuidance_.yawRate_radps;
    return cmd;
}

AutonomyStatus Autonomy::status() const
{
    AutonomyStatus s;
    s.t_s = t_s_;
    s.state = mission_.state();
    s.failsafes = mission_.failsafes();
    s.pose = estimator_->estimate();
    s.health = estimator_->health();
    s.fix = lastFix_;
    s.gnssHAcc_m = lastHAcc_m_;
    s.crossTrack_m = lastGuidance_.crossTrack_m;
    s.leg = lastGuidance_.leg;
    s.legs = follower_.legCount();
    s.distanceDone_m = lastGuidance_.distanceDone_m;
    s.pathLength_m = follower_.pathLength_m();
    s.battery_percent = battery_percent_;
    s.frames = frames_;
    s.detections = detections_;
    s.pickupsTried = pickupsTried_;
    s.pickupsSucceeded = pickupsSucceeded_;
    s.droppedEvents = droppedEvents_;
    s.pickupRetries = pickupRetries_;
    return s;
}

std::vector<AutonomyEvent> Autonomy::takeEvents()
{
    std::vector<AutonomyEvent> out(std::make_move_iterator(events_.begin()), std::make_move_iterator(events_.end()));
    events_.clear();
    return out;
}

} // namespace parkbot::autonomy
