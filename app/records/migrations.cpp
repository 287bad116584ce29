#include "migrations.hpp"

#include "parkbot/records/database.hpp"

namespace parkbot::records {

const std::vector<std::string>& migrationSteps()
{
    static const std::vector<std::string> steps = {
        // 0 -> 1: the trials themselves; their streams come with the records issue.
        "CREATE TABLE trials ("
        "  id INTEGER PRIMARY KEY,"
        "  started_utc TEXT NOT NULL,"
        "  ended_utc TEXT,"
        "  field_name TEXT NOT NULL,"
        "  field_geojson TEXT NOT NULL,"
        "  software_version TEXT NOT NULL,"
        "  notes TEXT NOT NULL DEFAULT ''"
        ");",
    };
    return steps;
}

void migrate(Database& db, int fromVersion)
{
    const auto& steps = migrationSteps();
    for (int v = fromVersion; v < static_cast<int>(steps.size()); ++v) {
        db.exec("BEGIN IMMEDIATE");
        try {
            db.exec(steps[static_cast<std::size_t>(v)]);
            db.exec("PRAGMA user_version=" + std::to_string(v + 1));
            db.exec("COMMIT");
        } catch (...) {
            db.exec("ROLLBACK");
            throw;
        }
    }
}

} // namespace parkbot::records
