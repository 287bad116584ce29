#pragma once
// The background when no imagery is configured: a plain grid in metres whose spacing follows
// the zoom (1-2-5 steps, lines at least ~60 px apart, every fifth line stronger), so distances
// can be judged without any tiles or network.

#include "parkbot/ui/map/map_layer.hpp"

namespace parkbot::ui::map {

class GridBackgroundLayer : public MapLayer {
    Q_OBJECT
public:
    explicit GridBackgroundLayer(QGraphicsItem* parent = nullptr);

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    /// Grid spacing in metres for a scale of pixelsPerMetre (lines >= minSpacingPx apart).
    static double spacingFor(double pixelsPerMetre, double minSpacingPx = 60.0);
};

} // namespace parkbot::ui::map
