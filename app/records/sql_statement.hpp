#pragma once
// A prepared SQLite statement with RAII, typed binds and column reads. Every error is a
// parkbot::Error naming the database file and SQLite's message (private to parkbot_records).

#include "parkbot/core/error.hpp"

#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace parkbot::records::sql {

[[noreturn]] inline void fail(sqlite3* db, const std::string& where, const std::string& what)
{
    const char* file = db ? sqlite3_db_filename(db, "main") : nullptr;
    throw Error("records database " + std::string(file && *file ? file : "(memory)") + ": " + what + ": "
                + (db ? sqlite3_errmsg(db) : "no connection") + (where.empty() ? "" : " (in: " + where + ")"));
}

class Statement {
public:
    Statement(sqlite3* db, std::string_view sql)
        : db_(db)
        , sql_(sql)
    {
        if (sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT, &stmt_, nullptr)
            != SQLITE_OK)
            fail(db_, sql_.substr(0, 80), "cannot prepare");
    }
    ~Statement() { sqlite3_finalize(stmt_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& bind(int i, std::int64_t v) { check(sqlite3_bind_int64(stmt_, i, v)); return *this; }
    Statement& bind(int i, int v) { check(sqlite3_bind_int64(stmt_, i, v)); return *this; }
    Statement& bind(int i, double v) { check(sqlite3_bind_double(stmt_, i, v)); return *this; }
    Statement& bind(int i, std::string_view v)
    {
        check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
        return *this;
    }
    Statement& bind(int i, const std::string& v) { return bind(i, std::string_view(v)); }
    Statement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
    Statement& bindBlob(int i, const void* data, std::size_t size)
    {
        check(sqlite3_bind_blob64(stmt_, i, data ? data : "", size, SQLITE_TRANSIENT));
        return *this;
    }
    Statement& bindNull(int i) { check(sqlite3_bind_null(stmt_, i)); return *this; }

    /// Steps once: true when a row is available, false when done.
    bool step()
    {
        const int rc = sqlite3_step(stmt_);
        if (rc == SQLITE_ROW)
            return true;
        if (rc == SQLITE_DONE)
            return false;
        fail(db_, sql_.substr(0, 80), "statement failed");
    }
    /// Steps a statement that returns no rows, then resets it for reuse.
    void run()
    {
        step();
        reset();
    }
    void reset()
    {
        sqlite3_reset(stmt_);
        sqlite3_clear_bindings(stmt_);
    }

    std::int64_t int64(int c) const { return sqlite3_column_int64(stmt_, c); }
    int integer(int c) const { return sqlite3_column_int(stmt_, c); }
    double real(int c) const { return sqlite3_column_double(stmt_, c); }
    bool isNull(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_NULL; }
    std::string text(int c) const
    {
        const auto* t = sqlite3_column_text(stmt_, c);
        return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, c)))
                 : std::string();
    }
    std::vector<std::uint8_t> blob(int c) const
    {
        const auto* b = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, c));
        return b ? std::vector<std::uint8_t>(b, b + sqlite3_column_bytes(stmt_, c)) : std::vector<std::uint8_t>();
    }
    sqlite3_stmt* get() const { return stmt_; }

private:
    void check(int rc)
    {
        if (rc != SQLITE_OK)
            fail(db_, sql_.substr(0, 80), "cannot bind");
    }
    sqlite3* db_;
    std::string sql_;
    sqlite3_stmt* stmt_ = nullptr;
};

} // namespace parkbot::records::sql
