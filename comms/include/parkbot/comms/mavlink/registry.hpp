#pragma once
// Every message Parkbot knows (common subset + Parkbot dialect): lookup by id for the
// parser (CRC_EXTRA), and compile-time iteration over the message types. Pure C++.

#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"

#include <cstdint>
#include <tuple>
#include <vector>

namespace parkbot::comms::mavlink {

using KnownMessages = std::tuple<
    msg::Heartbeat, msg::SysStatus, msg::SystemTime, msg::ParamRequestRead, msg::ParamRequestList, msg::ParamValue,
    msg::ParamSet, msg::GpsRawInt, msg::Attitude, msg::LocalPositionNed, msg::GlobalPositionInt, msg::MissionCurrent,
    msg::MissionRequestList, msg::MissionCount, msg::MissionClearAll, msg::MissionItemReached, msg::MissionAck,
    msg::MissionRequest, msg::MissionSetCurrent, msg::MissionRequestInt, msg::NavControllerOutput, msg::ManualControl,
    msg::MissionItemInt, msg::CommandInt, msg::CommandLong, msg::CommandAck,
    msg::RadioStatus, msg::DataTransmissionHandshake, msg::EncapsulatedData, msg::GpsRtcmData, msg::MessageInterval,
    msg::Statustext, msg::ParkbotFrameClassification, msg::ParkbotDetection, msg::ParkbotPickupResult,
    msg::ParkbotSimTruth, msg::ParkbotPlanDigest, msg::ParkbotGnssStatus, msg::ParkbotCaptureStatus>;

/// Calls f(M{}) for every known message type M.
template <class F> void forEachMessageType(F&& f)
{
    std::apply([&](auto... m) { (f(m), ...); }, KnownMessages{});
}

/// Calls f(M{}) for the type with this id; false when the id is unknown.
template <class F> bool withMessageType(std::uint32_t id, F&& f)
{
    bool found = false;
    forEachMessageType([&](auto m) {
        if (!found && decltype(m)::kId == id) {
            found = true;
            f(m);
        }
    });
    return found;
}

/// Layout of a known message, nullptr for an unknown id.
const MessageInfo* findMessageInfo(std::uint32_t id);
std::vector<const MessageInfo*> knownMessageInfos();

} // namespace parkbot::comms::mavlink
