#pragma once
// Level of detail for a polyline that only grows (the robot's trail): every appended point
// costs O(levels), never a pass over the whole line, and a paint at any zoom draws only the
// level whose tolerance is below a pixel, culled chunk by chunk to the exposed rect.
//
// Each level keeps a subset of the points with a one-pass "sleeve" simplification: from the
// last kept point (the anchor), every later point narrows the cone of directions whose ray
// passes within the level's tolerance of all of them; a point outside the cone, or one that
// backs up towards the anchor, closes the run and the previous point is kept. Every dropped
// point therefore lies within about tolerance * sqrt(2) of the kept polyline. Straight lanes
// collapse to their ends, so the drawn count follows the shape, not the number of fixes.
//
// Coordinates are those of the caller (the map's scene metres); tolerances in the same unit.

#include <QPointF>
#include <QRectF>

#include <functional>
#include <vector>

namespace parkbot::ui::livemap {

class IncrementalPolylineLod {
public:
    static constexpr int kChunkPoints = 128;

    /// Level k keeps points within finestTolerance * 2^k; levels >= 1.
    explicit IncrementalPolylineLod(double finestTolerance = 0.005, int levels = 14);

    void append(QPointF p);
    void clear();

    std::size_t size() const { return count_; }
    bool empty() const { return count_ == 0; }
    /// Bounds of every point appended.
    const QRectF& bounds() const { return bounds_; }
    QPointF last() const { return last_; }

    int levelCount() const { return static_cast<int>(levels_.size()); }
    double tolerance(int level) const { return levels_[static_cast<std::size_t>(level)].tolerance; }
    /// The coarsest level whose tolerance does not exceed maxTolerance (0 if none does).
    int levelFor(double maxTolerance) const;
    /// Points kept by a level (the newest point, not yet decided, is last()).
    std::size_t keptCount(int level) const { return levels_[static_cast<std::size_t>(level)].kept.size(); }
    /// The level's last kept point, where its open end to last() starts (last() when none).
    /// Appending a point changes the drawn line only between it, last() and this point.
    QPointF lastKept(int level) const;
    /// The level's kept points (keptCount(level) of them; null when none): visit() hands out
    /// pointers into this array, except for the open end.
    const QPointF* keptPoints(int level) const;

    /// Calls draw(points, n) for each run of consecutive segments of the level's polyline
    /// whose bounds meet rect (chunks outside it are skipped whole; the open end runs to
    /// last()). Returns the number of points handed out.
    std::size_t visit(int level, const QRectF& rect, const std::function<void(const QPointF*, int)>& draw) const;

private:
    struct Level {
        double tolerance = 0;
        std::vector<QPointF> kept;
        std::vector<QRectF> chunkBounds; ///< chunk c: kept[c*K .. c*K+K] (one shared point)
        // Sleeve state, relative to the anchor kept.back().
        bool coneSet = false;
        double coneCentre = 0;  ///< direction of the first point outside the tolerance, rad
        double lo = 0, hi = 0;  ///< allowed directions, offsets from coneCentre, rad
        double maxDist = 0;     ///< farthest point from the anchor in this run
        bool havePending = false;
        QPointF pending;        ///< the run's newest point (kept when the run closes)
    };
    void keep(Level& level, QPointF p);
    void feed(Level& level, QPointF p);

    std::vector<Level> levels_;
    std::size_t count_ = 0;
    QRectF bounds_;
    QPointF last_;
};

} // namespace parkbot::ui::livemap
