#include "parkbot/comms/gnss/rtcm_relay.hpp"

#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"

#include <algorithm>
#include <cstdio>

namespace parkbot::gnss {

RtcmRelay::RtcmRelay(double budget_bytes_per_s, std::uint8_t sysid, std::uint8_t compid) : budget_(budget_bytes_per_s)
{
    sender_.sysid = sysid;
    sender_.compid = compid;
}

void RtcmRelay::prune(double now_s)
{
    while (!window_.empty() && window_.front().t_s <= now_s - 1.0)
        window_.pop_front();
}

double RtcmRelay::linkBytesPerSecond(double now_s)
{
    prune(now_s);
    std::size_t b = 0;
    for (const Sent& s : window_)
        b += s.bytes;
    return static_cast<double>(b);
}

std::vector<std::vector<std::uint8_t>> RtcmRelay::relay(std::span<const std::uint8_t> rtcm, double now_s)
{
    std::vector<std::vector<std::uint8_t>> out;
    if (rtcm.empty())
        return out;
    const RtcmFragmentResult r = fragmentRtcm(rtcm, sequence_);
    sequence_ = r.next_sequence;
    // The message type, for the report (an RTCM 3 frame: 3 header bytes before the payload).
    int type = -1;
    if (rtcm.size() >= 6 && rtcm[0] == kRtcm3Preamble)
        type = rtcm3MessageType(rtcm.subspan(3, rtcm.size() - 6)).value_or(-1);
    if (r.oversize) {
        ++stats_.oversize;
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "RTCM message %d of %zu bytes is larger than GPS_RTCM_DATA can reassemble (720 bytes): "
                      "sent as %zu unfragmented packets, the receiver must re-frame it",
                      type, rtcm.size(), r.packets.size());
        stats_.last_problem = buf;
    }
    std::size_t bytes = 0;
    for (const RtcmPacket& p : r.packets) {
        comms::mavlink::msg::GpsRtcmData m;
        m.flags = p.flags;
        m.len = static_cast<std::uint8_t>(p.data.size());
        std::copy(p.data.begin(), p.data.end(), m.data.begin());
        out.push_back(comms::mavlink::serialize(comms::mavlink::encode(m, sender_)));
        bytes += out.back().size();
    }
    ++stats_.messages;
    stats_.packets += out.size();
    stats_.rtcm_bytes += rtcm.size();
    stats_.link_bytes += bytes;
    window_.push_back({now_s, bytes});
    const double rate = linkBytesPerSecond(now_s);
    if (budget_ > 0 && rate > budget_) {
        if (now_s - lastOverBudget_s_ >= 1.0) {
            ++stats_.over_budget_s;
            lastOverBudget_s_ = now_s;
        }
        char buf[160];
        std::snprintf(buf, sizeof buf, "corrections need %.0f B/s on the link, more than its budget of %.0f B/s", rate, budget_);
        stats_.last_problem = buf;
    }
    return out;
}

} // namespace parkbot::gnss
