#include "parkbot/ui/map/map_layer.hpp"

namespace parkbot::ui::map {

MapLayer::MapLayer(QString id, QString name, qreal zValue, QGraphicsItem* parent)
    : QGraphicsObject(parent)
    , id_(std::move(id))
    , name_(std::move(name))
{
    setZValue(zValue);
    setObjectName(QStringLiteral("layer_") + id_);
    // A layer is a container; it never takes mouse events itself (tools get them).
    setAcceptedMouseButtons(Qt::NoButton);
    setFlag(QGraphicsItem::ItemHasNoContents, false);
}

void MapLayer::reproject(const MapFrame&) {}

QRectF MapLayer::boundingRect() const
{
    return {};
}

void MapLayer::paint(QPainter*, const QStyleOptionGraphicsItem*, QWidget*) {}

void MapLayer::setViewScale(double pxPerMetre)
{
    if (!(pxPerMetre > 0) || pxPerMetre == viewScale_pxPerMetre_)
        return;
    viewScale_pxPerMetre_ = pxPerMetre;
    viewScaleChanged();
}

} // namespace parkbot::ui::map
