#include "manual_pickup.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::onboard {

using comms::vehicle::CommandReply;
using comms::vehicle::MavResult;
using mission::MissionState;

namespace {
constexpr int kProgressEvery_ms = 1000; ///< IN_PROGRESS again this often (the station waits 10 s per report)
constexpr std::uint8_t kWarning = 4, kInfo = 6; // MAV_SEVERITY
} // namespace

ManualPickup::ManualPickup(comms::vehicle::RobotEndpoint& endpoint, Hardware hardware)
    : endpoint_(endpoint)
    , hw_(std::move(hardware))
{
}

void ManualPickup::install()
{
    endpoint_.commands().setHandler(kCmdPickupHardware,
                                    [this](const comms::mavlink::msg::CommandLong& c, comms::vehicle::CommandSource from) {
                                        if (c.param1 == kPickupRakeCycle)
                                            return rake(from);
                                        if (c.param1 == kPickupBrushOn || c.param1 == kPickupBrushOff)
                                            return brush(c.param1 == kPickupBrushOn);
                                        CommandReply unknown;
                                        unknown.result = MavResult::Unsupported;
                                        return unknown;
                                    });
}

CommandReply ManualPickup::deny(const QString& reason)
{
    endpoint_.statusText(kWarning, reason);
    CommandReply r;
    r.result = MavResult::Denied;
    return r;
}

CommandReply ManualPickup::rake(comms::vehicle::CommandSource from)
{
    const MissionState s = hw_.missionState();
    const QString state = QString::fromStdString(mission::missionStateName(s));
    if (cycle_)
        return deny(QStringLiteral("rake refused: a rake cycle is running"));
    if (s == MissionState::Running || s == MissionState::Picking || s == MissionState::Holding)
        return deny(QStringLiteral("rake refused: %1 (pause first)").arg(state));
    if (s == MissionState::EStopped)
        return deny(QStringLiteral("rake refused: e-stopped (reset it first)"));
    if (hw_.drivenByHand && hw_.drivenByHand())
        return deny(QStringLiteral("rake refused: driven by hand (release keys)"));
    if (hw_.rakeBusy && hw_.rakeBusy())
        return deny(QStringLiteral("rake refused: the mission's pickup is raking"));
    if (hw_.unavailable)
        if (const QString why = hw_.unavailable(); !why.isEmpty())
            return deny(QStringLiteral("rake refused: %1").arg(why));
    Cycle c;
    c.from = from;
    c.started_s = hw_.now_s();
    c.lastReport.start();
    cycle_ = c;
    hw_.startRake(c.started_s);
    endpoint_.statusText(kInfo, QStringLiteral("rake cycle by hand started (about %1 s)").arg(hw_.cycle_s, 0, 'f', 0));
    CommandReply r;
    r.result = MavResult::InProgress;
    r.progress = 0;
    return r;
}

CommandReply ManualPickup::brush(bool on)
{
    if (hw_.missionState() == MissionState::EStopped)
        return deny(QStringLiteral("brush %1 refused: e-stopped").arg(on ? "on" : "off"));
    if (hw_.unavailable)
        if (const QString why = hw_.unavailable(); !why.isEmpty())
            return deny(QStringLiteral("brush %1 refused: %2").arg(on ? "on" : "off", why));
    if (hw_.setBrush)
        hw_.setBrush(on);
    brushOn_ = on;
    endpoint_.statusText(kInfo, on ? QStringLiteral("brush on") : QStringLiteral("brush off"));
    CommandReply r;
    r.result = MavResult::Accepted;
    r.resultParam2 = on ? 1 : 0;
    return r;
}

std::uint8_t ManualPickup::percentDone() const
{
    if (!cycle_ || hw_.cycle_s <= 0)
        return 0;
    const double f = (hw_.now_s() - cycle_->started_s) / hw_.cycle_s;
    return static_cast<std::uint8_t>(std::clamp(std::lround(f * 100.0), 0L, 99L));
}

void ManualPickup::poll()
{
    if (!cycle_)
        return;
    const double t = hw_.now_s();
    const std::optional<autonomy::PickupOutcome> outcome = hw_.pollRake(t);
    if (!outcome) {
        if (cycle_->lastReport.elapsed() >= kProgressEvery_ms) {
            cycle_->lastReport.start();
            CommandReply progress;
            progress.result = MavResult::InProgress;
            progress.progress = percentDone();
            endpoint_.commands().finish(cycle_->from, kCmdPickupHardware, progress);
        }
        return;
    }
    const Cycle c = *cycle_;
    cycle_.reset();
    // A cycle that ran is ACCEPTED whether or not it caught something (result_param2 says);
    // one the hardware could not complete (no result, jammed) is FAILED.
    const bool hardwareFault = !outcome->success && outcome->detail.rfind("actuator bridge", 0) == 0;
    CommandReply done;
    done.result = hardwareFault ? MavResult::Failed : MavResult::Accepted;
    done.progress = 100;
    done.resultParam2 = outcome->success ? 1 : 0;
    endpoint_.statusText(hardwareFault ? kWarning : kInfo,
                         QStringLiteral("rake done in %1 s: %2")
                             .arg(t - c.started_s, 0, 'f', 1)
                             .arg(QString::fromStdString(outcome->success ? "picked, " + outcome->detail : outcome->detail)));
    endpoint_.commands().finish(c.from, kCmdPickupHardware, done);
}

std::optional<mission::Transition> ManualPickup::blocksMission(mission::Command c) const
{
    if (!cycle_ || (c != mission::Command::Start && c != mission::Command::Resume))
        return std::nullopt;
    mission::Transition t;
    t.accepted = false;
    t.from = t.to = hw_.missionState();
    t.reason = mission::commandName(c) + " refused: the rake is down"; // STATUSTEXT: 50 bytes
    return t;
}

} // namespace parkbot::onboard
