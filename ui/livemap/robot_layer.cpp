#include "parkbot/ui/livemap/robot_layer.hpp"

#include "parkbot/ui/map/map_view.hpp"

#include <QGraphicsEllipseItem>
#include <QGraphicsRectItem>
#include <QPainter>
#include <QPainterPath>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::livemap {

namespace {
constexpr double kPi = 3.14159265358979323846;
const QColor kBodyColour(0x0d, 0x47, 0xa1); // dark blue, reads on grass and imagery
const QColor kHoldColour(0xc6, 0x28, 0x28);
} // namespace

/// The arrow (or, when held, a stop octagon with an arrow tip) in item coordinates: metres,
/// y up the screen is ahead. Its drawn size never falls below kMinSymbol_px.
class RobotSymbolItem : public QGraphicsItem {
public:
    explicit RobotSymbolItem(map::MapLayer* layer)
        : QGraphicsItem(layer)
        , layer_(layer)
    {
        setAcceptedMouseButtons(Qt::NoButton);
    }
    bool held = false;

    QRectF boundingRect() const override
    {
        // The symbol (the hold tip reaches 0.73 of its length from the centre) and its 3 px
        // outline at the view's zoom: the map repaints only this rect as the robot moves.
        const double ppm = layer_->viewScale_pxPerMetre();
        const double half = 0.8 * std::max(RobotLayer::kBodyLength_m, RobotLayer::kMinSymbol_px / ppm) + 3.0 / ppm;
        return {-half, -half, 2 * half, 2 * half};
    }
    void scaleChanged() { prepareGeometryChange(); }

    /// The symbol as last drawn (its size follows the zoom), for hit tests and the tooltip:
    /// the bounding rect is far larger.
    QPainterPath shape() const override
    {
        QPainterPath path;
        const double h = lastLen_ / 2;
        path.addRect(QRectF(-0.62 * h, -h, 1.24 * h, 2 * h));
        return path;
    }

    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override
    {
        const double ppm = std::max(1e-6, QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform()));
        const double len = std::max(RobotLayer::kBodyLength_m, RobotLayer::kMinSymbol_px / ppm);
        lastLen_ = len;
        const double h = len / 2;
        painter->setRenderHint(QPainter::Antialiasing, true);
        if (held) {
            QPolygonF oct;
            for (int k = 0; k < 8; ++k) {
                const double a = (22.5 + 45.0 * k) * kPi / 180.0;
                oct << QPointF(h * std::cos(a), h * std::sin(a));
            }
            painter->setPen(QPen(Qt::white, 3.0 / ppm));
            painter->setBrush(kHoldColour);
            painter->drawPolygon(oct);
            // A short bar across (the stop sign's mark) and a tip showing the heading.
            painter->setPen(QPen(Qt::white, 4.0 / ppm, Qt::SolidLine, Qt::FlatCap));
            painter->drawLine(QPointF(-0.5 * h, 0), QPointF(0.5 * h, 0));
            QPolygonF tip;
            tip << QPointF(0, -1.45 * h) << QPointF(0.3 * h, -0.95 * h) << QPointF(-0.3 * h, -0.95 * h);
            painter->setPen(QPen(Qt::black, 1.5 / ppm));
            painter->setBrush(Qt::white);
            painter->drawPolygon(tip);
            return;
        }
        // An arrowhead with a notched tail: the heading reads from the shape.
        QPolygonF arrow;
        arrow << QPointF(0, -h) << QPointF(0.62 * h, h) << QPointF(0, 0.55 * h) << QPointF(-0.62 * h, h);
        painter->setPen(QPen(Qt::white, 3.0 / ppm, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter->setBrush(kBodyColour);
        painter->drawPolygon(arrow);
        painter->setPen(QPen(Qt::black, 1.0 / ppm));
        painter->setBrush(Qt::NoBrush);
        painter->drawPolygon(arrow);
    }

private:
    const map::MapLayer* layer_;
    mutable double lastLen_ = RobotLayer::kBodyLength_m;
};

/// "HOLD: reason" on an opaque plate, in pixels beside the robot (not rotated).
class HoldLabelItem : public QGraphicsItem {
public:
    explicit HoldLabelItem(QGraphicsItem* parent)
        : QGraphicsItem(parent)
    {
        setFlag(QGraphicsItem::ItemIgnoresTransformations, true);
        setAcceptedMouseButtons(Qt::NoButton);
        QFont f;
        f.setBold(true);
        f.setPointSizeF(std::max(11.0, f.pointSizeF() * 1.2));
        font_ = f;
    }
    void setText(const QString& text)
    {
        prepareGeometryChange();
        text_ = text;
        update();
    }
    const QString& text() const { return text_; }

