#pragma once
// RTCM over MAVLink GPS_RTCM_DATA (id 233): splitting one RTCM message into packets of at most
// 180 bytes and joining them again, as pure functions (the MAVLink codec sends the packets).
// flags: bit 0 fragmented, bits 1-2 fragment id (0..3), bits 3-7 sequence id (0..31).
// At most 4 fragments, i.e. 720 bytes, can be reassembled; a message that is an exact multiple
// of 180 bytes with fewer than 4 fragments ends with an empty fragment so the receiver knows it
// is complete (the rule QGroundControl, ArduPilot and PX4 follow).
// Larger messages are never cut silently: fragmentRtcm reports them (oversize) and sends them as
// consecutive unfragmented packets, which a receiver that re-frames RTCM from the byte stream
// rebuilds (QGroundControl does the same).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace parkbot::gnss {

inline constexpr std::size_t kRtcmFragmentBytes = 180;
inline constexpr std::size_t kRtcmMaxFragments = 4;
inline constexpr std::size_t kRtcmMaxReassembled = kRtcmFragmentBytes * kRtcmMaxFragments; // 720

struct RtcmPacket {
    std::uint8_t flags = 0;
    std::string data; ///< 0..180 bytes
};

struct RtcmFragmentResult {
    std::vector<RtcmPacket> packets;
    std::uint8_t next_sequence = 0; ///< sequence id for the next message (5 bits)
    bool oversize = false;          ///< more than 720 bytes: sent unfragmented, receiver must re-frame
};

std::uint8_t rtcmFlags(bool fragmented, unsigned fragmentId, unsigned sequenceId);
bool rtcmIsFragmented(std::uint8_t flags);
unsigned rtcmFragmentId(std::uint8_t flags);
unsigned rtcmSequenceId(std::uint8_t flags);

/// Packets for one RTCM message (the whole 0xD3 frame); sequence is the 5-bit id to use.
RtcmFragmentResult fragmentRtcm(std::span<const std::uint8_t> message, std::uint8_t sequence);

/// The receiving side: joins fragments of the same sequence id. Fragments of a new sequence drop
/// an incomplete message (counted); unfragmented packets pass straight through.
class RtcmReassembler {
public:
    /// Returns a complete message when this packet finished one.
    std::optional<std::string> add(std::uint8_t flags, std::span<const std::uint8_t> data);
    std::uint64_t droppedIncomplete() const { return dropped_; }
    std::uint64_t malformed() const { return malformed_; }

private:
    void reset();
    std::optional<unsigned> sequence_;
    std::string parts_[kRtcmMaxFragments];
    bool have_[kRtcmMaxFragments] = {};
    std::uint64_t dropped_ = 0, malformed_ = 0;
};

} // namespace parkbot::gnss
