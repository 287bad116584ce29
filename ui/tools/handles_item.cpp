#include "parkbot/ui/tools/handles_item.hpp"

#include "parkbot/ui/map/map_layer.hpp"

#include <QGraphicsScene>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

namespace parkbot::ui::tools {

HandlesItem::HandlesItem(QGraphicsItem* parent)
    : QGraphicsObject(parent)
{
    setZValue(map::z::kEditor);
    setAcceptedMouseButtons(Qt::NoButton); // the tools take the mouse through MapView
}

void HandlesItem::setHandles(std::vector<Handle> handles)
{
    handles_ = std::move(handles);
    update();
}

void HandlesItem::setRubberBand(QPolygonF polyline, bool closed)
{
    rubber_ = std::move(polyline);
    rubberClosed_ = closed;
    update();
}

QRectF HandlesItem::boundingRect() const
{
    // Handles have a pixel size at any zoom, so a tight scene rect would change with the
    // zoom; the item covers the scene and culls against the exposed rect itself.
    return scene() ? scene()->sceneRect() : QRectF(-1e5, -1e5, 2e5, 2e5);
}

void HandlesItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const QTransform toDevice = painter->worldTransform();
    const QRectF exposed = toDevice.mapRect(option->exposedRect).adjusted(-20, -20, 20, 20);
    painter->save();
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing, true);

    if (rubber_.size() >= 1) {
        const QPolygonF line = toDevice.map(rubber_);
        // A white casing under a black line reads over grass, imagery and the grid.
        painter->setPen(QPen(Qt::white, 5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter->drawPolyline(line);
        painter->setPen(QPen(Qt::black, 2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter->drawPolyline(line);
        if (rubberClosed_ && line.size() >= 3) {
            painter->setPen(QPen(Qt::black, 2, Qt::DashLine));
            painter->drawLine(line.back(), line.front());
        }
    }

    for (const Handle& h : handles_) {
        const QPointF c = toDevice.map(h.scene);
        if (!exposed.contains(c))
            continue;
        switch (h.kind) {
        case Handle::Kind::Vertex:
        case Handle::Kind::Drawn: {
            const double s = h.selected ? kVertexSizePx + 4 : kVertexSizePx;
            painter->setPen(QPen(Qt::black, h.selected ? 3 : 2));
            painter->setBrush(h.selected ? QColor(0x00, 0x5f, 0xcc) : QColor(Qt::white));
            painter->drawRect(QRectF(c.x() - s / 2, c.y() - s / 2, s, s));
            break;
        }
        case Handle::Kind::Midpoint: {
            const double r = kMidpointSizePx / 2;
            painter->setPen(QPen(Qt::black, 1.5));
            painter->setBrush(QColor(255, 255, 255, 235));
            painter->drawEllipse(c, r, r);
            painter->setPen(QPen(Qt::black, 2));
            painter->drawLine(QPointF(c.x() - r + 3, c.y()), QPointF(c.x() + r - 3, c.y()));
            painter->drawLine(QPointF(c.x(), c.y() - r + 3), QPointF(c.x(), c.y() + r - 3));
            break;
        }
        case Handle::Kind::Centre: {
            const double r = kCentreSizePx / 2;
            painter->setPen(QPen(Qt::black, 2));
            painter->setBrush(QColor(255, 214, 0));
            painter->drawEllipse(c, r, r);
            // Four arrow heads: "move".
            const double a = r - 3, w = 3;
            painter->setBrush(Qt::black);
            painter->setPen(Qt::NoPen);
            for (int k = 0; k < 4; ++k) {
                const double dx = k == 0 ? 1 : k == 1 ? -1 : 0;
                const double dy = k == 2 ? 1 : k == 3 ? -1 : 0;
                QPolygonF tip;
                tip << QPointF(c.x() + dx * a, c.y() + dy * a)
                    << QPointF(c.x() + dx * (a - 4) - dy * w, c.y() + dy * (a - 4) - dx * w)
                    << QPointF(c.x() + dx * (a - 4) + dy * w, c.y() + dy * (a - 4) + dx * w);
                painter->drawPolygon(tip);
            }
            break;
        }
        }
    }
    painter->restore();
}

} // namespace parkbot::ui::tools
