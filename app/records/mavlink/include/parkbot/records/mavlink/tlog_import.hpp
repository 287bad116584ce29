#pragma once
// `parkbot trials import FILE.tlog`: an existing tlog (Parkbot's, QGroundControl's, Mission
// Planner's; ArduPilot rovers included) becomes a reviewable trial: its frames (direction
// from the sender: a ground station's frames went to the robot), poses decoded from
// GLOBAL_POSITION_INT / GPS_RAW_INT, events from STATUSTEXT and HEARTBEAT mode changes,
// commands and acks. The trial's times are the log's first and last timestamps.

#include "parkbot/records/trial_store.hpp"

#include <string>

namespace parkbot::records::mavlink_rows {

struct TlogImport {
    TrialId trialId = 0;
    std::int64_t frames = 0, poses = 0, events = 0;
    std::int64_t crcErrors = 0, bytesSkipped = 0; ///< damaged records skipped
};

/// Throws parkbot::Error naming the file when it cannot be read or holds no MAVLink frame.
TlogImport importTlog(TrialStore& store, const std::string& path, const std::string& softwareVersion);

} // namespace parkbot::records::mavlink_rows
