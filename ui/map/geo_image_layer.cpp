#include "parkbot/ui/map/geo_image_layer.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/ui/map/map_view.hpp"

#include <QFileInfo>
#include <QGraphicsScene>
#include <QImageReader>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::map {

GeoImageLayer::GeoImageLayer(QImage image, ImageGeoreference georef, QString id, QGraphicsItem* parent)
    : MapLayer(std::move(id), tr("Background image"), z::kBackground, parent)
    , georef_(georef)
{
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true); // exposedRect culls the pieces
    // Premultiplied ARGB (or RGB32) is what the raster paint engine draws fastest.
    levels_.append(image.convertToFormat(image.hasAlphaChannel() ? QImage::Format_ARGB32_Premultiplied
                                                                 : QImage::Format_RGB32));
    while (levels_.back().width() > kPieceSize_px || levels_.back().height() > kPieceSize_px) {
        const QImage& last = levels_.back();
        levels_.append(last.scaled(std::max(1, last.width() / 2), std::max(1, last.height() / 2), Qt::IgnoreAspectRatio,
                                   Qt::SmoothTransformation));
    }
    // Until the layer is on a view, place it around its own centre.
    const GeoPoint centre = georef_.toGeo(0.5 * image.width(), 0.5 * image.height());
    frame_ = MapFrame(centre);
    buildPieces();
}

std::unique_ptr<GeoImageLayer> GeoImageLayer::open(const QString& imagePath, const QString& crsText, QString* error)
{
    const auto failWith = [&](const QString& message) -> std::unique_ptr<GeoImageLayer> {
        if (error)
            *error = message;
        return nullptr;
    };
    if (!QFileInfo::exists(imagePath))
        return failWith(tr("Image %1: no such file").arg(imagePath));
    const QString worldPath = findWorldFile(imagePath);
    if (worldPath.isEmpty())
        return failWith(tr("Image %1 has no world file beside it (%2.pgw, .jgw, .tfw or .wld)")
                            .arg(imagePath, QFileInfo(imagePath).completeBaseName()));
    WorldFile world;
    try {
        world = readWorldFile(worldPath);
    } catch (const Error& e) {
        return failWith(QString::fromUtf8(e.what()));
    }
    std::optional<ImageCrs> crs;
    if (crsText.trimmed().isEmpty()) {
        crs = guessCrs(world);
        if (!crs)
            return failWith(tr("World file %1 is in metres: say which UTM zone (e.g. EPSG:32632 or UTM 32N)").arg(worldPath));
    } else {
        QString crsError;
        crs = ImageCrs::parse(crsText, &crsError);
        if (!crs)
            return failWith(tr("Image %1: %2").arg(imagePath, crsError));
    }
    QImageReader reader(imagePath);
    const QSize size = reader.size();
    if (size.isValid() && qint64(size.width()) * size.height() > kMaxPixels)
        return failWith(tr("Image %1 is %2 x %3 pixels; at most %4 million pixels are shown: use a tile set (MBTiles)")
                            .arg(imagePath)
                            .arg(size.width())
                            .arg(size.height())
                            .arg(kMaxPixels / 1000000));
    QImageReader::setAllocationLimit(int(kMaxPixels * 4 / (1024 * 1024)) + 1);
    QImage image = reader.read();
    if (image.isNull())
        return failWith(tr("Image %1: cannot read it (%2)").arg(imagePath, reader.errorString()));
    ImageGeoreference georef(world, *crs);
    try {
        for (const QPointF& c : {QPointF(0, 0), QPointF(image.width(), image.height())}) {
            const GeoPoint g = georef.toGeo(c.x(), c.y());
            if (!isValidLatLon(g.lat_deg, g.lon_deg))
                return failWith(tr("Image %1: its world file %2 puts it off the globe (as %3)")
                                    .arg(imagePath, worldPath, crs->displayName()));
        }
    } catch (const std::exception& e) { // GeographicLib: easting/northing outside the zone
        return failWith(tr("Image %1: its world file %2 does not fit %3 (%4)")
                            .arg(imagePath, worldPath, crs->displayName(), QString::fromUtf8(e.what())));
    }
    auto layer = std::make_unique<GeoImageLayer>(std::move(image), georef);
    layer->imagePath_ = imagePath;
    return layer;
}

QPointF GeoImageLayer::sceneOfPixel(double column, double row) const
{
    GeoPoint g = georef_.toGeo(column, row);
    g.height_m = frame_.origin().height_m;
    return frame_.toScene(g);
}

