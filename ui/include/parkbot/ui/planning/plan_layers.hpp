#pragma once
// The plan's map layers besides the cells (cell_raster_layer.hpp):
//   ClearanceLayer  "clearance"  the band between the field's edges and the free region the
//                                detection zone may sweep (hatched: the camera never sees it)
//   PlanPathLayer   "path"       the planned path (level of detail), direction arrows from
//                                a zoom where lanes are apart, and the start marker "S"
//   WarningsLayer   "warnings"   necks and narrow strips (hatched outlines), outlines of the
//                                unreachable groups, and the warning chosen in the list

#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/map/polyline_layer.hpp"
#include "parkbot/ui/planning/cell_raster_layer.hpp"
#include "parkbot/ui/planning/plan_scene.hpp"

#include <optional>

namespace parkbot::ui::planning {

class ClearanceLayer : public map::MapLayer {
    Q_OBJECT
public:
    explicit ClearanceLayer(QGraphicsItem* parent = nullptr);
    /// band: odd-even path (scene), width_m wide; empty clears. Where the band is under
    /// 1.5 px wide it is drawn as its outline (a fill would be invisible and cost time).
    void setBand(const QPainterPath& band, double width_m);
    const QPainterPath& band() const { return band_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    QPainterPath band_;
    QList<QPolygonF> rings_; ///< band_'s rings, clipped to the view when zoomed in
    double width_m_ = 0;
    QRectF bounds_;
};

class PlanPathLayer : public map::PolylineLayer {
    Q_OBJECT
public:
    explicit PlanPathLayer(QGraphicsItem* parent = nullptr);
    /// The path and its start (scene); a null lod clears both.
    void setPath(std::shared_ptr<const map::PolylineLod> lod, QPointF start);
    std::optional<QPointF> start() const { return start_; }
    /// Arrows appear where lanes of this spacing are at least 10 px apart.
    void setLaneSpacing(double lane_m);
    /// Drawn dimmed with a dashed line while the plan is stale.
    void setStale(bool stale);
    bool isStale() const { return stale_; }
    /// The covered cells in the path's colour: drawn light and translucent, with a few
    /// direction arrows, instead of the line where lanes are under 3 px apart (the line would
    /// be a solid mass hiding field, obstacles and warnings, at far more cost).
    void setCoverage(CellRaster covered, double cell_m);
    /// True when the last paint drew the coverage raster instead of the line.
    bool lastPaintUsedCoverage() const { return usedCoverage_; }

    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

protected:
    void paintOverlay(QPainter* painter, const QRectF& exposed, double pixelsPerMetre) override;
    double overlayMargin_m() const override { return 150.0; } // the marker's size at the lowest zoom

private:
    std::optional<QPointF> start_;
    bool stale_ = false;
    CellRaster covered_;
    double cell_m_ = 0.3;
    bool usedCoverage_ = false;
};

class WarningsLayer : public map::MapLayer {
    Q_OBJECT
public:
    explicit WarningsLayer(QGraphicsItem* parent = nullptr);
    void setWarnings(std::vector<PlanWarning> warnings);
    const std::vector<PlanWarning>& warnings() const { return warnings_; }
    /// The warning drawn highlighted (index into warnings()), -1: none.
    void setHighlighted(int index);
    int highlighted() const { return highlighted_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    std::vector<PlanWarning> warnings_;
    int highlighted_ = -1;
    QRectF bounds_;
};

} // namespace parkbot::ui::planning
