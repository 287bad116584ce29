#include "parkbot/records/database.hpp"

#include "migrations.hpp"
#include "parkbot/core/error.hpp"

#include <sqlite3.h>

namespace parkbot::records {
namespace {

std::string queryText(sqlite3* db, const char* sql, const std::string& path)
{
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr) != SQLITE_OK)
        throw Error("records database " + path + ": " + sqlite3_errmsg(db));
    std::string value;
    const int rc = sqlite3_step(stmt);
    if (rc == SQLITE_ROW) {
        const auto* text = sqlite3_column_text(stmt, 0);
        value = text ? reinterpret_cast<const char*>(text) : "";
    }
    sqlite3_finalize(stmt);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE)
        throw Error("records database " + path + ": " + sqlite3_errstr(rc));
    return value;
}

} // namespace

Database::Database(const std::string& path)
    : path_(path)
{
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr)
        != SQLITE_OK) {
        const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close(db_);
        db_ = nullptr;
        throw Error("records database " + path + ": cannot open: " + msg);
    }
    sqlite3_busy_timeout(db_, 5000);
    if (sqlite3_db_readonly(db_, "main") == 1) {
        sqlite3_close(db_);
        db_ = nullptr;
        throw Error("records database " + path + ": the file is read-only (permissions or a read-only disk); "
                    "nothing can be recorded into it");
    }
    try {
        // Reading the version first also rejects a file that is not a database.
        const int version = userVersion();
        if (version > schemaVersion())
            throw Error("records database " + path + ": schema version " + std::to_string(version)
                        + " is newer than this Parkbot understands (" + std::to_string(schemaVersion())
                        + "); open it with a newer Parkbot");
        exec("PRAGMA journal_mode=WAL");
        exec("PRAGMA synchronous=NORMAL");
        exec("PRAGMA foreign_keys=ON");
        migrate(*this, version);
    } catch (...) {
        sqlite3_close(db_);
        db_ = nullptr;
        throw;
    }
}

Database::Database(const std::string& path, ReadOnly)
    : path_(path)
    , readOnly_(true)
{
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK) {
        const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close(db_);
        db_ = nullptr;
        throw Error("records database " + path + ": cannot open for reading: " + msg);
    }
    sqlite3_busy_timeout(db_, 5000);
    try {
        const int version = userVersion();
        if (version < kOldestReadableSchema || version > schemaVersion())
            throw Error("records database " + path + ": schema version " + std::to_string(version) + ", this Parkbot reads "
                        + std::to_string(kOldestReadableSchema) + " to " + std::to_string(schemaVersion())
                        + (version < schemaVersion() ? "; open it read-write once to migrate it"
                                                     : "; open it with a newer Parkbot"));
    } catch (...) {
        sqlite3_close(db_);
        db_ = nullptr;
        throw;
    }
}

Database::~Database()
{
    if (db_)
        sqlite3_close(db_);
}

int Database::userVersion() const { return std::stoi(queryText(db_, "PRAGMA user_version", path_)); }

std::string Database::journalMode() const { return queryText(db_, "PRAGMA journal_mode", path_); }

void Database::exec(const std::string& sql)
{
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
        const std::string msg = err ? err : sqlite3_errmsg(db_);
        sqlite3_free(err);
        throw Error("records database " + path_ + ": " + msg + " (in: " + sql.substr(0, 80) + ")");
    }
}

int Database::schemaVersion() { return static_cast<int>(migrationSteps().size()); }

} // namespace parkbot::records
