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
    lod_.append(p);
    const QRectF b = lod_.bounds();
    if (b != bounds_) {
        prepareGeometryChange();
        bounds_ = b;
    }
    update(); // MapView repaints whole viewports; the paint itself is culled

}

void TrailLayer::clear()
{
    prepareGeometryChange();
    geo_.clear();
    t_s_.clear();
    lod_.clear();
    bounds_ = {};
    update();
}

void TrailLayer::reproject(const map::MapFrame& frame)
{
    frame_ = frame;
    prepareGeometryChange();
    lod_.clear();
    for (const GeoPoint& g : geo_)
        lod_.append(frame_.toScene(g));
    bounds_ = lod_.bounds();
    update();
}

QRectF TrailLayer::boundingRect() const
{
    if (lod_.empty())
        return {};
    // The pen is cosmetic (pixels): pad by what it covers at the widest zoom the view allows.
    const double pad = kCasingWidth_px / map::MapView::kMinPixelsPerMetre;
    return bounds_.adjusted(-pad, -pad, pad, pad);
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
    const std::size_t handed = lod_.visit(level, exposed, [&](const QPointF* pts, int n) {
        for (int i = 0; i + 1 < n; i += kStrokePiece - 1) {
            const int count = std::min(kStrokePiece, n - i);
            pieces.emplace_back(int(device.size()), count);
            for (int k = 0; k < count; ++k)
                device.append(toDevice.map(pts[i + k]));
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
