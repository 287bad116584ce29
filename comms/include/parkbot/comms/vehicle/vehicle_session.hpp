#pragma once
// The station's view of one robot (one MAVLink system id): its state from HEARTBEAT, its
// telemetry as signals, and a command API (arm, start, pause/resume, stream rates, any
// COMMAND_LONG) with one visible outcome per command; mission and fence transfer through
// missions(). Made by VehicleDirectory when a system first sends a heartbeat. Only
// routing and decoding live here; retries and state machines are in CommandSender and
// MissionClient.

#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/mavlink/statustext_chunks.hpp"
#include "parkbot/comms/vehicle/command_sender.hpp"
#include "parkbot/comms/vehicle/mission_client.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QString>

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::comms::vehicle {

struct VehicleState {
    std::uint8_t type = 0;          ///< MAV_TYPE
    std::uint8_t autopilot = 0;     ///< MAV_AUTOPILOT
    std::uint8_t baseMode = 0;      ///< MAV_MODE_FLAG bits
    std::uint32_t customMode = 0;
    std::uint8_t systemStatus = 0;  ///< MAV_STATE
    bool armed = false;             ///< MAV_MODE_FLAG_SAFETY_ARMED (128)
    bool linkAlive = false;
};

class VehicleSession : public QObject {
    Q_OBJECT
public:
    VehicleSession(link::MavlinkLink& link, std::uint8_t sysid, std::uint8_t compid, QObject* parent = nullptr);

    std::uint8_t sysid() const { return sysid_; }
    std::uint8_t compid() const { return compid_; }
    const VehicleState& state() const { return state_; }
    CommandSender& commands() { return commands_; }
    MissionClient& missions() { return missions_; }

    quint64 arm(bool arm, CommandSender::Callback done = {});
    quint64 startMission(CommandSender::Callback done = {});
    /// MAV_CMD_DO_PAUSE_CONTINUE: pause (true) or continue (false).
    quint64 pause(bool pause, CommandSender::Callback done = {});
    /// MAV_CMD_SET_MESSAGE_INTERVAL: interval_us -1 off, 0 the robot's default.
    quint64 setMessageInterval(std::uint32_t msgid, std::int64_t interval_us, CommandSender::Callback done = {});

    /// Called for each heartbeat of the system (by onFrame, and by VehicleDirectory for the
    /// first one, which arrives before the session exists).
    void applyHeartbeat(std::uint8_t compid, const mavlink::msg::Heartbeat& hb);
    /// Called by VehicleDirectory (heartbeat watch).
    void setLinkAlive(bool alive);

signals:
    void stateChanged(const parkbot::comms::vehicle::VehicleState& state);
    void linkLost();
    void linkRegained();
    void globalPosition(const parkbot::comms::mavlink::msg::GlobalPositionInt& m);
    void localPosition(const parkbot::comms::mavlink::msg::LocalPositionNed& m);
    void attitude(const parkbot::comms::mavlink::msg::Attitude& m);
    void gpsRaw(const parkbot::comms::mavlink::msg::GpsRawInt& m);
    void sysStatus(const parkbot::comms::mavlink::msg::SysStatus& m);
    void navController(const parkbot::comms::mavlink::msg::NavControllerOutput& m);
    void missionCurrent(const parkbot::comms::mavlink::msg::MissionCurrent& m);
    /// A STATUSTEXT, its chunks joined (MAVLink 2 id / chunk_seq) into the whole text.
    void statusText(std::uint8_t severity, const QString& text);
    /// Every frame from this system, for the recorder (raw, as received).
    void frameFromVehicle(const parkbot::comms::mavlink::Frame& frame);

private:
    void onFrame(const mavlink::Frame& frame);

    link::MavlinkLink& link_;
    std::uint8_t sysid_;
    std::uint8_t compid_;
    VehicleState state_;
    CommandSender commands_;
    MissionClient missions_;
    mavlink::StatusTextAssembler statusTexts_;
    QElapsedTimer clock_;
};

} // namespace parkbot::comms::vehicle
