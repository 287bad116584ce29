#include "parkbot/comms/gnss/rtcm_fragments.hpp"

#include <algorithm>

namespace parkbot::gnss {

std::uint8_t rtcmFlags(bool fragmented, unsigned fragmentId, unsigned sequenceId)
{
    std::uint8_t f = static_cast<std::uint8_t>((sequenceId & 0x1Fu) << 3);
    if (fragmented)
        f |= static_cast<std::uint8_t>(0x01u | (fragmentId & 0x03u) << 1);
    return f;
}

bool rtcmIsFragmented(std::uint8_t flags) { return flags & 0x01u; }
unsigned rtcmFragmentId(std::uint8_t flags) { return flags >> 1 & 0x03u; }
unsigned rtcmSequenceId(std::uint8_t flags) { return flags >> 3 & 0x1Fu; }

RtcmFragmentResult fragmentRtcm(std::span<const std::uint8_t> message, std::uint8_t sequence)
{
    RtcmFragmentResult r;
    sequence &= 0x1F;
    r.next_sequence = sequence;
    if (message.empty())
        return r;
    auto chunk = [&](std::size_t start) {
        const std::size_t n = std::min(kRtcmFragmentBytes, message.size() - start);
        return std::string(reinterpret_cast<const char*>(message.data()) + start, n);
    };
    if (message.size() > kRtcmMaxReassembled) {
        r.oversize = true;
        for (std::size_t start = 0; start < message.size(); start += kRtcmFragmentBytes) {
            r.packets.push_back({rtcmFlags(false, 0, r.next_sequence), chunk(start)});
            r.next_sequence = static_cast<std::uint8_t>((r.next_sequence + 1) & 0x1F);
        }
        return r;
    }
    r.next_sequence = static_cast<std::uint8_t>((sequence + 1) & 0x1F);
    if (message.size() <= kRtcmFragmentBytes) {
        r.packets.push_back({rtcmFlags(false, 0, sequence), chunk(0)});
        return r;
    }
    unsigned id = 0;
    for (std::size_t start = 0; start < message.size(); start += kRtcmFragmentBytes)
        r.packets.push_back({rtcmFlags(true, id++, sequence), chunk(start)});
    if (message.size() % kRtcmFragmentBytes == 0 && id < kRtcmMaxFragments)
        r.packets.push_back({rtcmFlags(true, id, sequence), std::string()});
    return r;
}

void RtcmReassembler::reset()
{
    sequence_.reset();
    for (std::size_t i = 0; i < kRtcmMaxFragments; ++i) {
        parts_[i].clear();
        have_[i] = false;
    }
}

std::optional<std::string> RtcmReassembler::add(std::uint8_t flags, std::span<const std::uint8_t> data)
{
    if (data.size() > kRtcmFragmentBytes) {
        ++malformed_;
        return std::nullopt;
    }
    const std::string bytes(reinterpret_cast<const char*>(data.data()), data.size());
    if (!rtcmIsFragmented(flags)) {
        if (bytes.empty()) {
            ++malformed_;
            return std::nullopt;
        }
        return bytes;
    }
    const unsigned seq = rtcmSequenceId(flags), id = rtcmFragmentId(flags);
    if (sequence_ && *sequence_ != seq) {
        ++dropped_;
        reset();
    }
    if (!sequence_)
        sequence_ = seq;
    if (have_[id]) { // the same fragment twice: the earlier message was lost in between
        ++dropped_;
        reset();
        sequence_ = seq;
    }
    parts_[id] = bytes;
    have_[id] = true;
    // Complete when all four are here, or when every fragment before the first short one is.
    for (std::size_t i = 0; i < kRtcmMaxFragments; ++i) {
        if (!have_[i])
            return std::nullopt;
        if (parts_[i].size() < kRtcmFragmentBytes || i + 1 == kRtcmMaxFragments) {
            std::string whole;
            for (std::size_t k = 0; k <= i; ++k)
                whole += parts_[k];
            reset();
            if (whole.empty()) {
                ++malformed_;
                return std::nullopt;
            }
            return whole;
        }
    }
    return std::nullopt;
}

} // namespace parkbot::gnss
