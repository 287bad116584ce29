#include "parkbot/comms/station/trial_supervisor.hpp"

#include "parkbot/comms/station/robot_preparation.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/vehicle/field_fence.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"
#include "parkbot/mission/mission_state_machine.hpp"

#include <cmath>

namespace parkbot::comms::station {

namespace msg = mavlink::msg;
using mission::MissionState;

namespace {

constexpr int kTick_ms = 100;
constexpr float kUserAbort = 1.0f; // MAV_CMD_USER_1 param1 (app/onboard/command_bridge.hpp)

QString modeName(std::uint32_t mode)
{
    if (mode <= static_cast<std::uint32_t>(MissionState::EStopped))
        return QString::fromStdString(mission::missionStateName(static_cast<MissionState>(mode)));
    return QStringLiteral("mode %1").arg(mode);
}

} // namespace

TrialSupervisor::TrialSupervisor(link::MavlinkLink& link, TrialRequest request, QObject* parent)
    : QObject(parent)
    , link_(link)
    , request_(std::move(request))
    , robotField_(vehicle::fieldAsTheRobotSeesIt(request_.field))
    , plan_(planning::planCoverage(robotField_, vehicle::asSentOverMavlink(request_.params)))
    , directory_(link_, {}, this)
{
    summary_.planDigest = plan_.report.digest;
    summary_.waypoints = plan_.waypoints_local.size();
    summary_.freeCells = plan_.report.free_cells;
    connect(&directory_, &vehicle::VehicleDirectory::vehicleAppeared, this, &TrialSupervisor::onVehicle);
    // The link's own trouble (a serial device that cannot be opened, retried every second) is
    // what explains a robot that never answers.
    connect(&link_, &link::MavlinkLink::problem, this, [this](const QString& m) { lastLinkProblem_ = m; });
    ticker_.setInterval(kTick_ms);
    connect(&ticker_, &QTimer::timeout, this, &TrialSupervisor::tick);
}

QString TrialSupervisor::stageName(Stage s)
{
    switch (s) {
    case Stage::WaitingForRobot: return QStringLiteral("waiting for the robot");
    case Stage::SettingParameters: return QStringLiteral("setting planner parameters");
    case Stage::UploadingFence: return QStringLiteral("uploading the fence");
    case Stage::CheckingDigest: return QStringLiteral("checking the plan digest");
    case Stage::Arming: return QStringLiteral("arming");
    case Stage::Starting: return QStringLiteral("starting the mission");
    case Stage::Running: return QStringLiteral("running");
    case Stage::WaitingForTruth: return QStringLiteral("waiting for the simulation truth");
    case Stage::Finished: return QStringLiteral("finished");
    }
    return {};
}

void TrialSupervisor::start()
{
    wall_.start();
    directory_.start();
    ticker_.start();
    enter(Stage::WaitingForRobot);
    emit progress(QStringLiteral("station plan %1: %2 waypoints, %3 free cells")
                      .arg(QString::fromStdString(plan_.report.digest))
                      .arg(plan_.waypoints_local.size())
                      .arg(plan_.report.free_cells));
}

void TrialSupervisor::enter(Stage s)
{
    stage_ = s;
    inStage_.start();
    if (s == Stage::Finished)
        return; // summary_.stage keeps the stage the trial ended in
    summary_.stage = stageName(s);
    emit progress(summary_.stage);
}

void TrialSupervisor::onVehicle(vehicle::VehicleSession* v)
{
    if (vehicle_ || (request_.robotSysid != 0 && v->sysid() != request_.robotSysid))
        return;
    vehicle_ = v;
    sinceRobot_.start();
    emit progress(QStringLiteral("robot %1 found").arg(v->sysid()));
    connect(v, &vehicle::VehicleSession::frameFromVehicle, this, &TrialSupervisor::onFrame);
    connect(v, &vehicle::VehicleSession::stateChanged, this, &TrialSupervisor::onState);
    connect(v, &vehicle::VehicleSession::statusText, this, [this](std::uint8_t, const QString& text) {
        summary_.statusTexts << text;
        emit progress(QStringLiteral("robot: ") + text);
    });
    connect(v, &vehicle::VehicleSession::linkLost, this,
            [this] { emit progress(QStringLiteral("robot lost (no heartbeat)")); });
    connect(v, &vehicle::VehicleSession::linkRegained, this, [this] { emit progress(QStringLiteral("robot back")); });
    lastMode_ = v->state().customMode;
    preparation_ = new RobotPreparation(link_, *v, request_.field, request_.params, plan_.report.digest,
                                        plan_.waypoints_local.size(), request_.digestWait_s, this);
    connect(preparation_, &RobotPreparation::stepEntered, this, [this](int step, const QString&) {
        switch (static_cast<RobotPreparation::Step>(step)) {
        case RobotPreparation::Step::SettingParameters: return enter(Stage::SettingParameters);
        case RobotPreparation::Step::UploadingFence: return enter(Stage::UploadingFence);
        case RobotPreparation::Step::CheckingDigest: return enter(Stage::CheckingDigest);
        default: return;
        }
    });
    connect(preparation_, &RobotPreparation::progress, this, &TrialSupervisor::progress);
    connect(preparation_, &RobotPreparation::finished, this, &TrialSupervisor::onPrepared);
    preparation_->start();
}

void TrialSupervisor::onPrepared(bool ok, const QString& error)
{
    if (stage_ == Stage::Finished)
        return;
    if (!ok)
        return fail(error);
    enter(Stage::Arming);
    vehicle_->arm(true, [this](const vehicle::CommandOutcome& o) {
        if (stage_ != Stage::Arming)
            return;
        if (!o.success())
            return fail(QStringLiteral("arm: ") + o.describe());
        enter(Stage::Starting);
        vehicle_->startMission([this](const vehicle::CommandOutcome& s) {
            if (stage_ != Stage::Starting)
                return;
            if (!s.success())
                return fail(QStringLiteral("start: ") + s.describe());
            enter(Stage::Running);
        });
    });
}

void TrialSupervisor::onFrame(const mavlink::Frame& f)
{
    sinceRobot_.start();
    if (mavlink::decode<msg::ParkbotFrameClassification>(f)) {
        ++summary_.frameVerdicts;
    } else if (mavlink::decode<msg::ParkbotDetection>(f)) {
        ++summary_.detections;
    } else if (auto p = mavlink::decode<msg::ParkbotPickupResult>(f)) {
        ++summary_.pickupReports;
        if (p->result == 0)
            ++summary_.pickupsSucceeded;
    } else if (auto n = mavlink::decode<msg::NavControllerOutput>(f)) {
        if (stage_ == Stage::Running && lastMode_ == static_cast<std::uint32_t>(MissionState::Running)) {
            sumXt2_ += double(n->xtrack_error) * double(n->xtrack_error);
            ++xtSamples_;
        }
    } else if (auto t = mavlink::decode<msg::ParkbotSimTruth>(f)) {
        if (t->live != 0) // a live sample (--truth-rate), not the end-of-trial report
            return;
        if (stage_ != Stage::Running && stage_ != Stage::WaitingForTruth)
            return;
        summary_.hasTruth = true;
        summary_.missionDone = t->mission_done != 0;
        summary_.items = t->items_total;
        summary_.drivenOver = t->items_driven_over;
        summary_.detected = t->items_detected;
        summary_.pickedOfDetected = t->items_picked_of_detected;
        summary_.picked = t->items_collected;
        summary_.falseDetections = t->false_detections;
        summary_.distractorsPicked = t->distractors_picked;
        summary_.duration_s = t->mission_s;
        summary_.positionRms_m = t->position_rms_m;
        summary_.crossTrackRms_m = t->crosstrack_rms_m;
        summary_.crossTrackMax_m = t->crosstrack_max_m;
        if (!summary_.missionDone)
            return fail(QStringLiteral("the simulation ended before the mission was done (%1 s of robot time)")
                            .arg(summary_.duration_s, 0, 'f', 0));
        succeed();
    }
}

void TrialSupervisor::onState(const vehicle::VehicleState& s)
{
    if (s.customMode == lastMode_)
        return;
    lastMode_ = s.customMode;
    emit progress(QStringLiteral("robot state: ") + modeName(s.customMode));
    const auto mode = static_cast<MissionState>(s.customMode);
    if (mode == MissionState::EStopped && stage_ != Stage::Finished)
        return fail(QStringLiteral("the robot is e-stopped"));
    if (mode == MissionState::Done && stage_ == Stage::Running)
        enter(Stage::WaitingForTruth);
}

void TrialSupervisor::tick()
{
    if (stage_ == Stage::Finished)
        return;
    const double inStage_s = double(inStage_.elapsed()) / 1000.0;
    if (request_.maxWall_s > 0 && double(wall_.elapsed()) / 1000.0 > request_.maxWall_s)
        return fail(QStringLiteral("the trial took longer than %1 s").arg(request_.maxWall_s));
    if (stage_ == Stage::WaitingForRobot) {
        if (inStage_s > request_.robotWait_s)
            fail(QStringLiteral("no robot heartbeat within %1 s on %2%3")
                     .arg(request_.robotWait_s)
                     .arg(link_.describe(), lastLinkProblem_.isEmpty() ? QString() : QStringLiteral(" (link: %1)").arg(lastLinkProblem_)));
        return;
    }
    if (vehicle_ && double(sinceRobot_.elapsed()) / 1000.0 > request_.robotLostLimit_s)
        return fail(QStringLiteral("the robot has been silent for %1 s").arg(request_.robotLostLimit_s));
    if (stage_ == Stage::WaitingForTruth && inStage_s > request_.truthWait_s)
        succeed(); // a real robot: done, without a simulation truth
}

void TrialSupervisor::fail(const QString& why)
{
    if (stage_ == Stage::Finished)
        return;
    const bool robotMayMove = stage_ == Stage::Arming || stage_ == Stage::Starting || stage_ == Stage::Running;
    if (robotMayMove && vehicle_) // never leave a robot running unsupervised
        vehicle_->commands().send(vehicle::cmd::kUser1, {kUserAbort});
    summary_.error = summary_.stage + QStringLiteral(": ") + why;
    finish(false);
}

void TrialSupervisor::succeed()
{
    summary_.error.clear();
    finish(true);
}

void TrialSupervisor::finish(bool ok)
{
    if (stage_ == Stage::Finished)
        return;
    summary_.ok = ok;
    enter(Stage::Finished);
    ticker_.stop();
    summary_.wall_s = double(wall_.elapsed()) / 1000.0;
    summary_.reportedCrossTrackRms_m = xtSamples_ ? std::sqrt(sumXt2_ / double(xtSamples_)) : 0.0;
    emit finished(summary_);
}

} // namespace parkbot::comms::station
