#pragma once
// JPEG thumbnails over MAVLink's image transmission messages. The robot's ImageSender
// announces an image with DATA_TRANSMISSION_HANDSHAKE (type JPEG, size, width, height,
// packet count, 253-byte payload, quality) and sends it as ENCAPSULATED_DATA packets
// numbered 0..n-1. The station's ImageReceiver joins them; when packets are missing after
// kQuiet_ms it asks again by sending the handshake back (the standard request form), up to
// kMaxRequests times, and the sender repeats the image if it still holds it (the latest
// one). Only one image is in flight at a time, as the messages carry no image id; a new
// handshake drops an incomplete image (counted), never delivers it cut.

#include "parkbot/comms/mavlink/frame.hpp"

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>

#include <vector>

class QTimer;

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::comms::vehicle {

inline constexpr std::uint8_t kDataStreamImgJpeg = 1; ///< MAVLINK_DATA_STREAM_TYPE IMG_JPEG
inline constexpr std::size_t kImagePacketBytes = 253;

class ImageSender : public QObject {
    Q_OBJECT
public:
    static constexpr std::size_t kMaxImageBytes = kImagePacketBytes * 65535;
    explicit ImageSender(link::MavlinkLink& link, QObject* parent = nullptr);
    /// Sends a JPEG; false (nothing sent) when empty or larger than kMaxImageBytes.
    bool send(const QByteArray& jpeg, std::uint16_t width, std::uint16_t height, std::uint8_t quality_pct);
    quint64 repeats() const { return repeats_; }

private:
    void onFrame(const mavlink::Frame& frame);
    void transmit();
    link::MavlinkLink& link_;
    QByteArray image_;
    std::uint16_t width_ = 0, height_ = 0;
    std::uint8_t quality_ = 0;
    quint64 repeats_ = 0;
};

class ImageReceiver : public QObject {
    Q_OBJECT
public:
    static constexpr int kQuiet_ms = 300;
    static constexpr int kMaxRequests = 10;
    ImageReceiver(link::MavlinkLink& link, std::uint8_t fromSystem, QObject* parent = nullptr);
    quint64 dropped() const { return dropped_; }
    /// An image was announced and is being collected.
    bool receiving() const { return active_; }

signals:
    void image(const QByteArray& jpeg, int width, int height);

private:
    void onFrame(const mavlink::Frame& frame);
    void check();
    void complete();
    link::MavlinkLink& link_;
    std::uint8_t from_;
    QTimer* timer_ = nullptr;
    bool active_ = false;
    std::uint32_t size_ = 0;
    std::uint16_t width_ = 0, height_ = 0, packets_ = 0;
    std::uint8_t quality_ = 0;
    std::vector<QByteArray> parts_;
    std::size_t have_ = 0;
    int requests_ = 0;
    QElapsedTimer quiet_;
    quint64 dropped_ = 0;
};

} // namespace parkbot::comms::vehicle
