#pragma once
// The robot's side of the link, for parkbot-onboard: its heartbeat, the station watch
// (station lost after the loss timeout: the onboard safety layer decides what to do),
// command execution, mission/fence reception, parameters, stream rates (SET_MESSAGE_INTERVAL), and
// telemetry sending. A composition of the protocol classes, each reachable for its own
// settings — no protocol logic lives here.

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/vehicle/command_receiver.hpp"
#include "parkbot/comms/vehicle/heartbeat_service.hpp"
#include "parkbot/comms/vehicle/mission_server.hpp"
#include "parkbot/comms/vehicle/param_protocol.hpp"
#include "parkbot/comms/vehicle/stream_rates.hpp"

#include <QElapsedTimer>
#include <QObject>

namespace parkbot::comms::vehicle {

class RobotEndpoint : public QObject {
    Q_OBJECT
public:
    struct Options {
        HeartbeatService::Options heartbeat;
        MissionServer::Options mission;
    };
    RobotEndpoint(link::MavlinkLink& link, mavlink::msg::Heartbeat own, Options options, QObject* parent = nullptr);
    RobotEndpoint(link::MavlinkLink& link, mavlink::msg::Heartbeat own, QObject* parent = nullptr)
        : RobotEndpoint(link, own, Options{}, parent)
    {
    }

    void start() { heartbeat_.start(); }
    HeartbeatService& heartbeat() { return heartbeat_; }
    CommandReceiver& commands() { return commands_; }
    MissionServer& missions() { return missions_; }
    ParamServer& params() { return params_; }
    StreamRates& rates() { return rates_; }
    bool stationAlive() const { return stationAlive_; }

    /// Sends message M if its stream is due (per StreamRates); returns whether it went out.
    template <class M> bool sendTelemetry(const M& m)
    {
        if (!rates_.due(M::kId, now_s()))
            return false;
        send(m);
        return true;
    }
    /// Sends now regardless of rates (events: STATUSTEXT, detections).
    template <class M> void send(const M& m) { link_.send(m); }
    /// STATUSTEXT; a text longer than 50 bytes goes in MAVLink 2 chunks (id, chunk_seq).
    void statusText(std::uint8_t severity, const QString& text);

signals:
    void stationLost();
    void stationFound();

private:
    double now_s() const { return static_cast<double>(clock_.nsecsElapsed()) * 1e-9; }

    link::MavlinkLink& link_;
    HeartbeatService heartbeat_;
    CommandReceiver commands_;
    MissionServer missions_;
    ParamServer params_;
    StreamRates rates_;
    QElapsedTimer clock_;
    bool stationAlive_ = false;
    std::uint16_t statusTextId_ = 0; ///< the last chunked STATUSTEXT's id
};

} // namespace parkbot::comms::vehicle

