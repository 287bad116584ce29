#pragma once
// MAVLink frames -> the records' decoded rows (the live recorder and tlog import share it):
// poses from GLOBAL_POSITION_INT (fix type and accuracy from the latest GPS_RAW_INT,
// cross-track from the latest NAV_CONTROLLER_OUTPUT; GPS_RAW_INT alone makes the poses of a
// log that has no GLOBAL_POSITION_INT), the Parkbot dialect's classifications, detections,
// pickups and simulation truth, events from STATUSTEXT and HEARTBEAT mode/arming changes,
// commands from outgoing COMMAND_LONG (resends counted by their confirmation field) matched to
// incoming COMMAND_ACK. Pure C++ (no Qt), part of parkbot_records_mavlink.

#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/mavlink/statustext_chunks.hpp"
#include "parkbot/records/rows.hpp"

#include <map>
#include <optional>

namespace parkbot::records::mavlink_rows {

class FrameRowDecoder {
public:
    struct Result {
        bool durable = false; ///< a command or event: commit before it is sent or shown
        std::optional<std::int64_t> thumbnailDetection; ///< a detection that announced a thumbnail
    };
    /// Appends the frame itself (when withFrames) and what it decodes to into out.
    Result decode(const comms::mavlink::Frame& frame, Direction direction, std::int64_t t_us, RowBatch& out,
                  bool withFrames = true);
    /// false: outgoing COMMAND_LONGs make no command row (the caller recorded the command itself,
    /// e.g. with TrialRecorder::recordCommandThen); resends, acks and latency are still tracked.
    void setCommandRowsFromFrames(bool on) { commandRows_ = on; }

private:
    struct OpenCommand {
        std::int64_t firstSent_us = 0;
        int resends = 0;
    };
    std::optional<int> fixType_;
    std::optional<double> hAcc_m_;
    std::optional<double> crossTrack_m_;
    bool sawGlobalPosition_ = false;
    bool commandRows_ = true;
    std::map<std::uint8_t, std::uint32_t> lastMode_; ///< per robot sysid
    std::map<std::uint8_t, bool> lastArmed_;
    comms::mavlink::StatusTextAssembler statusTexts_;
    std::map<std::uint16_t, OpenCommand> openCommands_; ///< by MAV_CMD number
};

/// The MAV_CMD's name for the records ("arm", "start mission", ...; "MAV_CMD n" otherwise).
std::string commandName(std::uint16_t command, float param1);

} // namespace parkbot::records::mavlink_rows
