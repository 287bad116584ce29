#include "parkbot/comms/vehicle/mission_client.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"

#include <QTimer>

namespace parkbot::comms::vehicle {

MissionClient::MissionClient(link::MavlinkLink& link, std::uint8_t targetSystem, std::uint8_t targetComponent,
                             Options options, QObject* parent)
    : QObject(parent), link_(link), targetSystem_(targetSystem), targetComponent_(targetComponent), options_(options)
{
    ticker_ = new QTimer(this);
    ticker_->setTimerType(Qt::PreciseTimer);
    ticker_->setInterval(std::max(5, options_.itemTimeout_ms / 10));
    connect(ticker_, &QTimer::timeout, this, &MissionClient::tick);
    connect(&link_, &link::MavlinkLink::frameReceived, this, &MissionClient::onFrame);
}

bool MissionClient::refuseBusy(bool upload, MissionType type, const Callback& done)
{
    if (!busy())
        return false;
    MissionTransferResult r;
    r.upload = upload;
    r.type = type;
    r.error = QStringLiteral("%1 %2 refused: another transfer is running")
                  .arg(QString::fromLatin1(upload ? "upload of" : "download of"), QString::fromLatin1(missionTypeName(type)));
    if (done)
        done(r);
    emit finished(r);
    return true;
}

bool MissionClient::upload(MissionType type, std::vector<MissionItem> items, Callback done)
{
    if (refuseBusy(true, type, done))
        return false;
    result_ = MissionTransferResult{};
    result_.upload = true;
    result_.type = type;
    done_ = std::move(done);
    items_ = std::move(items);
    count_ = static_cast<int>(items_.size());
    lastSent_ = -1;
    sentLast_ = false;
    retries_ = 0;
    since_.start();
    phase_ = Phase::SendingCount;
    sendCount();
    ticker_->start();
    return true;
}

bool MissionClient::download(MissionType type, Callback done)
{
    if (refuseBusy(false, type, done))
        return false;
    result_ = MissionTransferResult{};
    result_.upload = false;
    result_.type = type;
    done_ = std::move(done);
    items_.clear();
    count_ = -1;
    retries_ = 0;
    since_.start();
    phase_ = Phase::WaitingList;
    sendList();
    ticker_->start();
    return true;
}

void MissionClient::sendCount()
{
    mavlink::msg::MissionCount c;
    c.count = static_cast<std::uint16_t>(count_);
    c.target_system = targetSystem_;
    c.target_component = targetComponent_;
    c.mission_type = static_cast<std::uint8_t>(result_.type);
    activity_.start();
    link_.send(c);
}

void MissionClient::sendList()
{
    mavlink::msg::MissionRequestList l;
    l.target_system = targetSystem_;
    l.target_component = targetComponent_;
    l.mission_type = static_cast<std::uint8_t>(result_.type);
    activity_.start();
    link_.send(l);
}

void MissionClient::sendItem(std::uint16_t seq)
{
    MissionItem it = items_[seq];
    it.seq = seq;
    it.target_system = targetSystem_;
    it.target_component = targetComponent_;
    it.mission_type = static_cast<std::uint8_t>(result_.type);
    lastSent_ = seq;
    if (seq + 1 == count_)
        sentLast_ = true;
    activity_.start();
    link_.send(it);
}

void MissionClient::requestItem(std::uint16_t seq)
{
    mavlink::msg::MissionRequestInt r;
    r.seq = seq;
    r.target_system = targetSystem_;
    r.target_component = targetComponent_;
    r.mission_type = static_cast<std::uint8_t>(result_.type);
    activity_.start();
    link_.send(r);
}

void MissionClient::onFrame(const mavlink::Frame& frame)
{
    namespace msg = mavlink::msg;
    if (phase_ == Phase::Idle || frame.sysid != targetSystem_ || (targetComponent_ && frame.compid != targetComponent_))
        return;
    const auto forMe = [this](std::uint8_t ts, std::uint8_t tc, std::uint8_t type) {
        return addressedTo(ts, tc, link_.sysid(), link_.compid()) && type == static_cast<std::uint8_t>(result_.type);
    };
    const bool uploading = phase_ == Phase::SendingCount || phase_ == Phase::SendingItems;
    if (const auto ack = mavlink::decode<msg::MissionAck>(frame)) {
        if (!forMe(ack->target_system, ack->target_component, ack->mission_type))
            return;
        const auto r = static_cast<MissionResult>(ack->type);
        if (r != MissionResult::Accepted)
            finish(false, r, QStringLiteral("vehicle refused: %1").arg(QString::fromLatin1(missionResultName(r))));
        else if (uploading && (sentLast_ || count_ == 0)) // an accept before our last item is a stale one
            finish(true, r, {});
        return;
    }
    if (uploading) {
        const auto req = mavlink::decode<msg::MissionRequestInt>(frame);
        if (!req || !forMe(req->target_system, req->target_component, req->mission_type))
            return;
        if (req->seq >= count_)
            return;
        phase_ = Phase::SendingItems;
        retries_ = 0;
        sendItem(req->seq);
        emit progress(req->seq, count_);
        return;
    }
    if (phase_ == Phase::WaitingList) {
        const auto c = mavlink::decode<msg::MissionCount>(frame);
        if (!c || !forMe(c->target_system, c->target_component, c->mission_type))
            return;
        count_ = c->count;
        retries_ = 0;
        if (count_ == 0) {
            finish(true, MissionResult::Accepted, {});
            return;
        }
        phase_ = Phase::ReceivingItems;
        requestItem(0);
        return;
    }
    const auto item = mavlink::decode<msg::MissionItemInt>(frame);
    if (!item || !forMe(item->target_system, item->target_component, item->mission_type))
        return;
    if (item->seq != items_.size())
        return; // a copy or a reordered item: the timer asks again for the one we need
    items_.push_back(*item);
    retries_ = 0;
    emit progress(static_cast<int>(items_.size()), count_);
    if (static_cast<int>(items_.size()) == count_)
        finish(true, MissionResult::Accepted, {});
    else
        requestItem(static_cast<std::uint16_t>(items_.size()));
}

void MissionClient::tick()
{
    if (phase_ == Phase::Idle) {
        ticker_->stop();
        return;
    }
    // The vehicle drives an upload (it re-requests items itself), so mid-upload we wait the
    // longer ack timeout; waiting for the final ack or for an item we asked for, the short one.
    const bool shortWait = phase_ == Phase::ReceivingItems || (phase_ == Phase::SendingItems && sentLast_);
    if (activity_.elapsed() < (shortWait ? options_.itemTimeout_ms : options_.ackTimeout_ms))
        return;
    if (retries_ >= options_.maxRetries) {
        finish(false, MissionResult::Error,
               QStringLiteral("no answer from system %1 after %2 retries").arg(targetSystem_).arg(retries_));
        return;
    }
    ++retries_;
    ++result_.resends;
    resend();
}

void MissionClient::resend()
{
    switch (phase_) {
    case Phase::SendingCount: sendCount(); break;
    case Phase::SendingItems: sendItem(static_cast<std::uint16_t>(lastSent_)); break;
    case Phase::WaitingList: sendList(); break;
    case Phase::ReceivingItems: requestItem(static_cast<std::uint16_t>(items_.size())); break;
    case Phase::Idle: break;
    }
}

void MissionClient::finish(bool ok, MissionResult result, QString error)
{
    const bool download = phase_ == Phase::WaitingList || phase_ == Phase::ReceivingItems;
    if (download && ok) {
        mavlink::msg::MissionAck a; // tell the vehicle we have it all
        a.target_system = targetSystem_;
        a.target_component = targetComponent_;
        a.type = static_cast<std::uint8_t>(MissionResult::Accepted);
        a.mission_type = static_cast<std::uint8_t>(result_.type);
        link_.send(a);
        result_.items = std::move(items_);
    }
    phase_ = Phase::Idle;
    ticker_->stop();
    result_.ok = ok;
    result_.result = result;
    result_.error = ok ? QString() : QStringLiteral("%1 %2: %3")
                                         .arg(QString::fromLatin1(result_.upload ? "upload of" : "download of"),
                                              QString::fromLatin1(missionTypeName(result_.type)), error);
    result_.elapsed_s = static_cast<double>(since_.nsecsElapsed()) * 1e-9;
    items_.clear();
    const MissionTransferResult r = result_;
    Callback done = std::move(done_);
    done_ = {};
    if (done)
        done(r);
    emit finished(r);
}

} // namespace parkbot::comms::vehicle
