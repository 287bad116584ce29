#include "parkbot/mission/mission_state_machine.hpp"

namespace parkbot::mission {

std::string missionStateName(MissionState s)
{
    switch (s) {
    case MissionState::Idle: return "idle";
    case MissionState::Armed: return "armed";
    case MissionState::Running: return "running";
    case MissionState::Paused: return "paused";
    case MissionState::Picking: return "picking";
    case MissionState::Done: return "done";
    case MissionState::Holding: return "holding";
    case MissionState::EStopped: return "e-stopped";
    }
    return "unknown";
}

std::string commandName(Command c)
{
    switch (c) {
    case Command::Arm: return "arm";
    case Command::Disarm: return "disarm";
    case Command::Start: return "start";
    case Command::Pause: return "pause";
    case Command::Resume: return "resume";
    case Command::Abort: return "abort";
    case Command::EStop: return "e-stop";
    case Command::ResetEStop: return "reset e-stop";
    }
    return "unknown";
}

std::string failsafeNames(std::uint32_t mask)
{
    static const std::pair<Failsafe, const char*> names[] = {{Failsafe::LinkLost, "link lost"},
                                                             {Failsafe::RtkNotFixed, "RTK not fixed"},
                                                             {Failsafe::Geofence, "geofence"},
                                                             {Failsafe::LowBattery, "low battery"},
                                                             {Failsafe::Localization, "localisation lost"}};
    std::string out;
    for (const auto& [bit, name] : names)
        if (mask & static_cast<std::uint32_t>(bit))
            out += (out.empty() ? "" : ", ") + std::string(name);
    return out.empty() ? "none" : out;
}

Transition MissionStateMachine::move(MissionState to, std::string reason)
{
    Transition t{true, state_, to, std::move(reason)};
    state_ = to;
    history_.push_back(t);
    return t;
}

Transition MissionStateMachine::refuse(std::string reason) const { return {false, state_, state_, std::move(reason)}; }

MissionState MissionStateMachine::runningOrHolding() const
{
    return failsafes_ ? MissionState::Holding : MissionState::Running;
}

Transition MissionStateMachine::command(Command c)
{
    const std::string what = commandName(c);
    if (c == Command::EStop) // always accepted, from anywhere, and latched
        return state_ == MissionState::EStopped ? refuse("already e-stopped") : move(MissionState::EStopped, "e-stop");
    if (state_ == MissionState::EStopped && c != Command::ResetEStop)
        return refuse(what + " refused: e-stopped (reset the e-stop first)");

    switch (c) {
    case Command::ResetEStop:
        if (state_ != MissionState::EStopped)
            return refuse("reset e-stop refused: not e-stopped");
        return move(MissionState::Idle, "e-stop reset");
    case Command::Arm:
        if (state_ != MissionState::Idle && state_ != MissionState::Done)
            return refuse("arm refused: " + missionStateName(state_));
        return move(MissionState::Armed, "armed");
    case Command::Disarm:
        if (state_ != MissionState::Armed && state_ != MissionState::Done && state_ != MissionState::Paused)
            return refuse("disarm refused: " + missionStateName(state_) + " (pause or abort first)");
        return move(MissionState::Idle, "disarmed");
    case Command::Start:
        if (state_ != MissionState::Armed)
            return refuse("start refused: " + missionStateName(state_) + " (arm first)");
        beforeHold_ = MissionState::Running;
        return move(runningOrHolding(), failsafes_ ? "started, holding: " + failsafeNames(failsafes_) : "started");
    case Command::Pause:
        if (state_ == MissionState::Running)
            return move(MissionState::Paused, "paused");
        if (state_ == MissionState::Holding) { // resume into paused once the failsafes clear
            beforeHold_ = MissionState::Paused;
            return {true, state_, state_, "paused (still holding: " + failsafeNames(failsafes_) + ")"};
        }
        return refuse("pause refused: " + missionStateName(state_));
    case Command::Resume:
        if (state_ == MissionState::Paused) {
            beforeHold_ = MissionState::Running;
            return move(runningOrHolding(), failsafes_ ? "holding: " + failsafeNames(failsafes_) : "resumed");
        }
        if (state_ == MissionState::Holding && beforeHold_ == MissionState::Paused) {
            beforeHold_ = MissionState::Running;
            return {true, state_, state_, "will resume when clear: " + failsafeNames(failsafes_)};
        }
        return refuse("resume refused: " + missionStateName(state_));
    case Command::Abort:
        if (state_ == MissionState::Idle)
            return refuse("abort refused: idle");
        return move(MissionState::Idle, "aborted");
    case Command::EStop:
        break;
    }
    return refuse(what + " refused");
}

Transition MissionStateMachine::pickupTriggered()
{
    if (state_ != MissionState::Running)
        return refuse("pickup ignored: " + missionStateName(state_));
    return move(MissionState::Picking, "pickup started");
}

Transition MissionStateMachine::pickupFinished()
{
    if (state_ != MissionState::Picking)
        return refuse("pickup finish ignored: " + missionStateName(state_));
    beforeHold_ = MissionState::Running;
    return move(runningOrHolding(), failsafes_ ? "pickup done, holding: " + failsafeNames(failsafes_) : "pickup done");
}

Transition MissionStateMachine::pathComplete()
{
    if (state_ != MissionState::Running)
        return refuse("path complete ignored: " + missionStateName(state_));
    return move(MissionState::Done, "coverage complete");
}

Transition MissionStateMachine::setFailsafe(Failsafe f, bool active)
{
    const auto bit = static_cast<std::uint32_t>(f);
    const std::uint32_t before = failsafes_;
    failsafes_ = active ? (failsafes_ | bit) : (failsafes_ & ~bit);
    if (failsafes_ == before)
        return refuse("no change");
    const std::string name = failsafeNames(bit);
    if (active) {
        // A pickup in progress finishes first (the rake is mid-cycle and the robot is still);
        // pickupFinished() then goes to holding.
        if (state_ == MissionState::Running || state_ == MissionState::Paused) {
            beforeHold_ = state_;
            return move(MissionState::Holding, "holding: " + name);
        }
        return {true, state_, state_, "failsafe raised: " + name};
    }
    if (state_ == MissionState::Holding && failsafes_ == 0)
        return move(beforeHold_, "cleared: " + name);
    return {true, state_, state_, "failsafe cleared: " + name + " (still: " + failsafeNames(failsafes_) + ")"};
}

} // namespace parkbot::mission
