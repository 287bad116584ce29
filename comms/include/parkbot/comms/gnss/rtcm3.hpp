#pragma once
// RTCM 3 framing and the few fields Parkbot reads (no Qt).
// Frame: 0xD3, 6 reserved bits + 10-bit length, payload (length bytes), CRC-24Q over all before it.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>

namespace parkbot::gnss {

inline constexpr std::uint8_t kRtcm3Preamble = 0xD3;
inline constexpr std::size_t kRtcm3MaxPayload = 1023;

/// CRC-24Q (Qualcomm, polynomial 0x1864CFB, initial value 0) as RTCM 3 uses it.
std::uint32_t crc24q(std::span<const std::uint8_t> bytes);
/// Builds a frame around a payload (tests, simulator). Payload longer than 1023 bytes throws parkbot::Error.
std::string rtcm3Frame(std::span<const std::uint8_t> payload);

/// Unsigned field of `bits` bits starting at bit `pos` (MSB first) of data; 0 beyond the end.
std::uint64_t rtcmBits(std::span<const std::uint8_t> data, std::size_t pos, unsigned bits);
/// Signed (two's complement) field.
std::int64_t rtcmSignedBits(std::span<const std::uint8_t> data, std::size_t pos, unsigned bits);

/// Message number (first 12 bits of the payload); nullopt for an empty payload.
std::optional<int> rtcm3MessageType(std::span<const std::uint8_t> payload);
/// Reference station id (12 bits after the type) for the messages that carry it at that place
/// (1001-1013, 1019/1020 do not: nullopt for ephemerides and unknown layouts).
std::optional<int> rtcm3StationId(std::span<const std::uint8_t> payload);

/// Message 1005 / 1006: antenna reference point of the base station, ECEF (m).
struct RtcmStationPosition {
    int message_type = 0;
    int station_id = 0;
    double ecef_x_m = 0, ecef_y_m = 0, ecef_z_m = 0;
    double antenna_height_m = 0; ///< 1006 only
    bool gps = false, glonass = false, galileo = false;
};
std::optional<RtcmStationPosition> decodeStationPosition(std::span<const std::uint8_t> payload,
                                                         std::string* error = nullptr);

/// WGS84 ECEF -> geodetic (lat_deg, lon_deg, height_m); and back.
struct Geodetic {
    double lat_deg = 0, lon_deg = 0, height_m = 0;
};
Geodetic ecefToGeodetic(double x_m, double y_m, double z_m);
void geodeticToEcef(const Geodetic& g, double* x_m, double* y_m, double* z_m);

/// Message counts of a whole stream (what `parkbot rtcm stats` prints).
struct Rtcm3Counts {
    std::map<int, std::uint64_t> messages; ///< type -> count of CRC-clean frames
    std::uint64_t crc_errors = 0;          ///< frames whose CRC-24Q failed
    std::uint64_t bytes = 0;               ///< all bytes seen, framed or not
    std::uint64_t frame_bytes = 0;         ///< bytes inside CRC-clean frames
};

} // namespace parkbot::gnss
