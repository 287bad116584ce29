#include "parkbot/comms/vehicle/command_sender.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"

#include <QTimer>

#include <algorithm>

namespace parkbot::comms::vehicle {

QString CommandOutcome::describe() const
{
    const QString when = QStringLiteral(" after %1 attempt%2 (%3 s)").arg(attempts).arg(attempts == 1 ? "" : "s").arg(elapsed_s, 0, 'f', 2);
    if (!acked)
        return QStringLiteral("command %1: no answer").arg(command) + when;
    return QStringLiteral("command %1: %2").arg(command).arg(QString::fromLatin1(mavResultName(result))) + when;
}

CommandSender::CommandSender(link::MavlinkLink& link, std::uint8_t targetSystem, std::uint8_t targetComponent,
                             Options options, QObject* parent)
    : QObject(parent), link_(link), targetSystem_(targetSystem), targetComponent_(targetComponent), options_(options)
{
    ticker_ = new QTimer(this);
    ticker_->setTimerType(Qt::PreciseTimer);
    // A tenth of the ack timeout: resends go out at most 10% late.
    ticker_->setInterval(std::max(5, options_.ackTimeout_ms / 10));
    connect(ticker_, &QTimer::timeout, this, &CommandSender::tick);
    connect(&link_, &link::MavlinkLink::frameReceived, this, &CommandSender::onFrame);
}

quint64 CommandSender::send(std::uint16_t command, std::initializer_list<float> params, Callback done)
{
    mavlink::msg::CommandLong c;
    c.command = command;
    float* fields[7] = {&c.param1, &c.param2, &c.param3, &c.param4, &c.param5, &c.param6, &c.param7};
    int i = 0;
    for (float p : params)
        if (i < 7)
            *fields[i++] = p;
    return send(c, std::move(done));
}

quint64 CommandSender::send(mavlink::msg::CommandLong cmd, Callback done)
{
    cmd.target_system = targetSystem_;
    cmd.target_component = targetComponent_;
    const quint64 id = nextId_++;
    Pending& p = pending_[id];
    p.cmd = cmd;
    p.done = std::move(done);
    if (inFlight_.count(cmd.command) || settling(cmd.command)) {
        waiting_[cmd.command].push_back(id);
    } else {
        inFlight_[cmd.command] = id;
        transmit(p);
    }
    if (!ticker_->isActive())
        ticker_->start();
    return id;
}

void CommandSender::transmit(Pending& p)
{
    if (!p.inFlight) {
        p.inFlight = true;
        p.since.start();
    }
    p.cmd.confirmation = static_cast<std::uint8_t>(std::min(p.attempts, 255));
    ++p.attempts;
    p.lastSent.start();
    link_.send(p.cmd);
    const auto id = inFlight_.find(p.cmd.command); // set before every transmission
    emit transmitted(id == inFlight_.end() ? 0 : id->second, p.cmd.command, p.attempts);
}

void CommandSender::onFrame(const mavlink::Frame& frame)
{
    if (frame.sysid != targetSystem_ || (targetComponent_ != 0 && frame.compid != targetComponent_))
        return;
    const auto ack = mavlink::decode<mavlink::msg::CommandAck>(frame);
    if (!ack || !addressedTo(ack->target_system, ack->target_component, link_.sysid(), link_.compid()))
        return;
    const auto it = inFlight_.find(ack->command);
    if (it == inFlight_.end())
        return; // late ack of a command already finished: its outcome is already out
    Pending& p = pending_[it->second];
    const auto result = static_cast<MavResult>(ack->result);
    if (result == MavResult::InProgress) {
        p.inProgress = true;
        p.progress = ack->progress;
        p.lastSent.start(); // the in-progress timeout counts from the latest report
        emit progress(it->second, ack->command, ack->progress);
        return;
    }
    complete(it->second, true, result, ack->result_param2);
}

void CommandSender::tick()
{
    std::vector<quint64> expired;
    for (auto& [id, p] : pending_) {
        if (!p.inFlight)
            continue;
        if (p.inProgress) {
            if (p.lastSent.elapsed() > options_.inProgressTimeout_ms)
                expired.push_back(id);
        } else if (p.lastSent.elapsed() >= options_.ackTimeout_ms) {
            if (p.attempts >= options_.maxAttempts)
                expired.push_back(id);
            else
                transmit(p);
        }
    }
    for (quint64 id : expired)
        complete(id, false, MavResult::Failed, 0);
    for (auto it = settling_.begin(); it != settling_.end();) {
        const std::uint16_t command = it->first;
        if (it->second.elapsed() >= options_.ackTimeout_ms) {
            it = settling_.erase(it);
            startNext(command);
        } else {
            ++it;
        }
    }
    if (pending_.empty())
        ticker_->stop();
}

void CommandSender::complete(quint64 id, bool acked, MavResult result, std::int32_t param2)
{
    auto it = pending_.find(id);
    if (it == pending_.end())
        return;
    CommandOutcome o;
    o.command = it->second.cmd.command;
    o.acked = acked;
    o.result = result;
    o.progress = it->second.progress;
    o.resultParam2 = param2;
    o.attempts = it->second.attempts;
    o.elapsed_s = static_cast<double>(it->second.since.nsecsElapsed()) * 1e-9;
    Callback done = std::move(it->second.done);
    // The next command with this number waits until acks of this one's transmissions can no
    // longer be on their way: an ack names only the command number, so a late ack of this
    // command would otherwise complete the next one (found by the lossy-link test).
    settling_[o.command] = it->second.lastSent;
    pending_.erase(it);
    inFlight_.erase(o.command);
    if (done)
        done(o);
    emit finished(id, o);
}

bool CommandSender::settling(std::uint16_t command)
{
    const auto it = settling_.find(command);
    if (it == settling_.end())
        return false;
    if (it->second.elapsed() < options_.ackTimeout_ms)
        return true;
    settling_.erase(it);
    return false;
}

void CommandSender::startNext(std::uint16_t command)
{
    auto w = waiting_.find(command);
    if (w == waiting_.end() || w->second.empty())
        return;
    const quint64 id = w->second.front();
    w->second.pop_front();
    if (w->second.empty())
        waiting_.erase(w);
    inFlight_[command] = id;
    transmit(pending_[id]);
}

} // namespace parkbot::comms::vehicle
