#include "parkbot/comms/vehicle/vehicle_directory.hpp"

#include "parkbot/comms/vehicle/mav_enums.hpp"

namespace parkbot::comms::vehicle {

namespace {
mavlink::msg::Heartbeat stationHeartbeat()
{
    mavlink::msg::Heartbeat hb;
    hb.type = kMavTypeGcs;
    hb.autopilot = kMavAutopilotInvalid;
    hb.system_status = 4; // MAV_STATE_ACTIVE
    return hb;
}
} // namespace

VehicleDirectory::VehicleDirectory(link::MavlinkLink& link, HeartbeatService::Options options, QObject* parent)
    : QObject(parent), link_(link), heartbeat_(link, stationHeartbeat(), options, this)
{
    connect(&heartbeat_, &HeartbeatService::heartbeatReceived, this,
            [this](std::uint8_t sysid, std::uint8_t compid, const mavlink::msg::Heartbeat& hb) {
                if (hb.type == kMavTypeGcs || sessions_.count(sysid))
                    return;
                auto* s = new VehicleSession(link_, sysid, compid, this);
                sessions_[sysid] = s;
                s->applyHeartbeat(compid, hb);
                s->setLinkAlive(true);
                emit vehicleAppeared(s);
            });
    connect(&heartbeat_, &HeartbeatService::peerFound, this, [this](std::uint8_t sysid) {
        if (auto* s = vehicle(sysid))
            s->setLinkAlive(true);
    });
    connect(&heartbeat_, &HeartbeatService::peerLost, this, [this](std::uint8_t sysid) {
        if (auto* s = vehicle(sysid))
            s->setLinkAlive(false);
    });
}

VehicleSession* VehicleDirectory::vehicle(std::uint8_t sysid) const
{
    const auto it = sessions_.find(sysid);
    return it == sessions_.end() ? nullptr : it->second;
}

std::vector<VehicleSession*> VehicleDirectory::vehicles() const
{
    std::vector<VehicleSession*> out;
    for (const auto& [id, s] : sessions_)
        out.push_back(s);
    return out;
}

} // namespace parkbot::comms::vehicle
