#pragma once
// HEARTBEAT both ways: sends this end's heartbeat at 1 Hz and watches every peer system's
// heartbeats; a peer silent for longer than the loss timeout (default 3 s) is lost, and
// found again with its next heartbeat. Used by both the station and the robot.

#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"

#include <QElapsedTimer>
#include <QObject>

#include <map>

class QTimer;

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::comms::vehicle {

class HeartbeatService : public QObject {
    Q_OBJECT
public:
    struct Options {
        int interval_ms = 1000;     ///< own heartbeat period
        int lossTimeout_ms = 3000;  ///< a peer silent this long is lost
    };
    HeartbeatService(link::MavlinkLink& link, mavlink::msg::Heartbeat own, Options options, QObject* parent = nullptr);
    HeartbeatService(link::MavlinkLink& link, mavlink::msg::Heartbeat own, QObject* parent = nullptr)
        : HeartbeatService(link, own, Options{}, parent)
    {
    }

    /// Changes what the next heartbeats say (mode, state), e.g. after arming.
    void setOwn(const mavlink::msg::Heartbeat& own) { own_ = own; }
    const mavlink::msg::Heartbeat& own() const { return own_; }
    void start();
    void stop();

    bool isAlive(std::uint8_t sysid) const;
    /// Last heartbeat of a peer (default-constructed when never heard).
    mavlink::msg::Heartbeat lastHeartbeat(std::uint8_t sysid) const;

signals:
    void heartbeatReceived(std::uint8_t sysid, std::uint8_t compid, const parkbot::comms::mavlink::msg::Heartbeat& hb);
    void peerFound(std::uint8_t sysid);
    void peerLost(std::uint8_t sysid);

private:
    void onFrame(const mavlink::Frame& frame);
    void check();

    struct Peer {
        QElapsedTimer heard;
        bool alive = false;
        mavlink::msg::Heartbeat last;
    };
    link::MavlinkLink& link_;
    mavlink::msg::Heartbeat own_;
    Options options_;
    QTimer* send_ = nullptr;
    QTimer* watch_ = nullptr;
    std::map<std::uint8_t, Peer> peers_;
};

} // namespace parkbot::comms::vehicle
