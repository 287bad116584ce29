#pragma once
// Station side of the RTCM relay (no Qt): each RTCM 3 frame becomes GPS_RTCM_DATA packets
// (rtcm_fragments), encoded as MAVLink 2 frames, with bandwidth accounting against the link's
// budget. Oversize messages (more than 720 bytes, which four fragments cannot carry) are sent as
// consecutive unfragmented packets and reported, never cut; so is a rate above the budget.
// Time is passed in by the caller (seconds, any monotonic clock).

#include "parkbot/comms/gnss/rtcm_fragments.hpp"
#include "parkbot/comms/mavlink/frame.hpp"

#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

namespace parkbot::gnss {

struct RtcmRelayStats {
    std::uint64_t messages = 0;      ///< RTCM messages relayed
    std::uint64_t packets = 0;       ///< GPS_RTCM_DATA packets sent
    std::uint64_t rtcm_bytes = 0;    ///< RTCM bytes carried
    std::uint64_t link_bytes = 0;    ///< MAVLink bytes on the link (headers and CRCs included)
    std::uint64_t oversize = 0;      ///< messages larger than 720 bytes
    std::uint64_t over_budget_s = 0; ///< one-second windows in which the budget was exceeded
    std::string last_problem;        ///< what was last reported, with the message type and size
};

class RtcmRelay {
public:
    /// budget_bytes_per_s: what the radio can spare for corrections (0: no budget to check).
    /// A 57,600 baud SiK radio carries about 5 KB/s in all; corrections take about 1 KB/s.
    explicit RtcmRelay(double budget_bytes_per_s = 0, std::uint8_t sysid = 255, std::uint8_t compid = 190);

    /// MAVLink frames (serialised) carrying one RTCM message received at now_s.
    std::vector<std::vector<std::uint8_t>> relay(std::span<const std::uint8_t> rtcm, double now_s);

    const RtcmRelayStats& stats() const { return stats_; }
    /// MAVLink bytes per second over the last second.
    double linkBytesPerSecond(double now_s);
    double budgetBytesPerSecond() const { return budget_; }

private:
    struct Sent {
        double t_s;
        std::size_t bytes;
    };
    void prune(double now_s);

    double budget_;
    comms::mavlink::Sender sender_;
    std::uint8_t sequence_ = 0;
    std::deque<Sent> window_;
    double lastOverBudget_s_ = -1e9;
    RtcmRelayStats stats_;
};

} // namespace parkbot::gnss
