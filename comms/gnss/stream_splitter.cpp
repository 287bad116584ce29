#include "parkbot/comms/gnss/stream_splitter.hpp"

#include "parkbot/comms/gnss/nmea.hpp"
#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/comms/gnss/ubx.hpp"

#include <algorithm>

namespace parkbot::gnss {
namespace {
bool isText(std::uint8_t c)
{
    return (c >= 0x20 && c <= 0x7e) || c == '\t';
}
} // namespace

std::vector<GnssFrame> GnssStreamSplitter::feed(std::span<const std::uint8_t> bytes)
{
    stats_.bytes += bytes.size();
    buffer_.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    std::vector<GnssFrame> out;
    while (available() > 0 && step(out, false) != Step::NeedMore) {
    }
    // Compact once the consumed prefix dominates, so memory stays bounded by the largest frame.
    if (head_ > 4096 && head_ * 2 > buffer_.size()) {
        buffer_.erase(0, head_);
        head_ = 0;
    }
    return out;
}

std::vector<GnssFrame> GnssStreamSplitter::finish()
{
    std::vector<GnssFrame> out;
    while (available() > 0)
        step(out, true);
    buffer_.clear();
    head_ = 0;
    return out;
}

void GnssStreamSplitter::skip(std::size_t n, bool garbage)
{
    if (garbage)
        stats_.garbage_bytes += n;
    for (std::size_t i = 0; i < n; ++i)
        atLineStart_ = at(i) == '\n' || at(i) == '\r';
    head_ += n;
    headOffset_ += n;
}

void GnssStreamSplitter::pushFrame(std::vector<GnssFrame>& out, FrameKind kind, std::size_t length, std::size_t consumed)
{
    GnssFrame f;
    f.kind = kind;
    f.bytes = buffer_.substr(head_, length);
    f.offset = headOffset_;
    out.push_back(std::move(f));
    if (kind != FrameKind::Comment)
        ++stats_.frames;
    skip(consumed, false);
    atLineStart_ = kind == FrameKind::Nmea || kind == FrameKind::Comment;
}

GnssStreamSplitter::Step GnssStreamSplitter::step(std::vector<GnssFrame>& out, bool atEnd)
{
    const std::uint8_t c = at(0);
    Step s = Step::Skipped;
    if (c == '#' && atLineStart_)
        s = tryComment(out, atEnd);
    else if (c == '$')
        s = tryNmea(out, atEnd);
    else if (c == kUbxSync1)
        s = tryUbx(out, atEnd);
    else if (c == kRtcm3Preamble)
        s = tryRtcm3(out, atEnd);
    else {
        skip(1, c != '\r' && c != '\n');
        return Step::Skipped;
    }
    if (s == Step::NeedMore && atEnd) {
        skip(1, true); // an incomplete frame at the end of the stream
        return Step::Skipped;
    }
    return s;
}

GnssStreamSplitter::Step GnssStreamSplitter::tryComment(std::vector<GnssFrame>& out, bool atEnd)
{
    std::size_t i = 1;
    for (; i < available(); ++i) {
        const std::uint8_t b = at(i);
        if (b == '\n')
            break;
        if (!isText(b) && b != '\r') {
            skip(1, true); // binary after a line end that happens to be '#': not a comment
            return Step::Skipped;
        }
    }
    if (i == available() && !atEnd)
        return Step::NeedMore;
    std::size_t len = i;
    while (len > 0 && buffer_[head_ + len - 1] == '\r')
        --len;
    pushFrame(out, FrameKind::Comment, len, i < available() ? i + 1 : i);
    return Step::Emitted;
}

GnssStreamSplitter::Step GnssStreamSplitter::tryNmea(std::vector<GnssFrame>& out, bool atEnd)
{
    const std::size_t limit = std::min(available(), kMaxNmeaLength + 2);
    std::size_t end = 0;
    for (std::size_t i = 1; i < limit; ++i) {
        const std::uint8_t b = at(i);
        if (b == '\r' || b == '\n') {
            end = i;
            break;
        }
        if (!isText(b) || b == '$') {
            skip(1, true); // a '$' inside binary data, or a sentence cut by the next one
            return Step::Skipped;
        }
    }
    if (end == 0) {
        if (available() < kMaxNmeaLength + 2 && !atEnd)
            return Step::NeedMore;
        if (atEnd && available() < kMaxNmeaLength + 2)
            end = available(); // last sentence without a line end
        else {
            skip(1, true);
            return Step::Skipped;
        }
    }
    const std::string_view line(buffer_.data() + head_, end);
    if (!parseNmea(line).sentence) {
        ++stats_.nmea_errors;
        skip(end, true);
        return Step::Skipped;
    }
    pushFrame(out, FrameKind::Nmea, end, end);
    return Step::Emitted;
}

GnssStreamSplitter::Step GnssStreamSplitter::tryUbx(std::vector<GnssFrame>& out, bool /*atEnd*/)
{
    if (available() < 2)
        return Step::NeedMore;
    if (at(1) != kUbxSync2) {
        skip(1, true);
        return Step::Skipped;
    }
    if (available() < 6)
        return Step::NeedMore;
    const std::size_t len = at(4) | static_cast<std::size_t>(at(5)) << 8;
    if (len > kMaxUbxPayload) {
        skip(1, true);
        return Step::Skipped;
    }
    const std::size_t total = len + 8;
    if (available() < total)
        return Step::NeedMore;
    const auto* p = reinterpret_cast<const std::uint8_t*>(buffer_.data() + head_);
    const auto [a, b] = ubxChecksum({p + 2, len + 4});
    if (a != p[total - 2] || b != p[total - 1]) {
        ++stats_.ubx_errors;
        skip(1, true);
        return Step::Skipped;
    }
    pushFrame(out, FrameKind::Ubx, total, total);
    return Step::Emitted;
}

GnssStreamSplitter::Step GnssStreamSplitter::tryRtcm3(std::vector<GnssFrame>& out, bool /*atEnd*/)
{
    if (available() < 3)
        return Step::NeedMore;
    if ((at(1) & 0xFC) != 0) { // the 6 reserved bits must be zero
        skip(1, true);
        return Step::Skipped;
    }
    const std::size_t len = (static_cast<std::size_t>(at(1)) & 0x03) << 8 | at(2);
    const std::size_t total = len + 6;
    if (available() < total)
        return Step::NeedMore;
    const auto* p = reinterpret_cast<const std::uint8_t*>(buffer_.data() + head_);
    const std::uint32_t crc = crc24q({p, len + 3});
    const std::uint32_t want = static_cast<std::uint32_t>(p[total - 3]) << 16 |
        static_cast<std::uint32_t>(p[total - 2]) << 8 | p[total - 1];
    if (crc != want) { // an empty frame with a good CRC is a caster keep-alive: accepted
        ++stats_.rtcm3_crc_errors;
        skip(1, true);
        return Step::Skipped;
    }
    pushFrame(out, FrameKind::Rtcm3, total, total);
    return Step::Emitted;
}

} // namespace parkbot::gnss
