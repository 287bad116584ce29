#pragma once
// Link statistics, pure C++ (no Qt) so they are tested with a synthetic clock: bytes/s in
// each direction over a sliding window, frame loss from MAVLink sequence gaps per sender
// (sysid, compid), and the radio's own view from RADIO_STATUS (RSSI and noise, local and
// remote). Times are seconds on any monotonic clock.

#include <array>
#include <cstdint>
#include <map>

namespace parkbot::comms::link {

/// Bytes per second over the last kWindow_s, in kBuckets buckets (bounded memory).
class RateMeter {
public:
    static constexpr double kWindow_s = 2.0;
    static constexpr int kBuckets = 20;

    void add(std::uint64_t bytes, double now_s);
    double rate_Bps(double now_s);
    std::uint64_t total() const { return total_; }

private:
    void advance(double now_s);
    std::array<std::uint64_t, kBuckets> buckets_{};
    std::int64_t head_ = -1; ///< index (in bucket widths since t=0) of the newest bucket
    std::uint64_t total_ = 0;
    double first_s_ = 0;
};

struct RadioReport {
    bool valid = false;
    std::uint8_t rssi = 0;      ///< local signal strength, radio units (SiK: 0..254)
    std::uint8_t remrssi = 0;   ///< remote signal strength
    std::uint8_t noise = 0;     ///< local background noise
    std::uint8_t remnoise = 0;  ///< remote background noise
    std::uint8_t txbuf_pct = 0; ///< remaining free transmit buffer, percent
    std::uint16_t rxerrors = 0;
    std::uint16_t fixed = 0;    ///< packets corrected by error correction
};

struct LinkStats {
    std::uint64_t bytesIn = 0, bytesOut = 0;
    double in_Bps = 0, out_Bps = 0;
    std::uint64_t framesIn = 0, framesOut = 0;
    std::uint64_t framesLost = 0;       ///< from sequence gaps
    std::uint64_t framesDuplicate = 0;  ///< repeated or late sequence numbers
    double loss = 0;                    ///< framesLost / (framesLost + framesIn), 0..1
    std::uint64_t crcErrors = 0;
    std::uint64_t bytesDropped = 0;     ///< outgoing, buffer full or no peer
    std::uint64_t rejectedSignatures = 0; ///< all rejected frames (the sum of the three below)
    std::uint64_t rejectedUnsigned = 0;     ///< unsigned frames on a link that requires signing
    std::uint64_t rejectedBadSignature = 0; ///< signed with another key (or corrupted)
    std::uint64_t rejectedReplayed = 0;     ///< timestamp not newer than the stream's, or over a minute old
    std::uint64_t signedFramesIn = 0;       ///< received frames carrying a signature (accepted or not)
    RadioReport radio;
};

class LinkStatistics {
public:
    void onBytesIn(std::uint64_t n, double now_s) { in_.add(n, now_s); }
    void onBytesOut(std::uint64_t n, double now_s) { out_.add(n, now_s); }
    void onFrameOut() { ++framesOut_; }
    void onDropped(std::uint64_t bytes) { dropped_ += bytes; }
    void onRejectedSignature() { ++rejected_; }
    /// A rejected frame by reason (each also counts in rejectedSignatures).
    void onRejectedUnsigned() { ++rejected_; ++rejectedUnsigned_; }
    void onRejectedBadSignature() { ++rejected_; ++rejectedBad_; }
    void onRejectedReplayed() { ++rejected_; ++rejectedReplayed_; }
    void onSignedFrameIn() { ++signedIn_; }
    void setCrcErrors(std::uint64_t n) { crcErrors_ = n; }
    /// One received frame from sender (sysid, compid) with MAVLink sequence number seq.
    void onFrame(std::uint8_t sysid, std::uint8_t compid, std::uint8_t seq);
    void onRadioStatus(const RadioReport& report) { radio_ = report; radio_.valid = true; }

    LinkStats snapshot(double now_s);

private:
    RateMeter in_, out_;
    std::uint64_t framesIn_ = 0, framesOut_ = 0, lost_ = 0, duplicate_ = 0, dropped_ = 0, rejected_ = 0, crcErrors_ = 0;
    std::uint64_t rejectedUnsigned_ = 0, rejectedBad_ = 0, rejectedReplayed_ = 0, signedIn_ = 0;
    std::map<std::uint16_t, std::uint8_t> lastSeq_; ///< sysid << 8 | compid
    RadioReport radio_;
};

} // namespace parkbot::comms::link
