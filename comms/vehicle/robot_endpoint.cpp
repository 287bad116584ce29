#include "parkbot/comms/vehicle/robot_endpoint.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"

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
    mavlink::msg::Statustext s;
    s.severity = severity;
    const QByteArray utf8 = text.toUtf8();
    std::memcpy(s.text.data(), utf8.constData(), std::min<std::size_t>(s.text.size(), static_cast<std::size_t>(utf8.size())));
    link_.send(s);
}

} // namespace parkbot::comms::vehicle
