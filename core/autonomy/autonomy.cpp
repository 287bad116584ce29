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

guidance::FollowerParameters defaultMissionFollower()
{
    guidance::FollowerParameters p;
    p.cruiseSpeed_mps = 0.2;
    return p;
}

bool Autonomy::wantsFrames() const
{
    return mission_.state() == MissionState::Running && lastGuidance_.mode == guidance::FollowerMode::Following;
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
    // The fence is judged on the estimate; a robot that does not know where it is holds anyway.
    const bool breach = pose.valid && geofence_.check(pose.position_m, pose.yaw_rad, pose.speed_mps).breach;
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
    const perception::FrameDecision d = rule_.addFrame(t_s, v.pTrash);
    v.isTrash = d.frameIsTrash;
    v.movingAverage = d.movingAverage;
    push(v);
    if (!d.trigger)
        return;
    const localization::PoseEstimate pose = estimator_->estimate();
    Detection det;
    det.t_s = t_s;
    det.id = detections_++;
    det.position_m = pose.position_m + config_.cameraLookAhead_m * Point2{std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)};
    det.pTrash = v.pTrash;
    det.thumbnailJpeg = thumbnail(frameBgr);
    push(det);
    const mission::Transition t = mission_.pickupTriggered();
    note(t_s, t);
    if (t.accepted) {
        ++pickupsTried_;
        pickupStarted_s_ = t_s;
        actuator_.start(t_s, det.position_m);
    }
}

DriveCommand Autonomy::step(double t_s)
{
    const double dt = lastStep_s_ >= 0.0 ? std::max(0.0, t_s - lastStep_s_) : 0.0;
    lastStep_s_ = t_s;
    t_s_ = t_s;
    updateFailsafes(t_s);
    if (mission_.state() == MissionState::Picking) {
        if (auto outcome = actuator_.poll(t_s)) {
            pickupsSucceeded_ += outcome->success ? 1 : 0;
            push(PickupReport{t_s, detections_ - 1, outcome->success, t_s - pickupStarted_s_, outcome->detail});
            note(t_s, mission_.pickupFinished());
            rule_.reset();
        }
    }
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
    lastGuidance_ = follower_.update(pose.position_m, pose.yaw_rad);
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
    return s;
}

std::vector<AutonomyEvent> Autonomy::takeEvents()
{
    std::vector<AutonomyEvent> out(std::make_move_iterator(events_.begin()), std::make_move_iterator(events_.end()));
    events_.clear();
    return out;
}

} // namespace parkbot::autonomy
