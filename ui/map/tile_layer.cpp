#include "parkbot/ui/map/tile_layer.hpp"

#include "parkbot/ui/map/map_view.hpp"

#include <QDateTime>
#include <QGraphicsScene>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::map {

namespace {
constexpr qint64 kUnavailableRetry_ms = 60000; // a missing tile is asked for again after a minute
constexpr int kMaxFallbackLevels = 8;          // a parent tile enlarged more than 256x is useless
} // namespace

TileLayer::TileLayer(std::unique_ptr<TileSource> source, QString id, QGraphicsItem* parent)
    : MapLayer(std::move(id), tr("Background tiles"), z::kBackground, parent)
    , source_(std::move(source))
    , cache_(kDefaultCacheTiles)
{
    // paint() gets the exposed rect (not the whole layer) and draws only the tiles in it.
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true);
    connect(source_.get(), &TileSource::tileReady, this, &TileLayer::onTileReady);
    connect(source_.get(), &TileSource::tileUnavailable, this, &TileLayer::onTileUnavailable);
}

TileLayer::~TileLayer()
{
    for (TileId t : std::as_const(pending_))
        source_->cancel(t);
}

void TileLayer::setCacheCapacity(int tiles) { cache_.setMaxCost(std::max(1, tiles)); }

QRectF TileLayer::boundingRect() const
{
    const double h = MapView::kSceneHalfExtent_m;
    return {-h, -h, 2 * h, 2 * h};
}

QVariant TileLayer::itemChange(GraphicsItemChange change, const QVariant& value)
{
    if (change == ItemSceneHasChanged)
        attachToView();
    else if (change == ItemVisibleHasChanged)
        viewChanged();
    return MapLayer::itemChange(change, value);
}

void TileLayer::attachToView()
{
    if (view_)
        disconnect(view_, nullptr, this, nullptr);
    view_ = nullptr;
    if (!scene())
        return;
    for (QGraphicsView* v : scene()->views())
        if (auto* mv = qobject_cast<MapView*>(v)) {
            view_ = mv;
            frame_ = mv->frame();
            connect(mv, &MapView::viewChanged, this, &TileLayer::viewChanged);
            break;
        }
}

void TileLayer::reproject(const MapFrame& frame)
{
    frame_ = frame;
    update();
}

int TileLayer::zoomFor(double pixelsPerMetre) const
{
    return zoomForScale(pixelsPerMetre, frame_.origin().lat_deg, source_->minZoom(), source_->maxZoom());
}

QList<TileId> TileLayer::tilesFor(const QRectF& sceneRect, double pixelsPerMetre) const
{
    QList<TileId> out;
    if (sceneRect.isEmpty())
        return out;
    const int z = zoomFor(pixelsPerMetre);
    double x0 = 1e18, x1 = -1e18, y0 = 1e18, y1 = -1e18;
    for (const QPointF& c : {sceneRect.topLeft(), sceneRect.topRight(), sceneRect.bottomLeft(), sceneRect.bottomRight()}) {
        double tx = 0, ty = 0;
        tileCoordinates(frame_.toGeo(c), z, tx, ty);
        x0 = std::min(x0, tx);
        x1 = std::max(x1, tx);
        y0 = std::min(y0, ty);
        y1 = std::max(y1, ty);
    }
    const int n = 1 << z;
    const int ix0 = std::clamp(static_cast<int>(std::floor(x0)), 0, n - 1);
    const int ix1 = std::clamp(static_cast<int>(std::floor(x1)), 0, n - 1);
    const int iy0 = std::clamp(static_cast<int>(std::floor(y0)), 0, n - 1);
    const int iy1 = std::clamp(static_cast<int>(std::floor(y1)), 0, n - 1);
    if (qint64(ix1 - ix0 + 1) * (iy1 - iy0 + 1) > kMaxTilesInView)
        return out;
    // Centre tiles first, so they are requested (and arrive) first.
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    for (int y = iy0; y <= iy1; ++y)
        for (int x = ix0; x <= ix1; ++x)
            out.append(TileId{z, x, y});
    std::sort(out.begin(), out.end(), [&](TileId a, TileId b) {
        return std::hypot(a.x + 0.5 - cx, a.y + 0.5 - cy) < std::hypot(b.x + 0.5 - cx, b.y + 0.5 - cy);
    });
    return out;
}

void TileLayer::viewChanged()
{
    if (!view_ || !isVisible()) {
        want({}, true);
        return;
    }
    const QRectF rect = view_->mapToScene(view_->viewport()->rect()).boundingRect();
    want(tilesFor(rect, view_->pixelsPerMetre()), true);
}

