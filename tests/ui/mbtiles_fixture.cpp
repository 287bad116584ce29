#include "mbtiles_fixture.hpp"

#include "tile_colours.hpp"

#include <QFile>

#include <sqlite3.h>

namespace parkbot::test {
namespace {

QString exec(sqlite3* db, const char* sql)
{
    char* err = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &err) == SQLITE_OK)
        return {};
    const QString msg = QString::fromUtf8(err ? err : sqlite3_errmsg(db));
    sqlite3_free(err);
    return msg;
}

} // namespace

QString writeMbtiles(const QString& path, const std::map<std::string, std::string>& metadata,
                     const QList<FixtureTile>& tiles)
{
    QFile::remove(path);
    sqlite3* db = nullptr;
    if (sqlite3_open(path.toUtf8().constData(), &db) != SQLITE_OK)
        return QStringLiteral("cannot create %1").arg(path);
    QString err = exec(db, "CREATE TABLE metadata (name text, value text);"
                           "CREATE TABLE tiles (zoom_level integer, tile_column integer, tile_row integer, tile_data blob);"
                           "CREATE UNIQUE INDEX tile_index on tiles (zoom_level, tile_column, tile_row);");
    sqlite3_stmt* stmt = nullptr;
    if (err.isEmpty() && sqlite3_prepare_v2(db, "INSERT INTO metadata VALUES (?1, ?2)", -1, &stmt, nullptr) == SQLITE_OK) {
        for (const auto& [name, value] : metadata) {
            sqlite3_bind_text(stmt, 1, name.c_str(), -1, SQLITE_TRANSIENT);
            sqlite3_bind_text(stmt, 2, value.c_str(), -1, SQLITE_TRANSIENT);
            if (sqlite3_step(stmt) != SQLITE_DONE)
                err = QString::fromUtf8(sqlite3_errmsg(db));
            sqlite3_reset(stmt);
        }
        sqlite3_finalize(stmt);
    }
    if (err.isEmpty() && sqlite3_prepare_v2(db, "INSERT INTO tiles VALUES (?1, ?2, ?3, ?4)", -1, &stmt, nullptr) == SQLITE_OK) {
        for (const FixtureTile& t : tiles) {
            const QByteArray bytes = encodedTile(t.z, t.x, t.y, t.format);
            sqlite3_bind_int(stmt, 1, t.z);
            sqlite3_bind_int(stmt, 2, t.x);
            sqlite3_bind_int(stmt, 3, (1 << t.z) - 1 - t.y); // TMS row
            sqlite3_bind_blob(stmt, 4, bytes.constData(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
            if (sqlite3_step(stmt) != SQLITE_DONE)
                err = QString::fromUtf8(sqlite3_errmsg(db));
            sqlite3_reset(stmt);
        }
        sqlite3_finalize(stmt);
    }
    sqlite3_close(db);
    return err;
}

QString writeNonMbtilesDatabase(const QString& path)
{
    QFile::remove(path);
    sqlite3* db = nullptr;
    if (sqlite3_open(path.toUtf8().constData(), &db) != SQLITE_OK)
        return QStringLiteral("cannot create %1").arg(path);
    const QString err = exec(db, "CREATE TABLE trials (id integer primary key, name text);");
    sqlite3_close(db);
    return err;
}

} // namespace parkbot::test
