#pragma once
// Where a TileLayer gets its Web Mercator tiles from. Qt only (QImage out): the concrete
// sources adapt readers that live in records (MBTiles files) and comms (XYZ over HTTP), so
// the map never opens a database or a socket itself. A source is asynchronous: request()
// returns at once and tileReady() or tileUnavailable() follows later, on the GUI thread.

#include "parkbot/ui/map/tile_math.hpp"

#include <QImage>
#include <QMetaType>
#include <QObject>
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
    virtual void request(TileId tile) = 0;
    /// The tile is no longer wanted: drop the request if it has not been served yet.
    virtual void cancel(TileId tile) = 0;

signals:
    void tileReady(parkbot::ui::map::TileId tile, const QImage& image);
    /// The source has no such tile or gave up on it; the layer keeps showing a lower zoom.
    void tileUnavailable(parkbot::ui::map::TileId tile, const QString& reason);
};

} // namespace parkbot::ui::map

Q_DECLARE_METATYPE(parkbot::ui::map::TileId)
