// UBX NAV decoding; offsets follow the u-blox F9 interface description (little endian).
#include "parkbot/comms/gnss/ubx.hpp"

#include <cmath>
#include <cstring>

namespace parkbot::gnss {
namespace {

std::uint32_t u32(std::span<const std::uint8_t> p, std::size_t o)
{
    return static_cast<std::uint32_t>(p[o]) | static_cast<std::uint32_t>(p[o + 1]) << 8 |
        static_cast<std::uint32_t>(p[o + 2]) << 16 | static_cast<std::uint32_t>(p[o + 3]) << 24;
}
std::int32_t i32(std::span<const std::uint8_t> p, std::size_t o)
{
    return static_cast<std::int32_t>(u32(p, o));
}
std::uint16_t u16(std::span<const std::uint8_t> p, std::size_t o)
{
    return static_cast<std::uint16_t>(p[o] | p[o + 1] << 8);
}
std::int8_t i8(std::span<const std::uint8_t> p, std::size_t o)
{
    return static_cast<std::int8_t>(p[o]);
}

bool checkLength(std::span<const std::uint8_t> p, std::size_t want, const char* name, std::string* error, bool atLeast)
{
    if (atLeast ? p.size() >= want : p.size() == want)
        return true;
    if (error)
        *error = std::string(name) + ": payload of " + std::to_string(p.size()) + " bytes, expected " +
            (atLeast ? "at least " : "") + std::to_string(want);
    return false;
}

/// A position a receiver can report: a checksum does not make 200 deg of latitude true.
bool checkPosition(double lat_deg, double lon_deg, const char* name, std::string* error)
{
    if (std::abs(lat_deg) <= 90.0 && std::abs(lon_deg) <= 180.0)
        return true;
    if (error)
        *error = std::string(name) + ": latitude " + std::to_string(lat_deg) + ", longitude " + std::to_string(lon_deg)
                 + " deg: outside the earth's range";
    return false;
}

} // namespace

std::pair<std::uint8_t, std::uint8_t> ubxChecksum(std::span<const std::uint8_t> bytes)
{
    std::uint8_t a = 0, b = 0;
    for (std::uint8_t c : bytes) {
        a = static_cast<std::uint8_t>(a + c);
        b = static_cast<std::uint8_t>(b + a);
    }
    return {a, b};
}

std::string ubxFrame(std::uint8_t cls, std::uint8_t id, std::span<const std::uint8_t> payload)
{
    std::string f;
    f.push_back(static_cast<char>(kUbxSync1));
    f.push_back(static_cast<char>(kUbxSync2));
    f.push_back(static_cast<char>(cls));
    f.push_back(static_cast<char>(id));
    f.push_back(static_cast<char>(payload.size() & 0xff));
    f.push_back(static_cast<char>(payload.size() >> 8 & 0xff));
    f.append(reinterpret_cast<const char*>(payload.data()), payload.size());
    const auto [a, b] = ubxChecksum({reinterpret_cast<const std::uint8_t*>(f.data()) + 2, f.size() - 2});
    f.push_back(static_cast<char>(a));
    f.push_back(static_cast<char>(b));
    return f;
}

std::optional<UbxNavPvt> decodeNavPvt(std::span<const std::uint8_t> p, std::string* error)
{
    if (!checkLength(p, 92, "UBX NAV-PVT", error, false))
        return std::nullopt;
    UbxNavPvt v;
    v.itow_ms = u32(p, 0);
    v.year = u16(p, 4);
    v.month = p[6];
    v.day = p[7];
    v.hour = p[8];
    v.minute = p[9];
    v.second = p[10];
    v.valid_date = p[11] & 0x01;
    v.valid_time = p[11] & 0x02;
    v.nano = i32(p, 16);
    v.fix_type = p[20];
    v.gnss_fix_ok = p[21] & 0x01;
    v.diff_soln = p[21] & 0x02;
    v.carr_soln = p[21] >> 6 & 0x03;
    v.satellites = p[23];
    v.lon_deg = i32(p, 24) * 1e-7;
    v.lat_deg = i32(p, 28) * 1e-7;
    v.height_ellipsoid_m = i32(p, 32) * 1e-3;
    v.height_msl_m = i32(p, 36) * 1e-3;
    v.hacc_m = u32(p, 40) * 1e-3;
    v.vacc_m = u32(p, 44) * 1e-3;
    v.vel_n_mps = i32(p, 48) * 1e-3;
    v.vel_e_mps = i32(p, 52) * 1e-3;
    v.vel_d_mps = i32(p, 56) * 1e-3;
    v.ground_speed_mps = i32(p, 60) * 1e-3;
    v.head_mot_deg = i32(p, 64) * 1e-5;
    v.sacc_mps = u32(p, 68) * 1e-3;
    v.head_acc_deg = u32(p, 72) * 1e-5;
    v.pdop = u16(p, 76) * 0.01;
    if (!checkPosition(v.lat_deg, v.lon_deg, "UBX NAV-PVT", error))
        return std::nullopt;
    return v;
}

std::optional<UbxNavHpposllh> decodeNavHpposllh(std::span<const std::uint8_t> p, std::string* error)
{
    if (!checkLength(p, 36, "UBX NAV-HPPOSLLH", error, false))
        return std::nullopt;
    UbxNavHpposllh v;
    v.invalid = p[3] & 0x01;
    v.itow_ms = u32(p, 4);
    // Integer parts in 1e-7 deg / mm, high-precision parts in 1e-9 deg / 0.1 mm.
    v.lon_deg = i32(p, 8) * 1e-7 + i8(p, 24) * 1e-9;
    v.lat_deg = i32(p, 12) * 1e-7 + i8(p, 25) * 1e-9;
    v.height_ellipsoid_m = i32(p, 16) * 1e-3 + i8(p, 26) * 1e-4;
    v.height_msl_m = i32(p, 20) * 1e-3 + i8(p, 27) * 1e-4;
    v.hacc_m = u32(p, 28) * 1e-4;
    v.vacc_m = u32(p, 32) * 1e-4;
    if (!checkPosition(v.lat_deg, v.lon_deg, "UBX NAV-HPPOSLLH", error))
        return std::nullopt;
    return v;
}

std::optional<UbxNavRelposned> decodeNavRelposned(std::span<const std::uint8_t> p, std::string* error)
{
    // Version 1 (F9, 64 bytes); version 0 (M8, 40 bytes) has another layout and is not used by Parkbot.
    if (!checkLength(p, 64, "UBX NAV-RELPOSNED", error, false))
        return std::nullopt;
    if (p[0] != 1) {
        if (error)
            *error = "UBX NAV-RELPOSNED: version " + std::to_string(p[0]) + ", only version 1 is supported";
        return std::nullopt;
    }
    UbxNavRelposned v;
    v.ref_station_id = u16(p, 2);
    v.itow_ms = u32(p, 4);
    v.n_m = i32(p, 8) * 1e-2 + i8(p, 32) * 1e-4;
    v.e_m = i32(p, 12) * 1e-2 + i8(p, 33) * 1e-4;
    v.d_m = i32(p, 16) * 1e-2 + i8(p, 34) * 1e-4;
    v.length_m = i32(p, 20) * 1e-2 + i8(p, 35) * 1e-4;
    v.heading_deg = i32(p, 24) * 1e-5;
    v.acc_n_m = u32(p, 36) * 1e-4;
    v.acc_e_m = u32(p, 40) * 1e-4;
    v.acc_d_m = u32(p, 44) * 1e-4;
    const std::uint32_t flags = u32(p, 60);
    v.gnss_fix_ok = flags & 0x01;
    v.diff_soln = flags & 0x02;
    v.rel_pos_valid = flags & 0x04;
    v.carr_soln = static_cast<int>(flags >> 3 & 0x03);
    return v;
}

FixClass fixClassOf(const UbxNavPvt& pvt)
{
    const bool positional = pvt.fix_type == 2 || pvt.fix_type == 3 || pvt.fix_type == 4;
    if (!pvt.gnss_fix_ok || !positional)
        return FixClass::None;
    if (pvt.carr_soln == 2)
        return FixClass::RtkFixed;
    if (pvt.carr_soln == 1)
        return FixClass::RtkFloat;
    return pvt.diff_soln ? FixClass::Dgps : FixClass::Single;
}

} // namespace parkbot::gnss
