#pragma once
// parkbot-onboard --sim: the simulated robot (SimRig) and its autonomy (Autonomy) stepped on
// the simulation clock, paced against the wall clock by the speed-up, with the station on the
// other side of a real MAVLink link. The robot plans its own path (OnboardPlanning: from the
// --field file at first, then from the fence and planner parameters the station sends) and
// reports the digest; at the end it reports the simulation truth.
//
// Frames: the simulated world lives in the --field file's local frame; the autonomy in the
// frame of the field it planned on (an uploaded fence has an origin of its own). Positions that
// cross between them (GNSS fixes in, rake targets out, truth for scoring) are converted through
// WGS84.

#include "capture_service.hpp"
#include "command_bridge.hpp"
#include "onboard_classifier.hpp"
#include "manual_pickup.hpp"
#include "onboard_options.hpp"
#include "onboard_planning.hpp"
#include "telemetry_publisher.hpp"

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/vehicle/manual_control.hpp"
#include "parkbot/comms/vehicle/robot_endpoint.hpp"
#include "parkbot/comms/vehicle/rtcm_relay.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "parkbot/sim/sim_rig.hpp"
#include "parkbot/sim/trial_metrics.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>

namespace parkbot::onboard {

class SimMissionRunner : public QObject {
    Q_OBJECT
public:
    /// Throws parkbot::Error when the field cannot be planned or simulated.
    SimMissionRunner(const OnboardOptions& options, const Field& field, comms::link::MavlinkLink& link,
                     QObject* parent = nullptr);
    ~SimMissionRunner() override;
    void start();

signals:
    /// The simulation ended (mission done and reported, or the time limit).
    void finished(int exitCode);

private:
    void tick();
    bool stepOnce();
    /// live: a sample during the run (--truth-rate), else the end-of-trial report.
    /// copies: the same sample sent that many times (a transition must survive a lossy link).
    /// announce: also the operator's STATUSTEXT (once per trial, not with each repeat of the truth).
    void reportTruth(bool live = false, int copies = 1, bool announce = true);
    /// Manual drive (MANUAL_CONTROL) replaces the autonomy's command while armed or paused.
    void applyManualDrive();
    /// Satellites the simulated receiver uses now (the simulator has no sky model: see the .cpp).
    int simulatedSatellites(double t_s, localization::FixType fix);
    void placeRobotAtPlanStart();
    /// A fresh rig (its world, sensors and noise streams from the seed) with the robot at world_m.
    void placeRobot(Point2 world_m, double yaw_rad);
    /// A station command, applied between two steps at the last step's robot time; the first
    /// start goes through putDownForMission (docs/simulation.md "Time").
    mission::Transition executeCommand(mission::Command c);
    /// Rebuilds rig and autonomy at robot time 0, stands kSettle_s, arms; false (nothing changed)
    /// where the robot must start as it stands (relayed corrections, litter raked by hand).
    bool putDownForMission();
    void buildAutonomy();
    void adoptPlan();
    /// The rig's rake and the brush as the operator's MAV_CMD_USER_2 works them.
    ManualPickup::Hardware pickupHardware();
    Point2 worldToPlan(Point2 p) const;
    Point2 planToWorld(Point2 p) const;

    OnboardOptions options_;
    OnboardClassifier classifier_{options_.model}; ///< loaded at boot; throws for a model that cannot load
    Field worldField_;          ///< the simulated world's field (--field), the rig's frame
    Field field_;               ///< the field the autonomy works on (its plan's frame)
    bool sameFrame_ = true;     ///< field_ and worldField_ share their origin
    comms::vehicle::RobotEndpoint endpoint_;
    OnboardPlanning planning_;
    std::unique_ptr<sim::SimRig> rig_;
    std::unique_ptr<MissionRakeActuator> actuator_; ///< the rig's rake, seen in the plan's frame
    std::unique_ptr<autonomy::Autonomy> autonomy_;
    TelemetryPublisher telemetry_;
    sim::TrialMetrics metrics_;
    comms::vehicle::RtcmReceiver rtcm_;
    comms::vehicle::ManualControlReceiver manual_;
    ManualPickup manualPickup_; ///< MAV_CMD_USER_2: the rake and brush by hand
    CaptureService capture_;    ///< --capture-dir: frames saved under the station's label
    QTimer timer_;
    QElapsedTimer wall_;
    autonomy::DriveCommand command_;
    double lastPlanReport_s_ = -1e9;
    double lastTickWall_s_ = 0.0;
    double simBudget_s_ = 0.0;     ///< simulated time owed to the wall clock
    double missionStart_s_ = -1.0; ///< simulated time the mission started (left armed)
    double doneAt_s_ = -1.0;       ///< wall time the trial ended
    bool ended_ = false;           ///< the mission is done or out of time: no more steps
    bool settling_ = false;        ///< putDownForMission is stepping (no telemetry, heartbeat assumed)
    bool handDriven_ = false;      ///< driven by hand since it was put down at the plan's start
    bool awaitingStation_ = false; ///< started, the clock waits for the station's first heartbeat
    double awaitingSince_s_ = 0.0; ///< wall time of that start
    int truthReports_ = 0;
    sim::RandomSource satelliteRandom_{options_.seed, 40};
    int satellites_ = 18;
    double nextSatelliteChange_s_ = 0.0;
    double lastLiveTruthWall_s_ = -1e9; ///< wall time of the last live truth sample
    bool liveMoving_ = false;           ///< the wheel command in the last live sample was non-zero
    int liveState_ = -1;                ///< the mission state in the last live sample
    /// PARKBOT_ONBOARD_DEBUG: status lines on stderr (read once: stepOnce runs thousands of times a second).
    const bool debug_ = qEnvironmentVariableIsSet("PARKBOT_ONBOARD_DEBUG");
    std::uint32_t debugFailsafes_ = 0; ///< the failsafes last printed
};

} // namespace parkbot::onboard
