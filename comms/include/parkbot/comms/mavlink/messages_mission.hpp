#pragma once
// Mission, command and manual-control messages from common.xml (mission and fence
// transfer, COMMAND_LONG / COMMAND_INT / COMMAND_ACK, MANUAL_CONTROL).
// Fields in wire order; names, types, units and CRC_EXTRA as in the XML (tests/mavlink
// checks every layout and CRC_EXTRA against node-mavlink's definitions). Pure C++.

#include "parkbot/comms/mavlink/message_info.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace parkbot::comms::mavlink::msg {

/// MISSION_CURRENT (#42)
struct MissionCurrent {
    static constexpr std::uint32_t kId = 42;
    static constexpr const char* kName = "MISSION_CURRENT";
    static constexpr std::uint8_t kCrcExtra = 28;

    std::uint16_t seq = 0;
    std::uint16_t total = 0;
    std::uint8_t mission_state = 0;
    std::uint8_t mission_mode = 0;
    std::uint32_t mission_id = 0;
    std::uint32_t fence_id = 0;
    std::uint32_t rally_points_id = 0;

    template <class V> void visit(V& v)
    {
        v("seq", seq);
        v.extensions();
        v("total", total);
        v("mission_state", mission_state);
        v("mission_mode", mission_mode);
        v("mission_id", mission_id);
        v("fence_id", fence_id);
        v("rally_points_id", rally_points_id);
    }
};

/// MISSION_REQUEST_LIST (#43)
struct MissionRequestList {
    static constexpr std::uint32_t kId = 43;
    static constexpr const char* kName = "MISSION_REQUEST_LIST";
    static constexpr std::uint8_t kCrcExtra = 132;

    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::uint8_t mission_type = 0;

    template <class V> void visit(V& v)
    {
        v("target_system", target_system);
        v("target_component", target_component);
        v.extensions();
        v("mission_type", mission_type);
    }
};

/// MISSION_COUNT (#44)
struct MissionCount {
    static constexpr std::uint32_t kId = 44;
    static constexpr const char* kName = "MISSION_COUNT";
    static constexpr std::uint8_t kCrcExtra = 221;

    std::uint16_t count = 0;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::uint8_t mission_type = 0;
    std::uint32_t opaque_id = 0;

    template <class V> void visit(V& v)
    {
        v("count", count);
        v("target_system", target_system);
        v("target_component", target_component);
        v.extensions();
        v("mission_type", mission_type);
        v("opaque_id", opaque_id);
    }
};

/// MISSION_CLEAR_ALL (#45)
struct MissionClearAll {
    static constexpr std::uint32_t kId = 45;
    static constexpr const char* kName = "MISSION_CLEAR_ALL";
    static constexpr std::uint8_t kCrcExtra = 232;

    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::uint8_t mission_type = 0;

    template <class V> void visit(V& v)
    {
        v("target_system", target_system);
        v("target_component", target_component);
        v.extensions();
        v("mission_type", mission_type);
    }
};

/// MISSION_ITEM_REACHED (#46)
struct MissionItemReached {
    static constexpr std::uint32_t kId = 46;
    static constexpr const char* kName = "MISSION_ITEM_REACHED";
    static constexpr std::uint8_t kCrcExtra = 11;

    std::uint16_t seq = 0;

    template <class V> void visit(V& v)
    {
        v("seq", seq);
    }
};

/// MISSION_ACK (#47)
struct MissionAck {
    static constexpr std::uint32_t kId = 47;
    static constexpr const char* kName = "MISSION_ACK";
    static constexpr std::uint8_t kCrcExtra = 153;

    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::uint8_t type = 0;
    std::uint8_t mission_type = 0;
    std::uint32_t opaque_id = 0;

    template <class V> void visit(V& v)
    {
        v("target_system", target_system);
        v("target_component", target_component);
        v("type", type);
        v.extensions();
        v("mission_type", mission_type);
        v("opaque_id", opaque_id);
    }
};

/// MISSION_REQUEST (#40): deprecated for MISSION_REQUEST_INT, still sent by older peers.
struct MissionRequest {
    static constexpr std::uint32_t kId = 40;
    static constexpr const char* kName = "MISSION_REQUEST";
    static constexpr std::uint8_t kCrcExtra = 230;

    std::uint16_t seq = 0;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::uint8_t mission_type = 0;

    template <class V> void visit(V& v)
    {
        v("seq", seq);
        v("target_system", target_system);
        v("target_component", target_component);
        v.extensions();
        v("mission_type", mission_type);
    }
};

/// MISSION_SET_CURRENT (#41)
struct MissionSetCurrent {
    static constexpr std::uint32_t kId = 41;
    static constexpr const char* kName = "MISSION_SET_CURRENT";
    static constexpr std::uint8_t kCrcExtra = 28;

    std::uint16_t seq = 0;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;

    template <class V> void visit(V& v)
    {
        v("seq", seq);
        v("target_system", target_system);
        v("target_component", target_component);
    }
};

/// MISSION_REQUEST_INT (#51)
struct MissionRequestInt {
    static constexpr std::uint32_t kId = 51;
    static constexpr const char* kName = "MISSION_REQUEST_INT";
    static constexpr std::uint8_t kCrcExtra = 196;

    std::uint16_t seq = 0;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::uint8_t mission_type = 0;

