#pragma once
// The values of common.xml's enums that the protocol endpoints use (the codec carries
// them as plain integers). Pure C++.

#include <cstdint>

namespace parkbot::comms::vehicle {

/// MAV_RESULT (COMMAND_ACK.result)
enum class MavResult : std::uint8_t {
    Accepted = 0,
    TemporarilyRejected = 1,
    Denied = 2,
    Unsupported = 3,
    Failed = 4,
    InProgress = 5,
    Cancelled = 6,
};
const char* mavResultName(MavResult r);

/// MAV_MISSION_TYPE
enum class MissionType : std::uint8_t { Mission = 0, Fence = 1, Rally = 2, All = 255 };
const char* missionTypeName(MissionType t);

/// MAV_MISSION_RESULT (MISSION_ACK.type)
enum class MissionResult : std::uint8_t {
    Accepted = 0,
    Error = 1,
    UnsupportedFrame = 2,
    Unsupported = 3,
    NoSpace = 4,
    Invalid = 5,
    InvalidSequence = 13,
    Denied = 14,
    OperationCancelled = 15,
};
const char* missionResultName(MissionResult r);

/// MAV_CMD values used by Parkbot.
namespace cmd {
inline constexpr std::uint16_t kNavWaypoint = 16;
inline constexpr std::uint16_t kFencePolygonVertexInclusion = 5001;
inline constexpr std::uint16_t kFencePolygonVertexExclusion = 5002;
inline constexpr std::uint16_t kDoSetMode = 176;
inline constexpr std::uint16_t kDoPauseContinue = 193;
inline constexpr std::uint16_t kComponentArmDisarm = 400;
inline constexpr std::uint16_t kMissionStart = 300;
inline constexpr std::uint16_t kSetMessageInterval = 511;
inline constexpr std::uint16_t kRequestMessage = 512;
inline constexpr std::uint16_t kUser1 = 31010; ///< MAV_CMD_USER_1 .. USER_5 = 31010 .. 31014
} // namespace cmd

/// MAV_FRAME values for mission items.
inline constexpr std::uint8_t kFrameGlobalInt = 5;
inline constexpr std::uint8_t kFrameGlobalRelativeAltInt = 6;

/// Well-known ids: the robot is system 1 (its autopilot component 1); the station uses the
/// ground-station convention 255 / 190 (MAV_COMP_ID_MISSIONPLANNER).
inline constexpr std::uint8_t kRobotSysid = 1;
inline constexpr std::uint8_t kRobotCompid = 1;
inline constexpr std::uint8_t kStationSysid = 255;
inline constexpr std::uint8_t kStationCompid = 190;

/// MAV_TYPE / MAV_AUTOPILOT for our heartbeats.
inline constexpr std::uint8_t kMavTypeGroundRover = 10;
inline constexpr std::uint8_t kMavTypeGcs = 6;
inline constexpr std::uint8_t kMavAutopilotGeneric = 0;
inline constexpr std::uint8_t kMavAutopilotInvalid = 8;

/// Whether a message addressed to (target_system, target_component) is for us; 0 is broadcast.
inline bool addressedTo(std::uint8_t targetSystem, std::uint8_t targetComponent, std::uint8_t sysid, std::uint8_t compid)
{
    return (targetSystem == 0 || targetSystem == sysid) && (targetComponent == 0 || targetComponent == compid);
}

} // namespace parkbot::comms::vehicle
