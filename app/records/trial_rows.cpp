#include "parkbot/records/trial_rows.hpp"

#include "parkbot/core/error.hpp"

#include <sqlite3.h>

#include <memory>

#include <unistd.h>

namespace parkbot::records {

namespace {

using Statement = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

Statement prepare(Database& db, const char* sql)
{
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db.handle(), sql, -1, &s, nullptr) != SQLITE_OK)
        throw Error(db.path() + ": " + sqlite3_errmsg(db.handle()));
    return Statement(s, &sqlite3_finalize);
}

void bind(Database& db, sqlite3_stmt* s, int index, const std::string& text)
{
    if (sqlite3_bind_text(s, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT) != SQLITE_OK)
        throw Error(db.path() + ": " + sqlite3_errmsg(db.handle()));
}

void run(Database& db, sqlite3_stmt* s, const char* what)
{
    if (sqlite3_step(s) != SQLITE_DONE)
        throw Error(db.path() + ": " + what + ": " + sqlite3_errmsg(db.handle()));
}

} // namespace

std::int64_t beginTrial(Database& db, const TrialStart& start)
{
    // Schema v3: the recording process is noted, so a trial it is still running is not taken
    // for an interrupted one (SqliteTrialStore::recoverInterrupted).
    // Schema v4: the id after the highest ever issued, not after the highest left (trial_ids).
    Statement s = prepare(db, "INSERT INTO trials(id, started_utc, field_name, field_geojson, software_version, recorder_host, "
                              "recorder_pid) VALUES ((SELECT last_issued + 1 FROM trial_ids), ?1, ?2, ?3, ?4, ?5, ?6)");
    bind(db, s.get(), 1, start.startedUtc);
    bind(db, s.get(), 2, start.fieldName);
    bind(db, s.get(), 3, start.fieldGeoJson);
    bind(db, s.get(), 4, start.softwareVersion);
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    bind(db, s.get(), 5, host);
    sqlite3_bind_int64(s.get(), 6, static_cast<sqlite3_int64>(getpid()));
    run(db, s.get(), "cannot record the trial");
    return sqlite3_last_insert_rowid(db.handle());
}

void endTrial(Database& db, std::int64_t id, const std::string& endedUtc, const std::string& notes)
{
    // A JSON summary goes to summary_json (v3), its "outcome" (or completed) to outcome.
    Statement s = prepare(db, "UPDATE trials SET ended_utc = ?1, recorder_pid = NULL, "
                              "summary_json = CASE WHEN json_valid(?2) THEN ?2 ELSE summary_json END, "
                              "notes = CASE WHEN json_valid(?2) THEN notes ELSE ?2 END, "
                              "outcome = CASE WHEN json_valid(?2) THEN COALESCE(json_extract(?2, '$.outcome'), "
                              "CASE WHEN json_extract(?2, '$.ok') = 0 THEN 'failed' ELSE 'completed' END) "
                              "ELSE 'completed' END, "
                              "error = CASE WHEN json_valid(?2) THEN COALESCE(json_extract(?2, '$.error'), '') ELSE '' END "
                              "WHERE id = ?3");
    bind(db, s.get(), 1, endedUtc);
    bind(db, s.get(), 2, notes);
    sqlite3_bind_int64(s.get(), 3, id);
    run(db, s.get(), "cannot complete the trial's record");
    if (sqlite3_changes(db.handle()) != 1)
        throw Error(db.path() + ": no trial " + std::to_string(id) + " to complete");
}

} // namespace parkbot::records
