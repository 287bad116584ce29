#pragma once
// Data-carrying messages from common.xml: DATA_TRANSMISSION_HANDSHAKE and ENCAPSULATED_DATA
// (image transfer), GPS_RTCM_DATA (RTCM relay).
// Fields in wire order; names, types, units and CRC_EXTRA as in the XML (tests/mavlink
// checks every layout and CRC_EXTRA against node-mavlink's definitions). Pure C++.

#include "parkbot/comms/mavlink/message_info.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace parkbot::comms::mavlink::msg {

/// DATA_TRANSMISSION_HANDSHAKE (#130)
struct DataTransmissionHandshake {
    static constexpr std::uint32_t kId = 130;
    static constexpr const char* kName = "DATA_TRANSMISSION_HANDSHAKE";
    static constexpr std::uint8_t kCrcExtra = 29;

    std::uint32_t size = 0; ///< bytes
    std::uint16_t width = 0;
    std::uint16_t height = 0;
    std::uint16_t packets = 0;
    std::uint8_t type = 0;
    std::uint8_t payload = 0; ///< bytes
    std::uint8_t jpg_quality = 0; ///< %

    template <class V> void visit(V& v)
    {
        v("size", size);
        v("width", width);
        v("height", height);
        v("packets", packets);
        v("type", type);
        v("payload", payload);
        v("jpg_quality", jpg_quality);
    }
};

/// ENCAPSULATED_DATA (#131)
struct EncapsulatedData {
    static constexpr std::uint32_t kId = 131;
    static constexpr const char* kName = "ENCAPSULATED_DATA";
    static constexpr std::uint8_t kCrcExtra = 223;

    std::uint16_t seqnr = 0;
    std::array<std::uint8_t, 253> data{};

    template <class V> void visit(V& v)
    {
        v("seqnr", seqnr);
        v("data", data);
    }
};

/// GPS_RTCM_DATA (#233)
struct GpsRtcmData {
    static constexpr std::uint32_t kId = 233;
    static constexpr const char* kName = "GPS_RTCM_DATA";
    static constexpr std::uint8_t kCrcExtra = 35;

    std::uint8_t flags = 0;
    std::uint8_t len = 0; ///< bytes
    std::array<std::uint8_t, 180> data{};

    template <class V> void visit(V& v)
    {
        v("flags", flags);
        v("len", len);
        v("data", data);
    }
};

} // namespace parkbot::comms::mavlink::msg
