#pragma once
// The part of the scene a layer's paint() really has to draw: the exposed rect Qt passes
// (only meaningful with QGraphicsItem::ItemUsesExtendedStyleOption), cut to the painter's
// device mapped back into scene coordinates. QGraphicsView::render() passes an item's whole
// bounding rect as exposed, so a layer that trusted it alone would draw all of itself.

#include <QPaintDevice>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

namespace parkbot::ui::map {

inline QRectF visibleSceneRect(const QPainter* painter, const QStyleOptionGraphicsItem* option)
{
    QRectF r = option ? option->exposedRect : QRectF();
    const QPaintDevice* device = painter->device();
    bool invertible = false;
    const QTransform toScene = painter->worldTransform().inverted(&invertible);
    if (device && invertible) {
        const QRectF onDevice = toScene.mapRect(QRectF(0, 0, device->width(), device->height()));
        r = r.isNull() ? onDevice : r.intersected(onDevice);
    }
    if (painter->hasClipping())
        r = r.intersected(painter->clipBoundingRect());
    return r;
}

} // namespace parkbot::ui::map
