#pragma once
// The station's records database: one SQLite file, WAL mode, schema versioned with
// PRAGMA user_version and migrated forward on open. Errors are parkbot::Error with
// the file name and SQLite's message.

#include <memory>
#include <string>

struct sqlite3;

namespace parkbot::records {

class Database {
public:
    /// Opens (creating if needed) and migrates to schemaVersion(). Throws parkbot::Error
    /// when the file cannot be opened, is not a SQLite database, or was written by a
    /// newer Parkbot (user_version above what this build knows: never downgraded).
    explicit Database(const std::string& path);
    /// Read-only: never writes or migrates; throws when the file is missing or its schema
    /// is not this build's (open it read-write once to migrate).
    struct ReadOnly {};
    Database(const std::string& path, ReadOnly);
    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    const std::string& path() const { return path_; }
    /// user_version of the open file.
    int userVersion() const;
    /// journal_mode of the open file ("wal" once opened here).
    std::string journalMode() const;
    /// Executes SQL (one or more statements) or throws with the statement's error.
    void exec(const std::string& sql);

    /// The schema version this build writes.
    static int schemaVersion();
    /// The oldest version a read-only open reads as it is: v4 only added `trial_ids`, which no
    /// read uses, so `trials list` reads a v3 file without migrating it (unless it reopens the
    /// file for writing to mark a dead recorder's trial interrupted: that open migrates).
    static constexpr int kOldestReadableSchema = 3;

    sqlite3* handle() const { return db_; }
    bool readOnly() const { return readOnly_; }

private:
    std::string path_;
    sqlite3* db_ = nullptr;
    bool readOnly_ = false;
};

} // namespace parkbot::records
