#pragma once
// The live half of the station wired together once, for the GUI and for tests: the connection
// (ConnectionManager), the active robot's state (RobotMonitor), the readiness line (Readiness)
// and the commands (RunController). Widgets connect to these four; this class only joins them:
//   ConnectionManager::opened/closed        -> Readiness::setLinkOpen
//   ConnectionManager::activeVehicleChanged -> RobotMonitor::setVehicle, RunController::setVehicle,
//                                              Readiness::setRobotKnown
//   RobotMonitor::snapshotChanged           -> Readiness::setSnapshot
//   RunController::fieldUploadedChanged / digestsAgreeChanged -> Readiness
//   RunController::roundTrip                -> RobotMonitor::noteRoundTrip
//   ConnectionManager::activeVehicleChanged -> CaptureController::setVehicle (dataset capture)

#include "parkbot/comms/station/capture_controller.hpp"
#include "parkbot/comms/station/connection_manager.hpp"
#include "parkbot/comms/station/readiness.hpp"
#include "parkbot/comms/station/robot_monitor.hpp"
#include "parkbot/comms/station/run_controller.hpp"

#include <QObject>

#include <memory>

namespace parkbot::comms::station {

class LiveStation : public QObject {
    Q_OBJECT
public:
    /// settings: for the recent link URLs (not owned; nullptr: in memory).
    explicit LiveStation(QSettings* settings = nullptr, QObject* parent = nullptr);
    ~LiveStation() override;

    ConnectionManager& connection() { return *connection_; }
    RobotMonitor* monitor() { return monitor_.get(); } ///< nullptr while no link is open
    Readiness& readiness() { return readiness_; }
    RunController& run() { return run_; }
    CaptureController& capture() { return capture_; }
    /// Loads the field to run (RunController::setField) and tells the readiness line.
    bool setField(const Field& field, const planning::PlannerParams& params, QString* error = nullptr);

signals:
    /// A new RobotMonitor exists (a link was opened): connect the panels and map layers to it.
    void monitorChanged(parkbot::comms::station::RobotMonitor* monitor);

private:
    std::unique_ptr<ConnectionManager> connection_;
    std::unique_ptr<RobotMonitor> monitor_;
    Readiness readiness_;
    RunController run_;
    CaptureController capture_;
};

} // namespace parkbot::comms::station
