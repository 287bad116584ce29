#pragma once
// Records one MAVLink link into a TrialRecorder: every frame both ways (raw, with its
// station receive/send time), the rows decoded from them (FrameRowDecoder), the link
// statistics once a second, and detection thumbnails. Connected directly (same thread) to
// MavlinkLink::frameSent and frameReceived, so an outgoing command is committed before it is
// handed to the transport, and an incoming event is committed before later slots (the
// vehicle session, the GUI) show it: construct it BEFORE the VehicleDirectory / supervisor
// that use the same link. While the recorder has no trial open, nothing is recorded.

#include "parkbot/records/mavlink/frame_row_decoder.hpp"

#include <QObject>
#include <QTimer>

namespace parkbot::comms::link {
class MavlinkLink;
}
namespace parkbot::comms::vehicle {
class ImageReceiver;
}

namespace parkbot::records {
class TrialRecorder;
}

namespace parkbot::records::mavlink_rows {

class LinkRecorder : public QObject {
    Q_OBJECT
public:
    struct Options {
        int linkStatsInterval_ms = 1000;
        /// Collect thumbnails with an own ImageReceiver from robotSysid (`parkbot trial`); the
        /// station, which has one, connects its image signal to onThumbnail() instead.
        bool ownImageReceiver = false;
        std::uint8_t robotSysid = 1;
        /// true (`parkbot trial`): commands and events seen on the link are committed inside the
        /// frame's signal (the link waits: committed before sent / shown). false (the station GUI,
        /// whose thread must not wait for a disk): they are committed at once but not waited for;
        /// the GUI records each operator command with recordCommandThen() and sends it in then,
        /// and the link's COMMAND_LONGs make no second command row (acks still complete it).
        bool waitForDurable = true;
    };
    LinkRecorder(comms::link::MavlinkLink& link, TrialRecorder& recorder, Options options, QObject* parent = nullptr);
    LinkRecorder(comms::link::MavlinkLink& link, TrialRecorder& recorder, QObject* parent = nullptr)
        : LinkRecorder(link, recorder, Options{}, parent)
    {
    }

    std::uint64_t framesRecorded() const { return frames_; }

public slots:
    /// A thumbnail JPEG completed: it belongs to the latest detection that announced one.
    void onThumbnail(const QByteArray& jpeg);

private:
    void onFrame(const comms::mavlink::Frame& frame, Direction direction);
    void sampleLink();

    comms::link::MavlinkLink& link_;
    TrialRecorder& recorder_;
    FrameRowDecoder decoder_;
    QTimer statsTimer_;
    comms::vehicle::ImageReceiver* images_ = nullptr;
    std::optional<std::int64_t> thumbnailFor_;
    std::uint64_t frames_ = 0;
    bool waitForDurable_ = true;
};

} // namespace parkbot::records::mavlink_rows
