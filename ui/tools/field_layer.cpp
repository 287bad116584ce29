#include "parkbot/ui/tools/field_layer.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QGraphicsScene>
#include <QPainter>
#include <QPainterPath>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::tools {

using models::RingRef;

namespace {

// Text on an opaque plate, in device pixels, centred on c.
void drawLabel(QPainter* painter, QPointF c, const QString& text, bool bold)
{
    QFont font = painter->font();
    font.setBold(bold);
    font.setPointSizeF(std::max(9.0, font.pointSizeF()));
    painter->setFont(font);
    const QFontMetricsF fm(font);
    const QStringList lines = text.split(QLatin1Char('\n'));
    double w = 0;
    for (const QString& l : lines)
        w = std::max(w, fm.horizontalAdvance(l));
    const QRectF plate(c.x() - w / 2 - 5, c.y() - lines.size() * fm.height() / 2 - 3, w + 10,
                       lines.size() * fm.height() + 6);
    painter->setPen(QPen(Qt::black, 1));
    painter->setBrush(QColor(255, 255, 255, 235));
    painter->drawRoundedRect(plate, 3, 3);
    painter->setPen(Qt::black);
    painter->drawText(plate, Qt::AlignCenter, text);
}

constexpr double kLabelGapPx = 4; // between a ring's lowest point and its name plate

} // namespace

MapLabelItem::MapLabelItem(QString text, bool bold, QGraphicsItem* parent)
    : QGraphicsObject(parent)
{
    setFlag(QGraphicsItem::ItemIgnoresTransformations, true);
    setZValue(kZ);
    setAcceptedMouseButtons(Qt::NoButton); // clicks go to the map's tools underneath
    setText(text, bold);
}

void MapLabelItem::setText(const QString& text, bool bold)
{
    prepareGeometryChange();
    text_ = text;
    font_ = QFont();
    font_.setBold(bold);
    font_.setPointSizeF(std::max(9.0, font_.pointSizeF()));
    const QFontMetricsF fm(font_);
    const QStringList lines = text.split(QLatin1Char('\n'));
    double w = 0;
    for (const QString& l : lines)
        w = std::max(w, fm.horizontalAdvance(l));
    const double h = static_cast<double>(lines.size()) * fm.lineSpacing();
    plate_ = QRectF(-std::ceil(w / 2) - 6, kLabelGapPx, std::ceil(w) + 12, std::ceil(h) + 6);
    update();
}

void MapLabelItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(QPen(Qt::black, 1));
    painter->setBrush(QColor(255, 255, 255, 240));
    painter->drawRoundedRect(plate_.adjusted(0.5, 0.5, -0.5, -0.5), 3, 3);
    painter->setFont(font_);
    painter->setPen(Qt::black);
    painter->drawText(plate_, Qt::AlignCenter, text_);
}

FieldLayer::FieldLayer(models::FieldDraft* draft, const map::MapFrame& frame, QGraphicsItem* parent)
    : MapLayer(QStringLiteral("field"), tr("Field and obstacles"), map::z::kField, parent)
    , draft_(draft)
    , frame_(frame)
{
    // The field changes rarely but the map repaints under the robot at every move: paint it
    // from a device-space cache (Qt caches only the part in view for an item larger than the
    // view; MapView keeps QPixmapCache large enough for all such layers).
    setCacheMode(QGraphicsItem::DeviceCoordinateCache);
    connect(draft, &models::FieldDraft::changed, this, [this] {
        // A highlighted problem belongs to the check before this change.
        highlight_.reset();
        rebuild();
    });
    rebuild();
}

FieldLayer::~FieldLayer()
{
    for (const QPointer<MapLabelItem>& l : labels_)
        delete l.data();
}

std::vector<MapLabelItem*> FieldLayer::labels() const
{
    std::vector<MapLabelItem*> out;
    for (const QPointer<MapLabelItem>& l : labels_)
        if (l)
            out.push_back(l.data());
    return out;
}

QVariant FieldLayer::itemChange(GraphicsItemChange change, const QVariant& value)
{
    if (change == ItemSceneHasChanged) {
        QGraphicsScene* scene = value.value<QGraphicsScene*>();
        for (const QPointer<MapLabelItem>& l : labels_) {
            if (!l)
                continue;
            if (l->scene() && l->scene() != scene)
                l->scene()->removeItem(l);
            if (scene && !l->scene())
                scene->addItem(l);
        }
    } else if (change == ItemVisibleHasChanged) {
        for (const QPointer<MapLabelItem>& l : labels_)
            if (l)
                l->setVisible(value.toBool());
    }
    return MapLayer::itemChange(change, value);
}

