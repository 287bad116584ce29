#pragma once
// When the station may change the robot's field: the mission states StationLive reads (the
// robot's own, and the readiness line's when the robot is not heard).

#include "parkbot/comms/station/readiness.hpp"
#include "parkbot/mission/mission_state_machine.hpp"

namespace parkbot::station {

inline bool isMoving(int missionState)
{
    using mission::MissionState;
    return missionState == int(MissionState::Running) || missionState == int(MissionState::Picking);
}

/// The robot's own state is a mission under way (running, picking, paused or holding).
inline bool isOnMission(int missionState)
{
    using mission::MissionState;
    return isMoving(missionState) || missionState == int(MissionState::Paused) || missionState == int(MissionState::Holding);
}

/// A mission the robot may still be running: its state in the readiness line, or (the robot
/// not heard) the last state it reported.
inline bool missionUnderWay(int readinessState, int lastMissionState)
{
    using comms::station::ReadinessState;
    using mission::MissionState;
    if (readinessState == int(ReadinessState::Running) || readinessState == int(ReadinessState::Paused))
        return true;
    const bool unheard = readinessState == int(ReadinessState::LinkLost) || readinessState == int(ReadinessState::EStopNotDelivered);
    return unheard && isOnMission(lastMissionState);
}

} // namespace parkbot::station
