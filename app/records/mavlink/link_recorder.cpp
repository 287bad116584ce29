#include "parkbot/records/mavlink/link_recorder.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/vehicle/image_transfer.hpp"
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/records/utc_time.hpp"

namespace parkbot::records::mavlink_rows {

LinkRecorder::LinkRecorder(comms::link::MavlinkLink& link, TrialRecorder& recorder, Options options, QObject* parent)
    : QObject(parent)
    , link_(link)
    , recorder_(recorder)
    , waitForDurable_(options.waitForDurable)
{
    decoder_.setCommandRowsFromFrames(options.waitForDurable);
    connect(&link, &comms::link::MavlinkLink::frameReceived, this,
            [this](const comms::mavlink::Frame& f) { onFrame(f, Direction::FromRobot); }, Qt::DirectConnection);
    connect(&link, &comms::link::MavlinkLink::frameSent, this,
            [this](const comms::mavlink::Frame& f) { onFrame(f, Direction::ToRobot); }, Qt::DirectConnection);
    statsTimer_.setInterval(options.linkStatsInterval_ms);
    connect(&statsTimer_, &QTimer::timeout, this, &LinkRecorder::sampleLink);
    statsTimer_.start();
    if (options.ownImageReceiver) {
        images_ = new comms::vehicle::ImageReceiver(link, options.robotSysid, this);
        connect(images_, &comms::vehicle::ImageReceiver::image, this,
                [this](const QByteArray& jpeg, int, int) { onThumbnail(jpeg); });
    }
}

void LinkRecorder::onFrame(const comms::mavlink::Frame& frame, Direction direction)
{
    if (!recorder_.isRecording())
        return;
    RowBatch rows;
    const auto r = decoder_.decode(frame, direction, nowUtcMicros(), rows);
    if (r.thumbnailDetection)
        thumbnailFor_ = r.thumbnailDetection;
    ++frames_;
    if (r.durable && !waitForDurable_) {
        recorder_.recordBatch(std::move(rows), false);
        if (RecordWriter* w = recorder_.writer())
            w->commitAsync([](bool) {}); // on the disk as soon as the writer can, nobody waits
        return;
    }
    recorder_.recordBatch(std::move(rows), r.durable);
}

void LinkRecorder::onThumbnail(const QByteArray& jpeg)
{
    if (!thumbnailFor_ || !recorder_.isRecording())
        return;
    const auto* b = reinterpret_cast<const std::uint8_t*>(jpeg.constData());
    recorder_.recordThumbnail(*thumbnailFor_, std::vector<std::uint8_t>(b, b + jpeg.size()));
    thumbnailFor_.reset();
}

void LinkRecorder::sampleLink()
{
    if (!recorder_.isRecording())
        return;
    const comms::link::LinkStats s = link_.statistics();
    LinkStatsRow r;
    r.t_us = nowUtcMicros();
    r.in_Bps = s.in_Bps;
    r.out_Bps = s.out_Bps;
    r.framesIn = static_cast<std::int64_t>(s.framesIn);
    r.framesOut = static_cast<std::int64_t>(s.framesOut);
    r.framesLost = static_cast<std::int64_t>(s.framesLost);
    r.crcErrors = static_cast<std::int64_t>(s.crcErrors);
    r.loss = s.loss;
    if (s.radio.valid) {
        r.rssi = s.radio.rssi;
        r.remoteRssi = s.radio.remrssi;
    }
    recorder_.recordLinkStats(r);
}

} // namespace parkbot::records::mavlink_rows
