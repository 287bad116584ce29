#pragma once
// The worker-thread half of MbtilesTileSource (private to ui/map): owns the reader (one
// SQLite connection, used on this thread only) and serves requests in order, skipping those
// cancelled while queued.

#include "parkbot/records/mbtiles_reader.hpp"
#include "parkbot/ui/map/tile_source.hpp"

#include <QImage>
#include <QMutex>
#include <QObject>
#include <QSet>

#include <memory>

namespace parkbot::ui::map {

class MbtilesWorker : public QObject {
    Q_OBJECT
public:
    explicit MbtilesWorker(std::unique_ptr<records::MbtilesReader> reader);

    const records::MbtilesMetadata& metadata() const { return metadata_; }
    /// Thread-safe: marks a tile wanted / no longer wanted.
    void markWanted(TileId tile);
    void unmark(TileId tile);
    /// Runs on the worker thread.
    void load(TileId tile);

signals:
    /// image null: error says why (no such tile, unreadable bytes, read error).
    void loaded(parkbot::ui::map::TileId tile, const QImage& image, const QString& error);

private:
    std::unique_ptr<records::MbtilesReader> reader_;
    records::MbtilesMetadata metadata_; // copy: read from the GUI thread without locking
    QMutex mutex_;
    QSet<TileId> wanted_;
};

} // namespace parkbot::ui::map
