#include "parkbot/ui/planning/cell_raster_layer.hpp"

#include "parkbot/ui/map/visible_rect.hpp"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <cmath>

namespace parkbot::ui::planning {

namespace {
constexpr double kOutlinesFromPx = 12; // cell outlines once a cell is this many pixels wide
constexpr qint64 kMaxRectCells = 40000; // visible cells drawn as rects rather than an image
} // namespace

CellRasterLayer::CellRasterLayer(QString id, QString name, qreal zValue, QGraphicsItem* parent)
    : MapLayer(std::move(id), std::move(name), zValue, parent)
{
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true);
    setCacheMode(QGraphicsItem::DeviceCoordinateCache); // static between plans (see FieldLayer)
}

void CellRasterLayer::setRaster(CellRaster raster, double cell_m)
{
    prepareGeometryChange();
    raster_ = std::move(raster);
    cell_m_ = cell_m;
    bounds_ = raster_.isEmpty() ? QRectF()
                                : raster_.imageToScene.mapRect(QRectF(QPointF(0, 0), raster_.levels.front().size()));
    update();
}

int cellRasterLevel(const CellRaster& raster, double cell_m, double pixelsPerMetre)
{
    if (raster.isEmpty())
        return 0;
    const double cellPx = pixelsPerMetre * cell_m;
    if (cellPx >= 1.0)
        return 0;
    const int level = static_cast<int>(std::floor(std::log2(1.0 / cellPx)));
    return std::clamp(level, 0, static_cast<int>(raster.levels.size()) - 1);
}

int drawCellRaster(QPainter* painter, const CellRaster& raster, double cell_m, double ppm, const QRectF& visible,
                   bool outlines)
{
    if (raster.isEmpty())
        return 0;
    const int level = cellRasterLevel(raster, cell_m, ppm);
    const QImage& base = raster.levels.front();
    const QImage& img = raster.levels[static_cast<std::size_t>(level)];
    const QTransform levelToScene = QTransform::fromScale(static_cast<double>(base.width()) / img.width(),
                                                          static_cast<double>(base.height()) / img.height()) *
                                    raster.imageToScene;
    bool invertible = false;
    const QTransform sceneToLevel = levelToScene.inverted(&invertible);
    if (!invertible)
        return level;
    // Only the image pixels under the visible rect (plus one for rounding).
    const QRect src = sceneToLevel.mapRect(visible).toAlignedRect().adjusted(-1, -1, 1, 1) & img.rect();
    if (src.isEmpty())
        return level;
    painter->save();
    const bool magnified = level == 0 && ppm * cell_m >= 1.5;
    const QTransform levelToDevice = levelToScene * painter->worldTransform();
    if (magnified && levelToDevice.type() <= QTransform::TxScale && levelToDevice.m11() > 0 &&
        levelToDevice.m22() > 0) {
        // An unrotated grid, magnified: runs of equal cells as integer device rects (solid
        // span fills). Filling them as QRectF through the scene transform cost 7-16 ms CPU a
        // full-HD frame, a scaled drawImage of the visible cells ~7 ms; this ~3 ms.
        const QRectF target = levelToDevice.mapRect(QRectF(src));
        painter->resetTransform();
        painter->setRenderHint(QPainter::Antialiasing, false);
        const QRect onDevice(QPoint(0, 0), QSize(painter->device()->width(), painter->device()->height()));
        const double sx = target.width() / src.width(), sy = target.height() / src.height();
        auto deviceX = [&](int x) { return static_cast<int>(std::lround(target.left() + (x - src.left()) * sx)); };
        auto deviceY = [&](int y) { return static_cast<int>(std::lround(target.top() + (y - src.top()) * sy)); };
        const bool fewCells = static_cast<qint64>(src.width()) * src.height() <= kMaxRectCells;
        if (!fewCells) {
            painter->setRenderHint(QPainter::SmoothPixmapTransform, false);
            painter->drawImage(target, img, QRectF(src));
        }
        for (int y = src.top(); fewCells && y <= src.bottom(); ++y) {
            const int y0 = deviceY(y), y1 = deviceY(y + 1);
            const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
            for (int x = src.left(); x <= src.right();) {
                const QRgb c = line[x];
                int end = x + 1;
                while (end <= src.right() && line[end] == c)
                    ++end;
                if (qAlpha(c) != 0) {
                    const QRect r = QRect(QPoint(deviceX(x), y0), QPoint(deviceX(end) - 1, y1 - 1)) & onDevice;
                    if (!r.isEmpty())
                        painter->fillRect(r, QColor::fromRgba(qUnpremultiply(c)));
                }
                x = end;
            }
        }
        if (outlines && ppm * cell_m >= kOutlinesFromPx) {
            // One-pixel rects (solid span fills), not lines: 80 translucent lines across a
            // full-HD frame took ~20 ms through the line rasteriser.
            const QRect box = target.toAlignedRect() & onDevice;
            const QColor outline(0, 0, 0, 110);
            for (int x = 0; x <= src.width(); ++x) {
                const int dx = static_cast<int>(std::lround(target.left() + x * sx));
                if (dx >= box.left() && dx <= box.right())
                    painter->fillRect(QRect(dx, box.top(), 1, box.height()), outline);
            }
            for (int y = 0; y <= src.height(); ++y) {
                const int dy = static_cast<int>(std::lround(target.top() + y * sy));
                if (dy >= box.top() && dy <= box.bottom())
                    painter->fillRect(QRect(box.left(), dy, box.width(), 1), outline);
            }
        }
        painter->restore();
        return level;
    }
    painter->setTransform(levelToScene, true);
    painter->setRenderHint(QPainter::SmoothPixmapTransform, !magnified);
    painter->setRenderHint(QPainter::Antialiasing, false);
    if (magnified && static_cast<qint64>(src.width()) * src.height() <= kMaxRectCells) {
        // Few cells on screen, each many pixels wide: runs of equal cells as filled rects
        // (solid span fills; a magnified drawImage took ~20 ms CPU for a full-HD frame).
        painter->setPen(Qt::NoPen);
        for (int y = src.top(); y <= src.bottom(); ++y) {
            const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
            for (int x = src.left(); x <= src.right();) {
                const QRgb c = line[x];
                int end = x + 1;
                while (end <= src.right() && line[end] == c)
                    ++end;
                if (qAlpha(c) != 0)
                    painter->fillRect(QRectF(x, y, end - x, 1), QColor::fromRgba(qUnpremultiply(c)));
                x = end;
            }
        }
    } else {
        painter->drawImage(QRectF(src), img, QRectF(src));
    }
    if (outlines && level == 0 && ppm * cell_m >= kOutlinesFromPx) {
        QPen pen(QColor(0, 0, 0, 110), 1);
        pen.setCosmetic(true);
        painter->setPen(pen);
        for (int x = src.left(); x <= src.right() + 1; ++x)
            painter->drawLine(QLineF(x, src.top(), x, src.bottom() + 1));
        for (int y = src.top(); y <= src.bottom() + 1; ++y)
            painter->drawLine(QLineF(src.left(), y, src.right() + 1, y));
    }
    painter->restore();
    return level;
}

int CellRasterLayer::levelFor(double pixelsPerMetre) const { return cellRasterLevel(raster_, cell_m_, pixelsPerMetre); }

QRectF CellRasterLayer::boundingRect() const { return bounds_; }

void CellRasterLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const double ppm = QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    drawCellRaster(painter, raster_, cell_m_, ppm, map::visibleSceneRect(painter, option), outlines_);
}

} // namespace parkbot::ui::planning
