#pragma once
// Writes a small MBTiles 1.3 file for the tests with the SQLite C API directly (not through
// the reader under test): metadata rows and colour tiles (tile_colours.hpp) stored with the
// spec's TMS rows, tile_row = 2^z - 1 - y.

#include <QList>
#include <QString>

#include <map>
#include <string>

namespace parkbot::test {

struct FixtureTile {
    int z, x, y;            ///< XYZ (y from the north)
    const char* format = "PNG";
};

/// Writes path (replacing it); returns an empty string or SQLite's error.
QString writeMbtiles(const QString& path, const std::map<std::string, std::string>& metadata,
                     const QList<FixtureTile>& tiles);
/// An SQLite file with one unrelated table (a database, but not MBTiles).
QString writeNonMbtilesDatabase(const QString& path);

} // namespace parkbot::test
