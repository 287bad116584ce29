#include "parkbot/ui/map/grid_background_layer.hpp"

#include "parkbot/ui/map/map_view.hpp"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <cmath>

namespace parkbot::ui::map {

GridBackgroundLayer::GridBackgroundLayer(QGraphicsItem* parent)
    : MapLayer(QStringLiteral("grid"), tr("Grid"), z::kBackground, parent)
{
    // Without it option->exposedRect is the whole 200 km item: ~400 000 lines a frame at
    // cell zoom (measured 280 ms by station_render_bench).
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption);
}

QRectF GridBackgroundLayer::boundingRect() const
{
    const double h = MapView::kSceneHalfExtent_m;
    return {-h, -h, 2 * h, 2 * h};
}

double GridBackgroundLayer::spacingFor(double pixelsPerMetre, double minSpacingPx)
{
    const double want_m = minSpacingPx / std::max(pixelsPerMetre, 1e-9);
    const double p = std::pow(10.0, std::ceil(std::log10(want_m)));
    for (double m : {0.1, 0.2, 0.5, 1.0})
        if (m * p >= want_m)
            return m * p;
    return p;
}

void GridBackgroundLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const double ppm = painter->worldTransform().m11();
    const double step = spacingFor(ppm);
    const QRectF r = option->exposedRect.intersected(boundingRect());
    const long long i0 = static_cast<long long>(std::floor(r.left() / step));
    const long long i1 = static_cast<long long>(std::ceil(r.right() / step));
    const long long j0 = static_cast<long long>(std::floor(r.top() / step));
    const long long j1 = static_cast<long long>(std::ceil(r.bottom() / step));
    QPen minor(QColor(0xc8, 0xd0, 0xc4), 0);
    QPen major(QColor(0xa0, 0xac, 0x9c), 0);
    minor.setCosmetic(true);
    major.setCosmetic(true);
    painter->setRenderHint(QPainter::Antialiasing, false);
    for (long long i = i0; i <= i1; ++i) {
        painter->setPen(i % 5 == 0 ? major : minor);
        painter->drawLine(QPointF(i * step, r.top()), QPointF(i * step, r.bottom()));
    }
    for (long long j = j0; j <= j1; ++j) {
        painter->setPen(j % 5 == 0 ? major : minor);
        painter->drawLine(QPointF(r.left(), j * step), QPointF(r.right(), j * step));
    }
}

} // namespace parkbot::ui::map
