#include "parkbot/comms/vehicle/command_receiver.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"

namespace parkbot::comms::vehicle {

namespace {
std::uint32_t historyKey(CommandSource s, std::uint16_t command)
{
    return static_cast<std::uint32_t>(s.sysid) << 24 | static_cast<std::uint32_t>(s.compid) << 16 | command;
}
} // namespace

CommandReceiver::CommandReceiver(link::MavlinkLink& link, QObject* parent) : QObject(parent), link_(link)
{
    connect(&link_, &link::MavlinkLink::frameReceived, this, &CommandReceiver::onFrame);
}

CommandReceiver::Seen* CommandReceiver::findRepeat(std::deque<Seen>& history, const std::array<float, 7>& params,
                                                   std::uint8_t confirmation, std::uint8_t seq)
{
    while (!history.empty() && history.front().when.elapsed() > kRepeatWindow_ms)
        history.pop_front();
    for (auto it = history.rbegin(); it != history.rend(); ++it) {
        if (it->params != params)
            continue;
        // Same command and parameters: a resend, a copy of a resend, or a duplicated frame.
        // Only a fresh first transmission (confirmation 0, new frame) of a command whose
        // earlier copy also went through first time is a new command.
        if (confirmation > 0 || it->confirmation > 0 || it->seq == seq)
            return &*it;
        return nullptr;
    }
    return nullptr;
}

void CommandReceiver::onFrame(const mavlink::Frame& frame)
{
    const auto cmd = mavlink::decode<mavlink::msg::CommandLong>(frame);
    if (!cmd || !addressedTo(cmd->target_system, cmd->target_component, link_.sysid(), link_.compid()))
        return;
    const CommandSource from{frame.sysid, frame.compid};
    const std::array<float, 7> params{cmd->param1, cmd->param2, cmd->param3, cmd->param4,
                                      cmd->param5, cmd->param6, cmd->param7};
    auto& history = history_[historyKey(from, cmd->command)];
    if (Seen* seen = findRepeat(history, params, cmd->confirmation, frame.seq)) {
        ++repeats_;
        ack(from, cmd->command, seen->reply);
        return;
    }
    CommandReply reply;
    const auto h = handlers_.find(cmd->command);
    if (h == handlers_.end()) {
        reply.result = MavResult::Unsupported;
    } else {
        reply = h->second(*cmd, from);
        ++executed_;
        emit commandExecuted(cmd->command, reply);
    }
    Seen s;
    s.params = params;
    s.confirmation = cmd->confirmation;
    s.seq = frame.seq;
    s.reply = reply;
    s.when.start();
    history.push_back(s);
    if (history.size() > kHistoryPerCommand)
        history.pop_front();
    ack(from, cmd->command, reply);
}

void CommandReceiver::finish(CommandSource to, std::uint16_t command, CommandReply reply)
{
    // Later repeats of this command get the final answer, not "in progress" again.
    auto& history = history_[historyKey(to, command)];
    if (!history.empty())
        history.back().reply = reply;
    ack(to, command, reply);
}

void CommandReceiver::ack(CommandSource to, std::uint16_t command, const CommandReply& reply)
{
    mavlink::msg::CommandAck a;
    a.command = command;
    a.result = static_cast<std::uint8_t>(reply.result);
    a.progress = reply.progress;
    a.result_param2 = reply.resultParam2;
    a.target_system = to.sysid;
    a.target_component = to.compid;
    link_.send(a);
}

} // namespace parkbot::comms::vehicle
