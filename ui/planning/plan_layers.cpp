#include "parkbot/ui/planning/plan_layers.hpp"

#include "parkbot/ui/map/visible_rect.hpp"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <cmath>

namespace parkbot::ui::planning {

namespace {

constexpr double kLanesFromPx = 3.0;       // lanes drawn from this many pixels apart, else the coverage fill
constexpr double kCoverageOpacity = 0.35;  // the coverage fill: light, the field shows through
constexpr double kCoverageArrows = 24;     // arrows along the whole path in the coverage view...
constexpr double kCoverageArrowGapPx = 90; // ...but never closer than this along the path

QPen cosmetic(const QColor& c, double w, Qt::PenStyle style = Qt::SolidLine)
{
    QPen p(c, w, style);
    p.setCosmetic(true);
    return p;
}

// A rect of at least minPx pixels around r's centre (so a one-cell warning stays visible).
QRectF atLeast(const QRectF& r, double minPx, double ppm)
{
    const double m = minPx / std::max(ppm, 1e-9);
    QRectF out = r;
    if (out.width() < m)
        out.adjust(-(m - out.width()) / 2, 0, (m - out.width()) / 2, 0);
    if (out.height() < m)
        out.adjust(0, -(m - out.height()) / 2, 0, (m - out.height()) / 2);
    return out;
}

// Sutherland-Hodgman: the ring clipped to r (a ring around r becomes r). Clipping every
// ring of an odd-even area to the same rect keeps the area inside the rect unchanged.
QPolygonF clipRing(const QPolygonF& ring, const QRectF& r)
{
    QPolygonF out = ring;
    auto clipEdge = [&](auto inside, auto cut) {
        QPolygonF in = std::move(out);
        out.clear();
        for (qsizetype k = 0; k < in.size(); ++k) {
            const QPointF a = in[(k + in.size() - 1) % in.size()], b = in[k];
            const bool ia = inside(a), ib = inside(b);
            if (ib) {
                if (!ia)
                    out << cut(a, b);
                out << b;
            } else if (ia) {
                out << cut(a, b);
            }
        }
    };
    auto at = [](QPointF a, QPointF b, double t) { return a + t * (b - a); };
    clipEdge([&](QPointF p) { return p.x() >= r.left(); }, [&](QPointF a, QPointF b) { return at(a, b, (r.left() - a.x()) / (b.x() - a.x())); });
    clipEdge([&](QPointF p) { return p.x() <= r.right(); }, [&](QPointF a, QPointF b) { return at(a, b, (r.right() - a.x()) / (b.x() - a.x())); });
    clipEdge([&](QPointF p) { return p.y() >= r.top(); }, [&](QPointF a, QPointF b) { return at(a, b, (r.top() - a.y()) / (b.y() - a.y())); });
    clipEdge([&](QPointF p) { return p.y() <= r.bottom(); }, [&](QPointF a, QPointF b) { return at(a, b, (r.bottom() - a.y()) / (b.y() - a.y())); });
    return out;
}

} // namespace

// --- ClearanceLayer ---------------------------------------------------------------------

ClearanceLayer::ClearanceLayer(QGraphicsItem* parent)
    : MapLayer(QStringLiteral("clearance"), tr("Clearance band"), map::z::kClearance, parent)
{
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true);
    setCacheMode(QGraphicsItem::DeviceCoordinateCache); // static between plans (see FieldLayer)
}

void ClearanceLayer::setBand(const QPainterPath& band, double width_m)
{
    prepareGeometryChange();
    band_ = band;
    rings_ = band.toSubpathPolygons();
    width_m_ = width_m;
    bounds_ = band_.boundingRect();
    update();
}

QRectF ClearanceLayer::boundingRect() const { return bounds_; }

void ClearanceLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    if (band_.isEmpty())
        return;
    const double ppm = QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    if (width_m_ * ppm < 1.5) {
        painter->setRenderHint(QPainter::Antialiasing, false);
        painter->setBrush(Qt::NoBrush);
        painter->setPen(cosmetic(QColor(0xd0, 0x70, 0x00), 2));
        painter->drawPath(band_);
        return;
    }
    // Zoomed in, the band's rings are thousands of pixels long: fill only their visible part.
    const QRectF visible = map::visibleSceneRect(painter, option);
    const double margin = 4.0 / ppm;
    const QRectF clip = visible.adjusted(-margin, -margin, margin, margin);
    QPainterPath shown = band_;
    if (!clip.contains(bounds_)) {
        shown = QPainterPath();
        shown.setFillRule(Qt::OddEvenFill);
        for (const QPolygonF& ring : rings_) {
            if (!ring.boundingRect().intersects(clip) && !ring.boundingRect().contains(clip))
                continue;
            const QPolygonF part = clipRing(ring, clip);
            if (part.size() >= 3)
                shown.addPolygon(part);
        }
    }
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(0xff, 0x9a, 0x00, 110));
    painter->drawPath(shown);
    // The hatch says "not inspected" without relying on the colour (cosmetic pattern).
    painter->setBrush(QBrush(QColor(0x70, 0x38, 0x00, 200), Qt::BDiagPattern));
    painter->drawPath(shown);
}

// --- PlanPathLayer ----------------------------------------------------------------------

PlanPathLayer::PlanPathLayer(QGraphicsItem* parent)
    : PolylineLayer(QStringLiteral("path"), tr("Planned path"), map::z::kPath, parent)
{
    setLineStyle(QColor(0x0b, 0x3d, 0xc8), 2.0, QColor(255, 255, 255, 200), 4.0);
    setArrows(110.0, 10.0 / 0.3);
    setCacheMode(QGraphicsItem::DeviceCoordinateCache); // static between plans (see FieldLayer)
}

void PlanPathLayer::setPath(std::shared_ptr<const map::PolylineLod> lod, QPointF start)
{
    if (lod)
        start_ = start;
    else
        start_.reset();
    setPolyline(std::move(lod));
}

void PlanPathLayer::setLaneSpacing(double lane_m)
{
    if (lane_m > 0) {
        setArrows(110.0, 10.0 / lane_m);
        setDetailFrom(6.0 / lane_m); // casing and antialiasing once lanes are 6 px apart
    }
}

void PlanPathLayer::setCoverage(CellRaster covered, double cell_m)
{
    covered_ = std::move(covered);
    cell_m_ = cell_m;
    update();
}

void PlanPathLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget)
{
    const double ppm = QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    usedCoverage_ = !covered_.isEmpty() && cell_m_ * ppm < kLanesFromPx;
    if (!usedCoverage_) {
        PolylineLayer::paint(painter, option, widget);
        return;
    }
    // Lanes closer than a few pixels would merge into a solid mass hiding the field, its
    // obstacles and the warnings: the covered cells as a light translucent fill instead, and
    // a few arrows along the path for its direction.
    const QRectF visible = map::visibleSceneRect(painter, option);
    resetPaintStats(visible);
    painter->save();
    painter->setOpacity(painter->opacity() * kCoverageOpacity);
    drawCellRaster(painter, covered_, cell_m_, ppm, visible, false);
    painter->restore();
    if (const auto& lod = polyline(); lod && !lod->points().isEmpty()) {
        const map::PolylineLod::Level& level = lod->levelFor(ppm, 1.0);
        painter->save();
        paintArrows(painter, level, visible, std::max(level.length_m / kCoverageArrows, kCoverageArrowGapPx / ppm));
        painter->restore();
    }
    painter->save();
    paintOverlay(painter, visible, ppm);
    painter->restore();
}

void PlanPathLayer::setStale(bool stale)
{
    stale_ = stale;
    setOpacity(stale ? 0.45 : 1.0);
    update();
}

