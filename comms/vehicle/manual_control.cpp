#include "parkbot/comms/vehicle/manual_control.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/mavlink/messages_mission.hpp"

#include <QTimer>

#include <algorithm>
#include <cmath>

namespace parkbot::comms::vehicle {

namespace {
std::int16_t axis(double v) { return static_cast<std::int16_t>(std::lround(std::clamp(v, -1.0, 1.0) * 1000.0)); }
} // namespace

ManualControlSender::ManualControlSender(link::MavlinkLink& link, std::uint8_t targetSystem, QObject* parent)
    : QObject(parent)
    , link_(link)
    , target_(targetSystem)
    , timer_(new QTimer(this))
{
    timer_->setInterval(kInterval_ms);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, [this] {
        if (!active() && zerosLeft_-- <= 0) {
            timer_->stop();
            return;
        }
        transmit();
    });
}

void ManualControlSender::setAxes(double forward, double turnRight)
{
    const std::int16_t f = axis(forward), t = axis(turnRight);
    const bool changed = f != forward_ || t != turn_;
    forward_ = f;
    turn_ = t;
    if (!active()) {
        if (!changed && !timer_->isActive())
            return; // already stopped
        zerosLeft_ = kTrailingZeros;
    }
    if (changed)
        transmit(); // at once: a release must not wait for the next tick
    if (!timer_->isActive())
        timer_->start();
}

void ManualControlSender::transmit()
{
    mavlink::msg::ManualControl m;
    m.target = target_;
    m.x = forward_;
    m.r = turn_;
    m.z = 500; // "throttle" centre for consumers that read it (ArduPilot Rover uses z for throttle on some frames)
    link_.send(m);
    ++sent_;
    emit sent(m.x, m.r);
}

ManualControlReceiver::ManualControlReceiver(link::MavlinkLink& link, std::uint8_t ownSystem, QObject* parent)
    : QObject(parent)
    , own_(ownSystem)
{
    connect(&link, &link::MavlinkLink::frameReceived, this, &ManualControlReceiver::onFrame);
}

void ManualControlReceiver::onFrame(const mavlink::Frame& frame)
{
    const auto m = mavlink::decode<mavlink::msg::ManualControl>(frame);
    if (!m || (m->target != 0 && m->target != own_))
        return;
    forward_ = std::clamp(m->x / 1000.0, -1.0, 1.0);
    turn_ = std::clamp(m->r / 1000.0, -1.0, 1.0);
    heard_.start();
}

ManualControlReceiver::Axes ManualControlReceiver::axes() const
{
    Axes a;
    a.fresh = heard_.isValid() && heard_.elapsed() < kDeadman_ms;
    if (a.fresh) {
        a.forward = forward_;
        a.turnRight = turn_;
    }
    return a;
}

} // namespace parkbot::comms::vehicle
