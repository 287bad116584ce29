#pragma once
// The robot's autonomy for one mission: localisation, guidance, perception, pickup, safety and
// the mission states, wired together and driven by the onboard loop. Sensor samples and
// commands go in as they arrive; step() is called at the control rate and returns the drive
// command; everything worth reporting is queued as events. No I/O and no clock of its own:
// the caller owns time, so the same code runs against the simulator and the real robot.

#include "parkbot/autonomy/autonomy_events.hpp"
#include "parkbot/autonomy/pickup_actuator.hpp"
#include "parkbot/core_export.hpp"
#include "parkbot/field/field.hpp"
#include "parkbot/guidance/path_follower.hpp"
#include "parkbot/localization/ekf_localizer.hpp"
#include "parkbot/localization/two_fix_dead_reckoning.hpp"
#include "parkbot/mission/mission_state_machine.hpp"
#include "parkbot/perception/classifier.hpp"
#include "parkbot/perception/decision_rule.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "parkbot/safety/geofence.hpp"
#include "parkbot/safety/safety_monitors.hpp"

#include <deque>
#include <memory>
#include <optional>
#include <opencv2/core/mat.hpp>
#include <vector>

namespace parkbot::autonomy {

enum class Localizer { Ekf, PaperTwoFix };

/// The camera's frame rate a mission is planned for by default (frames/s), so 0.4 m/s: on the paper
/// field 762 s of robot time against 1225 s at 10 frames/s with the same detection; 25 and 30
/// frames/s save 60 and 110 s more but double the frames to classify and let the cross-track error
/// grow (measured: scripts/camera-rate-trials, docs/benchmarks.md "Simulated camera and camera rate").
inline constexpr double kDefaultCameraRate_hz = 20.0;

/// The mission speed for a camera rate: the paper's rule needs an item in view for 10
/// consecutive frames, and the 0.3 m patch passes over a 3 cm cap in (0.3 + 0.03) / v seconds,
/// so v must stay below 0.033 x rate m/s; the mission keeps 1.5 x that many frames (15 at the
/// rule's 10): v = 0.02 x rate (0.2 m/s at 10 frames/s, 0.4 at 20, 0.6 at 30: the body's limit).
PARKBOT_CORE_EXPORT double missionSpeedFor_mps(double cameraRate_hz);

/// The follower's defaults at the mission speed for the camera rate (missionSpeedFor_mps), point
/// turns slowed in proportion (0.5 rad/s at 10 frames/s; see the .cpp). Throws parkbot::Error
/// for a rate outside 1..60 frames/s.
PARKBOT_CORE_EXPORT guidance::FollowerParameters defaultMissionFollower(double cameraRate_hz = kDefaultCameraRate_hz);

/// The planner parameters a litter-picking mission is planned with: lanes 0.27 m apart, 3 cm
/// narrower than the 0.3 m camera patch, so the follower's centimetres of cross-track error leave
/// no strip unseen between lanes (measured: autonomy_bench --trial, docs/benchmarks.md); the
/// clearance grows by half the difference so the outer lanes stay as far from the edges as 0.3 m
/// cells put them (the geofence's slack is computed for that).
PARKBOT_CORE_EXPORT planning::PlannerParams defaultMissionPlanner();

struct AutonomyConfig {
    Localizer localizer = Localizer::Ekf;
    localization::EkfParameters ekf;
    localization::TwoFixParameters twoFix;
    guidance::FollowerParameters follower = defaultMissionFollower();
    perception::DecisionParameters decision;
    safety::GeofenceParameters geofence;
    safety::RtkGateParameters rtkGate;
    double linkLossTimeout_s = 3.0;
    double cameraLookAhead_m = 0.45; ///< where the camera's patch centre is ahead of the robot
    /// Without a yaw the robot creeps straight ahead this far at most, so GNSS sees it move and
    /// the estimator gets its heading (start with the robot facing into the field).
    double alignCreep_m = 0.6;
    double alignSpeed_mps = 0.2;
    /// Pickup. After a trigger the robot stops and drives straight, forwards or back, until the
    /// patch centre (where the rake works) is over the item: where the classifier located it in
    /// the last frame, or without a location the middle of the patch centres of the frames that
    /// triggered (the rule's window lags the item by about 10 frames).
    double cameraPatch_m = 0.3;             ///< side of the camera's patch (to place a located item)
    double pickupApproachSpeed_mps = 0.08;  ///< speed limit while lining the rake up
    double pickupApproachGain_per_s = 1.5;  ///< speed per metre of along-track error
    double pickupAlignTolerance_m = 0.012;  ///< lined up within this, along the heading
    double pickupMaxShift_m = 0.35;         ///< never drive further than this to line up
    double pickupApproachTimeout_s = 8.0;   ///< rake where it stands after this long
    /// Rake cycles per detection, the first included. After each cycle the robot, still stopped,
    /// looks again for `lookAgainFrames` frames; when most of them still show trash (the item
    /// missed, or another under the one picked) it lines up on it again and rakes again.
    int maxPickupAttempts = 3;
    int lookAgainFrames = 5;
    /// Once a pickup ends with a miss, a blob located this close to where it aimed is that item
    /// again (left behind: rooted, too large) and does not count as trash; without locations frames
    /// are not looked at until the patch has moved one patch side past it.
    double settledRadius_m = 0.12;
    /// The patch is 0.3-0.6 m ahead of the robot, so the first 0.3 m of a lane after a point turn
    /// would never be seen. Before a leg at least laneStartMinLeg_m long the robot backs up this
    /// far (less where the geofence would come within laneStartFenceMargin_m), then drives it.
    double laneStartBackUp_m = 0.3;
    double laneStartMinLeg_m = 0.6;
    double laneStartFenceMargin_m = 0.05;
    double lowBattery_percent = 15.0;
    double batteryRecovered_percent = 20.0;
    std::size_t maxQueuedEvents = 10000; ///< oldest frame verdicts are dropped first beyond this
};

struct DriveCommand {
    double speed_mps = 0.0;
    double yawRate_radps = 0.0;
};

/// A snapshot for telemetry.
struct AutonomyStatus {
    double t_s = 0.0;
    mission::MissionState state = mission::MissionState::Idle;
    std::uint32_t failsafes = 0;
    localization::PoseEstimate pose;
    localization::LocalizationHealth health;
    localization::FixType fix = localization::FixType::None;
    double gnssHAcc_m = 0.0;
    double crossTrack_m = 0.0;
    std::size_t leg = 0, legs = 0;
    double distanceDone_m = 0.0, pathLength_m = 0.0;
    double battery_percent = 100.0;
    std::uint32_t frames = 0, detections = 0, pickupsTried = 0, pickupsSucceeded = 0;
    std::size_t droppedEvents = 0;
    std::uint32_t pickupRetries = 0; ///< rake cycles after the first at the same detection
};

class PARKBOT_CORE_EXPORT Autonomy {
public:
    /// path_m: the coverage path, local ENU metres. Throws parkbot::Error for an unusable path,
    /// a field too narrow for the geofence, or invalid parameters.
    Autonomy(const Field& field, std::vector<Point2> path_m, const AutonomyConfig& config,
             std::unique_ptr<perception::Classifier> classifier, PickupActuator& actuator);

