#pragma once
// The station's list of robots on one link: sends the station's heartbeat (MAV_TYPE_GCS),
// makes one VehicleSession per system id that sends a vehicle heartbeat (not other ground
// stations), and tells each session when its link is lost (no heartbeat for the loss
// timeout) and found again.

#include "parkbot/comms/vehicle/heartbeat_service.hpp"
#include "parkbot/comms/vehicle/vehicle_session.hpp"

#include <QObject>

#include <map>

namespace parkbot::comms::vehicle {

class VehicleDirectory : public QObject {
    Q_OBJECT
public:
    explicit VehicleDirectory(link::MavlinkLink& link, HeartbeatService::Options options = {}, QObject* parent = nullptr);

    void start() { heartbeat_.start(); }
    /// The session of a system, nullptr before its first heartbeat.
    VehicleSession* vehicle(std::uint8_t sysid) const;
    std::vector<VehicleSession*> vehicles() const;

signals:
    void vehicleAppeared(parkbot::comms::vehicle::VehicleSession* vehicle);

private:
    link::MavlinkLink& link_;
    HeartbeatService heartbeat_;
    std::map<std::uint8_t, VehicleSession*> sessions_; ///< children of this
};

} // namespace parkbot::comms::vehicle
