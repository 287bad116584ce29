#pragma once
// The on-disk cache of fetched map tiles: one file per tile, folder/z/x/y.tile, written
// atomically (QSaveFile), its age from the file's modification time. A stale tile is still
// returned (marked stale): without a network the map shows old tiles rather than none.

#include <QByteArray>
#include <QString>

#include <optional>

namespace parkbot::comms::tiles {

class TileDiskCache {
public:
    /// folder: created on the first write. maxAge_s: tiles older than this are stale.
    TileDiskCache(QString folder, qint64 maxAge_s);

    struct Entry {
        QByteArray bytes;
        bool stale = false;
    };
    std::optional<Entry> read(int z, int x, int y) const;
    /// Writes the tile; false (with *error) when the folder or file cannot be written.
    bool write(int z, int x, int y, const QByteArray& bytes, QString* error = nullptr) const;
    QString pathFor(int z, int x, int y) const;
    const QString& folder() const { return folder_; }

    /// The default folder for a template: <CacheLocation>/tiles/<hash of the template>.
    static QString defaultFolderFor(const QString& templateText);

private:
    QString folder_;
    qint64 maxAge_s_;
};

} // namespace parkbot::comms::tiles
