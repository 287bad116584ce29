#include "parkbot/ui/map/polyline_lod.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace parkbot::ui::map {

namespace {

double segmentDistance2(QPointF p, QPointF a, QPointF b)
{
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double ex = a.x() + t * dx - p.x(), ey = a.y() + t * dy - p.y();
    return ex * ex + ey * ey;
}

double dist(QPointF a, QPointF b) { return std::hypot(b.x() - a.x(), b.y() - a.y()); }

} // namespace

QVector<QPointF> PolylineLod::simplify(const QVector<QPointF>& in, double tolerance_m)
{
    const int n = static_cast<int>(in.size());
    if (n <= 2)
        return in;
    std::vector<std::uint8_t> keep(static_cast<std::size_t>(n), 0);
    keep.front() = keep.back() = 1;
    const double tol2 = tolerance_m * tolerance_m;
    std::vector<std::pair<int, int>> stack{{0, n - 1}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        double worst = -1;
        int at = -1;
        for (int k = a + 1; k < b; ++k) {
            const double d2 = segmentDistance2(in[k], in[a], in[b]);
            if (d2 > worst) {
                worst = d2;
                at = k;
            }
        }
        if (at >= 0 && worst > tol2) {
            keep[static_cast<std::size_t>(at)] = 1;
            stack.emplace_back(a, at);
            stack.emplace_back(at, b);
        }
    }
    QVector<QPointF> out;
    out.reserve(static_cast<qsizetype>(std::count(keep.begin(), keep.end(), 1)));
    for (int k = 0; k < n; ++k)
        if (keep[static_cast<std::size_t>(k)])
            out.push_back(in[k]);
    return out;
}

PolylineLod::Level PolylineLod::makeLevel(QVector<QPointF> points, double maxError_m)
{
    Level level;
    level.maxError_m = maxError_m;
    level.points = std::move(points);
    const int n = static_cast<int>(level.points.size());
    double length = 0;
    for (int first = 0; first < n - 1 || (n == 1 && first == 0); first += kChunkPoints - 1) {
        Chunk c;
        c.first = first;
        c.count = std::min(kChunkPoints, n - first);
        c.startLength_m = length;
        double x0 = level.points[first].x(), x1 = x0, y0 = level.points[first].y(), y1 = y0;
        for (int k = first + 1; k < first + c.count; ++k) {
            const QPointF p = level.points[k];
            x0 = std::min(x0, p.x());
            x1 = std::max(x1, p.x());
            y0 = std::min(y0, p.y());
            y1 = std::max(y1, p.y());
            length += dist(level.points[k - 1], p);
        }
        c.bounds = QRectF(QPointF(x0, y0), QPointF(x1, y1));
        level.chunks.push_back(c);
        if (n == 1)
            break;
    }
    level.length_m = length;
    return level;
}

std::shared_ptr<const PolylineLod> PolylineLod::build(const QVector<QPointF>& points)
{
    std::shared_ptr<PolylineLod> lod(new PolylineLod);
    lod->levels_.push_back(makeLevel(points, 0.0));
    for (const Chunk& c : lod->levels_.front().chunks)
        lod->bounds_ = lod->bounds_.isNull() ? c.bounds : lod->bounds_.united(c.bounds);
    lod->length_m_ = lod->levels_.front().length_m;
    // Each level from the previous one: errors add up, so a level's bound is the sum of
    // the tolerances that dropped points below it (< twice its own tolerance).
    double error = 0;
    for (double tolerance = kFinestTolerance_m; lod->levels_.back().points.size() >= 64 && tolerance < 1e5;
         tolerance *= 2) {
        QVector<QPointF> next = simplify(lod->levels_.back().points, tolerance);
        if (next.size() == lod->levels_.back().points.size())
            continue; // nothing dropped: the level below stands for this tolerance too
        error += tolerance;
        lod->levels_.push_back(makeLevel(std::move(next), error));
    }
    return lod;
}

const PolylineLod::Level& PolylineLod::levelFor(double pixelsPerMetre, double maxErrorPx) const
{
    const double allowed_m = pixelsPerMetre > 0 ? maxErrorPx / pixelsPerMetre : 1e300;
    const Level* pick = &levels_.front();
    for (const Level& l : levels_)
        if (l.maxError_m <= allowed_m)
            pick = &l;
    return *pick;
}

} // namespace parkbot::ui::map
