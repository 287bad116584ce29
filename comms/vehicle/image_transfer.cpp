#include "parkbot/comms/vehicle/image_transfer.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"

#include <QTimer>

#include <algorithm>
#include <cstring>

namespace parkbot::comms::vehicle {

namespace {
mavlink::msg::DataTransmissionHandshake handshake(std::uint32_t size, std::uint16_t w, std::uint16_t h, std::uint8_t q)
{
    mavlink::msg::DataTransmissionHandshake m;
    m.type = kDataStreamImgJpeg;
    m.size = size;
    m.width = w;
    m.height = h;
    m.packets = static_cast<std::uint16_t>((size + kImagePacketBytes - 1) / kImagePacketBytes);
    m.payload = static_cast<std::uint8_t>(kImagePacketBytes);
    m.jpg_quality = q;
    return m;
}
} // namespace

ImageSender::ImageSender(link::MavlinkLink& link, QObject* parent) : QObject(parent), link_(link)
{
    connect(&link_, &link::MavlinkLink::frameReceived, this, &ImageSender::onFrame);
}

bool ImageSender::send(const QByteArray& jpeg, std::uint16_t width, std::uint16_t height, std::uint8_t quality_pct)
{
    if (jpeg.isEmpty() || static_cast<std::size_t>(jpeg.size()) > kMaxImageBytes)
        return false;
    image_ = jpeg;
    width_ = width;
    height_ = height;
    quality_ = quality_pct;
    transmit();
    return true;
}

void ImageSender::transmit()
{
    const auto size = static_cast<std::uint32_t>(image_.size());
    const auto hs = handshake(size, width_, height_, quality_);
    link_.send(hs);
    for (std::uint16_t i = 0; i < hs.packets; ++i) {
        mavlink::msg::EncapsulatedData d;
        d.seqnr = i;
        const std::size_t at = static_cast<std::size_t>(i) * kImagePacketBytes;
        std::memcpy(d.data.data(), image_.constData() + at, std::min(kImagePacketBytes, size - at));
        link_.send(d);
    }
}

void ImageSender::onFrame(const mavlink::Frame& frame)
{
    // The station's handshake asks for the image again (size names which one).
    const auto req = mavlink::decode<mavlink::msg::DataTransmissionHandshake>(frame);
    if (!req || frame.sysid == link_.sysid() || image_.isEmpty() || req->size != static_cast<std::uint32_t>(image_.size()))
        return;
    ++repeats_;
    transmit();
}

ImageReceiver::ImageReceiver(link::MavlinkLink& link, std::uint8_t fromSystem, QObject* parent)
    : QObject(parent), link_(link), from_(fromSystem)
{
    timer_ = new QTimer(this);
    timer_->setInterval(kQuiet_ms / 5);
    connect(timer_, &QTimer::timeout, this, &ImageReceiver::check);
    connect(&link_, &link::MavlinkLink::frameReceived, this, &ImageReceiver::onFrame);
}

void ImageReceiver::onFrame(const mavlink::Frame& frame)
{
    if (frame.sysid != from_)
        return;
    if (const auto hs = mavlink::decode<mavlink::msg::DataTransmissionHandshake>(frame)) {
        if (hs->type != kDataStreamImgJpeg || hs->size == 0 || hs->payload != kImagePacketBytes)
            return;
        const bool same = active_ && hs->size == size_ && hs->packets == packets_;
        if (same) // the repeat we asked for: keep what we have
            return;
        if (active_)
            ++dropped_;
        active_ = true;
        size_ = hs->size;
        width_ = hs->width;
        height_ = hs->height;
        packets_ = hs->packets;
        quality_ = hs->jpg_quality;
        parts_.assign(packets_, QByteArray());
        have_ = 0;
        requests_ = 0;
        quiet_.start();
        timer_->start();
        return;
    }
    const auto d = mavlink::decode<mavlink::msg::EncapsulatedData>(frame);
    if (!d || !active_ || d->seqnr >= packets_ || !parts_[d->seqnr].isNull())
        return;
    const std::size_t at = static_cast<std::size_t>(d->seqnr) * kImagePacketBytes;
    const std::size_t n = std::min<std::size_t>(kImagePacketBytes, size_ - at);
    parts_[d->seqnr] = QByteArray(reinterpret_cast<const char*>(d->data.data()), static_cast<qsizetype>(n));
    ++have_;
    quiet_.start();
    if (have_ == packets_)
        complete();
}

void ImageReceiver::complete()
{
    QByteArray jpeg;
    jpeg.reserve(static_cast<qsizetype>(size_));
    for (const QByteArray& p : parts_)
        jpeg += p;
    active_ = false;
    timer_->stop();
    parts_.clear();
    emit image(jpeg, width_, height_);
}

void ImageReceiver::check()
{
    if (!active_ || quiet_.elapsed() < kQuiet_ms)
        return;
    if (requests_ >= kMaxRequests) {
        active_ = false;
        timer_->stop();
        ++dropped_;
        return;
    }
    ++requests_;
    quiet_.start();
    link_.send(handshake(size_, width_, height_, quality_));
}

} // namespace parkbot::comms::vehicle
