#pragma once
// System, parameters and link messages from minimal.xml and common.xml: HEARTBEAT,
// SYS_STATUS, SYSTEM_TIME, PARAM_*, RADIO_STATUS, MESSAGE_INTERVAL, STATUSTEXT.
// Fields in wire order; names, types, units and CRC_EXTRA as in the XML (tests/mavlink
// checks every layout and CRC_EXTRA against node-mavlink's definitions). Pure C++.

#include "parkbot/comms/mavlink/message_info.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace parkbot::comms::mavlink::msg {

/// HEARTBEAT (#0)
struct Heartbeat {
    static constexpr std::uint32_t kId = 0;
    static constexpr const char* kName = "HEARTBEAT";
    static constexpr std::uint8_t kCrcExtra = 50;

    std::uint32_t custom_mode = 0;
    std::uint8_t type = 0;
    std::uint8_t autopilot = 0;
    std::uint8_t base_mode = 0;
    std::uint8_t system_status = 0;
    std::uint8_t mavlink_version = 0;

    template <class V> void visit(V& v)
    {
        v("custom_mode", custom_mode);
        v("type", type);
        v("autopilot", autopilot);
        v("base_mode", base_mode);
        v("system_status", system_status);
        v("mavlink_version", mavlink_version, FieldFlag::MavlinkVersion);
    }
};

/// SYS_STATUS (#1)
struct SysStatus {
    static constexpr std::uint32_t kId = 1;
    static constexpr const char* kName = "SYS_STATUS";
    static constexpr std::uint8_t kCrcExtra = 124;

    std::uint32_t onboard_control_sensors_present = 0;
    std::uint32_t onboard_control_sensors_enabled = 0;
    std::uint32_t onboard_control_sensors_health = 0;
    std::uint16_t load = 0; ///< d%
    std::uint16_t voltage_battery = 0; ///< mV
    std::int16_t current_battery = 0; ///< cA
    std::uint16_t drop_rate_comm = 0; ///< c%
    std::uint16_t errors_comm = 0;
    std::uint16_t errors_count1 = 0;
    std::uint16_t errors_count2 = 0;
    std::uint16_t errors_count3 = 0;
    std::uint16_t errors_count4 = 0;
    std::int8_t battery_remaining = 0; ///< %
    std::uint32_t onboard_control_sensors_present_extended = 0;
    std::uint32_t onboard_control_sensors_enabled_extended = 0;
    std::uint32_t onboard_control_sensors_health_extended = 0;

    template <class V> void visit(V& v)
    {
        v("onboard_control_sensors_present", onboard_control_sensors_present);
        v("onboard_control_sensors_enabled", onboard_control_sensors_enabled);
        v("onboard_control_sensors_health", onboard_control_sensors_health);
        v("load", load);
        v("voltage_battery", voltage_battery);
        v("current_battery", current_battery);
        v("drop_rate_comm", drop_rate_comm);
        v("errors_comm", errors_comm);
        v("errors_count1", errors_count1);
        v("errors_count2", errors_count2);
        v("errors_count3", errors_count3);
        v("errors_count4", errors_count4);
        v("battery_remaining", battery_remaining);
        v.extensions();
        v("onboard_control_sensors_present_extended", onboard_control_sensors_present_extended);
        v("onboard_control_sensors_enabled_extended", onboard_control_sensors_enabled_extended);
        v("onboard_control_sensors_health_extended", onboard_control_sensors_health_extended);
    }
};

/// SYSTEM_TIME (#2)
struct SystemTime {
    static constexpr std::uint32_t kId = 2;
    static constexpr const char* kName = "SYSTEM_TIME";
    static constexpr std::uint8_t kCrcExtra = 137;

    std::uint64_t time_unix_usec = 0; ///< us
    std::uint32_t time_boot_ms = 0; ///< ms

    template <class V> void visit(V& v)
    {
        v("time_unix_usec", time_unix_usec);
        v("time_boot_ms", time_boot_ms);
    }
};