    void addGyro(const localization::GyroSample& s) { estimator_->addGyro(s); }
    void addOdometry(const localization::OdometrySample& s) { estimator_->addOdometry(s); }
    void addGnss(const localization::GnssFix& fix);
    void addFrame(double t_s, const cv::Mat& frameBgr);
    void stationHeartbeat(double t_s) { link_.heartbeat(t_s); }
    void batteryLevel(double t_s, double remaining_percent);
    /// An operator command; the result is also queued as an event.
    mission::Transition command(double t_s, mission::Command c);

    /// One control step at robot time t_s: checks failsafes, advances pickups, guides.
    DriveCommand step(double t_s);

    AutonomyStatus status() const;
    /// True when a camera frame would be looked at now (running and following a leg); lets a
    /// caller skip decoding or rendering frames nobody will classify.
    bool wantsFrames() const;
    /// Takes the queued events (oldest first).
    std::vector<AutonomyEvent> takeEvents();
    const mission::MissionStateMachine& mission() const { return mission_; }
    const std::string& classifierName() const { return classifierName_; }
    /// The camera patch's centre for a pose estimate (local ENU metres), cameraLookAhead_m ahead.
    Point2 patchCentre(const localization::PoseEstimate& pose) const;

private:
    /// Where a pickup is: lining up, raking, or looking again after a cycle that missed.
    enum class PickupPhase { None, Approach, Raking, LookAgain };

