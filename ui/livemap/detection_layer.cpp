#include "parkbot/ui/livemap/detection_layer.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QBuffer>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <cmath>

namespace parkbot::ui::livemap {

namespace {
constexpr int kTooltipThumb_px = 200;
}

/// One detection's marker, in pixels around its position.
class DetectionMarkerItem : public QGraphicsItem {
public:
    explicit DetectionMarkerItem(QGraphicsItem* parent)
        : QGraphicsItem(parent)
    {
        setFlag(QGraphicsItem::ItemIgnoresTransformations, true);
        setAcceptedMouseButtons(Qt::NoButton);
    }
    DetectionOutcome outcome = DetectionOutcome::Pending;
    bool hovered = false;

    QRectF boundingRect() const override
    {
        const double h = DetectionLayer::kMarker_px / 2 + 5;
        return {-h, -h, 2 * h, 2 * h};
    }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override
    {
        const double h = DetectionLayer::kMarker_px / 2;
        if (hovered) {
            painter->setRenderHint(QPainter::Antialiasing, true);
            painter->setPen(QPen(Qt::white, 5));
            painter->setBrush(Qt::NoBrush);
            painter->drawEllipse(QPointF(0, 0), h + 2, h + 2);
            painter->setPen(QPen(Qt::black, 2));
            painter->drawEllipse(QPointF(0, 0), h + 2, h + 2);
        }
        paintOutcomeMarker(*painter, outcome, QRectF(-h, -h, 2 * h, 2 * h));
    }
};

/// Where a rake cycle ended: a small ring with a check (picked) or a cross (missed).
class PickupMarkerItem : public QGraphicsItem {
public:
    explicit PickupMarkerItem(QGraphicsItem* parent)
        : QGraphicsItem(parent)
    {
        setFlag(QGraphicsItem::ItemIgnoresTransformations, true);
        setAcceptedMouseButtons(Qt::NoButton);
    }
    bool picked = false;

