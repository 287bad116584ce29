#pragma once
// Manual drive over MAVLink MANUAL_CONTROL (#69), both ends.
//   x: forward (+) / backward (-), -1000..1000 of the robot's manual speed limit
//   r: turn right (+, clockwise seen from above) / left (-), -1000..1000 of its yaw-rate limit
// The station (ManualControlSender) repeats the latest axes at 10 Hz while a key is held and
// sends zero at once when the axes go to zero (and a few zeros after, so a lost datagram does
// not leave the robot moving); the robot (ManualControlReceiver) treats axes older than its
// deadman timeout as zero, so a lost link stops a manually driven robot within 0.5 s.

#include "parkbot/comms/mavlink/frame.hpp"

#include <QElapsedTimer>
#include <QObject>

class QTimer;

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::comms::vehicle {

class ManualControlSender : public QObject {
    Q_OBJECT
public:
    static constexpr int kInterval_ms = 100; ///< 10 Hz
    static constexpr int kTrailingZeros = 5; ///< zeros repeated after a release
    ManualControlSender(link::MavlinkLink& link, std::uint8_t targetSystem, QObject* parent = nullptr);

    /// forward, turnRight: -1..1 (clamped). Non-zero axes start the 10 Hz stream; zero sends
    /// a zero frame at once and ends the stream after kTrailingZeros more.
    void setAxes(double forward, double turnRight);
    void stop() { setAxes(0, 0); }
    bool active() const { return forward_ != 0 || turn_ != 0; }
    quint64 framesSent() const { return sent_; }

signals:
    /// Each MANUAL_CONTROL sent (x, r as on the wire), for a recorder or a test.
    void sent(int x, int r);

private:
    void transmit();
    link::MavlinkLink& link_;
    std::uint8_t target_;
    QTimer* timer_ = nullptr;
    std::int16_t forward_ = 0, turn_ = 0;
    int zerosLeft_ = 0;
    quint64 sent_ = 0;
};

class ManualControlReceiver : public QObject {
    Q_OBJECT
public:
    static constexpr int kDeadman_ms = 500;
    /// ownSystem: MANUAL_CONTROL frames whose target is another system are ignored.
    ManualControlReceiver(link::MavlinkLink& link, std::uint8_t ownSystem, QObject* parent = nullptr);

    struct Axes {
        double forward = 0;   ///< -1..1
        double turnRight = 0; ///< -1..1
        bool fresh = false;   ///< received within the deadman timeout
        bool moving() const { return fresh && (forward != 0 || turnRight != 0); }
    };
    /// The latest axes; zero (not fresh) when older than kDeadman_ms.
    Axes axes() const;

private:
    void onFrame(const mavlink::Frame& frame);
    std::uint8_t own_;
    double forward_ = 0, turn_ = 0;
    QElapsedTimer heard_;
};

} // namespace parkbot::comms::vehicle
