#pragma once
// RTCM corrections over MAVLink GPS_RTCM_DATA, both ends. The station's RtcmSender cuts
// each RTCM message into <= 180-byte fragments (comms/gnss/rtcm_fragments: fragment id and
// 5-bit sequence id in flags, at most 4 fragments, as QGroundControl sends them); the
// robot's RtcmReceiver joins them again and hands whole messages to its GNSS receiver.
// An incomplete message (a fragment lost) is dropped and counted, never passed on cut.

#include "parkbot/comms/gnss/rtcm_fragments.hpp"
#include "parkbot/comms/mavlink/frame.hpp"

#include <QByteArray>
#include <QObject>

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::comms::vehicle {

class RtcmSender : public QObject {
    Q_OBJECT
public:
    explicit RtcmSender(link::MavlinkLink& link, QObject* parent = nullptr);
    /// Sends one whole RTCM3 message (0xD3 frame). Messages over 720 bytes go out as
    /// consecutive unfragmented packets (counted in oversize()).
    void send(const QByteArray& rtcmMessage);
    quint64 oversize() const { return oversize_; }
    quint64 packetsSent() const { return packets_; }

private:
    link::MavlinkLink& link_;
    std::uint8_t sequence_ = 0;
    quint64 oversize_ = 0, packets_ = 0;
};

class RtcmReceiver : public QObject {
    Q_OBJECT
public:
    explicit RtcmReceiver(link::MavlinkLink& link, QObject* parent = nullptr);
    quint64 dropped() const { return reassembler_.droppedIncomplete(); }
    quint64 malformed() const { return reassembler_.malformed(); }

signals:
    /// One reassembled RTCM message (or an unfragmented packet's bytes).
    void rtcm(const QByteArray& message);

private:
    void onFrame(const mavlink::Frame& frame);
    link::MavlinkLink& link_;
    gnss::RtcmReassembler reassembler_;
};

} // namespace parkbot::comms::vehicle
