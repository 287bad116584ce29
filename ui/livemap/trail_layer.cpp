#include "parkbot/ui/livemap/trail_layer.hpp"

#include "parkbot/ui/map/map_view.hpp"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkbot::ui::livemap {

namespace {
constexpr double kPenWidth_px = 3.0;
constexpr double kCasingWidth_px = 5.0;
constexpr std::size_t kSmoothPointLimit = 200;
} // namespace

TrailLayer::TrailLayer(const map::MapFrame& frame, QGraphicsItem* parent)
    : MapLayer(QStringLiteral("trail"), tr("Trail"), map::z::kTrail, parent)
    , frame_(frame)
{
    // exposedRect is only filled in with this flag; culling relies on it.
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true);
}

double TrailLayer::lastTime_s() const
{
    return t_s_.empty() ? std::numeric_limits<double>::quiet_NaN() : t_s_.back();
}

int TrailLayer::levelForScale(double pixelsPerMetre) const
{
    return lod_.levelFor(std::max(kMinTolerance_m, kTolerance_px / std::max(1e-9, pixelsPerMetre)));
}

void TrailLayer::append(const GeoPoint& position, double t_s)
{
    if (!std::isfinite(position.lat_deg) || !std::isfinite(position.lon_deg))
        return;
    if (!t_s_.empty() && t_s < t_s_.back())
        clear();
    geo_.push_back(position);
    t_s_.push_back(t_s);
    const QPointF p = frame_.toScene(position);
    // What the new point changes on screen: the drawn level's open end, from its last kept
    // point through the previous newest point to this one (IncrementalPolylineLod::lastKept).
    const bool first = lod_.empty();
    const int level = levelForScale(viewScale_pxPerMetre());
    const QPointF anchor = first ? p : lod_.lastKept(level);
    const QPointF previous = first ? p : lod_.last();
    if (first)
        prepareGeometryChange(); // from no bounding rect to the scene's
    lod_.append(p);
    // (QRectF::united drops empty rects, so the corners are taken by hand.)
    const double pad = (kCasingWidth_px + 2.0) / viewScale_pxPerMetre();
    const double x0 = std::min({p.x(), previous.x(), anchor.x()}), x1 = std::max({p.x(), previous.x(), anchor.x()});
    const double y0 = std::min({p.y(), previous.y(), anchor.y()}), y1 = std::max({p.y(), previous.y(), anchor.y()});
    update(QRectF(QPointF(x0 - pad, y0 - pad), QPointF(x1 + pad, y1 + pad)));
}

void TrailLayer::clear()
{
    prepareGeometryChange();
    geo_.clear();
    t_s_.clear();
    lod_.clear();
    update();
}

void TrailLayer::reproject(const map::MapFrame& frame)
{
    frame_ = frame;
    prepareGeometryChange();
    lod_.clear();
    for (const GeoPoint& g : geo_)
        lod_.append(frame_.toScene(g));
    update();
}

QRectF TrailLayer::boundingRect() const
{
    if (lod_.empty())
        return {};
    // The whole scene, like the editor's handles: a bounding rect that grew with the trail
    // would repaint the whole layer (prepareGeometryChange) at every growth, and the paint
    // culls itself to the exposed rect (ItemUsesExtendedStyleOption) chunk by chunk anyway.
    if (scene())
        return scene()->sceneRect();
    const double pad = (kCasingWidth_px + 2.0) / viewScale_pxPerMetre();
    return lod_.bounds().adjusted(-pad, -pad, pad, pad);
}

void TrailLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    lastPainted_ = 0;
    if (lod_.size() < 2)
        return;
    const double ppm = QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    const int level = levelForScale(ppm);
    const double padScene = kCasingWidth_px / std::max(1e-9, ppm);
    const QRectF exposed = option->exposedRect.adjusted(-padScene, -padScene, padScene, padScene);

    painter->setRenderHint(QPainter::Antialiasing, true);
    // Bevel joins and flat caps: round ones cost ~2x in the raster engine's stroker and are not
    // visible at 3-5 px (station_render_bench, trail at cell zoom).
    const QPen casing(QColor(255, 255, 255, 220), kCasingWidth_px, Qt::SolidLine, Qt::FlatCap, Qt::BevelJoin);
    const QPen line(QColor(0x4a, 0x14, 0x8c), kPenWidth_px, Qt::SolidLine, Qt::FlatCap, Qt::BevelJoin);
    // A light casing under a dark line keeps the trail readable over grass, imagery and the
    // green coverage cells. The points are mapped to pixels once and stroked without a
    // transform: a cosmetic pen under a 100 px/m world transform is stroked through the
    // transform for every segment.
    const QTransform toDevice = painter->worldTransform();
    QPolygonF device;
    std::vector<std::pair<int, int>> pieces; // offset, count in `device`
    // Pieces end at fixed indices of the level (multiples of kStrokePiece - 1), wherever a run
    // starts: the map repaints small rects, and a piece boundary (flat caps, no bevel) that moved
    // with the rect would draw a turn differently from the full paint beside it.
    const QPointF* level0 = lod_.keptPoints(level);
    const std::size_t levelCount = lod_.keptCount(level);
    constexpr std::ptrdiff_t kStep = kStrokePiece - 1;
    const std::size_t handed = lod_.visit(level, exposed, [&](const QPointF* pts, int n) {
        const bool inLevel = level0 && pts >= level0 && pts < level0 + levelCount; // else the open end
        const std::ptrdiff_t first = inLevel ? pts - level0 : 0;
        for (int i = 0; i + 1 < n;) {
            const std::ptrdiff_t boundary = ((first + i) / kStep + 1) * kStep;
            const int last = static_cast<int>(std::min<std::ptrdiff_t>(n - 1, boundary - first));
            pieces.emplace_back(int(device.size()), last - i + 1);
            for (int k = i; k <= last; ++k)
                device.append(toDevice.map(pts[k]));
            i = last;
        }
    });
    painter->save();
    painter->resetTransform();
    // Antialiased wide strokes cost ~10x (station_render_bench, 864 points at cell zoom: 25 ms
    // with, 2.8 ms without): smooth only a short trail piece, where it shows and costs little.
    painter->setRenderHint(QPainter::Antialiasing, handed <= kSmoothPointLimit);
    for (const QPen& pen : {casing, line}) {
        painter->setPen(pen);
        for (const auto& [offset, count] : pieces)
            painter->drawPolyline(device.constData() + offset, count);
    }
    painter->restore();
    lastPainted_ = handed;
}

} // namespace parkbot::ui::livemap
