#pragma once
// Operator commands over MAVLink (COMMAND_LONG) mapped onto the mission state machine:
//   MAV_CMD_COMPONENT_ARM_DISARM (400): param1 1 arm, 0 disarm; param1 0 with param2 21196
//     (the "force" magic) is the e-stop
//   MAV_CMD_MISSION_START (300): start
//   MAV_CMD_DO_PAUSE_CONTINUE (193): param1 0 pause, 1 continue
//   MAV_CMD_USER_1 (31010): param1 1 abort, 2 reset the e-stop
//   (MAV_CMD_USER_2 (31011), the rake and brush by hand: manual_pickup.hpp)
// A refused transition answers MAV_RESULT_DENIED; the reason goes out as STATUSTEXT.

#include "parkbot/comms/vehicle/command_receiver.hpp"
#include "parkbot/mission/mission_state_machine.hpp"

#include <functional>

namespace parkbot::onboard {

inline constexpr float kForceDisarmMagic = 21196.0f;
inline constexpr float kUserAbort = 1.0f;
inline constexpr float kUserResetEStop = 2.0f;

void installMissionCommands(comms::vehicle::CommandReceiver& receiver,
                            std::function<mission::Transition(mission::Command)> execute);

} // namespace parkbot::onboard
