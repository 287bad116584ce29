#pragma once
// The rake and brush by hand: MAV_CMD_USER_2 (31011) from the station (docs/protocol.md,
// "Commands"), on the robot's pickup hardware (the simulated rig's rake, or the real actuator
// bridge):
//   param1 1 rake cycle: answered MAV_RESULT_IN_PROGRESS (progress %, again every second of wall
//     time), then ACCEPTED once the cycle ended (result_param2 1 an item went into the bin, 0
//     nothing picked) or FAILED (the bridge gave no result, jammed); DENIED at once, with the
//     reason as STATUSTEXT, unless the robot stands still under the operator: idle, armed, paused
//     or done, not being driven by hand, the rake free (no cycle of its own or of the mission).
//   param1 2 brush on, 3 brush off: ACCEPTED and the new state as STATUSTEXT ("brush on");
//     DENIED while e-stopped (the actuators are latched off) or when the hardware cannot.
// While a manual cycle runs the rake is down: start and resume are refused (blocksMission).

#include "parkbot/autonomy/pickup_actuator.hpp"
#include "parkbot/comms/vehicle/robot_endpoint.hpp"
#include "parkbot/mission/mission_state_machine.hpp"

#include <QElapsedTimer>
#include <QString>

#include <functional>
#include <optional>

namespace parkbot::onboard {

/// MAV_CMD_USER_2: param1 selects what the pickup hardware does.
inline constexpr std::uint16_t kCmdPickupHardware = 31011;
inline constexpr float kPickupRakeCycle = 1.0f, kPickupBrushOn = 2.0f, kPickupBrushOff = 3.0f;

/// The mission's side of the pickup hardware (what the autonomy holds): start and poll pass
/// through, targets mapped by toHardware (the simulated rig's frame); knows whether the mission's
/// cycle is under way, so the operator's waits for it, and a cycle the mission abandoned (abort,
/// e-stop in the middle of it) can be let finish.
class MissionRakeActuator final : public autonomy::PickupActuator {
public:
    MissionRakeActuator(autonomy::PickupActuator& hardware, std::function<Point2(Point2)> toHardware = {})
        : hardware_(hardware), toHardware_(std::move(toHardware))
    {
    }
    void start(double t_s, Point2 target_m) override
    {
        busy_ = true;
        hardware_.start(t_s, toHardware_ ? toHardware_(target_m) : target_m);
    }
    std::optional<autonomy::PickupOutcome> poll(double t_s) override
    {
        auto outcome = hardware_.poll(t_s);
        if (outcome)
            busy_ = false;
        return outcome;
    }
    bool busy() const { return busy_; }

private:
    autonomy::PickupActuator& hardware_;
    std::function<Point2(Point2)> toHardware_;
    bool busy_ = false;
};

class ManualPickup {
public:
    struct Hardware {
        std::function<double()> now_s;                       ///< the robot's clock, s
        std::function<mission::MissionState()> missionState;
        std::function<bool()> drivenByHand;                  ///< MANUAL_CONTROL is moving the wheels now
        std::function<bool()> rakeBusy;                      ///< the mission's own cycle is under way
        /// Why the hardware cannot act now (bridge silent...); empty when it can.
        std::function<QString()> unavailable;
        std::function<void(double t_s)> startRake;
        std::function<std::optional<autonomy::PickupOutcome>(double t_s)> pollRake;
        std::function<void(bool on)> setBrush;                ///< empty: a brush with no driver (simulated)
        double cycle_s = 6.0;                                 ///< expected cycle time, for progress
    };

    ManualPickup(comms::vehicle::RobotEndpoint& endpoint, Hardware hardware);
    /// Takes over MAV_CMD_USER_2 on the endpoint's command receiver.
    void install();
    /// Every control step: progress reports and the end of a manual cycle.
    void poll();

    bool raking() const { return cycle_.has_value(); }
    bool brushOn() const { return brushOn_; }
    /// A refusal for a mission command the manual cycle forbids now (start, resume); nothing otherwise.
    std::optional<mission::Transition> blocksMission(mission::Command c) const;

private:
    comms::vehicle::CommandReply rake(comms::vehicle::CommandSource from);
    comms::vehicle::CommandReply brush(bool on);
    comms::vehicle::CommandReply deny(const QString& reason);
    std::uint8_t percentDone() const;

    struct Cycle {
        comms::vehicle::CommandSource from;
        double started_s = 0.0;
        QElapsedTimer lastReport; ///< wall time of the last IN_PROGRESS
    };

    comms::vehicle::RobotEndpoint& endpoint_;
    Hardware hw_;
    std::optional<Cycle> cycle_;
    bool brushOn_ = false;
};

} // namespace parkbot::onboard
