#pragma once
// CRC-16/MCRF4XX (the "X.25" checksum MAVLink uses): poly 0x1021 reflected, init 0xFFFF,
// no final xor. Pure C++.

#include <cstddef>
#include <cstdint>

namespace parkbot::comms::mavlink {

inline constexpr std::uint16_t kCrcInit = 0xFFFF;

/// Accumulates one byte into crc.
constexpr std::uint16_t crcAccumulate(std::uint8_t byte, std::uint16_t crc)
{
    std::uint8_t tmp = static_cast<std::uint8_t>(byte ^ static_cast<std::uint8_t>(crc & 0xFF));
    tmp = static_cast<std::uint8_t>(tmp ^ static_cast<std::uint8_t>(tmp << 4));
    return static_cast<std::uint16_t>((crc >> 8) ^ (static_cast<std::uint16_t>(tmp) << 8)
                                      ^ (static_cast<std::uint16_t>(tmp) << 3) ^ (tmp >> 4));
}

/// CRC of n bytes, continuing from crc.
std::uint16_t crcCalculate(const std::uint8_t* data, std::size_t n, std::uint16_t crc = kCrcInit);

} // namespace parkbot::comms::mavlink
