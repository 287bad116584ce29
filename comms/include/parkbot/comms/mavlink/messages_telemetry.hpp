#pragma once
// Telemetry messages from common.xml: GPS_RAW_INT, ATTITUDE, LOCAL_POSITION_NED,
// GLOBAL_POSITION_INT, NAV_CONTROLLER_OUTPUT.
// Fields in wire order; names, types, units and CRC_EXTRA as in the XML (tests/mavlink
// checks every layout and CRC_EXTRA against node-mavlink's definitions). Pure C++.

#include "parkbot/comms/mavlink/message_info.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace parkbot::comms::mavlink::msg {

/// GPS_RAW_INT (#24)
struct GpsRawInt {
    static constexpr std::uint32_t kId = 24;
    static constexpr const char* kName = "GPS_RAW_INT";
    static constexpr std::uint8_t kCrcExtra = 24;

    std::uint64_t time_usec = 0; ///< us
    std::int32_t lat = 0; ///< degE7
    std::int32_t lon = 0; ///< degE7
    std::int32_t alt = 0; ///< mm
    std::uint16_t eph = 0;
    std::uint16_t epv = 0;
    std::uint16_t vel = 0; ///< cm/s
    std::uint16_t cog = 0; ///< cdeg
    std::uint8_t fix_type = 0;
    std::uint8_t satellites_visible = 0;
    std::int32_t alt_ellipsoid = 0; ///< mm
    std::uint32_t h_acc = 0; ///< mm
    std::uint32_t v_acc = 0; ///< mm
    std::uint32_t vel_acc = 0; ///< mm/s
    std::uint32_t hdg_acc = 0; ///< degE5
    std::uint16_t yaw = 0; ///< cdeg

    template <class V> void visit(V& v)
    {
        v("time_usec", time_usec);
        v("lat", lat);
        v("lon", lon);
        v("alt", alt);
        v("eph", eph);
        v("epv", epv);
        v("vel", vel);
        v("cog", cog);
        v("fix_type", fix_type);
        v("satellites_visible", satellites_visible);
        v.extensions();
        v("alt_ellipsoid", alt_ellipsoid);
        v("h_acc", h_acc);
        v("v_acc", v_acc);
        v("vel_acc", vel_acc);
        v("hdg_acc", hdg_acc);
        v("yaw", yaw);
    }
};

/// ATTITUDE (#30)
struct Attitude {
    static constexpr std::uint32_t kId = 30;
    static constexpr const char* kName = "ATTITUDE";
    static constexpr std::uint8_t kCrcExtra = 39;

    std::uint32_t time_boot_ms = 0; ///< ms
    float roll = 0; ///< rad
    float pitch = 0; ///< rad
    float yaw = 0; ///< rad
    float rollspeed = 0; ///< rad/s
    float pitchspeed = 0; ///< rad/s
    float yawspeed = 0; ///< rad/s

    template <class V> void visit(V& v)
    {
        v("time_boot_ms", time_boot_ms);
        v("roll", roll);
        v("pitch", pitch);
        v("yaw", yaw);
        v("rollspeed", rollspeed);
        v("pitchspeed", pitchspeed);
        v("yawspeed", yawspeed);
    }
};

/// LOCAL_POSITION_NED (#32)
struct LocalPositionNed {
    static constexpr std::uint32_t kId = 32;
    static constexpr const char* kName = "LOCAL_POSITION_NED";
    static constexpr std::uint8_t kCrcExtra = 185;

    std::uint32_t time_boot_ms = 0; ///< ms
    float x = 0; ///< m
    float y = 0; ///< m
    float z = 0; ///< m
    float vx = 0; ///< m/s
    float vy = 0; ///< m/s
    float vz = 0; ///< m/s

    template <class V> void visit(V& v)
    {
        v("time_boot_ms", time_boot_ms);
        v("x", x);
        v("y", y);
        v("z", z);
        v("vx", vx);
        v("vy", vy);
        v("vz", vz);
    }
};

/// GLOBAL_POSITION_INT (#33)
struct GlobalPositionInt {
    static constexpr std::uint32_t kId = 33;
    static constexpr const char* kName = "GLOBAL_POSITION_INT";
    static constexpr std::uint8_t kCrcExtra = 104;

    std::uint32_t time_boot_ms = 0; ///< ms
    std::int32_t lat = 0; ///< degE7
    std::int32_t lon = 0; ///< degE7
    std::int32_t alt = 0; ///< mm
    std::int32_t relative_alt = 0; ///< mm
    std::int16_t vx = 0; ///< cm/s
    std::int16_t vy = 0; ///< cm/s
    std::int16_t vz = 0; ///< cm/s
    std::uint16_t hdg = 0; ///< cdeg

    template <class V> void visit(V& v)
    {
        v("time_boot_ms", time_boot_ms);
        v("lat", lat);
        v("lon", lon);
        v("alt", alt);
        v("relative_alt", relative_alt);
        v("vx", vx);
        v("vy", vy);
        v("vz", vz);
        v("hdg", hdg);
    }
};

/// NAV_CONTROLLER_OUTPUT (#62)
struct NavControllerOutput {
    static constexpr std::uint32_t kId = 62;
    static constexpr const char* kName = "NAV_CONTROLLER_OUTPUT";
    static constexpr std::uint8_t kCrcExtra = 183;

    float nav_roll = 0; ///< deg
    float nav_pitch = 0; ///< deg
    float alt_error = 0; ///< m
    float aspd_error = 0; ///< m/s
    float xtrack_error = 0; ///< m
    std::int16_t nav_bearing = 0; ///< deg
    std::int16_t target_bearing = 0; ///< deg
    std::uint16_t wp_dist = 0; ///< m

    template <class V> void visit(V& v)
    {
        v("nav_roll", nav_roll);
        v("nav_pitch", nav_pitch);
        v("alt_error", alt_error);
        v("aspd_error", aspd_error);
        v("xtrack_error", xtrack_error);
        v("nav_bearing", nav_bearing);
        v("target_bearing", target_bearing);
        v("wp_dist", wp_dist);
    }
};

} // namespace parkbot::comms::mavlink::msg
