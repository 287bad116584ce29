#pragma once
// The Parkbot dialect (ids 52000-52009; comms/mavlink/parkbot.xml, docs/protocol.md).
// Wire order as the MAVLink generator lays it out; tests/mavlink checks layouts and
// CRC_EXTRA against the XML through node-mavlink's generator. Pure C++.

#include "parkbot/comms/mavlink/message_info.hpp"

#include <array>
#include <cstdint>

namespace parkbot::comms::mavlink::msg {

/// PARKBOT_FRAME_CLASSIFICATION (#52000): one camera frame's classification.
struct ParkbotFrameClassification {
    static constexpr std::uint32_t kId = 52000;
    static constexpr const char* kName = "PARKBOT_FRAME_CLASSIFICATION";
    static constexpr std::uint8_t kCrcExtra = 70;

    std::uint64_t time_usec = 0; ///< us since robot boot
    std::uint32_t frame_index = 0;
    float p_trash = 0;           ///< 0..1
    float moving_average = 0;    ///< 0..1, last 10 decisions
    std::int32_t lat = 0;        ///< degE7, patch centre
    std::int32_t lon = 0;        ///< degE7
    std::uint8_t decision = 0;   ///< 1 trash
    std::uint8_t model_id = 0;

    template <class V> void visit(V& v)
    {
        v("time_usec", time_usec);
        v("frame_index", frame_index);
        v("p_trash", p_trash);
        v("moving_average", moving_average);
        v("lat", lat);
        v("lon", lon);
        v("decision", decision);
        v("model_id", model_id);
    }
};

/// PARKBOT_DETECTION (#52001): the moving average passed the pickup threshold.
struct ParkbotDetection {
    static constexpr std::uint32_t kId = 52001;
    static constexpr const char* kName = "PARKBOT_DETECTION";
    static constexpr std::uint8_t kCrcExtra = 132;

    std::uint64_t time_usec = 0; ///< us since robot boot
    std::uint32_t detection_id = 0;
    std::int32_t lat = 0;        ///< degE7
    std::int32_t lon = 0;        ///< degE7
    float x_m = 0;               ///< m east of the field origin
    float y_m = 0;               ///< m north of the field origin
    float confidence = 0;        ///< 0..1
    std::uint16_t thumbnail_id = 0; ///< image transfer id, 0 none

    template <class V> void visit(V& v)
    {
        v("time_usec", time_usec);
        v("detection_id", detection_id);
        v("lat", lat);
        v("lon", lon);
        v("x_m", x_m);
        v("y_m", y_m);
        v("confidence", confidence);
        v("thumbnail_id", thumbnail_id);
    }
};

/// PARKBOT_PICKUP_RESULT (#52002): outcome of one rake cycle.
struct ParkbotPickupResult {
    static constexpr std::uint32_t kId = 52002;
    static constexpr const char* kName = "PARKBOT_PICKUP_RESULT";
    static constexpr std::uint8_t kCrcExtra = 223;

    std::uint64_t time_usec = 0;  ///< us since robot boot, end of cycle
    std::uint32_t detection_id = 0;
    std::uint32_t duration_ms = 0; ///< ms
    std::int32_t lat = 0;         ///< degE7
    std::int32_t lon = 0;         ///< degE7
    std::uint8_t result = 0;      ///< 0 picked, 1 missed, 2 aborted, 3 too large
    std::uint8_t bin_fill = 255;  ///< percent, 255 unknown

    template <class V> void visit(V& v)
    {
        v("time_usec", time_usec);
        v("detection_id", detection_id);
        v("duration_ms", duration_ms);
        v("lat", lat);
        v("lon", lon);
        v("result", result);
        v("bin_fill", bin_fill);
    }
};

/// PARKBOT_SIM_TRUTH (#52003): the simulated world's true state (simulation only).
struct ParkbotSimTruth {
    static constexpr std::uint32_t kId = 52003;
    static constexpr const char* kName = "PARKBOT_SIM_TRUTH";
    static constexpr std::uint8_t kCrcExtra = 15;

    std::uint64_t time_usec = 0;    ///< us of simulated time
    std::int32_t lat = 0;           ///< degE7
    std::int32_t lon = 0;           ///< degE7
    float x_m = 0;                  ///< m east of the field origin
    float y_m = 0;                  ///< m north of the field origin
    float yaw_rad = 0;              ///< rad counter-clockwise from east
    float gyro_bias_rad_s = 0;      ///< rad/s
    std::uint16_t items_total = 0;
    std::uint16_t items_collected = 0;
    std::uint16_t items_driven_over = 0;
    std::uint16_t items_detected = 0;           ///< of those driven over
    std::uint16_t items_picked_of_detected = 0; ///< of those detected
    std::uint16_t false_detections = 0;
    std::uint16_t distractors_picked = 0;
    float mission_s = 0;        ///< s of simulated time, leaving armed to the end
    float position_rms_m = 0;   ///< estimate minus truth, during the mission
    float crosstrack_rms_m = 0; ///< true robot from its path leg, during the mission
    float crosstrack_max_m = 0;
    std::uint8_t mission_done = 0; ///< 1 done, 0 the simulation ended first
    // Dialect 0.3 extensions: live samples (parkbot-onboard --sim --truth-rate HZ).
    float cmd_speed_mps = 0;        ///< the drive's commanded forward speed at time_usec, m/s
    float cmd_yaw_rate_radps = 0;   ///< the drive's commanded yaw rate, rad/s counter-clockwise
    std::uint64_t monotonic_usec = 0; ///< the robot computer's CLOCK_MONOTONIC when sampled, us
    std::uint8_t live = 0;          ///< 1 a live sample during the run, 0 the end-of-trial report
    std::uint8_t mission_state = 0; ///< mission::MissionState (as HEARTBEAT.custom_mode)