    void note(double t_s, const mission::Transition& t);
    /// A located item's position for a pose estimate.
    std::optional<Point2> locatedItem(const localization::PoseEstimate& pose) const;
    /// True when a blob at `item` (or, unlocated, a patch at `patch`) is a finished pickup's item.
    bool isSettled(std::optional<Point2> item, Point2 patch) const;
    void beginApproach(double t_s, Point2 target_m);
    /// The longest part of a straight move by shift_m (signed, along yaw) after which the robot,
    /// moving at speed_mps and at rest, is still judged inside the geofence with the margin.
    double fenceSafeShift(const localization::PoseEstimate& pose, double shift_m, double speed_mps) const;
    DriveCommand stepPickup(double t_s);
    void lookAgain(double t_s, double pTrash);
    void finishPickup(double t_s);
    void push(AutonomyEvent e);
    void updateFailsafes(double t_s);

    AutonomyConfig config_;
    std::unique_ptr<localization::PoseEstimator> estimator_;
    guidance::PathFollower follower_;
    std::unique_ptr<perception::Classifier> classifier_;
    std::string classifierName_;
    perception::TrashDecisionRule rule_;
    PickupActuator& actuator_;
    safety::Geofence geofence_;
    safety::LinkLossMonitor link_;
    safety::RtkGate rtkGate_;
    safety::BatteryMonitor battery_;
    mission::MissionStateMachine mission_;

    std::deque<AutonomyEvent> events_;
    std::size_t droppedEvents_ = 0;
    double t_s_ = 0.0;
    localization::FixType lastFix_ = localization::FixType::None;
    double lastHAcc_m_ = 0.0;
    double battery_percent_ = 100.0;
    guidance::GuidanceOutput lastGuidance_;
    std::uint32_t frames_ = 0, detections_ = 0, pickupsTried_ = 0, pickupsSucceeded_ = 0;
    double pickupStarted_s_ = 0.0;
    double lastStep_s_ = -1.0;
    double alignCreptSoFar_m_ = 0.0;
    bool alignFailedReported_ = false;

    PickupPhase phase_ = PickupPhase::None;
    bool approachMayDrive_ = true;     ///< triggered on a straight leg (not in a point turn)
    bool returningToStart_ = false;    ///< backing to the path's start after the heading creep
    bool returnedToStart_ = false;
    double returnedSoFar_m_ = 0.0;     ///< backed so far towards the start (commanded)
    std::size_t backedUpLeg_ = static_cast<std::size_t>(-1); ///< the leg whose start was last backed over
    bool backingUp_ = false;
    double backUpTo_m_ = 0.0;          ///< along the leg, from its start (negative: behind it)
    Point2 pickupTarget_m_;            ///< where the rake should go, local ENU
    double approachStarted_s_ = 0.0;
    int attempts_ = 0;                 ///< rake cycles for the current detection
    int lookFrames_ = 0, lookTrash_ = 0;
    std::optional<Point2> lookLocated_m_;
    std::uint32_t pickupRetries_ = 0;
    bool lastCycleSucceeded_ = false;
    std::deque<Point2> windowPatches_m_; ///< patch centres of the frames in the rule's window
    std::deque<Point2> settled_m_;       ///< targets of finished pickups (most recent last)
};

} // namespace parkbot::autonomy
