#pragma once
// Where a TileLayer gets its Web Mercator tiles from. Qt only (QImage out): the concrete
// sources adapt readers that live in records (MBTiles files) and comms (XYZ over HTTP), so
// the map never opens a database or a socket itself. A source is asynchronous: request()
// returns at once and tileReady() or tileUnavailable() follows later, on the GUI thread.

#include "parkbot/ui/map/tile_math.hpp"

#include <QImage>
#include <QMetaType>
#include <QObject>
#include <QSet>
#include <QString>

namespace parkbot::ui::map {

class TileSource : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    /// Zoom range the source has tiles for (the layer enlarges maxZoom tiles beyond it).
    virtual int minZoom() const = 0;
    virtual int maxZoom() const = 0;
    /// Attribution to show on the map (e.g. "© OpenStreetMap contributors"); may be empty.
    virtual QString attribution() const = 0;
    /// The text that recreates this source (a file path or a URL template), for the settings.
    virtual QString spec() const = 0;

    /// Asks for an XYZ tile; repeated requests of a pending tile are harmless.
    void request(TileId tile);
    /// The tile is no longer wanted: it is not served, even when its loading had finished on a
    /// worker thread and its delivery was already on the way to the GUI thread.
    void cancel(TileId tile);

signals:
    void tileReady(parkbot::ui::map::TileId tile, const QImage& image);
    /// The source has no such tile or gave up on it; the layer keeps showing a lower zoom.
    void tileUnavailable(parkbot::ui::map::TileId tile, const QString& reason);

protected:
    /// The source's own work: start loading a tile, or stop (best effort: it may finish anyway).
    virtual void startLoading(TileId tile) = 0;
    virtual void stopLoading(TileId tile) = 0;
    /// A source hands over what it loaded (or why it could not) on the GUI thread; it reaches
    /// the signals only while the tile is still wanted.
    void serve(TileId tile, const QImage& image);
    void refuse(TileId tile, const QString& reason);

private:
    QSet<TileId> wanted_; ///< requested and neither cancelled nor served yet (GUI thread)
};

} // namespace parkbot::ui::map

Q_DECLARE_METATYPE(parkbot::ui::map::TileId)