void PlanPathLayer::paintOverlay(QPainter* painter, const QRectF&, double)
{
    if (!start_)
        return;
    // The start marker in device pixels: a circle with "S" and a "Start" label.
    const QPointF d = painter->worldTransform().map(*start_);
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(QPen(Qt::black, 2));
    painter->setBrush(QColor(0xff, 0xe0, 0x00));
    painter->drawEllipse(d, 11, 11);
    QFont f = painter->font();
    f.setBold(true);
    f.setPixelSize(13);
    painter->setFont(f);
    painter->drawText(QRectF(d.x() - 11, d.y() - 11, 22, 22), Qt::AlignCenter, tr("S", "start marker"));
    const QString label = tr("Start");
    const QFontMetricsF fm(f);
    const QRectF plate(d.x() + 14, d.y() - fm.height() / 2 - 2, fm.horizontalAdvance(label) + 8, fm.height() + 4);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 230));
    painter->drawRoundedRect(plate, 3, 3);
    painter->setPen(Qt::black);
    painter->drawText(plate, Qt::AlignCenter, label);
}

// --- WarningsLayer ----------------------------------------------------------------------

WarningsLayer::WarningsLayer(QGraphicsItem* parent)
    : MapLayer(QStringLiteral("warnings"), tr("Plan warnings"), map::z::kWarnings, parent)
{
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true);
}

void WarningsLayer::setWarnings(std::vector<PlanWarning> warnings)
{
    prepareGeometryChange();
    warnings_ = std::move(warnings);
    highlighted_ = -1;
    bounds_ = QRectF();
    for (const PlanWarning& w : warnings_)
        bounds_ = bounds_.isNull() ? w.sceneRect : bounds_.united(w.sceneRect);
    bounds_.adjust(-200, -200, 200, 200); // markers have a minimum pixel size
    update();
}

void WarningsLayer::setHighlighted(int index)
{
    highlighted_ = index >= 0 && index < static_cast<int>(warnings_.size()) ? index : -1;
    update();
}

QRectF WarningsLayer::boundingRect() const { return warnings_.empty() ? QRectF() : bounds_; }

void WarningsLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const double ppm = QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    const QRectF exposed = map::visibleSceneRect(painter, option);
    painter->setRenderHint(QPainter::Antialiasing, true);
    for (std::size_t k = 0; k < warnings_.size(); ++k) {
        const PlanWarning& w = warnings_[k];
        const QRectF r = atLeast(w.sceneRect, 10, ppm);
        if (!r.intersects(exposed))
            continue;
        switch (w.kind) {
        case PlanWarning::Kind::Neck:
        case PlanWarning::Kind::NarrowPassage:
            painter->setPen(cosmetic(QColor(0x8a, 0x00, 0x8a), 2));
            painter->setBrush(QBrush(QColor(0x8a, 0x00, 0x8a, 200), Qt::DiagCrossPattern));
            painter->drawPath(w.shape);
            painter->setBrush(Qt::NoBrush);
            if (w.sceneRect.width() * ppm < 10 || w.sceneRect.height() * ppm < 10)
                painter->drawEllipse(r.center(), r.width() / 2, r.height() / 2);
            break;
        case PlanWarning::Kind::Unreachable:
            painter->setPen(cosmetic(QColor(0xb0, 0x00, 0x00), 2, Qt::DashLine));
            painter->setBrush(Qt::NoBrush);
            painter->drawRect(r);
            break;
        case PlanWarning::Kind::EdgeBand:
        case PlanWarning::Kind::InvalidSegments:
            break; // the clearance layer draws the band; invalid segments have no place of their own
        }
    }
    if (highlighted_ >= 0) {
        const QRectF r = atLeast(warnings_[static_cast<std::size_t>(highlighted_)].sceneRect, 24, ppm)
                             .adjusted(-6 / ppm, -6 / ppm, 6 / ppm, 6 / ppm);
        painter->setBrush(Qt::NoBrush);
        painter->setPen(cosmetic(Qt::black, 5));
        painter->drawRect(r);
        painter->setPen(cosmetic(QColor(0xff, 0xe0, 0x00), 3, Qt::DashLine));
        painter->drawRect(r);
    }
}

} // namespace parkbot::ui::planning
