#include "parkbot/comms/gnss/rtcm3.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::gnss {

std::uint32_t crc24q(std::span<const std::uint8_t> bytes)
{
    std::uint32_t crc = 0;
    for (std::uint8_t b : bytes) {
        crc ^= static_cast<std::uint32_t>(b) << 16;
        for (int i = 0; i < 8; ++i) {
            crc <<= 1;
            if (crc & 0x1000000)
                crc ^= 0x1864CFB;
        }
    }
    return crc & 0xFFFFFF;
}

std::string rtcm3Frame(std::span<const std::uint8_t> payload)
{
    if (payload.size() > kRtcm3MaxPayload)
        throw Error("RTCM3 frame: payload of " + std::to_string(payload.size()) + " bytes exceeds 1023");
    std::string f;
    f.push_back(static_cast<char>(kRtcm3Preamble));
    f.push_back(static_cast<char>(payload.size() >> 8 & 0x03));
    f.push_back(static_cast<char>(payload.size() & 0xff));
    f.append(reinterpret_cast<const char*>(payload.data()), payload.size());
    const std::uint32_t crc = crc24q({reinterpret_cast<const std::uint8_t*>(f.data()), f.size()});
    f.push_back(static_cast<char>(crc >> 16 & 0xff));
    f.push_back(static_cast<char>(crc >> 8 & 0xff));
    f.push_back(static_cast<char>(crc & 0xff));
    return f;
}

std::uint64_t rtcmBits(std::span<const std::uint8_t> data, std::size_t pos, unsigned bits)
{
    std::uint64_t v = 0;
    for (unsigned i = 0; i < bits; ++i) {
        const std::size_t bit = pos + i;
        const std::size_t byte = bit / 8;
        const unsigned b = byte < data.size() ? (data[byte] >> (7 - bit % 8)) & 1u : 0u;
        v = v << 1 | b;
    }
    return v;
}

std::int64_t rtcmSignedBits(std::span<const std::uint8_t> data, std::size_t pos, unsigned bits)
{
    const std::uint64_t u = rtcmBits(data, pos, bits);
    if (bits == 0 || bits >= 64)
        return static_cast<std::int64_t>(u);
    const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
    return static_cast<std::int64_t>(u ^ sign) - static_cast<std::int64_t>(sign);
}

std::optional<int> rtcm3MessageType(std::span<const std::uint8_t> payload)
{
    if (payload.size() < 2)
        return std::nullopt;
    return static_cast<int>(rtcmBits(payload, 0, 12));
}

std::optional<int> rtcm3StationId(std::span<const std::uint8_t> payload)
{
    const auto type = rtcm3MessageType(payload);
    if (!type || payload.size() < 3)
        return std::nullopt;
    const int t = *type;
    const bool hasStation = (t >= 1001 && t <= 1018) || (t >= 1021 && t <= 1027) || (t >= 1029 && t <= 1039) ||
        (t >= 1057 && t <= 1068) || (t >= 1070 && t <= 1137) || t == 1230;
    if (!hasStation)
        return std::nullopt;
    return static_cast<int>(rtcmBits(payload, 12, 12));
}

std::optional<RtcmStationPosition> decodeStationPosition(std::span<const std::uint8_t> payload, std::string* error)
{
    const auto type = rtcm3MessageType(payload);
    if (!type || (*type != 1005 && *type != 1006)) {
        if (error)
            *error = "RTCM3 station position: not a 1005/1006 message";
        return std::nullopt;
    }
    const std::size_t want = *type == 1005 ? 19 : 21;
    if (payload.size() < want) {
        if (error)
            *error = "RTCM3 " + std::to_string(*type) + ": payload of " + std::to_string(payload.size()) +
                " bytes, expected " + std::to_string(want);
        return std::nullopt;
    }
    RtcmStationPosition p;
    p.message_type = *type;
    p.station_id = static_cast<int>(rtcmBits(payload, 12, 12));
    // DF021 ITRF year (6), DF022-024 GPS/GLO/GAL indicators, DF141 reference station indicator.
    p.gps = rtcmBits(payload, 30, 1);
    p.glonass = rtcmBits(payload, 31, 1);
    p.galileo = rtcmBits(payload, 32, 1);
    // DF025 X (38 bits signed, 0.1 mm), DF142 + reserved (2), DF026 Y (38), DF364 (2), DF027 Z (38).
    p.ecef_x_m = static_cast<double>(rtcmSignedBits(payload, 34, 38)) * 1e-4;
    p.ecef_y_m = static_cast<double>(rtcmSignedBits(payload, 74, 38)) * 1e-4;
    p.ecef_z_m = static_cast<double>(rtcmSignedBits(payload, 114, 38)) * 1e-4;
    if (*type == 1006)
        p.antenna_height_m = static_cast<double>(rtcmBits(payload, 152, 16)) * 1e-4;
    return p;
}

namespace {
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2 - kF);
constexpr double kPi = 3.14159265358979323846;
} // namespace

Geodetic ecefToGeodetic(double x, double y, double z)
{
    Geodetic g;
    const double p = std::hypot(x, y);
    g.lon_deg = std::atan2(y, x) * 180.0 / kPi;
    // Fixed-point iteration on latitude; converges to < 1e-12 rad in a few steps for terrestrial points.
    double lat = std::atan2(z, p * (1 - kE2));
    double h = 0;
    for (int i = 0; i < 10; ++i) {
        const double s = std::sin(lat);
        const double n = kA / std::sqrt(1 - kE2 * s * s);
        h = p / std::max(std::cos(lat), 1e-12) - n;
        lat = std::atan2(z, p * (1 - kE2 * n / (n + h)));
    }
    g.lat_deg = lat * 180.0 / kPi;
    g.height_m = h;
    return g;
}

void geodeticToEcef(const Geodetic& g, double* x, double* y, double* z)
{
    const double lat = g.lat_deg * kPi / 180.0, lon = g.lon_deg * kPi / 180.0;
    const double s = std::sin(lat);
    const double n = kA / std::sqrt(1 - kE2 * s * s);
    *x = (n + g.height_m) * std::cos(lat) * std::cos(lon);
    *y = (n + g.height_m) * std::cos(lat) * std::sin(lon);
    *z = (n * (1 - kE2) + g.height_m) * s;
}

} // namespace parkbot::gnss
