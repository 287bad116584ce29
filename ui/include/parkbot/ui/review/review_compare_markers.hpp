#pragma once
// The comparison map's two cursor markers: where trial A and trial B were at the replay's
// time since their starts. A is a circle with "A", B a square with "B" (shape and letter,
// not colour alone), a fixed size on the screen at any zoom.

#include "parkbot/geo/point.hpp"
#include "parkbot/ui/map/map_layer.hpp"

#include <optional>

class QAbstractGraphicsShapeItem;
class QGraphicsSimpleTextItem;

namespace parkbot::ui::review {

class ReviewCompareMarkers : public parkbot::ui::map::MapLayer {
    Q_OBJECT
public:
    explicit ReviewCompareMarkers(QGraphicsItem* parent = nullptr);

    /// Puts marker which (0 A, 1 B) at position (nullopt hides it); frame: the map's.
    void setPosition(int which, const std::optional<GeoPoint>& position, const parkbot::ui::map::MapFrame& frame);
    /// The marker's scene position, or nullopt when hidden.
    std::optional<QPointF> scenePos(int which) const;
    void reproject(const parkbot::ui::map::MapFrame& frame) override;

private:
    QAbstractGraphicsShapeItem* shapes_[2];
    QGraphicsSimpleTextItem* letters_[2];
    std::optional<GeoPoint> geo_[2];
};

} // namespace parkbot::ui::review
