#include "command_bridge.hpp"

#include "parkbot/comms/vehicle/mav_enums.hpp"

#include <optional>

namespace parkbot::onboard {

using comms::vehicle::CommandReply;
using comms::vehicle::MavResult;
using mission::Command;
namespace cmd = comms::vehicle::cmd;

void installMissionCommands(comms::vehicle::CommandReceiver& receiver,
                            std::function<mission::Transition(mission::Command)> execute)
{
    const auto handler = [execute](std::function<std::optional<Command>(const comms::mavlink::msg::CommandLong&)> map) {
        return [execute, map](const comms::mavlink::msg::CommandLong& c, comms::vehicle::CommandSource) {
            CommandReply reply;
            const std::optional<Command> command = map(c);
            if (!command) {
                reply.result = MavResult::Unsupported;
                return reply;
            }
            reply.result = execute(*command).accepted ? MavResult::Accepted : MavResult::Denied;
            return reply;
        };
    };
    receiver.setHandler(cmd::kComponentArmDisarm, handler([](const auto& c) -> std::optional<Command> {
                            if (c.param1 == 1.0f)
                                return Command::Arm;
                            if (c.param1 == 0.0f)
                                return c.param2 == kForceDisarmMagic ? Command::EStop : Command::Disarm;
                            return std::nullopt;
                        }));
    receiver.setHandler(cmd::kMissionStart, handler([](const auto&) -> std::optional<Command> { return Command::Start; }));
    receiver.setHandler(cmd::kDoPauseContinue, handler([](const auto& c) -> std::optional<Command> {
                            if (c.param1 == 0.0f)
                                return Command::Pause;
                            if (c.param1 == 1.0f)
                                return Command::Resume;
                            return std::nullopt;
                        }));
    receiver.setHandler(cmd::kUser1, handler([](const auto& c) -> std::optional<Command> {
                            if (c.param1 == kUserAbort)
                                return Command::Abort;
                            if (c.param1 == kUserResetEStop)
                                return Command::ResetEStop;
                            return std::nullopt;
                        }));
}

} // namespace parkbot::onboard
