#include "parkbot/comms/vehicle/vehicle_session.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"

namespace parkbot::comms::vehicle {

namespace {
constexpr std::uint8_t kModeFlagSafetyArmed = 128;
}

VehicleSession::VehicleSession(link::MavlinkLink& link, std::uint8_t sysid, std::uint8_t compid, QObject* parent)
    : QObject(parent), link_(link), sysid_(sysid), compid_(compid), commands_(link, sysid, compid, this),
      missions_(link, sysid, compid, this)
{
    clock_.start();
    connect(&link_, &link::MavlinkLink::frameReceived, this, &VehicleSession::onFrame);
}

void VehicleSession::onFrame(const mavlink::Frame& f)
{
    namespace msg = mavlink::msg;
    if (f.sysid != sysid_)
        return;
    emit frameFromVehicle(f);
    if (const auto hb = mavlink::decode<msg::Heartbeat>(f)) {
        applyHeartbeat(f.compid, *hb);
    } else if (const auto gp = mavlink::decode<msg::GlobalPositionInt>(f)) {
        emit globalPosition(*gp);
    } else if (const auto lp = mavlink::decode<msg::LocalPositionNed>(f)) {
        emit localPosition(*lp);
    } else if (const auto at = mavlink::decode<msg::Attitude>(f)) {
        emit attitude(*at);
    } else if (const auto gps = mavlink::decode<msg::GpsRawInt>(f)) {
        emit gpsRaw(*gps);
    } else if (const auto ss = mavlink::decode<msg::SysStatus>(f)) {
        emit sysStatus(*ss);
    } else if (const auto nc = mavlink::decode<msg::NavControllerOutput>(f)) {
        emit navController(*nc);
    } else if (const auto mc = mavlink::decode<msg::MissionCurrent>(f)) {
        emit missionCurrent(*mc);
    } else if (const auto st = mavlink::decode<msg::Statustext>(f)) {
        // Long texts come in chunks (id, chunk_seq): joined before anyone sees them.
        for (const auto& t : statusTexts_.add(*st, static_cast<double>(clock_.elapsed()) * 1e-3))
            emit statusText(t.severity, QString::fromUtf8(t.text.data(), static_cast<qsizetype>(t.text.size())));
    }
}

void VehicleSession::applyHeartbeat(std::uint8_t compid, const mavlink::msg::Heartbeat& hb)
{
    if (compid != compid_)
        return; // other components of the robot (camera, radio) do not set its state
    VehicleState s = state_;
    s.type = hb.type;
    s.autopilot = hb.autopilot;
    s.baseMode = hb.base_mode;
    s.customMode = hb.custom_mode;
    s.systemStatus = hb.system_status;
    s.armed = (hb.base_mode & kModeFlagSafetyArmed) != 0;
    if (s.type != state_.type || s.baseMode != state_.baseMode || s.customMode != state_.customMode
        || s.systemStatus != state_.systemStatus || s.autopilot != state_.autopilot) {
        state_ = s;
        emit stateChanged(state_);
    }
}

void VehicleSession::setLinkAlive(bool alive)
{
    if (alive == state_.linkAlive)
        return;
    state_.linkAlive = alive;
    emit stateChanged(state_);
    if (alive)
        emit linkRegained();
    else
        emit linkLost();
}

quint64 VehicleSession::arm(bool arm, CommandSender::Callback done)
{
    return commands_.send(cmd::kComponentArmDisarm, {arm ? 1.0f : 0.0f}, std::move(done));
}

quint64 VehicleSession::startMission(CommandSender::Callback done)
{
    return commands_.send(cmd::kMissionStart, {0.0f, 0.0f}, std::move(done));
}

quint64 VehicleSession::pause(bool pause, CommandSender::Callback done)
{
    return commands_.send(cmd::kDoPauseContinue, {pause ? 0.0f : 1.0f}, std::move(done)); // 0 pause, 1 continue
}

quint64 VehicleSession::setMessageInterval(std::uint32_t msgid, std::int64_t interval_us, CommandSender::Callback done)
{
    return commands_.send(cmd::kSetMessageInterval, {static_cast<float>(msgid), static_cast<float>(interval_us)},
                          std::move(done));
}

} // namespace parkbot::comms::vehicle
