#pragma once
// The operator's commands to the active robot, each with a visible outcome: upload (planner
// parameters + fence + plan digest check, through RobotPreparation exactly as `parkbot trial`),
// arm, start, pause, resume, abort, e-stop, clear e-stop, rake cycle, brush on/off. Every command
// reports pending (with each retry), acknowledged (with its latency) or failed (with the reason)
// through commandChanged(), keyed by a short name ("arm", "estop", ...).
//
// E-stop has a CommandSender of its own with a 50 ms resend interval: it never queues behind
// another command with the same number (an arm or disarm is MAV_CMD 400 too), and at 30 % loss a
// copy gets through within 150 ms with p = 0.99. It is latched on the robot until cleared.
// An e-stop the robot has not acknowledged is owed (estopOwed()): when its 60 copies go
// unanswered (a dead radio) it is sent again at once while the robot is still heard, and
// again whenever it is heard anew (linkRegained, a new session), until the robot acknowledges it
// or reports itself e-stopped. It once lost an e-stop pressed during an outage: the robot
// drove on when the link came back.
//
// A run is a trial from its upload on (so the parameters, the fence, arm and start are in it):
// the record hooks, when set, are called when the upload begins (or at a start acknowledged
// without an upload from here) and at its end (the app wires them to the records database;
// comms has no database). An upload that fails ends it "failed", one replaced by another upload
// before the start "aborted", and stationClosing() ends it "aborted" with the note.

#include "parkbot/comms/vehicle/command_sender.hpp"
#include "parkbot/comms/vehicle/vehicle_session.hpp"
#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <QElapsedTimer>
#include <QHash>
#include <QJsonObject>
#include <QObject>
#include <QPointer>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

namespace parkbot::comms::station {

class RobotPreparation;
class RobotCopyPlanner;
struct RobotCopy;

/// Where trials go: begin returns the trial id (or throws parkbot::Error), end completes it.
struct TrialRecordHooks {
    std::function<qint64(const QString& fieldName, const QString& fieldGeoJson)> begin;
    /// outcome: completed|aborted|e-stopped|failed|interrupted (DESIGN.md §8); summary["error"],
    /// when present, says why the trial did not complete ("station closed", "upload failed: ...")
    std::function<void(qint64 trialId, const QString& outcome, const QJsonObject& summary)> end;
};

/// MAV_CMD_USER_2 (31011) param1: the pickup hardware by hand (docs/protocol.md).
inline constexpr std::uint16_t kCmdPickupHardware = 31011;
inline constexpr float kPickupRakeCycle = 1.0f, kPickupBrushOn = 2.0f, kPickupBrushOff = 3.0f;

class RunController : public QObject {
    Q_OBJECT
public:
    enum class CommandState { Pending, Acknowledged, Failed };
    explicit RunController(QObject* parent = nullptr);
    ~RunController() override;

