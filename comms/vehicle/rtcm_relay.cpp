#include "parkbot/comms/vehicle/rtcm_relay.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"

#include <algorithm>
#include <cstring>

namespace parkbot::comms::vehicle {

RtcmSender::RtcmSender(link::MavlinkLink& link, QObject* parent) : QObject(parent), link_(link) {}

void RtcmSender::send(const QByteArray& rtcmMessage)
{
    const auto* data = reinterpret_cast<const std::uint8_t*>(rtcmMessage.constData());
    const gnss::RtcmFragmentResult r
        = gnss::fragmentRtcm(std::span<const std::uint8_t>(data, static_cast<std::size_t>(rtcmMessage.size())), sequence_);
    sequence_ = r.next_sequence;
    if (r.oversize)
        ++oversize_;
    for (const gnss::RtcmPacket& p : r.packets) {
        mavlink::msg::GpsRtcmData m;
        m.flags = p.flags;
        m.len = static_cast<std::uint8_t>(p.data.size());
        std::memcpy(m.data.data(), p.data.data(), std::min(p.data.size(), m.data.size()));
        link_.send(m);
        ++packets_;
    }
}

RtcmReceiver::RtcmReceiver(link::MavlinkLink& link, QObject* parent) : QObject(parent), link_(link)
{
    connect(&link_, &link::MavlinkLink::frameReceived, this, &RtcmReceiver::onFrame);
}

void RtcmReceiver::onFrame(const mavlink::Frame& frame)
{
    const auto m = mavlink::decode<mavlink::msg::GpsRtcmData>(frame);
    if (!m)
        return;
    const std::size_t len = std::min<std::size_t>(m->len, m->data.size());
    if (auto whole = reassembler_.add(m->flags, std::span<const std::uint8_t>(m->data.data(), len)))
        emit rtcm(QByteArray(whole->data(), static_cast<qsizetype>(whole->size())));
}

} // namespace parkbot::comms::vehicle
