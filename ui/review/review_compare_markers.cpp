#include "parkbot/ui/review/review_compare_markers.hpp"

#include "parkbot/ui/map/map_frame.hpp"

#include <QBrush>
#include <QFont>
#include <QGraphicsEllipseItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QPen>

namespace parkbot::ui::review {

namespace {
constexpr double kSize_px = 22;
}

ReviewCompareMarkers::ReviewCompareMarkers(QGraphicsItem* parent)
    : MapLayer(QStringLiteral("compareMarkers"), tr("Compared trials at the replay's time"), map::z::kRobot, parent)
{
    const QRectF box(-kSize_px / 2, -kSize_px / 2, kSize_px, kSize_px);
    shapes_[0] = new QGraphicsEllipseItem(box, this);
    shapes_[0]->setBrush(QColor(0x15, 0x65, 0xc0));
    shapes_[1] = new QGraphicsRectItem(box, this);
    shapes_[1]->setBrush(QColor(0xe6, 0x7e, 0x00));
    QFont f;
    f.setBold(true);
    f.setPixelSize(15);
    for (int i = 0; i < 2; ++i) {
        shapes_[i]->setPen(QPen(Qt::black, 2));
        shapes_[i]->setFlag(QGraphicsItem::ItemIgnoresTransformations, true);
        shapes_[i]->setVisible(false);
        const QString letter = i == 0 ? tr("A", "trial A on the comparison map") : tr("B", "trial B on the comparison map");
        letters_[i] = new QGraphicsSimpleTextItem(letter, shapes_[i]);
        letters_[i]->setFont(f);
        letters_[i]->setBrush(i == 0 ? Qt::white : Qt::black);
        const QRectF b = letters_[i]->boundingRect();
        letters_[i]->setPos(-b.width() / 2, -b.height() / 2);
    }
}

void ReviewCompareMarkers::setPosition(int which, const std::optional<GeoPoint>& position, const map::MapFrame& frame)
{
    geo_[which] = position;
    shapes_[which]->setVisible(position.has_value());
    if (position)
        shapes_[which]->setPos(frame.toScene(*position));
}

std::optional<QPointF> ReviewCompareMarkers::scenePos(int which) const
{
    if (!geo_[which])
        return std::nullopt;
    return shapes_[which]->scenePos();
}

void ReviewCompareMarkers::reproject(const map::MapFrame& frame)
{
    for (int i = 0; i < 2; ++i)
        setPosition(i, geo_[i], frame);
}

} // namespace parkbot::ui::review