    /// The link and robot commands go to (nullptr: none; commands then fail at once, saying so).
    void setVehicle(link::MavlinkLink* link, vehicle::VehicleSession* vehicle);
    /// The field to run and the planner parameters; plans the station's own copy. False (and
    /// *error) when the field cannot be planned.
    bool setField(const Field& field, const planning::PlannerParams& params, QString* error = nullptr);
    /// As setField, with the robot's copy planned off this thread (the station's editor calls it
    /// at every edit; on a 50 ha field planning takes seconds). The upload is undone at once;
    /// the run keeps its old field until fieldLoadedChanged(true), or fieldRefused, says how the
    /// plan went. An Upload pressed meanwhile waits for the plan. The field and parameters the
    /// run holds already, or is planning already, change nothing. A newer call, or setField,
    /// supersedes a plan still being made.
    void planField(const Field& field, const planning::PlannerParams& params);
    /// As above, with key = planKey(field, params) from a caller that has it (a field's GeoJSON
    /// is written for it: the station's editor would write it twice per edit).
    void planField(const Field& field, const planning::PlannerParams& params, const QString& key);
    /// planField's plan is being made.
    bool planningField() const;
    /// Drops the plan planField is making, if any: the run keeps what it holds (and its upload,
    /// if the edit had undone it); an Upload waiting for the plan fails, saying why.
    void cancelFieldPlan();
    bool hasField() const { return field_.has_value(); }
    /// What the robot would be sent: the field's GeoJSON and the PLAN_* values, as one text;
    /// equal keys plan the same.
    static QString planKey(const Field& field, const planning::PlannerParams& params);
    /// planKey of the field and parameters the run holds ("" none).
    QString fieldKey() const { return fieldKey_; }
    QString stationDigest() const;
    const planning::CoveragePlan* stationPlan() const { return plan_.get(); }
    /// The field and parameters stationPlan() was planned with: the field after the trip through
    /// degE7 and the parameters after float32 (what the robot plans too). Null without a field.
    const Field* plannedField() const { return plannedField_ ? &*plannedField_ : nullptr; }
    planning::PlannerParams plannedParams() const { return plannedParams_; }
    bool fieldUploaded() const { return uploaded_; }
    void setRecordHooks(TrialRecordHooks hooks) { hooks_ = std::move(hooks); }
    qint64 currentTrial() const { return trialId_; }
    /// An e-stop was pressed and the robot has not yet acknowledged it.
    bool estopOwed() const { return estopOwed_; }
    /// A run is under way (started and not ended): closing the station would abort it.
    bool runUnderWay() const { return trialId_ != 0 && runStarted_; }
    /// The station is closing: a trial under way ends "aborted" with this note, and a robot that
    /// is running is told to abort (one transmission). Call before the link closes.
    void stationClosing(const QString& note);

public slots:
    void upload();
    void arm();
    void disarm();
    void start();
    void pause();
    void resume();
    void abort();
    void estop();
    void resetEStop();
    void rakeCycle();
    void setBrush(bool on);
    /// The plan digest the robot reports (PARKBOT_PLAN_DIGEST) whenever it changes: a digest
    /// other than the one uploaded (the robot restarted, another station uploaded) undoes the
    /// upload, so the readiness line stops saying READY for a plan the robot does not have.
    void robotReportedDigest(const QString& digest, int waypoints);

signals:
    /// state: CommandState as int; attempts: transmissions so far; latency_ms: first
    /// transmission to the ack (-1 while pending); detail: result or reason in words.
    void commandChanged(const QString& key, int state, int attempts, double latency_ms, const QString& detail);
    /// Upload progress: RobotPreparation::Step as int and its name.
    void uploadStep(int step, const QString& name);
    /// The run took a field (setField, or planField's plan made) or dropped it (one that cannot
    /// be planned).
    void fieldLoadedChanged(bool loaded);
    /// planField's field cannot be planned with its parameters: why (the run holds no field now).
    /// Not for setField, which answers its caller itself.
    void fieldRefused(const QString& error);
    void fieldUploadedChanged(bool uploaded);
    void digestsAgreeChanged(bool agree);
    void estopOwedChanged(bool owed);
    /// A command answered at its first attempt: the link's round trip, ms.
    void roundTrip(double ms);
    void trialStarted(qint64 trialId);
    void trialEnded(qint64 trialId, const QString& outcome);
    /// Station events for the messages panel (MAV_SEVERITY numbers: 3 error, 4 warning, 6 info).
    void message(int severity, const QString& text);

private:
    void send(const QString& key, std::uint16_t command, std::initializer_list<float> params, bool viaEStopSender = false);
    void report(const QString& key, CommandState state, int attempts, double latency_ms, const QString& detail);
    void onVehicleState(const vehicle::VehicleState& s);
    void openTrial();
    void endTrial(const QString& outcome, const QString& error = {});
    void setUploaded(bool uploaded, bool agree);
    /// The run's field becomes this copy or none (copy.error, said in the messages); planned:
    /// planField's job made it (else setField). An upload of the field it replaces ends.
    bool take(const RobotCopy& copy, const QString& key, bool planned);
    void sendEStop();
    void setEStopOwed(bool owed);
    /// A robot STATUSTEXT "<command> refused: <reason>": the reason goes on that command's
    /// outcome line (it was only in Messages, the button said "refused by the robot (denied)").
    void onRobotText(const QString& text);
    /// The station's key of a command the robot names ("reset e-stop" -> "reset-estop").
    static QString keyOfRobotCommand(const QString& word);

    link::MavlinkLink* link_ = nullptr;
    QPointer<vehicle::VehicleSession> vehicle_;
    std::unique_ptr<vehicle::CommandSender> estopSender_;
    QMetaObject::Connection stateConnection_, transmitConnection_, progressConnection_, regainConnection_, textConnection_;
    struct Refusal {
        qint64 at_ms = -1;
        int attempts = 0;
        double latency_ms = -1;
    };
    struct RobotReason {
        qint64 at_ms = -1;
        QString reason;
    };
    static constexpr qint64 kReasonWindow_ms = 3000; ///< a refusal and its text belong together
    QElapsedTimer clock_;
    QHash<QString, Refusal> refusals_;   ///< key -> the robot's last DENIED answer
    QHash<QString, RobotReason> reasons_; ///< key -> the robot's last "refused:" text
    std::optional<Field> field_;
    planning::PlannerParams params_;
    QString fieldKey_;
    std::shared_ptr<const planning::CoveragePlan> plan_;
    RobotCopyPlanner* copyPlanner_ = nullptr;
    QString jobKey_;          ///< planKey of the field copyPlanner_ is planning
    bool uploadOwed_ = false; ///< Upload was pressed while the field was being planned
    bool resumeUpload_ = false; ///< an edit undid the upload of the field the run still holds
    std::optional<Field> plannedField_;
    planning::PlannerParams plannedParams_;
    RobotPreparation* preparation_ = nullptr;
    bool uploaded_ = false;
    std::map<quint64, QString> keyOf_; ///< main sender's command id -> key
    TrialRecordHooks hooks_;
    qint64 trialId_ = 0;
    bool runStarted_ = false; ///< the open trial's start was acknowledged
    QString pendingOutcome_; ///< set by abort / e-stop, used when the run ends
    std::uint32_t lastMode_ = 0;
    std::uint32_t nonce_ = 0; ///< param7 of each new command (1..1e6, exact in a float)
    bool estopOwed_ = false;
    bool estopInFlight_ = false; ///< copies of an e-stop are being sent now
    bool uploading_ = false;     ///< preparation_ is at work
};

} // namespace parkbot::comms::station
