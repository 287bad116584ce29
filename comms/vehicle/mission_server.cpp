#include "parkbot/comms/vehicle/mission_server.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"

#include <QTimer>

namespace parkbot::comms::vehicle {

namespace {
const std::vector<MissionItem> kEmpty;

bool knownType(std::uint8_t t)
{
    return t == static_cast<std::uint8_t>(MissionType::Mission) || t == static_cast<std::uint8_t>(MissionType::Fence)
           || t == static_cast<std::uint8_t>(MissionType::Rally);
}
} // namespace

MissionServer::MissionServer(link::MavlinkLink& link, Options options, QObject* parent)
    : QObject(parent), link_(link), options_(options)
{
    ticker_ = new QTimer(this);
    ticker_->setTimerType(Qt::PreciseTimer);
    ticker_->setInterval(std::max(5, options_.itemTimeout_ms / 10));
    connect(ticker_, &QTimer::timeout, this, &MissionServer::tick);
    connect(&link_, &link::MavlinkLink::frameReceived, this, &MissionServer::onFrame);
}

const std::vector<MissionItem>& MissionServer::current(MissionType type) const
{
    const auto it = current_.find(type);
    return it == current_.end() ? kEmpty : it->second;
}

void MissionServer::setCurrent(MissionType type, std::vector<MissionItem> items)
{
    current_[type] = std::move(items);
}

bool MissionServer::completedMatches(Source from, MissionType type, std::uint16_t count) const
{
    return completed_.valid && completed_.from == from && completed_.type == type && completed_.count == count
           && completed_.when.elapsed() < options_.completedMemory_ms;
}

void MissionServer::onFrame(const mavlink::Frame& frame)
{
    namespace msg = mavlink::msg;
    const Source from{frame.sysid, frame.compid};
    const auto me = [this](std::uint8_t ts, std::uint8_t tc) { return addressedTo(ts, tc, link_.sysid(), link_.compid()); };
    if (const auto m = mavlink::decode<msg::MissionCount>(frame)) {
        if (me(m->target_system, m->target_component))
            onCount(*m, from, frame.seq);
    } else if (const auto item = mavlink::decode<msg::MissionItemInt>(frame)) {
        if (me(item->target_system, item->target_component))
            onItem(*item, from);
    } else if (const auto list = mavlink::decode<msg::MissionRequestList>(frame)) {
        if (!me(list->target_system, list->target_component))
            return;
        msg::MissionCount c;
        c.count = static_cast<std::uint16_t>(current(static_cast<MissionType>(list->mission_type)).size());
        c.target_system = from.sysid;
        c.target_component = from.compid;
        c.mission_type = list->mission_type;
        link_.send(c);
    } else if (const auto req = mavlink::decode<msg::MissionRequestInt>(frame)) {
        if (!me(req->target_system, req->target_component))
            return;
        const auto type = static_cast<MissionType>(req->mission_type);
        const auto& items = current(type);
        if (req->seq >= items.size()) {
            ack(from, type, MissionResult::InvalidSequence);
            return;
        }
        MissionItem it = items[req->seq];
        it.seq = req->seq;
        it.target_system = from.sysid;
        it.target_component = from.compid;
        it.mission_type = req->mission_type;
        link_.send(it);
    } else if (const auto clear = mavlink::decode<msg::MissionClearAll>(frame)) {
        if (!me(clear->target_system, clear->target_component))
            return;
        const auto type = static_cast<MissionType>(clear->mission_type);
        if (type == MissionType::All)
            current_.clear();
        else
            current_[type].clear();
        emit missionReplaced(type, 0);
        ack(from, type, MissionResult::Accepted);
    }
}

void MissionServer::onCount(const mavlink::msg::MissionCount& m, Source from, std::uint8_t frameSeq)
{
    const auto type = static_cast<MissionType>(m.mission_type);
    if (!knownType(m.mission_type)) {
        ack(from, type, MissionResult::Unsupported);
        return;
    }
    if (upload_.active && upload_.from == from && upload_.type == type && upload_.count == m.count) {
        upload_.countSeqs.insert(frameSeq); // the station resent its COUNT: carry on
        request(upload_.next);
        return;
    }
    if (completedMatches(from, type, m.count) && completed_.countSeqs.count(frameSeq)) {
        ack(from, type, completed_.result); // a late copy of a finished upload's COUNT
        return;
    }
    if (upload_.active && !(upload_.from == from)) {
        ack(from, type, MissionResult::Denied); // another station is uploading
        return;
    }
    if (upload_.active)
        emit uploadFailed(upload_.type, QStringLiteral("replaced by a new upload of %1 items").arg(m.count));
    if (m.count > options_.maxItems) {
        upload_.active = false;
        ack(from, type, MissionResult::NoSpace);
        return;
    }
    upload_ = Upload{};
    upload_.active = true;
    upload_.from = from;
    upload_.type = type;
    upload_.count = m.count;
    upload_.countSeqs.insert(frameSeq);
    upload_.staging.reserve(m.count);
    if (m.count == 0) {
        finishUpload();
        return;
    }
    request(0);
    ticker_->start();
}

void MissionServer::onItem(const mavlink::msg::MissionItemInt& m, Source from)
{
    const auto type = static_cast<MissionType>(m.mission_type);
    if (!upload_.active) {
        // The station resends the last item when our final ack was lost.
        if (completedMatches(from, type, static_cast<std::uint16_t>(m.seq + 1)))
            ack(from, type, completed_.result);
        return;
    }
    if (!(upload_.from == from) || upload_.type != type || m.seq != upload_.next)
        return; // a copy, a late or reordered item: the timer re-requests what is missing
    upload_.staging.push_back(m);
    ++upload_.next;
    upload_.retries = 0;
    if (upload_.next == upload_.count)
        finishUpload();
    else
        request(upload_.next);
}

void MissionServer::finishUpload()
{
    ticker_->stop();
    upload_.active = false;
    MissionResult result = MissionResult::Accepted;
    std::optional<std::string> error;
    if (validator_)
        error = validator_(upload_.type, upload_.staging);
    if (error) {
        result = MissionResult::Invalid;
        emit uploadFailed(upload_.type, QString::fromStdString(*error));
    } else {
        current_[upload_.type] = std::move(upload_.staging);
        emit missionReplaced(upload_.type, upload_.count);
    }
    completed_.valid = true;
    completed_.from = upload_.from;
    completed_.type = upload_.type;
    completed_.count = upload_.count;
    completed_.countSeqs = upload_.countSeqs;
    completed_.result = result;
    completed_.when.start();
    ack(upload_.from, upload_.type, result);
}

void MissionServer::tick()
{
    if (!upload_.active) {
        ticker_->stop();
        return;
    }
    if (upload_.lastRequest.elapsed() < options_.itemTimeout_ms)
        return;
    if (upload_.retries >= options_.maxItemRetries) {
        ticker_->stop();
        upload_.active = false;
        ack(upload_.from, upload_.type, MissionResult::OperationCancelled);
        emit uploadFailed(upload_.type, QStringLiteral("item %1 of %2 did not arrive after %3 requests; current %4 kept")
                                            .arg(upload_.next)
                                            .arg(upload_.count)
                                            .arg(upload_.retries + 1)
                                            .arg(QString::fromLatin1(missionTypeName(upload_.type))));
        return;
    }
    ++upload_.retries;
    request(upload_.next);
}

void MissionServer::request(std::uint16_t seq)
{
    mavlink::msg::MissionRequestInt r;
    r.seq = seq;
    r.target_system = upload_.from.sysid;
    r.target_component = upload_.from.compid;
    r.mission_type = static_cast<std::uint8_t>(upload_.type);
    upload_.lastRequest.start();
    link_.send(r);
}

void MissionServer::ack(Source to, MissionType type, MissionResult result)
{
    mavlink::msg::MissionAck a;
    a.target_system = to.sysid;
    a.target_component = to.compid;
    a.type = static_cast<std::uint8_t>(result);
    a.mission_type = static_cast<std::uint8_t>(type);
    link_.send(a);
}

} // namespace parkbot::comms::vehicle