void TileLayer::want(const QList<TileId>& wanted, bool cancelOthers)
{
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    if (cancelOthers) {
        const QSet<TileId> keep(wanted.begin(), wanted.end());
        for (auto it = pending_.begin(); it != pending_.end();) {
            if (!keep.contains(*it)) {
                source_->cancel(*it);
                it = pending_.erase(it);
            } else {
                ++it;
            }
        }
    }
    for (TileId t : wanted) {
        if (cache_.contains(t) || pending_.contains(t))
            continue;
        if (const auto u = unavailableUntil_ms_.constFind(t); u != unavailableUntil_ms_.cend() && *u > now)
            continue;
        pending_.insert(t);
        source_->request(t);
    }
}

void TileLayer::onTileReady(TileId tile, const QImage& image)
{
    if (!pending_.remove(tile))
        return; // cancelled after it was served
    if (image.isNull()) {
        onTileUnavailable(tile, tr("tile %1/%2/%3 is not a readable image").arg(tile.z).arg(tile.x).arg(tile.y));
        return;
    }
    cache_.insert(tile, new QImage(image), 1);
    unavailableUntil_ms_.remove(tile);
    update();
    emit tileArrived(tile);
}

void TileLayer::onTileUnavailable(TileId tile, const QString& reason)
{
    pending_.remove(tile);
    if (unavailableUntil_ms_.size() > 20000)
        unavailableUntil_ms_.clear(); // bounded: forgetting only means asking once more
    unavailableUntil_ms_.insert(tile, QDateTime::currentMSecsSinceEpoch() + kUnavailableRetry_ms);
    emit tileFailed(tile, reason);
}

void TileLayer::drawInto(QPainter* painter, TileId t, const QImage& image, const QRectF& from) const
{
    const QPointF c00 = frame_.toScene(tileCorner(t.z, t.x, t.y));
    const QPointF c10 = frame_.toScene(tileCorner(t.z, t.x + 1, t.y));
    const QPointF c11 = frame_.toScene(tileCorner(t.z, t.x + 1, t.y + 1));
    const QPointF c01 = frame_.toScene(tileCorner(t.z, t.x, t.y + 1));
    QPolygonF src, dst;
    src << from.topLeft() << from.topRight() << from.bottomRight() << from.bottomLeft();
    dst << c00 << c10 << c11 << c01;
    QTransform quad;
    if (!QTransform::quadToQuad(src, dst, quad))
        return;
    const QTransform base = painter->worldTransform();
    painter->setWorldTransform(quad * base);
    painter->drawImage(from, image, from);
    painter->setWorldTransform(base);
}

bool TileLayer::drawFallback(QPainter* painter, TileId t) const
{
    // A cached ancestor, enlarged: its part that covers this tile.
    for (int dz = 1; dz <= std::min(kMaxFallbackLevels, t.z); ++dz) {
        const TileId parent{t.z - dz, t.x >> dz, t.y >> dz};
        if (const QImage* img = cache_.object(parent)) {
            const double w = img->width() / double(1 << dz), h = img->height() / double(1 << dz);
            const int mask = (1 << dz) - 1;
            drawInto(painter, t, *img, QRectF((t.x & mask) * w, (t.y & mask) * h, w, h));
            return true;
        }
    }
    // Else the four children (just zoomed out: they are still in the cache).
    bool any = false;
    for (int i = 0; i < 4; ++i) {
        const TileId child{t.z + 1, 2 * t.x + (i & 1), 2 * t.y + (i >> 1)};
        if (const QImage* img = cache_.object(child)) {
            drawInto(painter, child, *img, QRectF(img->rect()));
            any = true;
        }
    }
    return any;
}

void TileLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const double ppm = painter->worldTransform().m11();
    const QList<TileId> tiles = tilesFor(option->exposedRect, ppm);
    painter->save();
    // No antialiasing: it would blend each tile's edge with the background and show seams.
    painter->setRenderHint(QPainter::Antialiasing, false);
    painter->setRenderHint(QPainter::SmoothPixmapTransform, true);
    QList<TileId> missing;
    for (TileId t : tiles) {
        if (const QImage* img = cache_.object(t)) {
            drawInto(painter, t, *img, QRectF(img->rect()));
        } else {
            drawFallback(painter, t);
            missing.append(t);
        }
    }
    painter->restore();
    if (!missing.isEmpty())
        want(missing, false);
}

} // namespace parkbot::ui::map
