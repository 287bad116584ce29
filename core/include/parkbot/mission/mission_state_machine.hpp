#pragma once
// The robot's mission states and the only transitions between them. Operator commands and
// onboard events go in; every change (and every refusal, with its reason) comes out so the
// station can show it. The machine is pure logic: the onboard loop acts on state().
//
//   idle --arm--> armed --start--> running <--> paused
//   running --pickup triggered--> picking --pickup finished--> running
//   running/picking/paused --failsafe--> holding --all failsafes clear--> (back)
//   running --path complete--> done;  any --e-stop--> e-stopped (latched until reset -> idle)

#include "parkbot/core_export.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace parkbot::mission {

enum class MissionState { Idle, Armed, Running, Paused, Picking, Done, Holding, EStopped };
PARKBOT_CORE_EXPORT std::string missionStateName(MissionState state);

enum class Command { Arm, Disarm, Start, Pause, Resume, Abort, EStop, ResetEStop };
PARKBOT_CORE_EXPORT std::string commandName(Command command);

/// Conditions that stop the robot where it is until they clear (bit flags).
enum class Failsafe : std::uint32_t {
    LinkLost = 1u << 0,      ///< no station heartbeat for the link-loss timeout
    RtkNotFixed = 1u << 1,   ///< fix worse than RTK fixed or position sigma above the limit
    Geofence = 1u << 2,      ///< outside the boundary minus the margin
    LowBattery = 1u << 3,    ///< battery below its threshold
    Localization = 1u << 4,  ///< the estimator lost its position or yaw
};
PARKBOT_CORE_EXPORT std::string failsafeNames(std::uint32_t mask);

struct Transition {
    bool accepted = false;
    MissionState from = MissionState::Idle;
    MissionState to = MissionState::Idle;
    std::string reason; ///< why it was refused, or what caused it (for STATUSTEXT)
};

class PARKBOT_CORE_EXPORT MissionStateMachine {
public:
    MissionState state() const { return state_; }
    /// Active failsafes (Failsafe bits).
    std::uint32_t failsafes() const { return failsafes_; }
    /// True in the states where the drive may move the robot along the path.
    bool mayDrive() const { return state_ == MissionState::Running; }

    /// An operator command. Refusals leave the state unchanged and say why.
    Transition command(Command c);
    /// Onboard events.
    Transition pickupTriggered();
    Transition pickupFinished();
    Transition pathComplete();
    /// Raise or clear one failsafe; entering or leaving holding as needed.
    Transition setFailsafe(Failsafe f, bool active);

    /// Every transition that happened, in order (refusals not included).
    const std::vector<Transition>& history() const { return history_; }

private:
    Transition move(MissionState to, std::string reason);
    Transition refuse(std::string reason) const;
    /// Where a robot that was doing `activity` goes now: holding if any failsafe is up.
    MissionState runningOrHolding() const;

    MissionState state_ = MissionState::Idle;
    MissionState beforeHold_ = MissionState::Running; ///< where to return when the failsafes clear
    std::uint32_t failsafes_ = 0;
    std::vector<Transition> history_;
};

} // namespace parkbot::mission
