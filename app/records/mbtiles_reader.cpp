#include "parkbot/records/mbtiles_reader.hpp"

#include "parkbot/core/error.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

namespace parkbot::records {
namespace {

bool hasTableOrView(sqlite3* db, const char* name)
{
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT 1 FROM sqlite_master WHERE type IN ('table','view') AND name = ?1", -1, &stmt,
                           nullptr)
        != SQLITE_OK)
        return false;
    sqlite3_bind_text(stmt, 1, name, -1, SQLITE_STATIC);
    const bool found = sqlite3_step(stmt) == SQLITE_ROW;
    sqlite3_finalize(stmt);
    return found;
}

std::optional<int> parseInt(const std::string& s)
{
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || end == s.c_str() || v < 0 || v > 30)
        return std::nullopt;
    return static_cast<int>(v);
}

} // namespace

std::string sniffTileFormat(const std::uint8_t* d, std::size_t n)
{
    if (n >= 8 && d[0] == 0x89 && d[1] == 'P' && d[2] == 'N' && d[3] == 'G')
        return "png";
    if (n >= 3 && d[0] == 0xFF && d[1] == 0xD8 && d[2] == 0xFF)
        return "jpg";
    if (n >= 12 && d[0] == 'R' && d[1] == 'I' && d[2] == 'F' && d[3] == 'F' && d[8] == 'W' && d[9] == 'E' && d[10] == 'B'
        && d[11] == 'P')
        return "webp";
    if (n >= 4 && d[0] == 'G' && d[1] == 'I' && d[2] == 'F' && d[3] == '8')
        return "gif";
    return "";
}

MbtilesReader::MbtilesReader(const std::string& path)
    : path_(path)
{
    // Read-only: a background file is never changed by the station.
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
        const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close(db_);
        db_ = nullptr;
        throw Error("MBTiles file " + path + ": cannot open: " + msg);
    }
    try {
        // The first read also rejects a file that is not an SQLite database.
        char* err = nullptr;
        if (sqlite3_exec(db_, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, &err) != SQLITE_OK) {
            const std::string msg = err ? err : sqlite3_errmsg(db_);
            sqlite3_free(err);
            fail("not an MBTiles file (" + msg + ")");
        }
        for (const char* table : {"metadata", "tiles"})
            if (!hasTableOrView(db_, table))
                fail(std::string("not an MBTiles file: it has no '") + table + "' table");
        if (sqlite3_prepare_v2(db_,
                               "SELECT tile_data FROM tiles WHERE zoom_level = ?1 AND tile_column = ?2 AND tile_row = ?3",
                               -1, &tileStmt_, nullptr)
            != SQLITE_OK)
            fail(std::string("table 'tiles' lacks zoom_level, tile_column, tile_row or tile_data (")
                 + sqlite3_errmsg(db_) + ")");
        readMetadata();
    } catch (...) {
        sqlite3_finalize(tileStmt_);
        sqlite3_close(db_);
        tileStmt_ = nullptr;
        db_ = nullptr;
        throw;
    }
}

MbtilesReader::~MbtilesReader()
{
    sqlite3_finalize(tileStmt_);
    sqlite3_close(db_);
}

void MbtilesReader::fail(const std::string& what) const { throw Error("MBTiles file " + path_ + ": " + what); }

