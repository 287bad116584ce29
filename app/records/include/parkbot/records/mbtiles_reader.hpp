#pragma once
// A read-only reader of MBTiles 1.3 files (raster tiles in one SQLite file): its `metadata`
// (name, format, bounds, zoom range, attribution) and the encoded bytes of one tile. Tiles
// are asked for in the XYZ scheme (row 0 at the north edge); the file stores TMS rows, so
// the reader flips them: tile_row = 2^z - 1 - y.
//
// One reader is used by one thread at a time (the station reads on a worker thread).
// Errors are parkbot::Error naming the file.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace parkbot::records {

struct MbtilesMetadata {
    std::string name;
    std::string format;      ///< "png", "jpg" or "webp" (raster formats only)
    std::string attribution; ///< may be empty
    std::string description;
    /// west, south, east, north in WGS84 degrees, when the file says.
    std::optional<std::array<double, 4>> bounds_deg;
    int minZoom = 0;
    int maxZoom = 0;
    /// Every metadata row as stored.
    std::map<std::string, std::string> values;
};

class MbtilesReader {
public:
    /// Opens path read-only. Throws parkbot::Error when the file cannot be opened, is not
    /// an SQLite database, lacks the `metadata` or `tiles` table, or holds vector tiles.
    explicit MbtilesReader(const std::string& path);
    ~MbtilesReader();
    MbtilesReader(const MbtilesReader&) = delete;
    MbtilesReader& operator=(const MbtilesReader&) = delete;

    const std::string& path() const { return path_; }
    const MbtilesMetadata& metadata() const { return metadata_; }

    /// Encoded bytes (PNG/JPEG/...) of XYZ tile (z, x, y), y from the north edge; empty when
    /// the file has no such tile. Throws parkbot::Error on a read error.
    std::vector<std::uint8_t> tileXyz(int z, int x, int y) const;
    /// The same with the row as stored (TMS, row 0 at the south edge).
    std::vector<std::uint8_t> tileTms(int z, int column, int tmsRow) const;

private:
    [[noreturn]] void fail(const std::string& what) const;
    void readMetadata();

    std::string path_;
    sqlite3* db_ = nullptr;
    sqlite3_stmt* tileStmt_ = nullptr;
    MbtilesMetadata metadata_;
};

/// Image format of encoded tile bytes from their signature: "png", "jpg", "webp", "gif" or "".
std::string sniffTileFormat(const std::uint8_t* data, std::size_t size);

} // namespace parkbot::records
