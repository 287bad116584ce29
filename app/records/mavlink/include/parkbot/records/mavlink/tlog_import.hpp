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
    std::int64_t implausibleTimes = 0; ///< records dropped for a time stamp outside 2000..now
};

/// Throws parkbot::Error naming the file when it cannot be read, holds no MAVLink frame with a
/// plausible time stamp, or more damaged records than good ones (random bytes frame by chance).
TlogImport importTlog(TrialStore& store, const std::string& path, const std::string& softwareVersion);

} // namespace parkbot::records::mavlink_rows
