#include "parkbot/comms/vehicle/heartbeat_service.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"

#include <QTimer>

#include <algorithm>

namespace parkbot::comms::vehicle {

HeartbeatService::HeartbeatService(link::MavlinkLink& link, mavlink::msg::Heartbeat own, Options options, QObject* parent)
    : QObject(parent), link_(link), own_(own), options_(options)
{
    own_.mavlink_version = 3; // MAVLink 2 peers send 3 here
    send_ = new QTimer(this);
    send_->setInterval(options_.interval_ms);
    connect(send_, &QTimer::timeout, this, [this] { link_.send(own_); });
    watch_ = new QTimer(this);
    // Check often enough that a loss is seen within a tenth of the timeout.
    watch_->setInterval(std::max(10, options_.lossTimeout_ms / 10));
    connect(watch_, &QTimer::timeout, this, &HeartbeatService::check);
    connect(&link_, &link::MavlinkLink::frameReceived, this, &HeartbeatService::onFrame);
}

void HeartbeatService::start()
{
    link_.send(own_);
    send_->start();
    watch_->start();
}

void HeartbeatService::stop()
{
    send_->stop();
    watch_->stop();
}

void HeartbeatService::onFrame(const mavlink::Frame& frame)
{
    const auto hb = mavlink::decode<mavlink::msg::Heartbeat>(frame);
    if (!hb || frame.sysid == link_.sysid())
        return;
    Peer& p = peers_[frame.sysid];
    p.heard.start();
    p.last = *hb;
    emit heartbeatReceived(frame.sysid, frame.compid, *hb);
    if (!p.alive) {
        p.alive = true;
        emit peerFound(frame.sysid);
    }
}

void HeartbeatService::check()
{
    for (auto& [sysid, p] : peers_) {
        if (p.alive && p.heard.elapsed() > options_.lossTimeout_ms) {
            p.alive = false;
            emit peerLost(sysid);
        }
    }
}

bool HeartbeatService::isAlive(std::uint8_t sysid) const
{
    const auto it = peers_.find(sysid);
    return it != peers_.end() && it->second.alive;
}

mavlink::msg::Heartbeat HeartbeatService::lastHeartbeat(std::uint8_t sysid) const
{
    const auto it = peers_.find(sysid);
    return it == peers_.end() ? mavlink::msg::Heartbeat{} : it->second.last;
}

} // namespace parkbot::comms::vehicle
