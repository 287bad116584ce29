#include "parkbot/ui/livemap/detection_outcome.hpp"

#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

#include <algorithm>

namespace parkbot::ui::livemap {

QString outcomeText(DetectionOutcome outcome)
{
    switch (outcome) {
    case DetectionOutcome::Pending: return QCoreApplication::translate("DetectionOutcome", "pending");
    case DetectionOutcome::Picked: return QCoreApplication::translate("DetectionOutcome", "picked");
    case DetectionOutcome::Missed: return QCoreApplication::translate("DetectionOutcome", "missed");
    case DetectionOutcome::False: return QCoreApplication::translate("DetectionOutcome", "false");
    }
    return {};
}

QColor outcomeColour(DetectionOutcome outcome)
{
    switch (outcome) {
    case DetectionOutcome::Pending: return QColor(0xff, 0xc8, 0x00); // amber
    case DetectionOutcome::Picked: return QColor(0x1b, 0x8a, 0x2e);  // green
    case DetectionOutcome::Missed: return QColor(0xd3, 0x2f, 0x2f);  // red
    case DetectionOutcome::False: return QColor(0x7b, 0x1f, 0xa2);   // purple
    }
    return Qt::black;
}

QString outcomeGlyph(DetectionOutcome outcome)
{
    switch (outcome) {
    case DetectionOutcome::Pending: return QStringLiteral("?");
    case DetectionOutcome::Picked: return QStringLiteral("\u2713"); // check mark
    case DetectionOutcome::Missed: return QStringLiteral("\u2717"); // ballot x
    case DetectionOutcome::False: return QStringLiteral("F");
    }
    return {};
}

void paintOutcomeMarker(QPainter& painter, DetectionOutcome outcome, const QRectF& box)
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    const QRectF r = box.adjusted(1.5, 1.5, -1.5, -1.5);
    const QPointF c = r.center();
    QPainterPath shape;
    switch (outcome) {
    case DetectionOutcome::Pending: {
        QPolygonF tri;
        tri << QPointF(c.x(), r.top()) << r.bottomRight() << r.bottomLeft();
        shape.addPolygon(tri);
        shape.closeSubpath();
        break;
    }
    case DetectionOutcome::Picked: shape.addEllipse(r); break;
    case DetectionOutcome::Missed: shape.addRect(r.adjusted(1, 1, -1, -1)); break;
    case DetectionOutcome::False: {
        QPolygonF dia;
        dia << QPointF(c.x(), r.top()) << QPointF(r.right(), c.y()) << QPointF(c.x(), r.bottom()) << QPointF(r.left(), c.y());
        shape.addPolygon(dia);
        shape.closeSubpath();
        break;
    }
    }
    painter.setPen(QPen(Qt::black, 2.0));
    painter.setBrush(outcomeColour(outcome));
    painter.drawPath(shape);
    QFont f = painter.font();
    f.setBold(true);
    f.setPixelSize(std::max(8, static_cast<int>(r.height() * 0.62)));
    painter.setFont(f);
    painter.setPen(outcome == DetectionOutcome::Pending ? Qt::black : Qt::white);
    QRectF textBox = r;
    if (outcome == DetectionOutcome::Pending)
        textBox.setTop(r.top() + r.height() * 0.3); // the triangle's body is low
    painter.drawText(textBox, Qt::AlignCenter, outcomeGlyph(outcome));
    painter.restore();
}

QIcon outcomeIcon(DetectionOutcome outcome, int px)
{
    QPixmap pm(px, px);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    paintOutcomeMarker(p, outcome, QRectF(0, 0, px, px));
    p.end();
    return QIcon(pm);
}

DetectionOutcome outcomeFromPickupResult(std::uint8_t result)
{
    return result == 0 ? DetectionOutcome::Picked : DetectionOutcome::Missed;
}

} // namespace parkbot::ui::livemap
