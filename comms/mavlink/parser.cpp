#include "parkbot/comms/mavlink/parser.hpp"

#include "parkbot/comms/mavlink/registry.hpp"

#include <algorithm>

namespace parkbot::comms::mavlink {

FrameAt frameAt(const std::uint8_t* data, std::size_t n)
{
    FrameAt r;
    if (n == 0)
        return r;
    const bool v2 = data[0] == kStxV2;
    if (!v2 && data[0] != kStxV1)
        return r;
    const std::size_t headerLength = v2 ? kHeaderLengthV2 : kHeaderLengthV1;
    if (n < 3) {
        r.status = FrameStatus::NeedMore;
        return r;
    }
    // MAVLink 2 says: drop frames with incompatibility flags we do not understand.
    if (v2 && (data[2] & ~kIncompatSigned) != 0)
        return r;
    const std::size_t payloadLength = data[1];
    const bool isSigned = v2 && (data[2] & kIncompatSigned);
    const std::size_t total = headerLength + payloadLength + 2 + (isSigned ? kSignatureLength : 0);
    if (n < total) {
        r.status = FrameStatus::NeedMore;
        return r;
    }
    Frame& f = r.frame;
    f.version = v2 ? 2 : 1;
    if (v2) {
        f.incompatFlags = data[2];
        f.compatFlags = data[3];
        f.seq = data[4];
        f.sysid = data[5];
        f.compid = data[6];
        f.msgid = static_cast<std::uint32_t>(data[7]) | (static_cast<std::uint32_t>(data[8]) << 8)
                | (static_cast<std::uint32_t>(data[9]) << 16);
    } else {
        f.seq = data[2];
        f.sysid = data[3];
        f.compid = data[4];
        f.msgid = data[5];
    }
    f.payload.assign(data + headerLength, data + headerLength + payloadLength);
    const std::size_t crcAt = headerLength + payloadLength;
    f.checksum = static_cast<std::uint16_t>(data[crcAt] | (data[crcAt + 1] << 8));
    if (isSigned)
        std::copy(data + crcAt + 2, data + crcAt + 2 + kSignatureLength, f.signature.begin());
    r.length = total;
    const MessageInfo* info = findMessageInfo(f.msgid);
    if (!info) {
        r.status = FrameStatus::Unknown;
        return r;
    }
    r.status = computeChecksum(f, info->crcExtra) == f.checksum ? FrameStatus::Ok : FrameStatus::CrcError;
    return r;
}

UnknownVerdict judgeUnknownFrame(const std::uint8_t* data, std::size_t n, std::size_t length,
                                 std::size_t nextStxOffset, bool endOfData)
{
    // An unknown id cannot be CRC-checked, so garbage starting with an STX looks like one.
    // Accept it only if the next frame starts right after it (or the data ends there) and
    // no CRC-valid known frame starts inside it. A damaged frame right after it (CRC error)
    // still shows where frames start (regression test in test_mavlink_codec).
    // A live stream waits for the bytes that decide (at most two frames' worth), so the
    // verdict never depends on how the stream was cut into chunks.
    const std::size_t next = length + nextStxOffset;
    bool waiting = false;
    if (next >= n) {
        waiting = !endOfData;
    } else {
        const FrameStatus after = frameAt(data + next, n - next).status;
        if (after == FrameStatus::NotAFrame)
            return UnknownVerdict::Implausible;
        waiting = after == FrameStatus::NeedMore && !endOfData;
    }
    for (std::size_t i = 1; i < length; ++i) {
        if (data[i] != kStxV1 && data[i] != kStxV2)
            continue;
        const FrameStatus inner = frameAt(data + i, n - i).status;
        if (inner == FrameStatus::Ok)
            return UnknownVerdict::Implausible;
        // A known frame may start here whose tail has not arrived: accepting the candidate
        // now would swallow it (regression test in test_mavlink_codec).
        if (inner == FrameStatus::NeedMore && !endOfData)
            waiting = true;
    }
    return waiting ? UnknownVerdict::NeedMore : UnknownVerdict::Plausible;
}

bool plausibleUnknownFrame(const std::uint8_t* data, std::size_t n, std::size_t length, std::size_t nextStxOffset)
{
    return judgeUnknownFrame(data, n, length, nextStxOffset, true) == UnknownVerdict::Plausible;
}

void Parser::countSequence(const Frame& f)
{
    const auto key = static_cast<std::uint16_t>((f.sysid << 8) | f.compid);
    const auto it = lastSeq_.find(key);
    if (it != lastSeq_.end()) {
        const auto gap = static_cast<std::uint8_t>(f.seq - it->second - 1);
        // A gap of more than half the sequence space is a duplicate or a reordered frame,
        // not 200 lost frames.
        if (gap < 128)
            stats_.seqDrops += gap;
        else
            return; // keep the newer reference
    }
    lastSeq_[key] = f.seq;
}

void Parser::feed(const std::uint8_t* data, std::size_t n, const Sink& sink)
{
    buffer_.insert(buffer_.end(), data, data + n);
    process(sink, false);
}

void Parser::flush(const Sink& sink)
{
    process(sink, true);
    stats_.bytesDiscarded += buffer_.size();
    buffer_.clear();
}

void Parser::process(const Sink& sink, bool final)
{
    std::size_t pos = 0;
    while (pos < buffer_.size()) {
        const std::uint8_t* p = buffer_.data() + pos;
        const std::size_t left = buffer_.size() - pos;
        if (*p != kStxV1 && *p != kStxV2) {
            const std::uint8_t* next = std::find_if(p, p + left, [](std::uint8_t b) { return b == kStxV1 || b == kStxV2; });
            const auto skipped = static_cast<std::size_t>(next - p);
            stats_.bytesDiscarded += skipped;
            pos += skipped;
            continue;
        }
        FrameAt r = frameAt(p, left);
        if (r.status == FrameStatus::NeedMore) {
            if (!final)
                break;
            r.status = FrameStatus::NotAFrame; // the stream ended: an incomplete candidate was garbage
        }
        if (r.status == FrameStatus::Unknown) {
            const UnknownVerdict verdict = judgeUnknownFrame(p, left, r.length, 0, final);
            if (verdict == UnknownVerdict::NeedMore)
                break; // bounded: the inner candidate needs at most one frame's worth more
            if (verdict == UnknownVerdict::Implausible)
                r.status = FrameStatus::NotAFrame;
        }
        if (r.status == FrameStatus::NotAFrame || r.status == FrameStatus::CrcError) {
            if (r.status == FrameStatus::CrcError)
                ++stats_.crcErrors;
            ++stats_.bytesDiscarded;
            ++pos; // resynchronise on the next STX, which may be inside this candidate
            continue;
        }
        pos += r.length;
        ++stats_.frames;
        ++stats_.byId[r.frame.msgid];
        if (r.frame.version == 1)
            ++stats_.framesV1;
        if (r.frame.isSigned())
            ++stats_.signedFrames;
        const bool known = r.status == FrameStatus::Ok;
        if (!known)
            ++stats_.unknownIds;
        countSequence(r.frame);
        sink(Parsed{std::move(r.frame), known});
    }
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos));
}

} // namespace parkbot::comms::mavlink
