#pragma once
// Splits a byte stream with NMEA, UBX and RTCM 3 interleaved (as a u-blox ZED-F9 sends, or a
// gpsd regression log) into checked frames. Resynchronises after garbage or a corrupt frame by
// moving one byte on; skips gpsd's '#' comment lines. Incremental: feed() any chunking, then finish().

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace parkbot::gnss {

enum class FrameKind { Nmea, Ubx, Rtcm3, Comment };

struct GnssFrame {
    FrameKind kind = FrameKind::Nmea;
    std::string bytes;         ///< the whole frame (NMEA without the line end)
    std::uint64_t offset = 0;  ///< of its first byte in the stream
};

struct SplitterStats {
    std::uint64_t bytes = 0;          ///< fed so far
    std::uint64_t garbage_bytes = 0;  ///< not part of any frame, comment or line end
    std::uint64_t nmea_errors = 0;    ///< sentences with a bad checksum or form
    std::uint64_t ubx_errors = 0;     ///< UBX candidates with a bad checksum
    std::uint64_t rtcm3_crc_errors = 0;
    std::uint64_t frames = 0;
};

class GnssStreamSplitter {
public:
    /// Largest UBX payload accepted (bigger lengths are taken as garbage).
    static constexpr std::size_t kMaxUbxPayload = 8192;
    /// Longest NMEA sentence accepted (u-blox exceeds the standard's 82 characters).
    static constexpr std::size_t kMaxNmeaLength = 256;

    /// Appends bytes and returns the frames completed by them, in stream order.
    std::vector<GnssFrame> feed(std::span<const std::uint8_t> bytes);
    std::vector<GnssFrame> feed(std::string_view bytes)
    {
        return feed({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
    }
    /// End of stream: what is still buffered is an incomplete frame, counted as garbage.
    std::vector<GnssFrame> finish();

    const SplitterStats& stats() const { return stats_; }

private:
    enum class Step { Emitted, Skipped, NeedMore };
    Step step(std::vector<GnssFrame>& out, bool atEnd);
    Step tryComment(std::vector<GnssFrame>& out, bool atEnd);
    Step tryNmea(std::vector<GnssFrame>& out, bool atEnd);
    Step tryUbx(std::vector<GnssFrame>& out, bool atEnd);
    Step tryRtcm3(std::vector<GnssFrame>& out, bool atEnd);
    void pushFrame(std::vector<GnssFrame>& out, FrameKind kind, std::size_t length, std::size_t consumed);
    void skip(std::size_t n, bool garbage);
    std::size_t available() const { return buffer_.size() - head_; }
    std::uint8_t at(std::size_t i) const { return static_cast<std::uint8_t>(buffer_[head_ + i]); }

    std::string buffer_;
    std::size_t head_ = 0;
    std::uint64_t headOffset_ = 0; ///< stream offset of buffer_[head_]
    bool atLineStart_ = true;
    SplitterStats stats_;
};

} // namespace parkbot::gnss
