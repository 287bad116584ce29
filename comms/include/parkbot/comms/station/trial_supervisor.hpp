#pragma once
// One trial, run from the station's side of a MAVLink link (DESIGN.md §4): wait for the robot,
// set the planner parameters, send the field as a fence, check that the robot's plan digest is
// the station's own, arm, start, supervise to the end, and sum it up: the Table IV figures from
// a simulated robot's PARKBOT_SIM_TRUTH, and what any robot's telemetry shows. Used by
// `parkbot trial`; the station GUI runs trials through the same class.
//
// Every stage has a time limit and ends the trial with a message that names the stage; a robot
// that is lost for longer than robotLostLimit_s, refuses a command, or is e-stopped ends it too.

#include "parkbot/comms/vehicle/param_protocol.hpp"
#include "parkbot/comms/vehicle/vehicle_directory.hpp"
#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <optional>

namespace parkbot::comms::station {

class RobotPreparation;

struct TrialRequest {
    Field field;                    ///< the field as the operator has it
    planning::PlannerParams params; ///< planner parameters (the start point is not sent)
    std::uint8_t robotSysid = 0;    ///< 0: the first robot that appears
    double robotWait_s = 30.0;      ///< for the robot's first heartbeat
    double digestWait_s = 30.0;     ///< for a matching plan digest after the fence went up
    double truthWait_s = 5.0;       ///< after the mission is done, for a simulated robot's truth
    double robotLostLimit_s = 30.0; ///< the trial fails when the robot is silent this long
    double maxWall_s = 0.0;         ///< the whole trial, wall clock; 0: no limit
};

/// Counts and figures of one trial. The truth fields are filled only for a simulated robot.
struct TrialSummary {
    bool ok = false;
    QString error;   ///< what stopped the trial, naming the stage; empty when ok
    QString stage;   ///< the stage it ended in
    std::string planDigest;
    std::size_t waypoints = 0, freeCells = 0;
    // From the robot's telemetry (any robot)
    int frameVerdicts = 0, detections = 0, pickupReports = 0, pickupsSucceeded = 0;
    double reportedCrossTrackRms_m = 0.0; ///< NAV_CONTROLLER_OUTPUT xtrack_error while running
    double wall_s = 0.0;
    QStringList statusTexts;
    // From PARKBOT_SIM_TRUTH
    bool hasTruth = false;
    bool missionDone = false;
    int items = 0, drivenOver = 0, detected = 0, pickedOfDetected = 0, picked = 0;
    int falseDetections = 0, distractorsPicked = 0;
    double duration_s = 0.0; ///< the robot's clock, leaving armed to the end
    double positionRms_m = 0.0, crossTrackRms_m = 0.0, crossTrackMax_m = 0.0;
    double navigation() const { return items ? double(drivenOver) / items : 0.0; }
    double detection() const { return drivenOver ? double(detected) / drivenOver : 0.0; }
    double pickup() const { return detected ? double(pickedOfDetected) / detected : 0.0; }
    /// navigation x detection x pickup (Table IV nests); litter removed outside that chain is
    /// removedOutsideChain(), reported separately.
    double total() const { return items ? double(pickedOfDetected) / items : 0.0; }
    int removedOutsideChain() const { return picked - pickedOfDetected; }
};

class TrialSupervisor : public QObject {
    Q_OBJECT
public:
    /// Throws parkbot::Error when the station cannot plan the field with these parameters.
    TrialSupervisor(link::MavlinkLink& link, TrialRequest request, QObject* parent = nullptr);

    void start();
    /// Ends the trial now (the operator stops it): the robot is told to abort if it may be
    /// moving, and finished() reports reason.
    void abort(const QString& reason) { fail(reason); }
    /// The station's own plan, on the field as the robot receives it.
    const planning::CoveragePlan& stationPlan() const { return plan_; }

signals:
    /// One line per stage and notable event, for a log or standard error.
    void progress(const QString& line);
    void finished(const parkbot::comms::station::TrialSummary& summary);

private:
    enum class Stage { WaitingForRobot, SettingParameters, UploadingFence, CheckingDigest, Arming, Starting,
                       Running, WaitingForTruth, Finished };
    static QString stageName(Stage s);
    void enter(Stage s);
    void onVehicle(vehicle::VehicleSession* v);
    void onFrame(const mavlink::Frame& f);
    void onState(const vehicle::VehicleState& s);
    void onPrepared(bool ok, const QString& error);
    void tick();
    void fail(const QString& why);
    void succeed();
    void finish(bool ok);

    link::MavlinkLink& link_;
    QString lastLinkProblem_; ///< the link's last problem() message, for a robot that never answers
    TrialRequest request_;
    Field robotField_;
    planning::CoveragePlan plan_;
    vehicle::VehicleDirectory directory_;
    vehicle::VehicleSession* vehicle_ = nullptr;
    RobotPreparation* preparation_ = nullptr; ///< child of this, made with the vehicle
    Stage stage_ = Stage::WaitingForRobot;
    QTimer ticker_;
    QElapsedTimer wall_, inStage_, sinceRobot_;
    std::uint32_t lastMode_ = 0;
    bool seenRunning_ = false;
    double sumXt2_ = 0.0;
    std::size_t xtSamples_ = 0;
    TrialSummary summary_;
};

} // namespace parkbot::comms::station
