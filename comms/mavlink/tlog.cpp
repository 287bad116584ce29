#include "parkbot/comms/mavlink/tlog.hpp"

#include "parkbot/core/error.hpp"

#include <iterator>

namespace parkbot::comms::mavlink {

TlogWriter::TlogWriter(const std::string& path) : path_(path), out_(path, std::ios::binary | std::ios::trunc)
{
    if (!out_)
        throw Error("tlog '" + path + "': cannot be created");
}

void TlogWriter::write(std::uint64_t unixTime_us, const std::vector<std::uint8_t>& frameBytes)
{
    char ts[8];
    for (int i = 0; i < 8; ++i)
        ts[i] = static_cast<char>((unixTime_us >> (8 * (7 - i))) & 0xFF);
    out_.write(ts, 8);
    out_.write(reinterpret_cast<const char*>(frameBytes.data()), static_cast<std::streamsize>(frameBytes.size()));
    if (!out_)
        throw Error("tlog '" + path_ + "': write failed");
}

void TlogWriter::flush()
{
    out_.flush();
}

TlogContents parseTlog(const std::vector<std::uint8_t>& bytes)
{
    TlogContents c;
    std::size_t pos = 0;
    const std::size_t n = bytes.size();
    while (pos + 8 < n) {
        FrameAt r = frameAt(bytes.data() + pos + 8, n - pos - 8);
        if (r.status == FrameStatus::Unknown && !plausibleUnknownFrame(bytes.data() + pos + 8, n - pos - 8, r.length, 8))
            r.status = FrameStatus::NotAFrame;
        if (r.status == FrameStatus::Ok || r.status == FrameStatus::Unknown) {
            TlogRecord rec;
            for (int i = 0; i < 8; ++i)
                rec.unixTime_us = (rec.unixTime_us << 8) | bytes[pos + static_cast<std::size_t>(i)];
            rec.parsed.frame = r.frame;
            rec.parsed.known = r.status == FrameStatus::Ok;
            ++c.stats.frames;
            ++c.stats.byId[r.frame.msgid];
            if (r.frame.version == 1)
                ++c.stats.framesV1;
            if (r.frame.isSigned())
                ++c.stats.signedFrames;
            if (!rec.parsed.known)
                ++c.stats.unknownIds;
            c.records.push_back(std::move(rec));
            pos += 8 + r.length;
            continue;
        }
        if (r.status == FrameStatus::NeedMore)
            break; // truncated last record
        if (r.status == FrameStatus::CrcError)
            ++c.stats.crcErrors;
        ++c.stats.bytesDiscarded;
        ++pos;
    }
    c.stats.bytesDiscarded += n - pos;
    return c;
}

TlogContents readTlog(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error("tlog '" + path + "': cannot be read");
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    return parseTlog(bytes);
}

} // namespace parkbot::comms::mavlink