    template <class V> void visit(V& v)
    {
        v("time_usec", time_usec);
        v("lat", lat);
        v("lon", lon);
        v("x_m", x_m);
        v("y_m", y_m);
        v("yaw_rad", yaw_rad);
        v("gyro_bias_rad_s", gyro_bias_rad_s);
        v("items_total", items_total);
        v("items_collected", items_collected);
        v("items_driven_over", items_driven_over);
        v.extensions(); // added in dialect 0.2: older stations read the base fields
        v("items_detected", items_detected);
        v("items_picked_of_detected", items_picked_of_detected);
        v("false_detections", false_detections);
        v("distractors_picked", distractors_picked);
        v("mission_s", mission_s);
        v("position_rms_m", position_rms_m);
        v("crosstrack_rms_m", crosstrack_rms_m);
        v("crosstrack_max_m", crosstrack_max_m);
        v("mission_done", mission_done);
        v("cmd_speed_mps", cmd_speed_mps);
        v("cmd_yaw_rate_radps", cmd_yaw_rate_radps);
        v("monotonic_usec", monotonic_usec);
        v("live", live);
        v("mission_state", mission_state);
    }
};

/// PARKBOT_PLAN_DIGEST (#52004): the robot's coverage plan digest.
struct ParkbotPlanDigest {
    static constexpr std::uint32_t kId = 52004;
    static constexpr const char* kName = "PARKBOT_PLAN_DIGEST";
    static constexpr std::uint8_t kCrcExtra = 209;

    std::uint32_t waypoint_count = 0;
    std::uint32_t free_cells = 0;
    std::array<std::uint8_t, 32> digest{}; ///< planner digest, 16 ASCII hex digits, zero padded

    template <class V> void visit(V& v)
    {
        v("waypoint_count", waypoint_count);
        v("free_cells", free_cells);
        v("digest", digest);
    }
};

/// PARKBOT_GNSS_STATUS (#52005): how fresh the GNSS receiver's RTK corrections are.
struct ParkbotGnssStatus {
    static constexpr std::uint32_t kId = 52005;
    static constexpr const char* kName = "PARKBOT_GNSS_STATUS";
    static constexpr std::uint8_t kCrcExtra = 33;
    static constexpr std::uint32_t kAgeUnknown = 0xFFFFFFFFu;

    std::uint64_t time_usec = 0;                 ///< us since robot boot, the latest solution
    std::uint32_t correction_age_ms = kAgeUnknown; ///< ms, kAgeUnknown: none received or unknown
    std::uint8_t correction_source = 0;          ///< 0 unknown, 1 relayed by the station, 2 the robot's own

    template <class V> void visit(V& v)
    {
        v("time_usec", time_usec);
        v("correction_age_ms", correction_age_ms);
        v("correction_source", correction_source);
    }
};

/// PARKBOT_CAPTURE_STATUS (#52006): the robot's dataset capture (frames saved onboard under the
/// operator's label), at 1 Hz.
struct ParkbotCaptureStatus {
    static constexpr std::uint32_t kId = 52006;
    static constexpr const char* kName = "PARKBOT_CAPTURE_STATUS";
    static constexpr std::uint8_t kCrcExtra = 115;
    static constexpr std::uint32_t kFreeUnknown = 0xFFFFFFFFu;
    enum Label : std::uint8_t { kOff = 0, kTrash = 1, kNoTrash = 2 };
    enum State : std::uint8_t { kNotEnabled = 0, kReady = 1, kCapturing = 2, kFailed = 3 };

    std::uint64_t time_usec = 0;        ///< us since robot boot
    std::uint32_t frames_trash = 0;     ///< frames under trash/ in the capture folder
    std::uint32_t frames_no_trash = 0;  ///< frames under no-trash/
    std::uint32_t frames_dropped = 0;   ///< not saved (writer behind) since the robot started
    std::uint32_t free_mb = kFreeUnknown; ///< MiB free where the frames go
    std::uint16_t every = 1;            ///< one frame saved in this many camera frames
    std::uint8_t label = kOff;          ///< Label
    std::uint8_t state = kNotEnabled;   ///< State

    template <class V> void visit(V& v)
    {
        v("time_usec", time_usec);
        v("frames_trash", frames_trash);
        v("frames_no_trash", frames_no_trash);
        v("frames_dropped", frames_dropped);
        v("free_mb", free_mb);
        v("every", every);
        v("label", label);
        v("state", state);
    }
};

} // namespace parkbot::comms::mavlink::msg
