#include "parkbot/comms/link/link_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::comms::link {

namespace {
constexpr double kBucket_s = RateMeter::kWindow_s / RateMeter::kBuckets;
}

void RateMeter::advance(double now_s)
{
    const auto index = static_cast<std::int64_t>(std::floor(now_s / kBucket_s));
    if (head_ < 0) {
        head_ = index;
        first_s_ = now_s;
        return;
    }
    if (index <= head_)
        return;
    // Clear the buckets that have passed since the newest one (all of them after a long gap).
    const std::int64_t steps = std::min<std::int64_t>(index - head_, kBuckets);
    for (std::int64_t i = 1; i <= steps; ++i)
        buckets_[static_cast<std::size_t>((head_ + i) % kBuckets)] = 0;
    head_ = index;
}

void RateMeter::add(std::uint64_t bytes, double now_s)
{
    advance(now_s);
    buckets_[static_cast<std::size_t>(head_ % kBuckets)] += bytes;
    total_ += bytes;
}

double RateMeter::rate_Bps(double now_s)
{
    advance(now_s);
    std::uint64_t sum = 0;
    for (std::uint64_t b : buckets_)
        sum += b;
    // The window is the completed buckets plus the part of the current one that has passed
    // (dividing by the full window would read 5% low), and no longer than the meter has run.
    const double current_s = now_s - static_cast<double>(head_) * kBucket_s;
    double span = (kBuckets - 1) * kBucket_s + current_s;
    span = std::min(span, now_s - first_s_);
    return static_cast<double>(sum) / std::max(span, kBucket_s);
}

void LinkStatistics::onFrame(std::uint8_t sysid, std::uint8_t compid, std::uint8_t seq)
{
    ++framesIn_;
    const std::uint16_t key = static_cast<std::uint16_t>(sysid << 8 | compid);
    const auto it = lastSeq_.find(key);
    if (it == lastSeq_.end()) {
        lastSeq_.emplace(key, seq);
        return;
    }
    const std::uint8_t gap = static_cast<std::uint8_t>(seq - it->second - 1); // frames skipped, mod 256
    if (gap >= 128) {
        // seq is not ahead of the last one: a duplicate or a late (reordered) frame. It
        // neither counts as loss nor moves the reference back.
        ++duplicate_;
        if (lost_ > 0 && gap != 255)
            --lost_; // a late frame that was counted lost when the gap opened
        return;
    }
    lost_ += gap;
    it->second = seq;
}

LinkStats LinkStatistics::snapshot(double now_s)
{
    LinkStats s;
    s.bytesIn = in_.total();
    s.bytesOut = out_.total();
    s.in_Bps = in_.rate_Bps(now_s);
    s.out_Bps = out_.rate_Bps(now_s);
    s.framesIn = framesIn_;
    s.framesOut = framesOut_;
    s.framesLost = lost_;
    s.framesDuplicate = duplicate_;
    s.loss = framesIn_ + lost_ > 0 ? static_cast<double>(lost_) / static_cast<double>(framesIn_ + lost_) : 0.0;
    s.crcErrors = crcErrors_;
    s.bytesDropped = dropped_;
    s.rejectedSignatures = rejected_;
    s.rejectedUnsigned = rejectedUnsigned_;
    s.rejectedBadSignature = rejectedBad_;
    s.rejectedReplayed = rejectedReplayed_;
    s.signedFramesIn = signedIn_;
    s.radio = radio_;
    return s;
}

} // namespace parkbot::comms::link