/// PARAM_REQUEST_READ (#20)
struct ParamRequestRead {
    static constexpr std::uint32_t kId = 20;
    static constexpr const char* kName = "PARAM_REQUEST_READ";
    static constexpr std::uint8_t kCrcExtra = 214;

    std::int16_t param_index = 0;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::array<char, 16> param_id{};

    template <class V> void visit(V& v)
    {
        v("param_index", param_index);
        v("target_system", target_system);
        v("target_component", target_component);
        v("param_id", param_id);
    }
};

/// PARAM_REQUEST_LIST (#21)
struct ParamRequestList {
    static constexpr std::uint32_t kId = 21;
    static constexpr const char* kName = "PARAM_REQUEST_LIST";
    static constexpr std::uint8_t kCrcExtra = 159;

    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;

    template <class V> void visit(V& v)
    {
        v("target_system", target_system);
        v("target_component", target_component);
    }
};

/// PARAM_VALUE (#22)
struct ParamValue {
    static constexpr std::uint32_t kId = 22;
    static constexpr const char* kName = "PARAM_VALUE";
    static constexpr std::uint8_t kCrcExtra = 220;

    float param_value = 0;
    std::uint16_t param_count = 0;
    std::uint16_t param_index = 0;
    std::array<char, 16> param_id{};
    std::uint8_t param_type = 0;

    template <class V> void visit(V& v)
    {
        v("param_value", param_value);
        v("param_count", param_count);
        v("param_index", param_index);
        v("param_id", param_id);
        v("param_type", param_type);
    }
};

/// PARAM_SET (#23)
struct ParamSet {
    static constexpr std::uint32_t kId = 23;
    static constexpr const char* kName = "PARAM_SET";
    static constexpr std::uint8_t kCrcExtra = 168;

    float param_value = 0;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::array<char, 16> param_id{};
    std::uint8_t param_type = 0;

    template <class V> void visit(V& v)
    {
        v("param_value", param_value);
        v("target_system", target_system);
        v("target_component", target_component);
        v("param_id", param_id);
        v("param_type", param_type);
    }
};

/// RADIO_STATUS (#109)
struct RadioStatus {
    static constexpr std::uint32_t kId = 109;
    static constexpr const char* kName = "RADIO_STATUS";
    static constexpr std::uint8_t kCrcExtra = 185;

    std::uint16_t rxerrors = 0;
    std::uint16_t fixed = 0;
    std::uint8_t rssi = 0;
    std::uint8_t remrssi = 0;
    std::uint8_t txbuf = 0; ///< %
    std::uint8_t noise = 0;
    std::uint8_t remnoise = 0;

    template <class V> void visit(V& v)
    {
        v("rxerrors", rxerrors);
        v("fixed", fixed);
        v("rssi", rssi);
        v("remrssi", remrssi);
        v("txbuf", txbuf);
        v("noise", noise);
        v("remnoise", remnoise);
    }
};

/// MESSAGE_INTERVAL (#244)
struct MessageInterval {
    static constexpr std::uint32_t kId = 244;
    static constexpr const char* kName = "MESSAGE_INTERVAL";
    static constexpr std::uint8_t kCrcExtra = 95;

    std::int32_t interval_us = 0; ///< us
    std::uint16_t message_id = 0;

    template <class V> void visit(V& v)
    {
        v("interval_us", interval_us);
        v("message_id", message_id);
    }
};

/// STATUSTEXT (#253)
struct Statustext {
    static constexpr std::uint32_t kId = 253;
    static constexpr const char* kName = "STATUSTEXT";
    static constexpr std::uint8_t kCrcExtra = 83;

    std::uint8_t severity = 0;
    std::array<char, 50> text{};
    std::uint16_t id = 0;
    std::uint8_t chunk_seq = 0;

    template <class V> void visit(V& v)
    {
        v("severity", severity);
        v("text", text);
        v.extensions();
        v("id", id);
        v("chunk_seq", chunk_seq);
    }
};

} // namespace parkbot::comms::mavlink::msg