void FieldLayer::syncLabels()
{
    // One plate per ring, hanging below the ring's lowest point: beside the ring, never over
    // a small obstacle, and never cut off, whatever the zoom.
    struct Want {
        QString text;
        bool bold;
        QPointF anchor;
    };
    std::vector<Want> want;
    if (draft_ && boundary_.size() >= 3) {
        const QString name = QString::fromStdString(draft_->name());
        const QString area = draft_->areaDefined() ? tr("%1 m²").arg(decimal(draft_->area_m2(), 1)) : tr("area undefined");
        const QRectF b = boundary_.boundingRect();
        // The field's name just inside its top edge, clear of the obstacles' plates.
        want.push_back({(name.isEmpty() ? tr("Field") : name) + QLatin1Char('\n') + area, true, QPointF(b.center().x(), b.top())});
    }
    for (int i = 0; draft_ && i < static_cast<int>(obstacles_.size()); ++i) {
        const QPolygonF& ring = obstacles_[static_cast<std::size_t>(i)];
        if (ring.size() < 3)
            continue;
        const QRectF b = ring.boundingRect();
        want.push_back({draft_->ringLabel(RingRef::obstacle(i)), false, QPointF(b.center().x(), b.bottom())});
    }
    labels_.erase(std::remove_if(labels_.begin(), labels_.end(), [](const QPointer<MapLabelItem>& l) { return !l; }),
                  labels_.end());
    while (labels_.size() > want.size()) {
        delete labels_.back().data();
        labels_.pop_back();
    }
    for (std::size_t k = 0; k < want.size(); ++k) {
        if (k == labels_.size()) {
            auto* l = new MapLabelItem(want[k].text, want[k].bold);
            l->setVisible(isVisible());
            if (scene())
                scene()->addItem(l);
            labels_.emplace_back(l);
        } else if (labels_[k]->text() != want[k].text) {
            labels_[k]->setText(want[k].text, want[k].bold);
        }
        labels_[k]->setPos(want[k].anchor);
    }
}

void FieldLayer::reproject(const map::MapFrame& frame)
{
    frame_ = frame;
    rebuild();
}

QPointF FieldLayer::toScene(Point2 local_m) const
{
    return draft_ ? frame_.toScene(draft_->frame(), local_m) : map::MapFrame::localToScene(local_m);
}

Point2 FieldLayer::toLocal(QPointF scene) const
{
    return draft_ ? frame_.toLocal(draft_->frame(), scene) : map::MapFrame::sceneToLocal(scene);
}

QPolygonF FieldLayer::toScene(const Ring& ring) const
{
    QPolygonF out;
    out.reserve(static_cast<qsizetype>(ring.size()));
    for (const Point2& p : ring)
        out << toScene(p);
    return out;
}

QPolygonF FieldLayer::sceneRing(RingRef ring) const
{
    if (previewRing_ && *previewRing_ == ring)
        return preview_;
    if (ring.isBoundary())
        return boundary_;
    return ring.index >= 0 && ring.index < static_cast<int>(obstacles_.size()) ? obstacles_[static_cast<std::size_t>(ring.index)]
                                                                            : QPolygonF();
}

QRectF FieldLayer::sceneExtent() const
{
    QRectF r = boundary_.boundingRect();
    for (const QPolygonF& o : obstacles_)
        r = r.isNull() ? o.boundingRect() : r.united(o.boundingRect());
    return r;
}

void FieldLayer::setPreview(RingRef ring, const Ring& preview_m)
{
    previewRing_ = ring;
    preview_ = toScene(preview_m);
    prepareGeometryChange();
    bounds_ = sceneExtent().united(preview_.boundingRect());
    update();
}

void FieldLayer::clearPreview()
{
    previewRing_.reset();
    preview_.clear();
    rebuild();
}

QRectF FieldLayer::setHighlight(std::optional<models::DraftProblem> problem)
{
    highlight_ = std::move(problem);
    update();
    if (!highlight_)
        return {};
    QRectF rect;
    if (highlight_->ring)
        rect = sceneRing(*highlight_->ring).boundingRect();
    if (highlight_->at_m) {
        const QPointF c = toScene(*highlight_->at_m);
        // Show the spot with some ground around it (at least 10 m across).
        QRectF spot(c.x() - 5, c.y() - 5, 10, 10);
        if (highlight_->edge && highlight_->ring) {
            const QPolygonF r = sceneRing(*highlight_->ring);
            for (std::optional<int> e : {highlight_->edge, highlight_->otherEdge})
                if (e && *e < r.size()) {
                    spot = spot.united(QRectF(r[*e], r[(*e + 1) % r.size()]).normalized());
                }
        }
        rect = spot;
    }
    if (rect.isNull())
        rect = sceneExtent();
    return rect;
}

