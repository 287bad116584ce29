#include "parkbot/ui/map/polyline_layer.hpp"

#include "parkbot/ui/map/visible_rect.hpp"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <cmath>

namespace parkbot::ui::map {

namespace {
constexpr int kMaxArrowsPerFrame = 600; // beyond that arrows are clutter, and cost time
constexpr int kRunPoints = 8;            // points per stroke of a clipped line

// Liang-Barsky: clips segment a-b to r in place; false when nothing of it is inside.
bool clipSegment(QPointF& a, QPointF& b, const QRectF& r)
{
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    double t0 = 0, t1 = 1;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x() - r.left(), r.right() - a.x(), a.y() - r.top(), r.bottom() - a.y()};
    for (int k = 0; k < 4; ++k) {
        if (p[k] == 0) {
            if (q[k] < 0)
                return false;
            continue;
        }
        const double t = q[k] / p[k];
        if (p[k] < 0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1)
            return false;
    }
    const QPointF a0 = a;
    if (t1 < 1)
        b = a0 + t1 * QPointF(dx, dy);
    if (t0 > 0)
        a = a0 + t0 * QPointF(dx, dy);
    return true;
}
// Bounds of a chunk grown by this many pixels still count as exposed (pen width, arrows).
constexpr double kCullMarginPx = 12;
} // namespace

PolylineLayer::PolylineLayer(QString id, QString name, qreal zValue, QGraphicsItem* parent)
    : MapLayer(std::move(id), std::move(name), zValue, parent)
{
    // exposedRect in paint(): only the visible chunks are drawn.
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true);
}

void PolylineLayer::setPolyline(std::shared_ptr<const PolylineLod> lod)
{
    prepareGeometryChange();
    lod_ = std::move(lod);
    update();
}

void PolylineLayer::setLineStyle(const QColor& colour, double widthPx, const QColor& casing, double casingWidthPx)
{
    colour_ = colour;
    widthPx_ = widthPx;
    casing_ = casing;
    casingWidthPx_ = casingWidthPx;
    update();
}

void PolylineLayer::setArrows(double spacingPx, double minPixelsPerMetre)
{
    arrowSpacingPx_ = spacingPx;
    arrowMinPpm_ = minPixelsPerMetre;
    update();
}

QRectF PolylineLayer::boundingRect() const
{
    if (!lod_ || lod_->points().isEmpty())
        return {};
    // Pens and arrows are in pixels: a generous margin in metres (the layer culls itself).
    const double m = 2.0 + overlayMargin_m();
    return lod_->bounds().adjusted(-m, -m, m, m);
}

void PolylineLayer::paintOverlay(QPainter*, const QRectF&, double) {}

void PolylineLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    stats_ = {};
    const double ppm = QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    const QRectF exposed = visibleSceneRect(painter, option);
    stats_.exposed = exposed;
    if (lod_ && !lod_->points().isEmpty() && ppm > 0) {
        const PolylineLod::Level& level = lod_->levelFor(ppm, std::max(maxErrorPx_, minError_m_ * ppm));
        stats_.level = static_cast<int>(&level - lod_->levels().data());
        const double margin = kCullMarginPx / ppm;
        const QRectF cull = exposed.adjusted(-margin, -margin, margin, margin);
        const bool detailed = ppm >= detailFromPpm_;
        painter->save();
        painter->setRenderHint(QPainter::Antialiasing, antialiased_ && detailed);
        painter->setBrush(Qt::NoBrush);
        auto drawLine = [&](const QColor& c, double w) {
            QPen pen(c, w);
            pen.setCosmetic(true);
            pen.setCapStyle(Qt::RoundCap);
            pen.setJoinStyle(Qt::RoundJoin);
            painter->setPen(pen);
            QPolygonF run; // consecutive visible pieces, drawn as one polyline
            auto flush = [&] {
                if (run.size() >= 2) {
                    painter->drawPolyline(run);
                    stats_.points += static_cast<int>(run.size());
                }
                run.clear();
            };
            for (const PolylineLod::Chunk& ch : level.chunks) {
                if (!ch.bounds.adjusted(-1e-9, -1e-9, 1e-9, 1e-9).intersects(cull))
                    continue;
                ++stats_.chunks;
                if (cull.contains(ch.bounds)) { // wholly inside: no clipping
                    flush();
                    painter->drawPolyline(level.points.constData() + ch.first, ch.count);
                    stats_.points += ch.count;
                    continue;
                }
                // Partly inside: only the segments' visible parts (a lane at cell zoom is
                // thousands of pixels long; stroking it whole costs more than clipping).
                for (int k = ch.first + 1; k < ch.first + ch.count; ++k) {
                    QPointF a = level.points[k - 1], b = level.points[k];
                    const QPointF bIn = b;
                    if (!clipSegment(a, b, cull)) {
                        flush();
                        continue;
                    }
                    if (run.isEmpty() || run.back() != a) {
                        flush();
                        run << a;
                    }
                    run << b;
                    if (b != bIn)
                        flush();
                    else if (run.size() >= kRunPoints) { // short strokes rasterise faster than one long one
                        flush();
                        run << b;
                    }
                }
            }
            flush();
        };
        if (casing_.isValid() && casingWidthPx_ > 0 && detailed)
            drawLine(casing_, casingWidthPx_);
        drawLine(colour_, detailed ? widthPx_ : std::min(widthPx_, 1.5));
        if (arrowSpacingPx_ > 0 && arrowMinPpm_ > 0 && ppm >= arrowMinPpm_)
            paintArrows(painter, level, cull, arrowSpacingPx_ / ppm);
        painter->restore();
    }
    painter->save();
    paintOverlay(painter, exposed, ppm);
    painter->restore();
}

void PolylineLayer::paintArrows(QPainter* painter, const PolylineLod::Level& level, const QRectF& cull, double spacing_m)
{
    if (!(spacing_m > 0))
        return;
    const QTransform toDevice = painter->worldTransform();
    painter->resetTransform();
    painter->setPen(QPen(Qt::white, 1.0));
    painter->setBrush(colour_.darker(140));
    for (const PolylineLod::Chunk& ch : level.chunks) {
        if (!ch.bounds.intersects(cull))
            continue;
        double along = ch.startLength_m; // length at the segment's start
        for (int k = ch.first + 1; k < ch.first + ch.count; ++k) {
            const QPointF a = level.points[k - 1], b = level.points[k];
            const double len = std::hypot(b.x() - a.x(), b.y() - a.y());
            // The arrows whose arc length falls on this segment: multiples of spacing_m.
            for (double s = std::ceil(along / spacing_m) * spacing_m; len > 0 && s < along + len; s += spacing_m) {
                const double t = (s - along) / len;
                const QPointF p = a + t * (b - a);
                if (!cull.contains(p))
                    continue;
                if (stats_.arrows >= kMaxArrowsPerFrame)
                    return;
                const QPointF d = toDevice.map(p);
                const QPointF dir = toDevice.map(b) - toDevice.map(a);
                const double dl = std::hypot(dir.x(), dir.y());
                if (dl <= 0)
                    continue;
                const QPointF u = dir / dl, n(-u.y(), u.x());
                const double L = 7, W = 4.5;
                const QPointF tri[3] = {d + u * L, d - u * (L * 0.6) + n * W, d - u * (L * 0.6) - n * W};
                painter->drawPolygon(tri, 3);
                ++stats_.arrows;
            }
            along += len;
        }
    }
}

} // namespace parkbot::ui::map
