#pragma once
// A background of Web Mercator tiles (MBTiles file, XYZ server) on the map's local frame.
// Each tile is drawn placed by its four corners (quadToQuad from the image to the corners'
// scene positions), so tiles line up with field geometry in the ENU scene. The zoom follows
// the view's scale (zoomForScale within the source's range; enlarged beyond its maxZoom).
// While a tile is missing, the nearest cached lower zoom is drawn enlarged in its place (or
// the four cached tiles of the next zoom). A bounded LRU cache keeps decoded tiles; requests
// for tiles that left the view are cancelled.

#include "parkbot/ui/map/map_frame.hpp"
#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/map/tile_source.hpp"

#include <QCache>
#include <QHash>
#include <QPointer>
#include <QSet>

#include <memory>

namespace parkbot::ui::map {

class MapView;

class TileLayer : public MapLayer {
    Q_OBJECT
public:
    static constexpr int kDefaultCacheTiles = 256;
    /// Above this many tiles in view nothing is requested (a zoom far below minZoom).
    static constexpr int kMaxTilesInView = 600;

    /// Takes ownership of source. id "background" unless given.
    explicit TileLayer(std::unique_ptr<TileSource> source, QString id = QStringLiteral("background"),
                       QGraphicsItem* parent = nullptr);
    ~TileLayer() override;

    TileSource* source() const { return source_.get(); }

    void setCacheCapacity(int tiles);
    int cachedTileCount() const { return cache_.size(); }
    bool isCached(TileId tile) const { return cache_.contains(tile); }
    int pendingRequestCount() const { return pending_.size(); }
    bool isPending(TileId tile) const { return pending_.contains(tile); }

    /// The zoom drawn at pixelsPerMetre at the map's centre latitude.
    int zoomFor(double pixelsPerMetre) const;
    /// The tiles (at zoomFor(ppm)) that cover sceneRect; empty when more than kMaxTilesInView.
    QList<TileId> tilesFor(const QRectF& sceneRect, double pixelsPerMetre) const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    void reproject(const MapFrame& frame) override;

signals:
    /// A tile arrived and the layer repainted (tests and status bars follow it).
    void tileArrived(parkbot::ui::map::TileId tile);
    /// The source could not deliver a tile (reason for the status bar).
    void tileFailed(parkbot::ui::map::TileId tile, const QString& reason);

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    void attachToView();
    void viewChanged();
    /// Requests the missing tiles of `wanted` and cancels pending ones not in it.
    void want(const QList<TileId>& wanted, bool cancelOthers);
    void onTileReady(TileId tile, const QImage& image);
    void onTileUnavailable(TileId tile, const QString& reason);
    /// Draws source rect `from` of image into the quad of tile `target`.
    void drawInto(QPainter* painter, TileId target, const QImage& image, const QRectF& from) const;
    bool drawFallback(QPainter* painter, TileId tile) const;

    std::unique_ptr<TileSource> source_;
    MapFrame frame_;
    QPointer<MapView> view_;
    QCache<TileId, QImage> cache_;
    QSet<TileId> pending_;
    QHash<TileId, qint64> unavailableUntil_ms_; ///< not asked again before then
};

} // namespace parkbot::ui::map