void FieldLayer::setEditing(bool editing)
{
    editing_ = editing;
    // While editing the rings change at every drag, so the device cache buys nothing; and for a
    // field larger than the view Qt caches only the exposed part, which the audit saw drawn
    // ~20 px away from the rings' own handles after draws and drags until a zoom repainted it.
    setCacheMode(editing ? QGraphicsItem::NoCache : QGraphicsItem::DeviceCoordinateCache);
    update();
}

void FieldLayer::rebuild()
{
    prepareGeometryChange();
    boundary_.clear();
    obstacles_.clear();
    if (draft_) {
        boundary_ = toScene(draft_->ring(RingRef::boundary()));
        for (int i = 0; i < draft_->obstacleCount(); ++i)
            obstacles_.push_back(toScene(draft_->ring(RingRef::obstacle(i))));
    }
    bounds_ = sceneExtent();
    if (previewRing_)
        bounds_ = bounds_.united(preview_.boundingRect());
    syncLabels();
    update();
}

QRectF FieldLayer::boundingRect() const
{
    if (bounds_.isNull())
        return {};
    // Labels and the highlight are drawn in pixels around the rings: a generous margin.
    const double m = std::max(5.0, 0.25 * std::max(bounds_.width(), bounds_.height()));
    return bounds_.adjusted(-m, -m, m, m);
}

void FieldLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    if (!draft_)
        return;
    painter->setRenderHint(QPainter::Antialiasing, true);
    const QPolygonF boundary = sceneRing(RingRef::boundary());
    if (boundary.size() >= 2) {
        QPen pen(QColor(0x1b, 0x5e, 0x20), 3);
        pen.setCosmetic(true);
        pen.setJoinStyle(Qt::RoundJoin);
        painter->setPen(pen);
        painter->setBrush(QColor(0x66, 0xbb, 0x6a, 90));
        painter->drawPolygon(boundary);
    }
    for (int i = 0; i < draft_->obstacleCount(); ++i) {
        const QPolygonF ring = sceneRing(RingRef::obstacle(i));
        QPen pen(QColor(0x4e, 0x34, 0x2e), 2.5);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->setBrush(QColor(0x8d, 0x6e, 0x63, 150));
        painter->drawPolygon(ring);
        // Hatching as well as colour: an obstacle reads as "no-go" in grey scale too.
        // The brush pattern is in device pixels, so it stays readable at every zoom.
        QBrush hatch(Qt::black, Qt::BDiagPattern);
        hatch.setTransform(painter->worldTransform().inverted());
        painter->setPen(Qt::NoPen);
        painter->setBrush(hatch);
        painter->drawPolygon(ring);
    }

    if (editing_) {
        // Dashed black over white: "editing", readable on grass, imagery and the grid.
        QPen under(Qt::white, 5);
        under.setCosmetic(true);
        QPen dash(Qt::black, 2, Qt::DashLine);
        dash.setCosmetic(true);
        painter->setBrush(Qt::NoBrush);
        for (const QPolygonF& ring : [&] {
                 std::vector<QPolygonF> all{boundary};
                 for (int i = 0; i < draft_->obstacleCount(); ++i)
                     all.push_back(sceneRing(RingRef::obstacle(i)));
                 return all;
             }()) {
            if (ring.size() < 2)
                continue;
            painter->setPen(under);
            painter->drawPolygon(ring);
            painter->setPen(dash);
            painter->drawPolygon(ring);
        }
    }

    // The highlight in device pixels (the names are MapLabelItems, above the plan's layers).
    const QTransform toDevice = painter->worldTransform();
    painter->save();
    painter->resetTransform();
    if (highlight_) {
        const QColor orange(0xff, 0x6d, 0x00);
        if (highlight_->ring) {
            const QPolygonF ring = toDevice.map(sceneRing(*highlight_->ring));
            if (highlight_->edge && ring.size() >= 2) {
                painter->setPen(QPen(orange, 7, Qt::SolidLine, Qt::RoundCap));
                for (std::optional<int> e : {highlight_->edge, highlight_->otherEdge})
                    if (e && *e < ring.size())
                        painter->drawLine(ring[*e], ring[(*e + 1) % ring.size()]);
            } else if (!highlight_->at_m) {
                painter->setPen(QPen(orange, 6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
                painter->setBrush(Qt::NoBrush);
                painter->drawPolygon(ring);
            }
        }
        if (highlight_->at_m) {
            const QPointF c = toDevice.map(toScene(*highlight_->at_m));
            painter->setBrush(Qt::NoBrush);
            painter->setPen(QPen(Qt::white, 7));
            painter->drawEllipse(c, 18, 18);
            painter->setPen(QPen(orange, 4, Qt::DashLine));
            painter->drawEllipse(c, 18, 18);
            drawLabel(painter, c + QPointF(0, -34), QStringLiteral("!"), true);
        }
    }
    painter->restore();
}

} // namespace parkbot::ui::tools