    QRectF boundingRect() const override { return {-10, -10, 20, 20}; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override
    {
        painter->setRenderHint(QPainter::Antialiasing, true);
        painter->setPen(QPen(Qt::black, 2));
        painter->setBrush(Qt::white);
        painter->drawEllipse(QPointF(0, 0), 8, 8);
        painter->setPen(QPen(picked ? QColor(0x1b, 0x8a, 0x2e) : QColor(0xd3, 0x2f, 0x2f), 2.5, Qt::SolidLine, Qt::RoundCap));
        if (picked) {
            painter->drawLine(QPointF(-4, 0), QPointF(-1, 3.5));
            painter->drawLine(QPointF(-1, 3.5), QPointF(4.5, -3.5));
        } else {
            painter->drawLine(QPointF(-3.5, -3.5), QPointF(3.5, 3.5));
            painter->drawLine(QPointF(-3.5, 3.5), QPointF(3.5, -3.5));
        }
    }
};

DetectionLayer::DetectionLayer(const map::MapFrame& frame, QGraphicsItem* parent)
    : MapLayer(QStringLiteral("detections"), tr("Detections and pickups"), map::z::kDetections, parent)
    , frame_(frame)
{
    setFlag(QGraphicsItem::ItemHasNoContents, true);
}

// Qt drops an event filter by itself when either side is destroyed.
DetectionLayer::~DetectionLayer() = default;

DetectionOutcome DetectionLayer::outcome(quint32 id) const
{
    const auto it = detections_.constFind(id);
    return it == detections_.cend() ? DetectionOutcome::Pending : it->outcome;
}

QGraphicsItem* DetectionLayer::markerItem(quint32 id) const
{
    const auto it = detections_.constFind(id);
    return it == detections_.cend() ? nullptr : it->marker;
}

QGraphicsItem* DetectionLayer::pickupItem(quint32 id) const
{
    const auto it = detections_.constFind(id);
    return it == detections_.cend() ? nullptr : it->pickup;
}

void DetectionLayer::addDetection(quint32 id, double t_s, const GeoPoint& position, double p_trash, const QImage& thumbnail)
{
    if (!std::isfinite(position.lat_deg) || !std::isfinite(position.lon_deg))
        return;
    Detection& d = detections_[id];
    d.t_s = t_s;
    d.position = position;
    d.p_trash = p_trash;
    if (!thumbnail.isNull())
        d.thumbnail = thumbnail;
    if (!d.marker) {
        d.marker = new DetectionMarkerItem(this);
        d.marker->setZValue(1);
    }
    refresh(id);
}

void DetectionLayer::setThumbnail(quint32 id, const QImage& thumbnail)
{
    const auto it = detections_.find(id);
    if (it != detections_.end())
        it->thumbnail = thumbnail;
}

bool DetectionLayer::setOutcome(quint32 id, DetectionOutcome outcome)
{
    const auto it = detections_.find(id);
    if (it == detections_.end())
        return false;
    it->outcome = outcome;
    refresh(id);
    return true;
}

void DetectionLayer::addPickupResult(quint32 id, double t_s, const GeoPoint& position, bool picked)
{
    if (!std::isfinite(position.lat_deg) || !std::isfinite(position.lon_deg))
        return;
    if (!detections_.contains(id))
        addDetection(id, t_s, position, std::nan(""));
    Detection& d = detections_[id];
    d.hasPickup = true;
    d.picked = picked;
    d.pickup_t_s = t_s;
    d.pickupPosition = position;
    d.outcome = picked ? DetectionOutcome::Picked : DetectionOutcome::Missed;
    if (!d.pickup) {
        d.pickup = new PickupMarkerItem(this);
        d.pickup->setZValue(2); // a badge over its detection's marker when they are close
    }
    refresh(id);
}

void DetectionLayer::clear()
{
    for (Detection& d : detections_) {
        delete d.marker;
        delete d.pickup;
    }
    detections_.clear();
    hovered_.reset();
    pressed_.reset();
}

void DetectionLayer::refresh(quint32 id)
{
    Detection& d = detections_[id];
    d.marker->outcome = d.outcome;
    d.marker->setPos(frame_.toScene(d.position));
    d.marker->update();
    if (d.pickup) {
        d.pickup->picked = d.picked;
        d.pickup->setPos(frame_.toScene(d.pickupPosition));
        d.pickup->update();
    }
}

void DetectionLayer::reproject(const map::MapFrame& frame)
{
    frame_ = frame;
    for (auto it = detections_.begin(); it != detections_.end(); ++it)
        refresh(it.key());
}

QString DetectionLayer::toolTipHtml(quint32 id) const
{
    const auto it = detections_.constFind(id);
    if (it == detections_.cend())
        return {};
    const Detection& d = *it;
    const QString p = std::isfinite(d.p_trash) ? decimal(d.p_trash, 2) : tr("unknown");
    QString html = QStringLiteral("<p style='font-size:large'><b>%1</b></p>")
                       .arg(tr("Detection %1: %2").arg(id).arg(outcomeText(d.outcome)).toHtmlEscaped());
    html += QStringLiteral("<p>%1<br>%2</p>")
                .arg(tr("p(trash) %1").arg(p).toHtmlEscaped(), tr("at t = %1 s").arg(decimal(d.t_s, 1)).toHtmlEscaped());
    if (d.hasPickup)
        html += QStringLiteral("<p>%1</p>").arg((d.picked ? tr("Pickup: picked at t = %1 s") : tr("Pickup: missed at t = %1 s")).arg(decimal(d.pickup_t_s, 1)).toHtmlEscaped());
    if (!d.thumbnail.isNull()) {
        const QImage small = d.thumbnail.width() > kTooltipThumb_px || d.thumbnail.height() > kTooltipThumb_px
                                 ? d.thumbnail.scaled(kTooltipThumb_px, kTooltipThumb_px, Qt::KeepAspectRatio, Qt::SmoothTransformation)
                                 : d.thumbnail;
        QByteArray png;
        QBuffer buffer(&png);
        buffer.open(QIODevice::WriteOnly);
        small.save(&buffer, "PNG");
        html += QStringLiteral("<img src=\"data:image/png;base64,%1\" width=\"%2\" height=\"%3\">")
                    .arg(QString::fromLatin1(png.toBase64()))
                    .arg(small.width())
                    .arg(small.height());
    } else {
        html += QStringLiteral("<p><i>%1</i></p>").arg(tr("no thumbnail received").toHtmlEscaped());
    }
    return html;
}

std::optional<quint32> DetectionLayer::detectionAt(const QGraphicsView* view, QPoint viewportPos) const
{
    std::optional<quint32> best;
    if (!isVisible()) // hidden from the layer list: not hoverable either
        return best;
    double bestD2 = (kMarker_px / 2 + 3) * (kMarker_px / 2 + 3);
    for (auto it = detections_.cbegin(); it != detections_.cend(); ++it) {
        if (!it->marker)
            continue;
        const QPointF v = view->mapFromScene(it->marker->scenePos());
        const double dx = v.x() - viewportPos.x();
        const double dy = v.y() - viewportPos.y();
        const double d2 = dx * dx + dy * dy;
        if (d2 <= bestD2) {
            bestD2 = d2;
            best = it.key();
        }
    }
    return best;
}

QVariant DetectionLayer::itemChange(GraphicsItemChange change, const QVariant& value)
{
    if (change == ItemSceneHasChanged)
        watchViews();
    return MapLayer::itemChange(change, value);
}

void DetectionLayer::watchViews()
{
    if (!scene())
        return;
    for (QGraphicsView* v : scene()->views()) {
        bool known = false;
        for (const Watched& w : watched_)
            known = known || w.view == v;
        if (!known) {
            v->viewport()->installEventFilter(this);
            v->viewport()->setMouseTracking(true); // hover without a button held
            watched_.append({v, v->viewport()});
        }
    }
}

QGraphicsView* DetectionLayer::viewOf(QObject* viewport) const
{
    for (const Watched& w : watched_)
        if (w.view && w.viewport && w.viewport == viewport)
            return w.view;
    return nullptr;
}

bool DetectionLayer::eventFilter(QObject* watched, QEvent* event)
{
    const QEvent::Type type = event->type();
    if (type != QEvent::MouseMove && type != QEvent::MouseButtonPress && type != QEvent::MouseButtonRelease &&
        type != QEvent::ToolTip && type != QEvent::Leave)
        return false;
    QGraphicsView* view = viewOf(watched);
    if (!view || detections_.isEmpty())
        return false;
    const auto setHovered = [this](std::optional<quint32> id) {
        if (id == hovered_)
            return;
        if (hovered_ && detections_.contains(*hovered_)) {
            detections_[*hovered_].marker->hovered = false;
            detections_[*hovered_].marker->update();
        }
        hovered_ = id;
        if (id) {
            detections_[*id].marker->hovered = true;
            detections_[*id].marker->update();
            emit detectionHovered(*id);
        } else {
            emit hoverEnded();
        }
    };
    switch (type) {
    case QEvent::MouseMove: {
        const auto* e = static_cast<QMouseEvent*>(event);
        setHovered(detectionAt(view, e->position().toPoint()));
        return false;
    }
    case QEvent::Leave: setHovered(std::nullopt); return false;
    case QEvent::MouseButtonPress: {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton) {
            pressPos_ = e->position().toPoint();
            pressed_ = detectionAt(view, pressPos_);
        }
        return false; // the view still pans from here
    }
    case QEvent::MouseButtonRelease: {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton && pressed_) {
            const QPoint pos = e->position().toPoint();
            const std::optional<quint32> id = detectionAt(view, pos);
            if ((pos - pressPos_).manhattanLength() <= kClickSlop_px && id == pressed_)
                emit detectionClicked(*id);
            pressed_.reset();
        }
        return false;
    }
    case QEvent::ToolTip: {
        const auto* e = static_cast<QHelpEvent*>(event);
        const std::optional<quint32> id = detectionAt(view, e->pos());
        if (!id)
            return false;
        const QPoint c = view->mapFromScene(detections_[*id].marker->scenePos());
        const int r = static_cast<int>(kMarker_px / 2) + 3;
        QToolTip::showText(e->globalPos(), toolTipHtml(*id), view->viewport(), QRect(c.x() - r, c.y() - r, 2 * r, 2 * r));
        return true;
    }
    default: return false;
    }
}

} // namespace parkbot::ui::livemap
