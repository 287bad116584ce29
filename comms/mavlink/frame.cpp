#include "parkbot/comms/mavlink/frame.hpp"

#include "parkbot/comms/mavlink/crc.hpp"
#include "parkbot/core/error.hpp"

#include <string>

namespace parkbot::comms::mavlink {
namespace {

std::vector<std::uint8_t> headerBytes(const Frame& f)
{
    const auto len = static_cast<std::uint8_t>(f.payload.size());
    if (f.version == 1)
        return {kStxV1, len, f.seq, f.sysid, f.compid, static_cast<std::uint8_t>(f.msgid & 0xFF)};
    return {kStxV2,
            len,
            f.incompatFlags,
            f.compatFlags,
            f.seq,
            f.sysid,
            f.compid,
            static_cast<std::uint8_t>(f.msgid & 0xFF),
            static_cast<std::uint8_t>((f.msgid >> 8) & 0xFF),
            static_cast<std::uint8_t>((f.msgid >> 16) & 0xFF)};
}

} // namespace

std::uint64_t Frame::signatureTimestamp() const
{
    std::uint64_t t = 0;
    for (int i = 6; i >= 1; --i)
        t = (t << 8) | signature[static_cast<std::size_t>(i)];
    return t;
}

std::uint16_t computeChecksum(const Frame& frame, std::uint8_t crcExtra)
{
    const std::vector<std::uint8_t> header = headerBytes(frame);
    std::uint16_t crc = crcCalculate(header.data() + 1, header.size() - 1);
    crc = crcCalculate(frame.payload.data(), frame.payload.size(), crc);
    return crcAccumulate(crcExtra, crc);
}

std::vector<std::uint8_t> serialize(const Frame& frame)
{
    // The length is one byte on the wire: a longer payload cannot be framed.
    if (frame.payload.size() > 255)
        throw Error("mavlink frame of message " + std::to_string(frame.msgid) + ": payload of "
                    + std::to_string(frame.payload.size()) + " bytes, at most 255 fit in a frame");
    if (frame.version == 1 && frame.msgid > 255)
        throw Error("mavlink frame of message " + std::to_string(frame.msgid) + ": MAVLink 1 carries ids 0..255 only");
    std::vector<std::uint8_t> out = headerBytes(frame);
    out.insert(out.end(), frame.payload.begin(), frame.payload.end());
    out.push_back(static_cast<std::uint8_t>(frame.checksum & 0xFF));
    out.push_back(static_cast<std::uint8_t>(frame.checksum >> 8));
    if (frame.isSigned())
        out.insert(out.end(), frame.signature.begin(), frame.signature.end());
    return out;
}

std::size_t truncatedLength(const std::vector<std::uint8_t>& payload)
{
    std::size_t n = payload.size();
    while (n > 1 && payload[n - 1] == 0)
        --n;
    return n;
}

Frame makeFrame(Sender& sender, std::uint32_t msgid, std::uint8_t crcExtra, std::vector<std::uint8_t> payload,
                std::size_t baseLength, int version)
{
    Frame f;
    f.version = version == 1 ? 1 : 2;
    f.seq = sender.seq++;
    f.sysid = sender.sysid;
    f.compid = sender.compid;
    f.msgid = msgid;
    if (f.version == 1)
        payload.resize(baseLength < payload.size() ? baseLength : payload.size());
    else
        payload.resize(truncatedLength(payload));
    f.payload = std::move(payload);
    f.checksum = computeChecksum(f, crcExtra);
    return f;
}

} // namespace parkbot::comms::mavlink
