#include "parkbot/comms/station/run_controller.hpp"

#include "parkbot/comms/station/robot_copy_planner.hpp"
#include "parkbot/comms/station/robot_preparation.hpp"
#include "parkbot/comms/vehicle/field_fence.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/mission/mission_state_machine.hpp"

#include <QElapsedTimer>

#include <utility>

namespace parkbot::comms::station {

using mission::MissionState;
namespace cmd = vehicle::cmd;

namespace {
// app/onboard/command_bridge.hpp: the robot's meaning of these parameters
constexpr float kForceDisarmMagic = 21196.0f;
constexpr float kUserAbort = 1.0f;
constexpr float kUserResetEStop = 2.0f;
constexpr double kDigestWait_s = 30.0;
} // namespace

RunController::RunController(QObject* parent)
    : QObject(parent)
    , copyPlanner_(new RobotCopyPlanner(this))
{
    clock_.start();
    connect(copyPlanner_, &RobotCopyPlanner::planned, this,
            [this](quint64, const std::shared_ptr<const RobotCopy>& copy) { take(*copy, jobKey_, true); });
}

RunController::~RunController()
{
    delete copyPlanner_; // waits for a plan under way, before the members it reports to go
}

void RunController::setVehicle(link::MavlinkLink* link, vehicle::VehicleSession* v)
{
    if (v == vehicle_ && link == link_)
        return;
    disconnect(stateConnection_);
    disconnect(transmitConnection_);
    disconnect(progressConnection_);
    disconnect(regainConnection_);
    disconnect(textConnection_);
    refusals_.clear();
    reasons_.clear();
    delete preparation_;
    preparation_ = nullptr;
    uploading_ = false;
    estopSender_.reset(); // its pending e-stop ends unanswered with it, still owed
    estopInFlight_ = false;
    keyOf_.clear();
    if (trialId_)
        endTrial(QStringLiteral("interrupted"));
    resumeUpload_ = false;
    if (std::exchange(uploadOwed_, false)) // not for another robot, or this one restarted
        report(QStringLiteral("upload"), CommandState::Failed, 0, -1, tr("the robot changed before the field was planned"));
    link_ = link;
    vehicle_ = v;
    setUploaded(false, false);
    if (!v || !link)
        return;
    lastMode_ = v->state().customMode;
    vehicle::CommandSender::Options fast;
    fast.ackTimeout_ms = 50;
    fast.maxAttempts = 60; // 3 s, like the other commands
    estopSender_ = std::make_unique<vehicle::CommandSender>(*link, v->sysid(), v->compid(), fast);
    connect(estopSender_.get(), &vehicle::CommandSender::transmitted, this, [this](quint64, std::uint16_t, int attempt) {
        report(QStringLiteral("estop"), CommandState::Pending, attempt, -1, tr("sent"));
    });
    stateConnection_ = connect(v, &vehicle::VehicleSession::stateChanged, this, &RunController::onVehicleState);
    regainConnection_ = connect(v, &vehicle::VehicleSession::linkRegained, this, [this] {
        if (estopOwed_ && !estopInFlight_)
            sendEStop();
    });
    textConnection_ = connect(v, &vehicle::VehicleSession::statusText, this,
                              [this](std::uint8_t, const QString& text) { onRobotText(text); });
    if (estopOwed_) // heard anew (a new session after a restart or a reconnection)
        sendEStop();
    // A command the robot answers IN_PROGRESS (the rake cycle) stays pending with its progress.
    progressConnection_ = connect(&v->commands(), &vehicle::CommandSender::progress, this,
                                  [this](quint64 id, std::uint16_t, int percent) {
                                      const auto k = keyOf_.find(id);
                                      if (k != keyOf_.end())
                                          report(k->second, CommandState::Pending, 1, -1, tr("in progress, %1 %").arg(percent));
                                  });
    transmitConnection_ = connect(&v->commands(), &vehicle::CommandSender::transmitted, this,
                                  [this](quint64 id, std::uint16_t, int attempt) {
                                      const auto k = keyOf_.find(id);
                                      if (k != keyOf_.end())
                                          report(k->second, CommandState::Pending, attempt, -1,
                                                 attempt == 1 ? tr("sent") : tr("no answer yet, resent"));
                                  });
}

QString RunController::planKey(const Field& field, const planning::PlannerParams& params)
{
    QString key = QString::fromStdString(writeFieldDocument(FieldFormat::GeoJson, {field}));
    for (const auto& [name, value] : vehicle::plannerParameterValues(params))
        key += QStringLiteral("\n%1=%2").arg(QString::fromStdString(name)).arg(double(value), 0, 'g', 9);
    return key;
}

bool RunController::setField(const Field& field, const planning::PlannerParams& params, QString* error)
{
    copyPlanner_->cancel(); // this one is newer
    if (std::exchange(uploadOwed_, false))
        report(QStringLiteral("upload"), CommandState::Failed, 0, -1, tr("the field to upload was replaced before it was planned"));
    const QString key = planKey(field, params);
    try {
        return take(planRobotCopy(field, params), key, false);
    } catch (const Error& e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        take(RobotCopy{field, params, std::nullopt, planning::PlannerParams{}, {}, QString::fromUtf8(e.what())}, key, false);
        return false;
    }
}

void RunController::planField(const Field& field, const planning::PlannerParams& params)
{
    planField(field, params, planKey(field, params));
}

void RunController::planField(const Field& field, const planning::PlannerParams& params, const QString& key)
{
    Q_ASSERT(key == planKey(field, params));
    if (copyPlanner_->busy() && key == jobKey_)
        return;
    if (field_ && key == fieldKey_) {
        copyPlanner_->cancel(); // back to what the run holds (an edit undone): no plan wanted
        if (std::exchange(resumeUpload_, false))
            setUploaded(true, true); // the robot still has it; the edit had undone its upload
        if (std::exchange(uploadOwed_, false))
            upload();
        return;
    }
    if (uploaded_)
        resumeUpload_ = true;
    jobKey_ = key;
    setUploaded(false, false);
    copyPlanner_->plan(field, params);
}

bool RunController::planningField() const { return copyPlanner_->busy(); }

void RunController::cancelFieldPlan()
{
    if (!copyPlanner_->busy())
        return;
    copyPlanner_->cancel();
    if (std::exchange(resumeUpload_, false) && field_)
        setUploaded(true, true);
    if (std::exchange(uploadOwed_, false))
        report(QStringLiteral("upload"), CommandState::Failed, 0, -1, tr("the field to upload was replaced before it was planned"));
}

bool RunController::take(const RobotCopy& copy, const QString& key, bool planned)
{
    const bool owed = std::exchange(uploadOwed_, false);
    resumeUpload_ = false;
    if (uploading_) { // an upload of the field this one replaces: its digest check would be against this plan
        delete preparation_;
        preparation_ = nullptr;
        uploading_ = false;
        report(QStringLiteral("upload"), CommandState::Failed, 1, -1, tr("the field changed during the upload: upload it again"));
        if (trialId_ && !runStarted_)
            endTrial(QStringLiteral("aborted"), tr("not started: the field changed during the upload"));
    }
    if (copy.plan && copy.field) {
        plannedField_ = *copy.field;
        plannedParams_ = copy.params;
        field_ = copy.requestedField;
        params_ = copy.requestedParams;
        fieldKey_ = key;
        plan_ = copy.plan;
        setUploaded(false, false);
        emit fieldLoadedChanged(true);
        if (owed)
            upload();
        return true;
    }
    emit message(3, tr("Cannot plan %1: %2").arg(QString::fromStdString(copy.requestedField.name()), copy.error));
    // The run drops what it held: the operator now sees a field or parameters the robot
    // cannot run, and the old upload stayed Ready, so arm and start ran the old plan.
    plan_.reset();
    field_.reset();
    plannedField_.reset();
    fieldKey_.clear();
    setUploaded(false, false);
    emit fieldLoadedChanged(false);
    if (planned) // setField's caller has its answer (the demo's field is not the editor's)
        emit fieldRefused(copy.error);
    if (owed)
        report(QStringLiteral("upload"), CommandState::Failed, 0, -1, tr("the field cannot be planned: %1").arg(copy.error));
    return false;
}

QString RunController::stationDigest() const { return plan_ ? QString::fromStdString(plan_->report.digest) : QString(); }

void RunController::setUploaded(bool uploaded, bool agree)
{
    const bool changed = uploaded != uploaded_;
    uploaded_ = uploaded;
    if (changed)
        emit fieldUploadedChanged(uploaded);
    emit digestsAgreeChanged(agree);
}

void RunController::report(const QString& key, CommandState state, int attempts, double latency_ms, const QString& detail)
{
    emit commandChanged(key, static_cast<int>(state), attempts, latency_ms, detail);
}

void RunController::upload()
{
    const QString key = QStringLiteral("upload");
    if (!vehicle_ || !link_)
        return report(key, CommandState::Failed, 0, -1, tr("no robot connected"));
    if (copyPlanner_->busy()) { // the field changed: its plan comes first
        uploadOwed_ = true;
        return report(key, CommandState::Pending, 0, -1, tr("planning the field first"));
    }
    if (!field_ || !plan_)
        return report(key, CommandState::Failed, 0, -1, tr("no field loaded"));
    delete preparation_;
    resumeUpload_ = false;
    setUploaded(false, false);
    // A run is a trial from its upload on: the parameters, the fence and every command after
    // them are recorded in it. A trial opened by an earlier upload that never started ends here.
    if (trialId_ && !runStarted_)
        endTrial(QStringLiteral("aborted"), tr("not started: replaced by a new upload"));
    if (!trialId_)
        openTrial();
    preparation_ = new RobotPreparation(*link_, *vehicle_, *field_, params_, plan_->report.digest,
                                        plan_->waypoints_local.size(), kDigestWait_s, this);
    auto* clock = new QElapsedTimer;
    clock->start();
    connect(preparation_, &RobotPreparation::stepEntered, this, [this, key](int step, const QString& name) {
        emit uploadStep(step, name);
        report(key, CommandState::Pending, 1, -1, name);
    });
    connect(preparation_, &RobotPreparation::progress, this, [this](const QString& line) { emit message(6, line); });
    connect(preparation_, &RobotPreparation::finished, this, [this, key, clock](bool ok, const QString& error) {
        const double ms = double(clock->nsecsElapsed()) * 1e-6;
        delete clock;
        uploading_ = false;
        if (ok) {
            setUploaded(true, true);
            report(key, CommandState::Acknowledged, 1, ms, tr("plan digests agree: %1").arg(stationDigest()));
        } else {
            setUploaded(false, false);
            report(key, CommandState::Failed, 1, ms, error);
            emit message(3, tr("Upload failed: %1").arg(error));
            if (trialId_ && !runStarted_)
                endTrial(QStringLiteral("failed"), tr("upload failed: %1").arg(error));
        }
    });
    uploading_ = true;
    preparation_->start();
}

void RunController::send(const QString& key, std::uint16_t command, std::initializer_list<float> params, bool viaEStopSender)
{
    if (!vehicle_ || !link_)
        return report(key, CommandState::Failed, 0, -1, tr("no robot connected"));
    auto done = [this, key](const vehicle::CommandOutcome& o) {
        const double ms = o.elapsed_s * 1000.0;
        if (o.success()) {
            // What the pickup hardware did (MAV_CMD_USER_2, result_param2: docs/protocol.md).
            const QString detail = key == QStringLiteral("rake")    ? (o.resultParam2 ? tr("cycle done, an item in the bin")
                                                                                       : tr("cycle done, nothing picked"))
                                   : key == QStringLiteral("brush") ? (o.resultParam2 ? tr("brush on") : tr("brush off"))
                                                                    : tr("accepted");
            report(key, CommandState::Acknowledged, o.attempts, ms, detail);
            if (o.attempts == 1)
                emit roundTrip(ms);
            if (key == QStringLiteral("start")) {
                if (!trialId_) // started without an upload from here (the robot had the field)
                    openTrial();
                runStarted_ = trialId_ != 0;
                pendingOutcome_.clear();
            }
        } else {
            const QString why = o.acked ? tr("refused by the robot (%1)").arg(QString::fromLatin1(vehicle::mavResultName(o.result)))
                                        : tr("no answer after %1 attempts").arg(o.attempts);
            if (key == QStringLiteral("estop") && !o.acked && estopOwed_) {
                // Not delivered: never a mere failure. Keep sending while the robot is heard,
                // else when it is heard again.
                report(key, CommandState::Failed, o.attempts, ms,
                       tr("NOT DELIVERED (%1): sent again as soon as the robot is heard").arg(why));
                emit message(2, tr("E-stop NOT delivered: %1. The station sends it again as soon as the robot is heard.").arg(why));
                if (vehicle_ && vehicle_->state().linkAlive)
                    sendEStop();
                return;
            }
            const RobotReason said = reasons_.value(key);
            if (o.acked && o.result == vehicle::MavResult::Denied) {
                refusals_.insert(key, {clock_.elapsed(), o.attempts, ms});
                if (said.at_ms >= 0 && clock_.elapsed() - said.at_ms <= kReasonWindow_ms) {
                    report(key, CommandState::Failed, o.attempts, ms, tr("refused by the robot: %1").arg(said.reason));
                    return; // the robot's text is in the messages already
                }
            }
            report(key, CommandState::Failed, o.attempts, ms, why);
            emit message(key == QStringLiteral("estop") ? 2 : 4, tr("%1: %2").arg(key, why));
        }
    };
    // param7 (reserved in every command sent here) carries a nonce: the robot's CommandReceiver
    // takes a command equal to one of the last 5 s whose executed copy was a resend for a late
    // copy of it and only answers it; an operator repeating e-stop, clear, arm within 5 s on a
    // lossy link would otherwise get "accepted" for a command never executed. Resends keep the
    // nonce, so they are still recognised.
    mavlink::msg::CommandLong c;
    c.command = command;
    float* fields[6] = {&c.param1, &c.param2, &c.param3, &c.param4, &c.param5, &c.param6};
    int n = 0;
    for (float p : params)
        if (n < 6)
            *fields[n++] = p;
    nonce_ = nonce_ % 1000000 + 1;
    c.param7 = static_cast<float>(nonce_);
    if (viaEStopSender) {
        estopInFlight_ = true;
        estopSender_->send(c, [this, done](const vehicle::CommandOutcome& o) {
            estopInFlight_ = false;
            if (o.success() || o.acked)
                setEStopOwed(false); // heard: accepted (or refused, which resending cannot change)
            done(o);
        });
        return;
    }
    auto idHolder = std::make_shared<quint64>(0); // the id is known only once send() returns
    const quint64 id = vehicle_->commands().send(c, [this, done, idHolder](const vehicle::CommandOutcome& o) {
        keyOf_.erase(*idHolder);
        done(o);
    });
    *idHolder = id;
    keyOf_[id] = key;
    report(key, CommandState::Pending, 1, -1, tr("sent"));
}

void RunController::arm() { send(QStringLiteral("arm"), cmd::kComponentArmDisarm, {1.0f}); }
void RunController::disarm() { send(QStringLiteral("disarm"), cmd::kComponentArmDisarm, {0.0f}); }
void RunController::start() { send(QStringLiteral("start"), cmd::kMissionStart, {}); }
void RunController::pause() { send(QStringLiteral("pause"), cmd::kDoPauseContinue, {0.0f}); }
void RunController::resume() { send(QStringLiteral("resume"), cmd::kDoPauseContinue, {1.0f}); }
void RunController::abort()
{
    pendingOutcome_ = QStringLiteral("aborted");
    send(QStringLiteral("abort"), cmd::kUser1, {kUserAbort});
}
void RunController::estop()
{
    pendingOutcome_ = QStringLiteral("e-stopped");
    // Owed to a robot we have (unheard or not); with none, it fails at once, saying so.
    if (vehicle_ && link_)
        setEStopOwed(true);
    sendEStop();
}

void RunController::sendEStop()
{
    send(QStringLiteral("estop"), cmd::kComponentArmDisarm, {0.0f, kForceDisarmMagic}, true);
}

void RunController::setEStopOwed(bool owed)
{
    if (owed == estopOwed_)
        return;
    estopOwed_ = owed;
    emit estopOwedChanged(owed);
}

QString RunController::keyOfRobotCommand(const QString& word)
{
    if (word == QLatin1String("reset e-stop"))
        return QStringLiteral("reset-estop");
    if (word.startsWith(QLatin1String("brush")))
        return QStringLiteral("brush");
    return word;
}

void RunController::onRobotText(const QString& text)
{
    const qsizetype at = text.indexOf(QLatin1String(" refused: "));
    if (at <= 0)
        return;
    const QString key = keyOfRobotCommand(text.left(at));
    const QString reason = text.mid(at + 10);
    reasons_.insert(key, {clock_.elapsed(), reason});
    // The answer came first: its outcome line gets the reason now.
    const Refusal r = refusals_.value(key);
    if (r.at_ms >= 0 && clock_.elapsed() - r.at_ms <= kReasonWindow_ms)
        report(key, CommandState::Failed, r.attempts, r.latency_ms, tr("refused by the robot: %1").arg(reason));
}

void RunController::robotReportedDigest(const QString& digest, int)
{
    if (resumeUpload_ && !digest.isEmpty() && digest != stationDigest())
        resumeUpload_ = false; // the robot no longer holds the plan an undone edit would return to
    if (!uploaded_ || uploading_ || digest.isEmpty() || digest == stationDigest())
        return; // an upload under way checks the digest itself
    setUploaded(false, false);
    const QString why = tr("the robot now reports plan %1, not the uploaded %2 (it restarted, or another station uploaded): upload the field again")
                            .arg(digest, stationDigest());
    report(QStringLiteral("upload"), CommandState::Failed, 0, -1, why);
    emit message(3, tr("Plan no longer on the robot: %1").arg(why));
}
void RunController::resetEStop() { send(QStringLiteral("reset-estop"), cmd::kUser1, {kUserResetEStop}); }
void RunController::rakeCycle() { send(QStringLiteral("rake"), kCmdPickupHardware, {kPickupRakeCycle}); }
void RunController::setBrush(bool on) { send(QStringLiteral("brush"), kCmdPickupHardware, {on ? kPickupBrushOn : kPickupBrushOff}); }

void RunController::onVehicleState(const vehicle::VehicleState& s)
{
    if (estopOwed_ && s.customMode == static_cast<std::uint32_t>(MissionState::EStopped))
        setEStopOwed(false); // the robot says it is e-stopped: delivered, whatever the ack did
    if (s.customMode == lastMode_)
        return;
    const auto from = static_cast<MissionState>(lastMode_);
    lastMode_ = s.customMode;
    const auto mode = static_cast<MissionState>(s.customMode);
    if (!trialId_)
        return;
    if (mode == MissionState::Done)
        endTrial(QStringLiteral("completed"));
    else if (mode == MissionState::EStopped)
        endTrial(QStringLiteral("e-stopped"));
    else if (mode == MissionState::Idle && from != MissionState::Idle)
        endTrial(pendingOutcome_.isEmpty() ? QStringLiteral("aborted") : pendingOutcome_);
}

void RunController::openTrial()
{
    if (!hooks_.begin || !field_)
        return;
    try {
        trialId_ = hooks_.begin(QString::fromStdString(field_->name()),
                                QString::fromStdString(writeFieldDocument(FieldFormat::GeoJson, {*field_})));
        runStarted_ = false;
        pendingOutcome_.clear();
        emit trialStarted(trialId_);
    } catch (const Error& e) {
        trialId_ = 0;
        emit message(3, tr("The trial could not be recorded: %1").arg(QString::fromUtf8(e.what())));
    }
}

void RunController::stationClosing(const QString& note)
{
    if (!trialId_)
        return;
    // A robot left running unsupervised would only stop at its link-loss hold: tell it to
    // abort (one transmission; there is no event loop left for resends).
    // (The heartbeat's mode may still say idle or armed just after the start: only an ended
    // run is left alone; an idle robot refuses the abort harmlessly.)
    if (vehicle_ && link_ && runStarted_ && lastMode_ != static_cast<std::uint32_t>(MissionState::Done) &&
        lastMode_ != static_cast<std::uint32_t>(MissionState::EStopped))
        send(QStringLiteral("abort"), cmd::kUser1, {kUserAbort});
    endTrial(QStringLiteral("aborted"), note);
}

void RunController::endTrial(const QString& outcome, const QString& error)
{
    const qint64 id = trialId_;
    trialId_ = 0;
    runStarted_ = false;
    if (!id)
        return;
    if (hooks_.end) {
        QJsonObject summary{{QStringLiteral("outcome"), outcome},
                            {QStringLiteral("digest"), stationDigest()},
                            {QStringLiteral("started_from"), QStringLiteral("parkbot-station")}};
        if (!error.isEmpty())
            summary.insert(QStringLiteral("error"), error);
        try {
            hooks_.end(id, outcome, summary);
        } catch (const Error& e) {
            emit message(3, tr("The end of trial %1 could not be recorded: %2").arg(id).arg(QString::fromUtf8(e.what())));
        }
    }
    emit trialEnded(id, outcome);
}

} // namespace parkbot::comms::station
