#pragma once
// Cells drawn from a raster pyramid (plan_scene.hpp CellRaster): whatever the zoom, a
// frame draws one image level of about one image pixel per screen pixel, only the part in
// the exposed rect; magnified, level 0 is drawn unsmoothed, so each cell is a crisp square
// (with its outline from 12 px per cell on). Used for the grid cells (id "cells", off by
// default) and the unreachable cells (id "unreachable").

#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/planning/plan_scene.hpp"

namespace parkbot::ui::planning {

/// Draws the raster's level for the painter's scale (pixelsPerMetre), only the part in
/// visible (scene); cell outlines from 12 px per cell when outlines is set. Returns the level.
int drawCellRaster(QPainter* painter, const CellRaster& raster, double cell_m, double pixelsPerMetre,
                   const QRectF& visible, bool outlines);
/// The pyramid level drawn at pixelsPerMetre for cells of cell_m (0: one pixel per cell).
int cellRasterLevel(const CellRaster& raster, double cell_m, double pixelsPerMetre);

class CellRasterLayer : public map::MapLayer {
    Q_OBJECT
public:
    CellRasterLayer(QString id, QString name, qreal zValue, QGraphicsItem* parent = nullptr);

    /// cell_m: the cells' side, metres (for the outlines); an empty raster clears.
    void setRaster(CellRaster raster, double cell_m);
    const CellRaster& raster() const { return raster_; }
    void setCellOutlines(bool on) { outlines_ = on; update(); }

    /// The pyramid level drawn at a scale of pixelsPerMetre (0: one pixel per cell).
    int levelFor(double pixelsPerMetre) const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    CellRaster raster_;
    double cell_m_ = 0.3;
    bool outlines_ = true;
    QRectF bounds_;
};

} // namespace parkbot::ui::planning
