#include "parkbot/comms/vehicle/robot_endpoint.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/mavlink/statustext_chunks.hpp"

#include <cmath>
#include <cstring>

namespace parkbot::comms::vehicle {

RobotEndpoint::RobotEndpoint(link::MavlinkLink& link, mavlink::msg::Heartbeat own, Options options, QObject* parent)
    : QObject(parent), link_(link), heartbeat_(link, own, options.heartbeat, this), commands_(link, this),
      missions_(link, options.mission, this),
      params_(link, this)
{
    clock_.start();
    connect(&heartbeat_, &HeartbeatService::heartbeatReceived, this,
            [this](std::uint8_t, std::uint8_t, const mavlink::msg::Heartbeat& hb) {
                if (hb.type == kMavTypeGcs && !stationAlive_) {
                    stationAlive_ = true;
                    emit stationFound();
                }
            });
    connect(&heartbeat_, &HeartbeatService::peerLost, this, [this](std::uint8_t sysid) {
        if (heartbeat_.lastHeartbeat(sysid).type == kMavTypeGcs && stationAlive_) {
            stationAlive_ = false;
            emit stationLost();
        }
    });
    // SET_MESSAGE_INTERVAL: param1 message id, param2 interval us (-1 off, 0 default).
    commands_.setHandler(cmd::kSetMessageInterval, [this](const mavlink::msg::CommandLong& c, CommandSource) {
        const float id = c.param1, interval = c.param2;
        if (!(id >= 0) || id != std::floor(id) || !(interval >= -1))
            return CommandReply{MavResult::Denied, 0, 0};
        const bool ok = rates_.request(static_cast<std::uint32_t>(id), static_cast<std::int64_t>(interval));
        return CommandReply{ok ? MavResult::Accepted : MavResult::Unsupported, 0, 0};
    });
}

void RobotEndpoint::statusText(std::uint8_t severity, const QString& text)
{
    const QByteArray utf8 = text.toUtf8();
    if (++statusTextId_ == 0) // 0 means "not chunked"
        statusTextId_ = 1;
    for (const auto& m : mavlink::chunkStatusText(severity, utf8.toStdString(), statusTextId_))
        link_.send(m);
}

} // namespace parkbot::comms::vehicle
