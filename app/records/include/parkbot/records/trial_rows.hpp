#pragma once
// A trial's row in the records database, the short way (kept for callers written before the
// records issue): created when the trial starts, completed when it ends. A JSON summary given to
// endTrial goes into summary_json (its "outcome", or completed / failed from "ok", into
// outcome); other text into notes. New code records through TrialRecorder (docs/records.md).

#include "parkbot/records/database.hpp"

#include <cstdint>
#include <string>

namespace parkbot::records {

struct TrialStart {
    std::string startedUtc;   ///< ISO 8601, e.g. 2026-12-13T09:00:00Z
    std::string fieldName;
    std::string fieldGeoJson; ///< the field as the operator had it
    std::string softwareVersion;
};

/// Inserts the row and returns its id (the trial id). Throws parkbot::Error naming the file.
std::int64_t beginTrial(Database& db, const TrialStart& start);

/// Sets ended_utc and notes of trial id. Throws parkbot::Error when there is no such trial.
void endTrial(Database& db, std::int64_t id, const std::string& endedUtc, const std::string& notes);

} // namespace parkbot::records