void GeoImageLayer::buildPieces()
{
    prepareGeometryChange();
    pieces_.clear();
    bounds_ = QRectF();
    const QImage& full = levels_.front();
    for (int level = 0; level < levelCount(); ++level) {
        const QImage& img = levels_[level];
        // Level pixel -> full-size pixel scale (levels are halved, with rounding).
        const double sx = double(full.width()) / img.width(), sy = double(full.height()) / img.height();
        for (int top = 0; top < img.height(); top += kPieceSize_px)
            for (int left = 0; left < img.width(); left += kPieceSize_px) {
                Piece p;
                p.level = level;
                p.source = QRect(left, top, std::min(kPieceSize_px, img.width() - left),
                                 std::min(kPieceSize_px, img.height() - top));
                QPolygonF src, dst;
                for (const QPointF& c : {QPointF(p.source.left(), p.source.top()),
                                         QPointF(p.source.left() + p.source.width(), p.source.top()),
                                         QPointF(p.source.left() + p.source.width(), p.source.top() + p.source.height()),
                                         QPointF(p.source.left(), p.source.top() + p.source.height())}) {
                    src << c;
                    dst << sceneOfPixel(c.x() * sx, c.y() * sy);
                }
                if (!QTransform::quadToQuad(src, dst, p.toScene))
                    continue;
                p.sceneBounds = dst.boundingRect();
                if (level == 0)
                    bounds_ |= p.sceneBounds;
                pieces_.append(p);
            }
    }
    const QPointF tl = sceneOfPixel(0, 0), topRight = sceneOfPixel(full.width(), 0), bl = sceneOfPixel(0, full.height());
    const double w_m = std::hypot(topRight.x() - tl.x(), topRight.y() - tl.y()), h_m = std::hypot(bl.x() - tl.x(), bl.y() - tl.y());
    resolution_m_ = std::max(1e-6, 0.5 * (w_m / full.width() + h_m / full.height()));
    update();
}

int GeoImageLayer::levelFor(double pixelsPerMetre) const
{
    // Screen pixels per full-size image pixel; the level keeps that at >= 1 (never shrinks a
    // level more than 2x when drawing).
    const double screenPerImage = pixelsPerMetre * resolution_m_;
    const int level = screenPerImage >= 1.0 ? 0 : static_cast<int>(std::floor(std::log2(1.0 / screenPerImage)));
    return std::clamp(level, 0, levelCount() - 1);
}

void GeoImageLayer::setOffset_m(double east_m, double north_m)
{
    if (offsetEast_m() == east_m && offsetNorth_m() == north_m)
        return;
    setPos(east_m, -north_m); // scene x = east, y = -north
    emit offsetChanged(east_m, north_m);
}

QPolygonF GeoImageLayer::sceneOutline() const
{
    const QImage& full = levels_.front();
    QPolygonF out;
    for (const QPointF& c : {QPointF(0, 0), QPointF(full.width(), 0), QPointF(full.width(), full.height()),
                             QPointF(0, full.height())})
        out << sceneOfPixel(c.x(), c.y()) + pos();
    return out;
}

QRectF GeoImageLayer::boundingRect() const { return bounds_; }

QVariant GeoImageLayer::itemChange(GraphicsItemChange change, const QVariant& value)
{
    if (change == ItemSceneHasChanged && scene())
        for (QGraphicsView* v : scene()->views())
            if (auto* mv = qobject_cast<MapView*>(v)) {
                reproject(mv->frame());
                break;
            }
    return MapLayer::itemChange(change, value);
}

void GeoImageLayer::reproject(const MapFrame& frame)
{
    frame_ = frame;
    buildPieces();
}

void GeoImageLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const int level = levelFor(painter->worldTransform().m11());
    const QRectF exposed = option->exposedRect;
    const QTransform base = painter->worldTransform();
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing, false); // no seams between pieces
    painter->setRenderHint(QPainter::SmoothPixmapTransform, true);
    for (const Piece& p : std::as_const(pieces_)) {
        if (p.level != level || !p.sceneBounds.intersects(exposed))
            continue;
        painter->setWorldTransform(p.toScene * base);
        painter->drawImage(QRectF(p.source), levels_[p.level], QRectF(p.source));
    }
    painter->restore();
}

} // namespace parkbot::ui::map
