#include "sim_mission_runner.hpp"

#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/perception/colour_classifier.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <functional>

namespace parkbot::onboard {

namespace msg = comms::mavlink::msg;

namespace {

constexpr int kTickInterval_ms = 10;
constexpr int kMaxStepsPerTick = 500; ///< at most 10 simulated seconds per tick (keeps the link served)
constexpr int kMaxTickWall_ms = 20;   ///< and at most this much wall time per tick
constexpr int kTransitionCopies = 5;  ///< live truth at a wheel stop/start: 0.3^5 = 0.2 % all lost at 30 % loss
constexpr double kManualSpeed_mps = 0.3;      ///< full stick forward in manual drive
constexpr double kManualYawRate_radps = 0.8;  ///< full stick sideways in manual drive
/// Robot seconds a robot put down for its mission stands before the start (docs/simulation.md
/// "Time"): RTK fixed 3 s after the first corrections, good for the gate 2 s later, margin.
constexpr double kSettle_s = 8.0;
/// Wall seconds the mission's clock waits after the start for the station's first heartbeat
/// (a start can overtake it); then it runs and the link monitor judges as always.
constexpr double kAwaitStation_s = 3.0;

/// What a receiver accepts as a correction: a whole RTCM3 frame with a good CRC-24Q.
bool isRtcm3Frame(const QByteArray& m)
{
    const auto* b = reinterpret_cast<const std::uint8_t*>(m.constData());
    const auto n = static_cast<std::size_t>(m.size());
    if (n < 6 || b[0] != 0xD3)
        return false;
    const std::size_t length = (std::size_t(b[1] & 0x03) << 8) | b[2];
    if (n != length + 6)
        return false;
    const std::uint32_t crc = (std::uint32_t(b[n - 3]) << 16) | (std::uint32_t(b[n - 2]) << 8) | b[n - 1];
    return gnss::crc24q({b, n - 3}) == crc;
}

sim::SimWorld makeWorld(const Field& field, const OnboardOptions& o)
{
    sim::WorldParameters wp;
    wp.seed = o.seed;
    wp.trashCount = o.trash;
    wp.distractorCount = o.distractors;
    // "auto": the colour classifier keeps the flat look it was tuned on (on photo grass it calls
    // most lawn frames trash: docs/benchmarks.md); a learned model sees real grass photos.
    wp.photoGrass = o.simLook == QStringLiteral("photo") ||
                    (o.simLook == QStringLiteral("auto") && o.model != QStringLiteral("colour"));
    wp.capsOnly = o.capsOnly;
    return sim::SimWorld(field, wp);
}

} // namespace

SimMissionRunner::~SimMissionRunner() = default;

SimMissionRunner::SimMissionRunner(const OnboardOptions& options, const Field& field, comms::link::MavlinkLink& link,
                                   QObject* parent)
    : QObject(parent)
    , options_(options)
    , worldField_(field)
    , field_(field)
    , endpoint_(link, robotHeartbeat())
    , planning_(endpoint_, field)
    , telemetry_(endpoint_, link, field_)
    , rtcm_(link)
    , manual_(link, comms::vehicle::kRobotSysid)
    , manualPickup_(endpoint_, pickupHardware())
    , capture_(endpoint_, options_.captureDir)
{
    placeRobotAtPlanStart();
    telemetry_.setModelReports(classifier_.reports());
    buildAutonomy();
    planning_.setChangeAllowed([this] { return autonomy_->mission().state() == mission::MissionState::Idle; });
    connect(&planning_, &OnboardPlanning::planChanged, this, &SimMissionRunner::adoptPlan);
    if (options_.correctionsFromLink) {
        connect(&rtcm_, &comms::vehicle::RtcmReceiver::rtcm, this, [this](const QByteArray& message) {
            if (isRtcm3Frame(message))
                rig_->correctionsArrived();
        });
    }
    installMissionCommands(endpoint_.commands(), [this](mission::Command c) {
        if (auto refused = manualPickup_.blocksMission(c)) {
            endpoint_.statusText(4, QString::fromStdString(refused->reason));
            return *refused;
        }
        return executeCommand(c);
    });
    manualPickup_.install();
    timer_.setInterval(kTickInterval_ms);
    connect(&timer_, &QTimer::timeout, this, &SimMissionRunner::tick);
}

ManualPickup::Hardware SimMissionRunner::pickupHardware()
{
    ManualPickup::Hardware h;
    h.now_s = [this] { return rig_->now_s(); };
    h.missionState = [this] { return autonomy_->mission().state(); };
    h.drivenByHand = [this] { return manual_.axes().moving(); };
    h.rakeBusy = [this] { return actuator_->busy(); };
    // The simulation stops stepping once the trial is over: a cycle would never end.
    h.unavailable = [this] { return ended_ ? QStringLiteral("the simulated trial has ended") : QString(); };
    h.startRake = [this](double t_s) { rig_->start(t_s, {}); }; // the rig rakes under the patch
    h.pollRake = [this](double t_s) { return rig_->poll(t_s); };
    h.cycle_s = sim::RigParameters{}.rake.cycle_s;
    return h;
}

void SimMissionRunner::placeRobotAtPlanStart()
{
    // The operator puts the robot down at the start of the plan it will run, facing along the
    // first lane: at boot the plan of the --field file, and again when the station's fence gives
    // a plan that starts elsewhere before any mission ran (the robot is carried, not driven; a
    // fence rounded to degE7 can move the start by a cell). The simulated clock starts afresh.
    const auto& path = planning_.plan().waypoints_local;
    placeRobot(planToWorld(path[0]), std::atan2(path[1].y - path[0].y, path[1].x - path[0].x));
    handDriven_ = false;
}

void SimMissionRunner::placeRobot(Point2 world_m, double yaw_rad)
{
    sim::RigParameters rp;
    rp.seed = options_.seed;
    rp.batteryDrain_percentPerHour = options_.batteryDrain_percentPerHour;
    rp.cameraRate_hz = options_.cameraRate_hz > 0 ? options_.cameraRate_hz : autonomy::kDefaultCameraRate_hz;
    rig_ = std::make_unique<sim::SimRig>(makeWorld(worldField_, options_), rp, world_m, yaw_rad);
    if (options_.correctionsFromLink)
        rig_->setCorrections(false);
    actuator_ = std::make_unique<MissionRakeActuator>(*rig_, [this](Point2 p) { return planToWorld(p); });
    metrics_ = {};
}

void SimMissionRunner::buildAutonomy()
{
    autonomy::AutonomyConfig config;
    // The model runs at the operating point it was calibrated and measured at (its card's
    // threshold); the paper's 0.5 was applied to every model before (regression: the shipped
    // model's 2 of 48 shadowed-grass false alarms were 5 of 48 at 0.5).
    config.decision = classifier_.decision();
    config.localizer = options_.paperLocalizer ? autonomy::Localizer::PaperTwoFix : autonomy::Localizer::Ekf;
    // The mission speed follows the camera's frame rate (the rule's 10 frames in view).
    config.follower = autonomy::defaultMissionFollower(options_.cameraRate_hz > 0 ? options_.cameraRate_hz
                                                                                  : autonomy::kDefaultCameraRate_hz);
    autonomy_ = std::make_unique<autonomy::Autonomy>(field_, planning_.plan().waypoints_local, config,
                                                     classifier_.make(), *actuator_);
}

mission::Transition SimMissionRunner::executeCommand(mission::Command c)
{
    // The first start puts the robot down afresh so that nothing of its wait (wall time) reaches
    // the mission; the start is then applied at robot time kSettle_s of the new clock.
    if (c == mission::Command::Start && missionStart_s_ < 0 &&
        autonomy_->mission().state() == mission::MissionState::Armed && putDownForMission()) {
        const mission::Transition t = autonomy_->command(rig_->now_s(), c);
        if (t.accepted) {
            missionStart_s_ = rig_->now_s();
            awaitingStation_ = !endpoint_.stationAlive();
            awaitingSince_s_ = static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
            if (debug_ && awaitingStation_)
                qWarning("t %.2f started before the station's first heartbeat: the clock waits for it", rig_->now_s());
        }
        return t;
    }
    return autonomy_->command(rig_->now_s(), c); // applied between two steps, at the last step's time
}

bool SimMissionRunner::putDownForMission()
{
    // Relayed corrections arrive in wall time (the receiver's state is theirs), and litter raked
    // by hand is gone: either robot starts as it stands.
    const sim::TrialScore before = rig_->score();
    if (options_.correctionsFromLink || before.picked > 0 || before.distractorsPicked > 0)
        return false;
    telemetry_.publishEvents(autonomy_->takeEvents()); // the arm's report, from the robot that heard it
    const sim::RobotTruth where = rig_->truth();
    if (handDriven_) // where the operator drove it, still
        placeRobot(where.position_m, where.yaw_rad);
    else
        placeRobotAtPlanStart();
    buildAutonomy();
    settling_ = true;
    while (rig_->now_s() + 1e-9 < kSettle_s)
        stepOnce();
    settling_ = false;
    autonomy_->command(rig_->now_s(), mission::Command::Arm);
    autonomy_->takeEvents(); // the station saw this robot armed already
    command_ = {};
    return true;
}

void SimMissionRunner::adoptPlan()
{
    // Only while idle (OnboardPlanning asks): nothing of a mission is lost by starting afresh;
    // the estimator finds its pose again from the next fixes.
    field_ = planning_.field();
    const GeoPoint a = field_.frame().origin(), b = worldField_.frame().origin();
    sameFrame_ = a.lat_deg == b.lat_deg && a.lon_deg == b.lon_deg && a.height_m == b.height_m;
    if (missionStart_s_ < 0)
        placeRobotAtPlanStart();
    buildAutonomy();
}

Point2 SimMissionRunner::worldToPlan(Point2 p) const
{
    return sameFrame_ ? p : field_.frame().toLocal2(worldField_.frame().toGeo2(p));
}

Point2 SimMissionRunner::planToWorld(Point2 p) const
{
    return sameFrame_ ? p : worldField_.frame().toLocal2(field_.frame().toGeo2(p));
}

void SimMissionRunner::start()
{
    endpoint_.start();
    wall_.start();
    timer_.start();
    endpoint_.statusText(6, QStringLiteral("parkbot-onboard --sim: %1, %2 waypoints, plan %3")
                                .arg(QString::fromStdString(worldField_.name()))
                                .arg(planning_.plan().waypoints_local.size())
                                .arg(QString::fromStdString(planning_.plan().report.digest)));
    for (const QString& text : classifier_.reports())
        endpoint_.statusText(6, text);
}

void SimMissionRunner::tick()
{
    const double wall_s = static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
    const double dWall_s = wall_s - lastTickWall_s_;
    lastTickWall_s_ = wall_s;
    const auto before = autonomy_->mission().state();
    // A manually driven robot lives in real time too (the operator's keys are in wall time).
    const bool waiting = before == mission::MissionState::Idle || before == mission::MissionState::Armed ||
                         manual_.axes().moving();
    if (!waiting && missionStart_s_ < 0)
        missionStart_s_ = rig_->now_s();
    // A robot waiting for the operator lives in real time; a running mission at the speed-up
    // (0: as fast as this machine can, a bounded number of steps per tick so the link is served).
    // So does a robot holding for a lost link: the station's heartbeat comes in wall time, and at
    // full speed one second without it was 740 s of robot time (regression: the trial's first
    // heartbeat reaches the robot about a second after arm and start).
    const bool linkHold = (autonomy_->mission().failsafes() & static_cast<std::uint32_t>(mission::Failsafe::LinkLost)) != 0;
    const double k = waiting || linkHold ? 1.0 : options_.speedUp;
    simBudget_s_ = k > 0 ? std::min(simBudget_s_ + dWall_s * k, 10.0) : 1e300;
    if (awaitingStation_ && (endpoint_.stationAlive() || wall_s - awaitingSince_s_ > kAwaitStation_s))
        awaitingStation_ = false;
    if (awaitingStation_) { // started, the clock stands until the station is heard
        telemetry_.publishEvents(autonomy_->takeEvents());
        telemetry_.updateHeartbeat(autonomy_->status());
        simBudget_s_ = 0;
    }
    const double step_s = sim::RigParameters{}.step_s;
    // At most kMaxTickWall_ms of stepping per tick: the link (commands, the e-stop) is served
    // at least that often however far the simulation lags its speed-up.
    QElapsedTimer busy;
    busy.start();
    for (int i = 0; !awaitingStation_ && i < kMaxStepsPerTick && simBudget_s_ >= step_s &&
                    busy.elapsed() < kMaxTickWall_ms;
         ++i) {
        if (!stepOnce())
            break;
        simBudget_s_ -= step_s;
    }
    if (k <= 0)
        simBudget_s_ = 0;
    capture_.poll(rig_->now_s());
    if (options_.truthRate_Hz > 0 && wall_s - lastLiveTruthWall_s_ >= 1.0 / options_.truthRate_Hz)
        reportTruth(true);
    if (wall_s - lastPlanReport_s_ >= 2.0) {
        if (debug_) // a status line every 2 s on stderr
            qWarning("t %.1f state %s failsafes %s station %d", rig_->now_s(),
                     mission::missionStateName(autonomy_->mission().state()).c_str(),
                     mission::failsafeNames(autonomy_->mission().failsafes()).c_str(), int(endpoint_.stationAlive()));
        planning_.reportDigest();
        lastPlanReport_s_ = wall_s;
    }
    const auto state = autonomy_->mission().state();
    if (ended_ && doneAt_s_ < 0) {
        doneAt_s_ = wall_s;
        if (debug_) // the items the scoring counts as missed, for looking at them one by one
            for (const sim::WorldItem& item : rig_->world().items())
                if (sim::isTrash(item.kind) && rig_->drivenOverIds().count(item.id) && !rig_->detectedIds().count(item.id))
                    qWarning("missed item %d %s at %.3f %.3f (world frame) yaw %.2f size %.3f x %.3f m", item.id,
                             sim::itemKindName(item.kind).c_str(), item.position_m.x, item.position_m.y, item.yaw_rad,
                             item.length_m, item.width_m);
        reportTruth();
        truthReports_ = 1;
    }
    // The truth goes out three times, a second apart, so one lost datagram does not lose it.
    if (doneAt_s_ >= 0 && truthReports_ < 3 && wall_s - doneAt_s_ >= truthReports_) {
        reportTruth(false, 1, false); // the message was said with the first report
        if (++truthReports_ == 3 && options_.exitWhenDone)
            QTimer::singleShot(1000, this, [this, state] { emit finished(state == mission::MissionState::Done ? 0 : 3); });
    }
}

bool SimMissionRunner::stepOnce()
{
    if (ended_)
        return false; // the trial is over: the robot stands still and reports
    const sim::RigSamples s = rig_->step(command_.speed_mps, command_.yawRate_radps);
    const double t = rig_->now_s();
    // The link's health is judged in wall time by the endpoint (a real radio); the autonomy's
    // monitor sees it as heartbeats on the simulation clock.
    if (settling_ || endpoint_.stationAlive()) // a robot being put down has just heard the station
        autonomy_->stationHeartbeat(t);
    autonomy_->addGyro(s.gyro);
    autonomy_->addOdometry(s.odometry);
    if (s.gnss) {
        localization::GnssFix fix = *s.gnss;
        fix.antenna_m = worldToPlan(fix.antenna_m);
        autonomy_->addGnss(fix);
    }
    std::optional<dataset::CaptureRow> where;
    if (s.frameDue && capture_.takesFrame())
        where = captureContext(t, *autonomy_, field_);
    const bool capture = where && capture_.worthSaving(*where); // before rendering: a still robot's is skipped
    if (s.frameDue && (autonomy_->wantsFrames() || capture)) { // rendered once for both
        const cv::Mat frame = rig_->renderFrame();
        if (autonomy_->wantsFrames())
            autonomy_->addFrame(t, frame);
        if (capture)
            capture_.save(frame, *where);
    }
    autonomy_->batteryLevel(t, s.battery_percent);
    command_ = autonomy_->step(t);
    // A pickup ended from outside (abort, e-stop) leaves its rake cycle to finish by itself;
    // until it is polled the rig keeps the wheels locked.
    if (actuator_->busy() && autonomy_->mission().state() != mission::MissionState::Picking)
        if (const auto left = actuator_->poll(t))
            endpoint_.statusText(6, QStringLiteral("the interrupted pickup's rake cycle ended: %1")
                                        .arg(QString::fromStdString(left->detail)));
    manualPickup_.poll();
    applyManualDrive();
    if (settling_) { // put down afresh: nothing of the settle is news for the station
        autonomy_->takeEvents();
        return true;
    }
    if (options_.truthRate_Hz > 0) { // the wheels' stop and start go out at once (e-stop latency)
        const bool moving = command_.speed_mps != 0.0 || command_.yawRate_radps != 0.0;
        if (moving != liveMoving_ || static_cast<int>(autonomy_->mission().state()) != liveState_)
            reportTruth(true, kTransitionCopies);
    }
    const auto events = autonomy_->takeEvents();
    for (const auto& e : events)
        if (std::holds_alternative<autonomy::Detection>(e))
            rig_->noteDetection(t);
    if (debug_) { // state and failsafe changes, simulated time
        if (autonomy_->mission().failsafes() != debugFailsafes_) {
            debugFailsafes_ = autonomy_->mission().failsafes();
            qWarning("t %.2f failsafes %s", t, mission::failsafeNames(debugFailsafes_).c_str());
        }
        for (const auto& e : events)
            if (const auto* change = std::get_if<autonomy::MissionChange>(&e))
                if (change->transition.from != change->transition.to)
                    qWarning("t %.2f %s -> %s: %s", t, mission::missionStateName(change->transition.from).c_str(),
                             mission::missionStateName(change->transition.to).c_str(), change->transition.reason.c_str());
    }
    telemetry_.publishEvents(events);
    const autonomy::AutonomyStatus status = autonomy_->status();
    metrics_.add(status, worldToPlan(rig_->truth().position_m), planning_.plan().waypoints_local);
    telemetry_.updateHeartbeat(status);
    const double age_s = rig_->receiver().correctionAge_s(t);
    telemetry_.setReceiverStatus(simulatedSatellites(t, status.fix),
                                 age_s < 1e6 ? std::optional<double>(age_s) : std::nullopt, // 1e6: none ever
                                 options_.correctionsFromLink ? 1 : 2);
    telemetry_.publishStatus(status);
    // The trial ends at the step the mission is done (or its time is up), not at the end of a
    // tick: how many steps a tick runs is the wall clock's business.
    if (status.state == mission::MissionState::Done ||
        (missionStart_s_ >= 0 && t - missionStart_s_ >= options_.maxSimTime_s)) {
        ended_ = true;
        return false;
    }
    return true;
}

int SimMissionRunner::simulatedSatellites(double t_s, localization::FixType fix)
{
    // The simulator has no sky: an open-sky multi-constellation receiver in a park uses 14 to 22
    // satellites, changing by one every 20-40 s as they rise and set (an assumption for the
    // display; the fix model does not depend on it). No solution: none used.
    if (t_s >= nextSatelliteChange_s_) {
        satellites_ = std::clamp(satellites_ + (satelliteRandom_.chance(0.5) ? 1 : -1), 14, 22);
        nextSatelliteChange_s_ = t_s + satelliteRandom_.uniform(20.0, 40.0);
    }
    return fix == localization::FixType::None ? 0 : satellites_;
}

void SimMissionRunner::applyManualDrive()
{
    const auto state = autonomy_->mission().state();
    if (state != mission::MissionState::Armed && state != mission::MissionState::Paused)
        return;
    const auto axes = manual_.axes();
    if (!axes.moving())
        return;
    handDriven_ = true;
    command_.speed_mps = axes.forward * kManualSpeed_mps;
    command_.yawRate_radps = -axes.turnRight * kManualYawRate_radps; // right = clockwise = negative ENU yaw rate
}

void SimMissionRunner::reportTruth(bool live, int copies, bool announce)
{
    const sim::RobotTruth& truth = rig_->truth();
    const sim::TrialScore score = rig_->score();
    const GeoPoint g = worldField_.frame().toGeo2(truth.position_m);
    const Point2 p = worldToPlan(truth.position_m);
    msg::ParkbotSimTruth m;
    m.time_usec = static_cast<std::uint64_t>(std::llround(truth.t_s * 1e6));
    m.lat = static_cast<std::int32_t>(std::lround(g.lat_deg * 1e7));
    m.lon = static_cast<std::int32_t>(std::lround(g.lon_deg * 1e7));
    m.x_m = static_cast<float>(p.x);
    m.y_m = static_cast<float>(p.y);
    m.yaw_rad = static_cast<float>(truth.yaw_rad);
    m.items_total = static_cast<std::uint16_t>(score.trash);
    m.items_collected = static_cast<std::uint16_t>(score.picked);
    m.items_driven_over = static_cast<std::uint16_t>(score.drivenOver);
    m.items_detected = static_cast<std::uint16_t>(score.detected);
    m.items_picked_of_detected = static_cast<std::uint16_t>(score.pickedOfDetected);
    m.false_detections = static_cast<std::uint16_t>(score.falseDetections);
    m.distractors_picked = static_cast<std::uint16_t>(score.distractorsPicked);
    m.mission_s = missionStart_s_ >= 0 ? static_cast<float>(truth.t_s - missionStart_s_) : 0.0f;
    m.position_rms_m = static_cast<float>(metrics_.positionRms_m());
    m.crosstrack_rms_m = static_cast<float>(metrics_.crossTrackRms_m());
    m.crosstrack_max_m = static_cast<float>(metrics_.crossTrackMax_m());
    m.mission_done = autonomy_->mission().state() == mission::MissionState::Done ? 1 : 0;
    m.cmd_speed_mps = static_cast<float>(command_.speed_mps);
    m.cmd_yaw_rate_radps = static_cast<float>(command_.yawRate_radps);
    // CLOCK_MONOTONIC (libstdc++'s steady_clock): one clock for every process on this machine,
    // so a station on the same computer compares it with its own without any mapping.
    m.monotonic_usec = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
    m.live = live ? 1 : 0;
    m.mission_state = static_cast<std::uint8_t>(autonomy_->mission().state());
    for (int i = 0; i < copies; ++i)
        endpoint_.send(m);
    if (live) {
        lastLiveTruthWall_s_ = static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
        liveMoving_ = command_.speed_mps != 0.0 || command_.yawRate_radps != 0.0;
        liveState_ = m.mission_state;
        return;
    }
    if (!announce)
        return;
    endpoint_.statusText(6, QStringLiteral("truth: %1/%2 picked, %3 seen, %4 detected")
                                .arg(score.picked)
                                .arg(score.trash)
                                .arg(score.drivenOver)
                                .arg(score.detected));
}

} // namespace parkbot::onboard
