#pragma once
// A long polyline prepared for drawing at any zoom (level of detail): a pyramid of
// Douglas-Peucker simplifications (each level from the one below it with twice the
// tolerance), each cut into chunks with their bounding boxes so a frame only draws the
// chunks in the exposed rect. Immutable once built; build() may run on any thread (it uses
// no GUI objects), so a plan or a trail is prepared on a worker and handed to the layer.
// Coordinates are scene units (metres, map_frame.hpp).

#include <QPointF>
#include <QRectF>
#include <QVector>

#include <memory>
#include <vector>

namespace parkbot::ui::map {

class PolylineLod {
public:
    /// Points per chunk (the last point of a chunk is the first of the next).
    static constexpr int kChunkPoints = 64;
    /// Tolerance of the first simplified level, metres (level 0 is the polyline itself).
    static constexpr double kFinestTolerance_m = 0.005;

    struct Chunk {
        QRectF bounds;          ///< scene rect of the chunk's points
        int first = 0;          ///< index of its first point in Level::points
        int count = 0;          ///< points in the chunk (>= 2 unless the level has one point)
        double startLength_m = 0; ///< length along this level's polyline up to `first`, metres
    };
    struct Level {
        double maxError_m = 0;  ///< largest distance of the original polyline from this level, metres (bound)
        QVector<QPointF> points;
        std::vector<Chunk> chunks;
        double length_m = 0;    ///< length of this level's polyline, metres
    };

    /// Builds the pyramid; levels stop when a level has fewer than 64 points or stops shrinking.
    static std::shared_ptr<const PolylineLod> build(const QVector<QPointF>& points);

    /// The coarsest level whose error stays within maxErrorPx at this scale (pixels per metre).
    const Level& levelFor(double pixelsPerMetre, double maxErrorPx = 0.5) const;
    const std::vector<Level>& levels() const { return levels_; }
    const QVector<QPointF>& points() const { return levels_.front().points; }
    QRectF bounds() const { return bounds_; }
    double length_m() const { return length_m_; }

    /// Douglas-Peucker (iterative): the points of `in` kept at tolerance_m (ends always kept).
    static QVector<QPointF> simplify(const QVector<QPointF>& in, double tolerance_m);

private:
    PolylineLod() = default;
    static Level makeLevel(QVector<QPointF> points, double maxError_m);

    std::vector<Level> levels_;
    QRectF bounds_;
    double length_m_ = 0;
};

} // namespace parkbot::ui::map
