#pragma once
// u-blox UBX binary messages: frame checksum and the NAV messages Parkbot uses (no Qt).
// Frame: 0xB5 0x62 class id length(u16 LE) payload ck_a ck_b (8-bit Fletcher over class..payload).

#include "parkbot/comms/gnss/fix_class.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace parkbot::gnss {

inline constexpr std::uint8_t kUbxSync1 = 0xB5, kUbxSync2 = 0x62;
inline constexpr std::uint8_t kUbxClassNav = 0x01;
inline constexpr std::uint8_t kUbxNavPvt = 0x07, kUbxNavHpposllh = 0x14, kUbxNavRelposned = 0x3C;

/// Fletcher checksum (ck_a, ck_b) over bytes (class, id, length, payload).
std::pair<std::uint8_t, std::uint8_t> ubxChecksum(std::span<const std::uint8_t> bytes);
/// Builds a complete frame (used by tests and the simulator).
std::string ubxFrame(std::uint8_t cls, std::uint8_t id, std::span<const std::uint8_t> payload);

struct UbxNavPvt {
    std::uint32_t itow_ms = 0; ///< GPS time of week
    int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
    std::int32_t nano = 0;      ///< fraction of second, -1e9..1e9
    bool valid_date = false, valid_time = false;
    int fix_type = 0;           ///< 0 none, 1 DR only, 2 2D, 3 3D, 4 GNSS+DR, 5 time only
    bool gnss_fix_ok = false;   ///< flags bit 0
    bool diff_soln = false;     ///< differential corrections applied
    int carr_soln = 0;          ///< 0 none, 1 RTK float, 2 RTK fixed
    int satellites = 0;
    double lat_deg = 0, lon_deg = 0;
    double height_ellipsoid_m = 0, height_msl_m = 0;
    double hacc_m = 0, vacc_m = 0;
    double vel_n_mps = 0, vel_e_mps = 0, vel_d_mps = 0; ///< NED
    double ground_speed_mps = 0;
    double head_mot_deg = 0; ///< heading of motion, clockwise from north
    double sacc_mps = 0, head_acc_deg = 0;
    double pdop = 0;
};

struct UbxNavHpposllh {
    std::uint32_t itow_ms = 0;
    bool invalid = false;                ///< flags bit 0: invalidLlh
    double lat_deg = 0, lon_deg = 0;     ///< with the high-precision parts (1e-9 deg)
    double height_ellipsoid_m = 0, height_msl_m = 0;
    double hacc_m = 0, vacc_m = 0;
};

struct UbxNavRelposned {
    std::uint32_t itow_ms = 0;
    int ref_station_id = 0;
    double n_m = 0, e_m = 0, d_m = 0;    ///< rover relative to the base, NED
    double length_m = 0, heading_deg = 0;
    double acc_n_m = 0, acc_e_m = 0, acc_d_m = 0;
    bool gnss_fix_ok = false, diff_soln = false, rel_pos_valid = false;
    int carr_soln = 0;                   ///< 0 none, 1 float, 2 fixed
};

/// Decoders of a payload (without sync, header and checksum). nullopt + error when the length is wrong.
std::optional<UbxNavPvt> decodeNavPvt(std::span<const std::uint8_t> payload, std::string* error = nullptr);
std::optional<UbxNavHpposllh> decodeNavHpposllh(std::span<const std::uint8_t> payload, std::string* error = nullptr);
std::optional<UbxNavRelposned> decodeNavRelposned(std::span<const std::uint8_t> payload, std::string* error = nullptr);

/// Fix class of a NAV-PVT solution: carrSoln, then diffSoln, then fixType (gnssFixOK required).
FixClass fixClassOf(const UbxNavPvt& pvt);

} // namespace parkbot::gnss