void MbtilesReader::readMetadata()
{
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db_, "SELECT name, value FROM metadata", -1, &stmt, nullptr) != SQLITE_OK)
        fail(std::string("table 'metadata' lacks name or value (") + sqlite3_errmsg(db_) + ")");
    int rc;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
        const auto* n = sqlite3_column_text(stmt, 0);
        const auto* v = sqlite3_column_text(stmt, 1);
        if (n)
            metadata_.values[reinterpret_cast<const char*>(n)] = v ? reinterpret_cast<const char*>(v) : "";
    }
    sqlite3_finalize(stmt);
    if (rc != SQLITE_DONE)
        fail(std::string("cannot read 'metadata': ") + sqlite3_errstr(rc));

    const auto value = [&](const char* key) {
        const auto it = metadata_.values.find(key);
        return it == metadata_.values.end() ? std::string() : it->second;
    };
    metadata_.name = value("name");
    metadata_.attribution = value("attribution");
    metadata_.description = value("description");
    metadata_.format = value("format");
    std::transform(metadata_.format.begin(), metadata_.format.end(), metadata_.format.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (metadata_.format == "jpeg")
        metadata_.format = "jpg";
    if (metadata_.format == "pbf")
        fail("holds vector tiles (format pbf); the map shows raster tiles (png, jpg, webp) only");

    // Zoom range: the metadata's, else the tiles' own (the spec makes both optional).
    const auto minZ = parseInt(value("minzoom"));
    const auto maxZ = parseInt(value("maxzoom"));
    if (minZ && maxZ) {
        metadata_.minZoom = *minZ;
        metadata_.maxZoom = *maxZ;
    } else {
        if (sqlite3_prepare_v2(db_, "SELECT min(zoom_level), max(zoom_level) FROM tiles", -1, &stmt, nullptr) != SQLITE_OK)
            fail(std::string("cannot read 'tiles': ") + sqlite3_errmsg(db_));
        if (sqlite3_step(stmt) == SQLITE_ROW && sqlite3_column_type(stmt, 0) != SQLITE_NULL) {
            metadata_.minZoom = minZ.value_or(sqlite3_column_int(stmt, 0));
            metadata_.maxZoom = maxZ.value_or(sqlite3_column_int(stmt, 1));
        }
        sqlite3_finalize(stmt);
    }
    if (metadata_.minZoom > metadata_.maxZoom)
        fail("metadata minzoom " + std::to_string(metadata_.minZoom) + " is above maxzoom "
             + std::to_string(metadata_.maxZoom));

    const std::string b = value("bounds");
    if (!b.empty()) {
        std::array<double, 4> v{};
        std::istringstream in(b);
        char comma = 0;
        if (in >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3] && v[0] < v[2] && v[1] < v[3])
            metadata_.bounds_deg = v;
    }
    if (metadata_.format.empty()) {
        // Older files omit the format: take it from the first tile's signature.
        if (sqlite3_prepare_v2(db_, "SELECT tile_data FROM tiles LIMIT 1", -1, &stmt, nullptr) == SQLITE_OK
            && sqlite3_step(stmt) == SQLITE_ROW)
            metadata_.format = sniffTileFormat(static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt, 0)),
                                               static_cast<std::size_t>(sqlite3_column_bytes(stmt, 0)));
        sqlite3_finalize(stmt);
    }
}

std::vector<std::uint8_t> MbtilesReader::tileTms(int z, int column, int tmsRow) const
{
    sqlite3_reset(tileStmt_);
    sqlite3_bind_int(tileStmt_, 1, z);
    sqlite3_bind_int(tileStmt_, 2, column);
    sqlite3_bind_int(tileStmt_, 3, tmsRow);
    std::vector<std::uint8_t> bytes;
    const int rc = sqlite3_step(tileStmt_);
    if (rc == SQLITE_ROW) {
        const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(tileStmt_, 0));
        bytes.assign(data, data + sqlite3_column_bytes(tileStmt_, 0));
    }
    sqlite3_reset(tileStmt_);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE)
        fail("cannot read tile " + std::to_string(z) + "/" + std::to_string(column) + "/" + std::to_string(tmsRow)
             + ": " + sqlite3_errstr(rc));
    return bytes;
}

std::vector<std::uint8_t> MbtilesReader::tileXyz(int z, int x, int y) const
{
    if (z < 0 || z > 30 || x < 0 || y < 0 || x >= (1 << z) || y >= (1 << z))
        return {};
    return tileTms(z, x, (1 << z) - 1 - y);
}

} // namespace parkbot::records