    template <class V> void visit(V& v)
    {
        v("seq", seq);
        v("target_system", target_system);
        v("target_component", target_component);
        v.extensions();
        v("mission_type", mission_type);
    }
};

/// MISSION_ITEM_INT (#73)
struct MissionItemInt {
    static constexpr std::uint32_t kId = 73;
    static constexpr const char* kName = "MISSION_ITEM_INT";
    static constexpr std::uint8_t kCrcExtra = 38;

    float param1 = 0;
    float param2 = 0;
    float param3 = 0;
    float param4 = 0;
    std::int32_t x = 0;
    std::int32_t y = 0;
    float z = 0;
    std::uint16_t seq = 0;
    std::uint16_t command = 0;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::uint8_t frame = 0;
    std::uint8_t current = 0;
    std::uint8_t autocontinue = 0;
    std::uint8_t mission_type = 0;

    template <class V> void visit(V& v)
    {
        v("param1", param1);
        v("param2", param2);
        v("param3", param3);
        v("param4", param4);
        v("x", x);
        v("y", y);
        v("z", z);
        v("seq", seq);
        v("command", command);
        v("target_system", target_system);
        v("target_component", target_component);
        v("frame", frame);
        v("current", current);
        v("autocontinue", autocontinue);
        v.extensions();
        v("mission_type", mission_type);
    }
};

/// COMMAND_LONG (#76)
struct CommandLong {
    static constexpr std::uint32_t kId = 76;
    static constexpr const char* kName = "COMMAND_LONG";
    static constexpr std::uint8_t kCrcExtra = 152;

    float param1 = 0;
    float param2 = 0;
    float param3 = 0;
    float param4 = 0;
    float param5 = 0;
    float param6 = 0;
    float param7 = 0;
    std::uint16_t command = 0;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::uint8_t confirmation = 0;

    template <class V> void visit(V& v)
    {
        v("param1", param1);
        v("param2", param2);
        v("param3", param3);
        v("param4", param4);
        v("param5", param5);
        v("param6", param6);
        v("param7", param7);
        v("command", command);
        v("target_system", target_system);
        v("target_component", target_component);
        v("confirmation", confirmation);
    }
};

/// COMMAND_INT (#75): a command with a position (x, y in degE7 for global frames).
struct CommandInt {
    static constexpr std::uint32_t kId = 75;
    static constexpr const char* kName = "COMMAND_INT";
    static constexpr std::uint8_t kCrcExtra = 158;

    float param1 = 0;
    float param2 = 0;
    float param3 = 0;
    float param4 = 0;
    std::int32_t x = 0; ///< degE7 (global frames) or m * 1e4 (local frames)
    std::int32_t y = 0;
    float z = 0; ///< m
    std::uint16_t command = 0;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::uint8_t frame = 0;
    std::uint8_t current = 0;
    std::uint8_t autocontinue = 0;

    template <class V> void visit(V& v)
    {
        v("param1", param1);
        v("param2", param2);
        v("param3", param3);
        v("param4", param4);
        v("x", x);
        v("y", y);
        v("z", z);
        v("command", command);
        v("target_system", target_system);
        v("target_component", target_component);
        v("frame", frame);
        v("current", current);
        v("autocontinue", autocontinue);
    }
};

/// COMMAND_ACK (#77)
struct CommandAck {
    static constexpr std::uint32_t kId = 77;
    static constexpr const char* kName = "COMMAND_ACK";
    static constexpr std::uint8_t kCrcExtra = 143;

    std::uint16_t command = 0;
    std::uint8_t result = 0;
    std::uint8_t progress = 0; ///< %
    std::int32_t result_param2 = 0;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;

    template <class V> void visit(V& v)
    {
        v("command", command);
        v("result", result);
        v.extensions();
        v("progress", progress);
        v("result_param2", result_param2);
        v("target_system", target_system);
        v("target_component", target_component);
    }
};

/// MANUAL_CONTROL (#69)
struct ManualControl {
    static constexpr std::uint32_t kId = 69;
    static constexpr const char* kName = "MANUAL_CONTROL";
    static constexpr std::uint8_t kCrcExtra = 243;

    std::int16_t x = 0;
    std::int16_t y = 0;
    std::int16_t z = 0;
    std::int16_t r = 0;
    std::uint16_t buttons = 0;
    std::uint8_t target = 0;
    std::uint16_t buttons2 = 0;
    std::uint8_t enabled_extensions = 0;
    std::int16_t s = 0;
    std::int16_t t = 0;
    std::int16_t aux1 = 0;
    std::int16_t aux2 = 0;
    std::int16_t aux3 = 0;
    std::int16_t aux4 = 0;
    std::int16_t aux5 = 0;
    std::int16_t aux6 = 0;

    template <class V> void visit(V& v)
    {
        v("x", x);
        v("y", y);
        v("z", z);
        v("r", r);
        v("buttons", buttons);
        v("target", target);
        v.extensions();
        v("buttons2", buttons2);
        v("enabled_extensions", enabled_extensions);
        v("s", s);
        v("t", t);
        v("aux1", aux1);
        v("aux2", aux2);
        v("aux3", aux3);
        v("aux4", aux4);
        v("aux5", aux5);
        v("aux6", aux6);
    }
};

} // namespace parkbot::comms::mavlink::msg
