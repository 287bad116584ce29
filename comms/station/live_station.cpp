#include "parkbot/comms/station/live_station.hpp"

namespace parkbot::comms::station {

LiveStation::LiveStation(QSettings* settings, QObject* parent)
    : QObject(parent)
    , connection_(std::make_unique<ConnectionManager>(settings))
{
    connect(connection_.get(), &ConnectionManager::opened, this, [this](const QString&) {
        // One monitor per link (it reads the link's statistics).
        monitor_ = std::make_unique<RobotMonitor>(*connection_->link());
        connect(monitor_.get(), &RobotMonitor::snapshotChanged, &readiness_, &Readiness::setSnapshot);
        connect(monitor_.get(), &RobotMonitor::planDigest, &run_, &RunController::robotReportedDigest);
        readiness_.setLinkOpen(true);
        emit monitorChanged(monitor_.get());
    });
    connect(connection_.get(), &ConnectionManager::closed, this, [this] {
        run_.setVehicle(nullptr, nullptr);
        capture_.setVehicle(nullptr, nullptr);
        readiness_.setLinkOpen(false);
        emit monitorChanged(nullptr);
        monitor_.reset();
    });
    connect(connection_.get(), &ConnectionManager::activeVehicleChanged, this, [this](vehicle::VehicleSession* v) {
        if (monitor_)
            monitor_->setVehicle(v);
        run_.setVehicle(connection_->link(), v);
        capture_.setVehicle(connection_->link(), v);
        readiness_.setRobotKnown(v != nullptr);
    });
    connect(&run_, &RunController::fieldLoadedChanged, &readiness_, &Readiness::setFieldLoaded);
    connect(&run_, &RunController::fieldUploadedChanged, &readiness_, &Readiness::setFieldUploaded);
    connect(&run_, &RunController::digestsAgreeChanged, &readiness_, &Readiness::setDigestsAgree);
    connect(&run_, &RunController::estopOwedChanged, &readiness_, &Readiness::setEStopOwed);
    connect(&run_, &RunController::roundTrip, this, [this](double ms) {
        if (monitor_)
            monitor_->noteRoundTrip(ms);
    });
}

LiveStation::~LiveStation()
{
    run_.setVehicle(nullptr, nullptr);
    capture_.setVehicle(nullptr, nullptr);
    connection_->disconnectLink();
}

bool LiveStation::setField(const Field& field, const planning::PlannerParams& params, QString* error)
{
    return run_.setField(field, params, error); // fieldLoadedChanged tells the readiness line
}

} // namespace parkbot::comms::station
