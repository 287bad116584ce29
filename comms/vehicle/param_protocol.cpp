#include "parkbot/comms/vehicle/param_protocol.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/core/error.hpp"

#include <QTimer>

#include <cstring>

namespace parkbot::comms::vehicle {

namespace {
std::array<char, 16> paramId(const std::string& name)
{
    std::array<char, 16> id{};
    std::memcpy(id.data(), name.data(), std::min(name.size(), id.size()));
    return id;
}
} // namespace

ParamServer::ParamServer(link::MavlinkLink& link, QObject* parent) : QObject(parent), link_(link)
{
    pump_ = new QTimer(this);
    pump_->setInterval(kBurstInterval_ms);
    connect(pump_, &QTimer::timeout, this, &ParamServer::pump);
    connect(&link_, &link::MavlinkLink::frameReceived, this, &ParamServer::onFrame);
}

void ParamServer::add(Parameter p)
{
    if (p.name.empty() || p.name.size() > 16)
        throw Error("parameter '" + p.name + "': name must have 1 to 16 characters");
    if (byName_.count(p.name))
        throw Error("parameter '" + p.name + "' is defined twice");
    byName_[p.name] = params_.size();
    params_.push_back(std::move(p));
}

std::optional<float> ParamServer::value(const std::string& name) const
{
    const auto it = byName_.find(name);
    if (it == byName_.end())
        return std::nullopt;
    return params_[it->second].value;
}

bool ParamServer::setOwn(const std::string& name, float value)
{
    const auto it = byName_.find(name);
    if (it == byName_.end())
        return false;
    Parameter& p = params_[it->second];
    if (!(value >= p.min && value <= p.max))
        return false;
    p.value = value;
    sendValue(it->second);
    return true;
}

void ParamServer::sendValue(std::size_t index)
{
    const Parameter& p = params_[index];
    mavlink::msg::ParamValue v;
    v.param_value = p.value;
    v.param_count = static_cast<std::uint16_t>(params_.size());
    v.param_index = static_cast<std::uint16_t>(index);
    v.param_id = paramId(p.name);
    v.param_type = p.type;
    link_.send(v);
}

void ParamServer::pump()
{
    // Paced, so a list request does not put 100 frames into a radio's buffer at once.
    for (int i = 0; i < kBurst && listNext_ < params_.size(); ++i)
        sendValue(listNext_++);
    if (listNext_ >= params_.size()) {
        listing_ = false;
        pump_->stop();
    }
}

void ParamServer::onFrame(const mavlink::Frame& frame)
{
    namespace msg = mavlink::msg;
    const auto me = [this](std::uint8_t ts, std::uint8_t tc) { return addressedTo(ts, tc, link_.sysid(), link_.compid()); };
    if (const auto l = mavlink::decode<msg::ParamRequestList>(frame)) {
        if (!me(l->target_system, l->target_component))
            return;
        listNext_ = 0; // a repeated request restarts the list
        listing_ = true;
        pump();
        if (listing_)
            pump_->start();
    } else if (const auto r = mavlink::decode<msg::ParamRequestRead>(frame)) {
        if (!me(r->target_system, r->target_component))
            return;
        if (r->param_index >= 0) {
            if (static_cast<std::size_t>(r->param_index) < params_.size())
                sendValue(static_cast<std::size_t>(r->param_index));
            return;
        }
        const auto it = byName_.find(mavlink::toString(r->param_id));
        if (it != byName_.end())
            sendValue(it->second);
    } else if (const auto s = mavlink::decode<msg::ParamSet>(frame)) {
        if (!me(s->target_system, s->target_component))
            return;
        const std::string name = mavlink::toString(s->param_id);
        const auto it = byName_.find(name);
        if (it == byName_.end()) {
            emit refused(QStringLiteral("PARAM_SET %1: no such parameter").arg(QString::fromStdString(name)));
            return;
        }
        Parameter& p = params_[it->second];
        if (!(s->param_value >= p.min && s->param_value <= p.max)) {
            emit refused(QStringLiteral("PARAM_SET %1 = %2: outside %3 .. %4, kept %5")
                             .arg(QString::fromStdString(name))
                             .arg(double(s->param_value))
                             .arg(double(p.min))
                             .arg(double(p.max))
                             .arg(double(p.value)));
        } else if (p.value != s->param_value) {
            p.value = s->param_value;
            emit changed(QString::fromStdString(name), p.value);
        }
        sendValue(it->second);
    }
}

ParamClient::ParamClient(link::MavlinkLink& link, std::uint8_t targetSystem, std::uint8_t targetComponent, Options options,
                         QObject* parent)
    : QObject(parent), link_(link), targetSystem_(targetSystem), targetComponent_(targetComponent), options_(options)
{
    ticker_ = new QTimer(this);
    ticker_->setInterval(std::max(5, options_.timeout_ms / 5));
    connect(ticker_, &QTimer::timeout, this, &ParamClient::tick);
    connect(&link_, &link::MavlinkLink::frameReceived, this, &ParamClient::onFrame);
}

bool ParamClient::refuse(const Callback& done)
{
    if (!busy())
        return false;
    ParamResult r;
    r.error = QStringLiteral("parameter request refused: another one is running");
    if (done)
        done(r);
    return true;
}

bool ParamClient::fetchAll(Callback done)
{
    if (refuse(done))
        return false;
    op_ = Op::List;
    maxRetries_ = options_.maxRetries;
    done_ = std::move(done);
    count_ = -1;
    got_.clear();
    retries_ = 0;
    mavlink::msg::ParamRequestList l;
    l.target_system = targetSystem_;
    l.target_component = targetComponent_;
    activity_.start();
    link_.send(l);
    ticker_->start();
    return true;
}

bool ParamClient::set(const std::string& name, float value, std::uint8_t type, Callback done)
{
    if (refuse(done))
        return false;
    op_ = Op::Set;
    maxRetries_ = options_.maxRetries;
    done_ = std::move(done);
    wanted_ = Parameter{name, value, type};
    retries_ = 0;
    tick(); // sends the first PARAM_SET
    ticker_->start();
    return true;
}

bool ParamClient::read(const std::string& name, Callback done, int maxRetries)
{
    if (refuse(done))
        return false;
    op_ = Op::Read;
    maxRetries_ = maxRetries >= 0 ? maxRetries : options_.maxRetries;
    done_ = std::move(done);
    wanted_ = Parameter{name, 0.0f, 0};
    retries_ = 0;
    tick(); // sends the first PARAM_REQUEST_READ
    ticker_->start();
    return true;
}

void ParamClient::onFrame(const mavlink::Frame& frame)
{
    if (op_ == Op::None || frame.sysid != targetSystem_)
        return;
    const auto v = mavlink::decode<mavlink::msg::ParamValue>(frame);
    if (!v)
        return;
    Parameter p{mavlink::toString(v->param_id), v->param_value, v->param_type};
    if (op_ == Op::Read) {
        if (p.name == wanted_.name) {
            got_ = {{0, p}};
            finish(true, {});
        }
        return;
    }
    if (op_ == Op::Set) {
        if (p.name != wanted_.name)
            return;
        if (p.value == wanted_.value) {
            got_ = {{0, p}};
            finish(true, {});
        } else {
            got_ = {{0, p}};
            finish(false, QStringLiteral("robot refused %1 = %2, keeps %3")
                              .arg(QString::fromStdString(p.name))
                              .arg(double(wanted_.value))
                              .arg(double(p.value)));
        }
        return;
    }
    count_ = v->param_count;
    if (v->param_index < count_ && !got_.count(v->param_index)) {
        got_[v->param_index] = p;
        retries_ = 0;
        activity_.start();
    }
    if (static_cast<int>(got_.size()) == count_)
        finish(true, {});
}

void ParamClient::tick()
{
    if (op_ == Op::None) {
        ticker_->stop();
        return;
    }
    if ((op_ == Op::Set || op_ == Op::Read) && retries_ == 0 && !activity_.isValid()) {
        // first transmission
    } else if (activity_.isValid() && activity_.elapsed() < options_.timeout_ms) {
        return;
    }
    if (retries_ >= maxRetries_) {
        finish(false, QStringLiteral("no answer from system %1 after %2 retries%3")
                          .arg(targetSystem_)
                          .arg(retries_)
                          .arg(op_ == Op::List  ? QStringLiteral(" (%1 of %2 parameters)").arg(got_.size()).arg(count_)
                               : op_ == Op::Read ? QStringLiteral(" reading ") + QString::fromStdString(wanted_.name)
                                                 : QStringLiteral(" setting ") + QString::fromStdString(wanted_.name)));
        return;
    }
    if (activity_.isValid())
        ++retries_;
    activity_.start();
    if (op_ == Op::Read) {
        mavlink::msg::ParamRequestRead r;
        r.param_index = -1; // by name
        r.param_id = paramId(wanted_.name);
        r.target_system = targetSystem_;
        r.target_component = targetComponent_;
        link_.send(r);
        return;
    }
    if (op_ == Op::Set) {
        mavlink::msg::ParamSet s;
        s.param_value = wanted_.value;
        s.target_system = targetSystem_;
        s.target_component = targetComponent_;
        s.param_id = paramId(wanted_.name);
        s.param_type = wanted_.type;
        link_.send(s);
        return;
    }
    if (count_ < 0) { // the list request itself got no answer
        mavlink::msg::ParamRequestList l;
        l.target_system = targetSystem_;
        l.target_component = targetComponent_;
        link_.send(l);
        return;
    }
    // Ask for each missing index by index (a few per round, to stay within the radio).
    int asked = 0;
    for (int i = 0; i < count_ && asked < 20; ++i) {
        if (got_.count(i))
            continue;
        mavlink::msg::ParamRequestRead r;
        r.param_index = static_cast<std::int16_t>(i);
        r.target_system = targetSystem_;
        r.target_component = targetComponent_;
        link_.send(r);
        ++asked;
    }
}

void ParamClient::finish(bool ok, QString error)
{
    ParamResult r;
    r.ok = ok;
    r.error = std::move(error);
    for (auto& [i, p] : got_)
        r.values.push_back(p);
    op_ = Op::None;
    ticker_->stop();
    activity_.invalidate();
    got_.clear();
    Callback done = std::move(done_);
    done_ = {};
    if (done)
        done(r);
}

} // namespace parkbot::comms::vehicle
