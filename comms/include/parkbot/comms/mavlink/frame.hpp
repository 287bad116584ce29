#pragma once
// One MAVLink frame (v1 or v2) and its serialisation: header, payload as on the wire
// (MAVLink 2 truncates trailing zero bytes), CRC-16/MCRF4XX seeded with CRC_EXTRA, and the
// optional 13-byte signature (link id, 48-bit timestamp, 6 bytes of SHA-256). Pure C++.

#include "parkbot/comms/mavlink/message_info.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace parkbot::comms::mavlink {

inline constexpr std::uint8_t kStxV1 = 0xFE;
inline constexpr std::uint8_t kStxV2 = 0xFD;
inline constexpr std::uint8_t kIncompatSigned = 0x01;
inline constexpr std::size_t kHeaderLengthV1 = 6; ///< STX .. msgid
inline constexpr std::size_t kHeaderLengthV2 = 10;
inline constexpr std::size_t kSignatureLength = 13;
inline constexpr std::size_t kMaxFrameLength = kHeaderLengthV2 + 255 + 2 + kSignatureLength;

struct Frame {
    std::uint8_t version = 2; ///< 1 or 2
    std::uint8_t incompatFlags = 0;
    std::uint8_t compatFlags = 0;
    std::uint8_t seq = 0;
    std::uint8_t sysid = 0;
    std::uint8_t compid = 0;
    std::uint32_t msgid = 0;          ///< 24 bits (v1: 8 bits)
    std::vector<std::uint8_t> payload; ///< as on the wire
    std::uint16_t checksum = 0;
    std::array<std::uint8_t, kSignatureLength> signature{}; ///< valid when isSigned()

    bool isSigned() const { return version == 2 && (incompatFlags & kIncompatSigned); }
    std::uint8_t signatureLinkId() const { return signature[0]; }
    /// 48-bit signature timestamp in units of 10 us since 2015-01-01 00:00 UTC.
    std::uint64_t signatureTimestamp() const;
};

/// The frame's bytes: header, payload, checksum, signature if signed. Throws parkbot::Error
/// for a frame that cannot exist on the wire (payload over 255 bytes, MAVLink 1 id over 255).
std::vector<std::uint8_t> serialize(const Frame& frame);
/// Checksum over header (without STX) and payload, then CRC_EXTRA.
std::uint16_t computeChecksum(const Frame& frame, std::uint8_t crcExtra);

/// Length of the payload a MAVLink 2 sender puts on the wire: trailing zeros removed,
/// at least one byte (MAVLink 2 keeps the first byte of an all-zero payload).
std::size_t truncatedLength(const std::vector<std::uint8_t>& payload);

/// Who sends: system id, component id; seq comes from the sender's counter.
struct Sender {
    std::uint8_t sysid = 1;
    std::uint8_t compid = 1;
    std::uint8_t seq = 0; ///< next sequence number (incremented by encode)
};

/// Builds an unsigned frame from an untruncated payload (truncated for v2; v1 carries the
/// first baseLength bytes, i.e. no extensions).
Frame makeFrame(Sender& sender, std::uint32_t msgid, std::uint8_t crcExtra, std::vector<std::uint8_t> payload,
                std::size_t baseLength, int version = 2);

template <class M> Frame encode(const M& message, Sender& sender, int version = 2)
{
    return makeFrame(sender, M::kId, M::kCrcExtra, packPayload(message), messageInfo<M>().baseLength, version);
}

/// The message if frame carries M (by id), else nullopt.
template <class M> std::optional<M> decode(const Frame& frame)
{
    if (frame.msgid != M::kId)
        return std::nullopt;
    return unpackPayload<M>(frame.payload.data(), frame.payload.size());
}

} // namespace parkbot::comms::mavlink
