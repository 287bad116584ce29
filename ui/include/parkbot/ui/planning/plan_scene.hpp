#pragma once
// What the map draws of a plan, prepared off the GUI thread (buildPlanScene runs on the
// planning worker): the path as a level-of-detail polyline, the cells as raster pyramids,
// the clearance band as a path, and the warnings with their places. Everything is in the
// map's scene coordinates (map_frame.hpp) for the MapFrame it was built with; QImage,
// QPainterPath and PolylineLod are safe to build on any thread.

#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "parkbot/ui/map/map_frame.hpp"
#include "parkbot/ui/map/polyline_lod.hpp"

#include <QImage>
#include <QPainterPath>
#include <QRectF>
#include <QTransform>

#include <functional>
#include <memory>
#include <vector>

namespace parkbot::ui::planning {

/// Cells as images: level k has one pixel per 2^k x 2^k cells (area-averaged colours).
struct CellRaster {
    std::vector<QImage> levels;   ///< level 0: one pixel per cell, ARGB32 premultiplied
    QTransform imageToScene;      ///< level-0 pixel coordinates -> scene
    bool isEmpty() const { return levels.empty(); }
};

/// One warning of a plan, with where it is.
struct PlanWarning {
    enum class Kind {
        Unreachable,     ///< free cells the tour cannot reach (one 4-connected group)
        Neck,            ///< a neck narrower than the robot between parts of the field
        NarrowPassage,   ///< a strip narrower than the robot (no parts on both sides)
        EdgeBand,        ///< the band along every edge the camera cannot inspect
        InvalidSegments, ///< segments the independent check found leaving free space
    };
    Kind kind = Kind::Unreachable;
    double area_m2 = 0;
    std::size_t cells = 0;     ///< Unreachable: cells; InvalidSegments: segments
    double width_m = 0;        ///< Neck/NarrowPassage: the robot width; EdgeBand: band width
    QRectF sceneRect;          ///< where to look on the map
    QPainterPath shape;        ///< its outline (scene), empty when drawn by another layer
};

struct PlanScene {
    std::shared_ptr<const map::PolylineLod> path; ///< the waypoints, scene
    QPointF start;                                ///< the tour's start, scene
    QPainterPath clearanceBand;                   ///< field minus free region, scene (odd-even)
    QPainterPath fieldOutline;                    ///< boundary and obstacles, scene
    CellRaster cells;                             ///< covered and unreachable cells
    CellRaster unreachable;                       ///< unreachable cells only (cropped to them)
    CellRaster covered;                           ///< covered cells in the path's colour (the path far out)
    double clearance_m = 0;                       ///< width of the clearance band, metres
    std::vector<PlanWarning> warnings;            ///< unreachable groups largest first, then the rest
    std::size_t unreachableGroupsOmitted = 0;     ///< groups beyond the listed ones
    QRectF fieldRect;                             ///< the field's bounds, scene
};

/// Field-local ENU metres -> scene for this map frame: exact when the origins coincide,
/// otherwise the affine map through three points 100 m apart (sub-millimetre within a park).
QTransform localToScene(const map::MapFrame& frame, const LocalFrame& local);

/// Robot body width implied by the planner's parameters: detection zone (cell) plus twice
/// the clearance (PlannerParams::clearance_m is half the body minus half the zone), metres.
inline double robotWidth_m(double cell_m, double clearance_m) { return cell_m + 2.0 * clearance_m; }

/// Builds the scene data (any thread). At most maxUnreachableGroups groups are listed.
PlanScene buildPlanScene(const Field& field, const parkbot::planning::CoveragePlan& plan, const map::MapFrame& frame,
                         std::size_t maxUnreachableGroups = 50);

/// The raster pyramid of the cells whose state passes keep, coloured by colourOf (ARGB,
/// premultiplied), cropped to the cells kept. Empty when none is kept.
CellRaster buildCellRaster(const parkbot::planning::CoverageGrid& grid, const QTransform& gridToScene,
                           const std::function<QRgb(parkbot::planning::CellState)>& colourOf);

} // namespace parkbot::ui::planning
