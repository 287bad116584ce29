#pragma once
// Covered cells, painted as the camera patch sweeps them, and the coverage progress.
//
// The grid is the plan's CoverageGrid (cells in the field's ENU frame) or, without a plan, a
// 0.3 m grid aligned to the field's longest outer edge. A cell counts as covered when its
// centre lies inside the swept area: the patch square, joined to the previous patch by
// their convex hull while the sweep is continuous (so a fast robot leaves no gaps between
// pose updates). Blocked cells never count.
//
// Painting: one ARGB image per tile of 256 x 256 cells (one pixel per cell), drawn through
// the grid-to-scene transform; a sweep sets the few pixels it covers, so painting stays
// cheap at millions of cells and nothing is recomputed per frame.
//
// Progress: fraction of free cells covered, remaining free area (m^2) and an ETA from the
// covering rate over the last kRateWindow_s of covering time (-1 while unknown): robot time
// while sweeping, pickups included (they recur over the rest of the field), pauses and link
// losses left out. A window of minutes, not one: a pickup of 20 s in a 60 s window made the ETA
// jump by half and back.

#include "parkbot/geo/local_frame.hpp"
#include "parkbot/geo/polygon_ops.hpp"
#include "parkbot/planning/coverage_grid.hpp"
#include "parkbot/ui/map/map_frame.hpp"
#include "parkbot/ui/map/map_layer.hpp"

#include <QImage>
#include <QRect>
#include <QTransform>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

namespace parkbot::ui::livemap {

/// eta_s for coverageProgressText when the mission has ended: "mission done", no estimate.
inline constexpr double kMissionDoneEta = -2.0;
/// One line for a status bar or panel: "Covered 42.3 % - 12.4 m² left - ETA 3 min 20 s"
/// ("ETA unknown" while eta_s < 0, "mission done" for kMissionDoneEta). Translated.
QString coverageProgressText(double fraction, double remaining_m2, double eta_s);

class CoverageLayer : public map::MapLayer {
    Q_OBJECT
public:
    static constexpr int kTileCells = 256;
    static constexpr double kRateWindow_s = 300.0;
    /// Two sweeps further apart in robot time count as this much covering time at most (the
    /// robot stopped reporting: a pause the station did not see, a dead link).
    static constexpr double kMaxSampleGap_s = 5.0;
    /// Two patches further apart than this are not joined (a jump, a relocalisation).
    static constexpr double kMaxJoin_m = 1.5;
    /// Largest default grid made from a field outline.
    static constexpr double kMaxDefaultCells = 50e6;

    explicit CoverageLayer(const map::MapFrame& frame, QGraphicsItem* parent = nullptr);

    /// The plan's grid; its cell centres are ENU metres of fieldFrame. Clears the coverage.
    /// Throws parkbot::Error (changing nothing) when cells does not hold nx * ny states or
    /// cell_m is not positive.
    void setGrid(const parkbot::planning::CoverageGrid& grid, const LocalFrame& fieldFrame);
    /// Without a plan: a cell_m grid aligned to the region's longest outer edge, a cell free
    /// where its whole square lies inside (planning::rasterise). Throws parkbot::Error when
    /// the region is empty or the grid too large.
    void setFieldGrid(const PolygonSet& regionInFieldFrame, const LocalFrame& fieldFrame, double cell_m = 0.3);
    bool hasGrid() const { return grid_ != nullptr; }
    const parkbot::planning::CoverageGrid* grid() const { return grid_.get(); }

    std::size_t freeCells() const { return freeCells_; }
    std::size_t coveredCells() const { return coveredCells_; }
    bool isCovered(int i, int j) const;
    /// Covered share of the free cells, 0..1 (0 without a grid).
    double fraction() const;
    double remaining_m2() const;
    /// Seconds of covering to cover the rest at the recent rate; -1 while unknown.
    double eta_s() const { return eta_s_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    void reproject(const map::MapFrame& frame) override;

public slots:
    /// The camera patch, side_m square centred at centre, heading_deg clockwise from north,
    /// at robot time t_s.
    void sweepPatch(const parkbot::GeoPoint& centre, double heading_deg, double t_s, double side_m = 0.3);
    /// Marks cells whose centres lie inside a polygon given in the field frame's ENU metres.
    void sweepPolygon(const std::vector<parkbot::Point2>& ringInFieldFrame, double t_s);
    /// The next patch is not joined to the previous one (pause, manual drive, jump).
    void breakSweep();
    /// Forgets the coverage (the grid stays).
    void resetCoverage();

signals:
    void coverageChanged(double fraction, double remaining_m2, double eta_s);

private:
    void markInside(const std::vector<Point2>& ringUv);
    void setCovered(int i, int j);
    void updateRate(double t_s);
    void computeTransform();
    void allocateTiles();

    map::MapFrame frame_;
    std::unique_ptr<parkbot::planning::CoverageGrid> grid_;
    std::optional<LocalFrame> fieldFrame_;
    std::vector<std::uint8_t> covered_; ///< per cell, 1 covered
    std::vector<QImage> tiles_;
    int tilesX_ = 0;
    int tilesY_ = 0;
    QTransform gridToScene_; ///< grid (u, v) metres -> scene
    std::size_t freeCells_ = 0;
    std::size_t coveredCells_ = 0;
    /// Cells newly covered since the last repaint request, as a box of cell indices (x = i,
    /// y = j; null when none).
    QRect dirtyCells_;
    /// Asks the map to repaint the newly covered cells only (a sweep changes a few cells).
    void updateDirtyCells();

    std::optional<std::vector<Point2>> lastPatchUv_;
    std::deque<std::pair<double, std::size_t>> rateSamples_; ///< (covering time s, covered cells)
    double coveringTime_s_ = 0.0;
    std::optional<double> lastRate_t_s_; ///< robot time of the last sweep
    bool rateGap_ = false;               ///< a break since the last sweep: its interval does not count
    double eta_s_ = -1.0;
};

} // namespace parkbot::ui::livemap
