#pragma once
// The editor's handles and rubber band, drawn on top of every layer (z::kEditor) at a
// constant size in screen pixels whatever the zoom: positions are scene coordinates, the
// shapes are painted after resetting the painter's transform. Hit testing is done by the
// tools in viewport pixels (kHitRadiusPx), not by this item.

#include <QGraphicsObject>
#include <QPolygonF>

#include <vector>

namespace parkbot::ui::tools {

struct Handle {
    enum class Kind {
        Vertex,   ///< a ring's vertex: white square, drag to move
        Midpoint, ///< an edge's midpoint: circle with "+", drag or click to insert a vertex
        Centre,   ///< a ring's centre: circle with four arrows, drag to move the ring
        Drawn,    ///< a vertex placed by the drawing tool
    };
    QPointF scene;
    Kind kind = Kind::Vertex;
    bool selected = false;
};

class HandlesItem : public QGraphicsObject {
    Q_OBJECT
public:
    static constexpr double kVertexSizePx = 12.0;
    static constexpr double kMidpointSizePx = 13.0;
    static constexpr double kCentreSizePx = 18.0;
    static constexpr double kHitRadiusPx = 10.0;

    explicit HandlesItem(QGraphicsItem* parent = nullptr);

    void setHandles(std::vector<Handle> handles);
    const std::vector<Handle>& handles() const { return handles_; }
    /// The line being drawn (scene coordinates); closed draws the closing edge dashed.
    void setRubberBand(QPolygonF polyline, bool closed);

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    std::vector<Handle> handles_;
    QPolygonF rubber_;
    bool rubberClosed_ = false;
};

} // namespace parkbot::ui::tools
