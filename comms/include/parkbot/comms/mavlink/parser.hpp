#pragma once
// Byte-stream parser: finds MAVLink 1 and 2 frames in any stream (serial noise, UDP
// datagrams, tlog bodies), checks CRC with each message's CRC_EXTRA, resynchronises after
// garbage (a bad candidate frame costs one byte, never the frames after it), and counts.
// Frames whose id it does not know cannot be CRC-checked: they are passed on raw, marked
// unknown and counted, never decoded. Pure C++.

#include "parkbot/comms/mavlink/frame.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

namespace parkbot::comms::mavlink {

struct ParserStats {
    std::uint64_t frames = 0;         ///< all frames delivered (known + unknown id)
    std::uint64_t framesV1 = 0;
    std::uint64_t signedFrames = 0;
    std::uint64_t crcErrors = 0;      ///< candidate frames of a known id whose CRC failed
    std::uint64_t unknownIds = 0;     ///< frames delivered raw
    std::uint64_t bytesDiscarded = 0; ///< garbage skipped while resynchronising
    std::uint64_t seqDrops = 0;       ///< frames missing from sequence gaps, all senders
    std::map<std::uint32_t, std::uint64_t> byId;
};

/// Result of looking for one frame at the start of a buffer.
enum class FrameStatus { Ok, Unknown, NeedMore, NotAFrame, CrcError };

struct FrameAt {
    FrameStatus status = FrameStatus::NotAFrame;
    std::size_t length = 0; ///< bytes of the frame (Ok, Unknown, CrcError)
    Frame frame;            ///< filled for Ok and Unknown
};

/// Examines data[0..n): data[0] must be an STX for anything but NotAFrame.
FrameAt frameAt(const std::uint8_t* data, std::size_t n);

/// Whether an Unknown result at data[0] (length bytes) is a real frame or garbage that starts
/// with an STX. Implausible: what follows it (nextStxOffset bytes later: 0 in a stream, 8 in
/// a tlog) is neither a frame (known, unknown or damaged) nor the end of the data, or a
/// CRC-valid known frame starts inside it. NeedMore: a candidate frame starting inside it runs past the end of the data,
/// so only more bytes can tell (a live stream waits; at the end of a stream it is Plausible).
enum class UnknownVerdict { Plausible, Implausible, NeedMore };
UnknownVerdict judgeUnknownFrame(const std::uint8_t* data, std::size_t n, std::size_t length,
                                 std::size_t nextStxOffset = 0, bool endOfData = true);
/// judgeUnknownFrame(..., endOfData = true) == Plausible.
bool plausibleUnknownFrame(const std::uint8_t* data, std::size_t n, std::size_t length, std::size_t nextStxOffset = 0);

class Parser {
public:
    struct Parsed {
        Frame frame;
        bool known = false; ///< CRC checked against a known message definition
    };
    using Sink = std::function<void(Parsed&&)>;

    /// Parses what it can; keeps an incomplete frame's bytes for the next call.
    void feed(const std::uint8_t* data, std::size_t n, const Sink& sink);
    void feed(const std::vector<std::uint8_t>& data, const Sink& sink) { feed(data.data(), data.size(), sink); }

    /// The stream ended (or went quiet): candidates still waiting for bytes were garbage;
    /// frames behind them are delivered. Live links call it after a quiet spell, so a
    /// corrupted length byte cannot hold back the frames after it.
    void flush(const Sink& sink);

    const ParserStats& stats() const { return stats_; }
    /// Bytes held waiting for the rest of a frame: at most 2 * kMaxFrameLength (an unknown-id
    /// candidate and a known frame starting inside it).
    std::size_t pending() const { return buffer_.size(); }

private:
    void process(const Sink& sink, bool final);
    void countSequence(const Frame& f);

    std::vector<std::uint8_t> buffer_;
    ParserStats stats_;
    std::map<std::uint16_t, std::uint8_t> lastSeq_; ///< key sysid<<8|compid
};

} // namespace parkbot::comms::mavlink