    QRectF boundingRect() const override
    {
        const QFontMetricsF fm(font_);
        return {kDx, -fm.height() / 2 - kPad, fm.horizontalAdvance(text_) + 2 * kPad, fm.height() + 2 * kPad};
    }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override
    {
        const QRectF r = boundingRect().adjusted(1, 1, -1, -1);
        painter->setRenderHint(QPainter::Antialiasing, true);
        painter->setPen(QPen(kHoldColour, 3));
        painter->setBrush(Qt::white);
        painter->drawRoundedRect(r, 4, 4);
        painter->setFont(font_);
        painter->setPen(Qt::black);
        painter->drawText(r, Qt::AlignCenter, text_);
    }

private:
    static constexpr double kDx = 26; // px right of the robot, clear of the symbol
    static constexpr double kPad = 5;
    QFont font_;
    QString text_;
};

RobotLayer::RobotLayer(const map::MapFrame& frame, QGraphicsItem* parent)
    : MapLayer(QStringLiteral("robot"), tr("Robot"), map::z::kRobot, parent)
    , frame_(frame)
{
    setFlag(QGraphicsItem::ItemHasNoContents, true);

    accuracy_ = new QGraphicsEllipseItem(this);
    QPen accPen(QColor(0x0d, 0x47, 0xa1), 2, Qt::DashLine);
    accPen.setCosmetic(true);
    accuracy_->setPen(accPen);
    accuracy_->setBrush(QColor(0x42, 0x8b, 0xff, 50));
    accuracy_->setToolTip(tr("Horizontal accuracy of the robot's position fix"));

    symbol_ = new RobotSymbolItem(this);
    symbol_->setZValue(2);
    symbol_->setToolTip(tr("Robot (arrow points along its heading)"));

    // The patch rides on the symbol, so it follows position and heading.
    patch_ = new QGraphicsRectItem(-kPatchSide_m / 2, -kPatchSide_m / 2, kPatchSide_m, kPatchSide_m, symbol_);
    QPen patchPen(Qt::black, 2);
    patchPen.setCosmetic(true);
    patch_->setPen(patchPen);
    patch_->setBrush(QColor(0xff, 0xeb, 0x3b, 140));
    patch_->setToolTip(tr("Camera detection patch (0.3 m x 0.3 m)"));

    holdLabel_ = new HoldLabelItem(this);
    holdLabel_->setZValue(3);

    place();
}

QGraphicsItem* RobotLayer::robotItem() const
{
    return symbol_;
}

void RobotLayer::viewScaleChanged()
{
    symbol_->scaleChanged();
}

void RobotLayer::reproject(const map::MapFrame& frame)
{
    frame_ = frame;
    place();
}

void RobotLayer::setPose(const GeoPoint& position, double heading_deg, double hAcc_m)
{
    if (!std::isfinite(position.lat_deg) || !std::isfinite(position.lon_deg) || !std::isfinite(heading_deg))
        return; // a fix without a position is not a pose; the last pose stays shown
    position_ = position;
    heading_deg_ = std::fmod(std::fmod(heading_deg, 360.0) + 360.0, 360.0);
    hAcc_m_ = hAcc_m;
    hasPose_ = true;
    place();
}

void RobotLayer::setPose(const GeoPoint& position, double heading_deg, double hAcc_m, double cameraAhead_m)
{
    if (std::isfinite(cameraAhead_m))
        cameraAhead_m_ = cameraAhead_m;
    setPose(position, heading_deg, hAcc_m);
}

void RobotLayer::setCameraOffset(double ahead_m, double right_m)
{
    if (!std::isfinite(ahead_m) || !std::isfinite(right_m))
        return;
    cameraAhead_m_ = ahead_m;
    cameraRight_m_ = right_m;
    place();
}

void RobotLayer::setHold(bool held, const QString& reason)
{
    held_ = held;
    holdReason_ = held ? reason : QString();
    place();
}

void RobotLayer::clearPose()
{
    hasPose_ = false;
    place();
}

GeoPoint RobotLayer::patchCentre() const
{
    return frame_.toGeo(symbol_->mapToScene(patch_->pos()));
}

void RobotLayer::place()
{
    symbol_->setVisible(hasPose_);
    accuracy_->setVisible(hasPose_ && std::isfinite(hAcc_m_) && hAcc_m_ > 0);
    holdLabel_->setVisible(hasPose_ && held_);
    if (!hasPose_)
        return;
    const QPointF p = frame_.toScene(position_);
    symbol_->setPos(p);
    symbol_->setRotation(heading_deg_);
    symbol_->held = held_;
    symbol_->update();
    // Item y grows backwards (screen down); ahead is -y.
    patch_->setPos(cameraRight_m_, -cameraAhead_m_);
    if (accuracy_->isVisible())
        accuracy_->setRect(p.x() - hAcc_m_, p.y() - hAcc_m_, 2 * hAcc_m_, 2 * hAcc_m_);
    holdLabel_->setPos(p);
    holdLabel_->setText(holdReason_.isEmpty() ? tr("HOLD") : tr("HOLD: %1").arg(holdReason_));
}

} // namespace parkbot::ui::livemap
