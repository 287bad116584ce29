#include "parkbot/ui/livemap/incremental_polyline_lod.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::ui::livemap {

namespace {
constexpr double kPi = 3.14159265358979323846;

double wrap(double a)
{
    while (a > kPi)
        a -= 2 * kPi;
    while (a <= -kPi)
        a += 2 * kPi;
    return a;
}

QRectF pointRect(QPointF p)
{
    return {p, QSizeF(0, 0)};
}

/// Closed-interval overlap: unlike QRectF::intersects, true for zero-width rects (a lane
/// straight north has bounds of width 0).
bool touches(const QRectF& a, const QRectF& b)
{
    return a.left() <= b.right() && b.left() <= a.right() && a.top() <= b.bottom() && b.top() <= a.bottom();
}

QRectF unite(const QRectF& r, QPointF p)
{
    return QRectF(QPointF(std::min(r.left(), p.x()), std::min(r.top(), p.y())),
                  QPointF(std::max(r.right(), p.x()), std::max(r.bottom(), p.y())));
}
} // namespace

IncrementalPolylineLod::IncrementalPolylineLod(double finestTolerance, int levels)
{
    levels_.resize(static_cast<std::size_t>(std::max(1, levels)));
    double t = finestTolerance;
    for (Level& l : levels_) {
        l.tolerance = t;
        t *= 2;
    }
}

void IncrementalPolylineLod::clear()
{
    for (Level& l : levels_) {
        const double t = l.tolerance;
        l = Level{};
        l.tolerance = t;
    }
    count_ = 0;
    bounds_ = {};
}

int IncrementalPolylineLod::levelFor(double maxTolerance) const
{
    int best = 0;
    for (int k = 0; k < levelCount(); ++k)
        if (levels_[static_cast<std::size_t>(k)].tolerance <= maxTolerance)
            best = k;
    return best;
}

void IncrementalPolylineLod::keep(Level& level, QPointF p)
{
    const std::size_t n = level.kept.size();
    if (n % kChunkPoints == 0) {
        // A new chunk starts here; it also holds the previous point so runs join up.
        QRectF r = pointRect(p);
        if (n > 0)
            r = unite(r, level.kept.back());
        level.chunkBounds.push_back(r);
    } else {
        level.chunkBounds.back() = unite(level.chunkBounds.back(), p);
    }
    level.kept.push_back(p);
    level.coneSet = false;
    level.maxDist = 0;
    level.havePending = false;
}

void IncrementalPolylineLod::feed(Level& level, QPointF p)
{
    if (level.kept.empty()) {
        keep(level, p);
        return;
    }
    const QPointF a = level.kept.back();
    const double dx = p.x() - a.x();
    const double dy = p.y() - a.y();
    const double d = std::hypot(dx, dy);
    const double t = level.tolerance;
    if (d <= t) {
        // Still within the tolerance of the anchor: any later ray serves it.
        if (!level.coneSet) {
            level.pending = p;
            level.havePending = true;
            level.maxDist = std::max(level.maxDist, d);
            return;
        }
        // Inside the anchor's disc after leaving it: a turn back. Close the run.
    } else {
        const double dir = std::atan2(dy, dx);
        const double halfWidth = std::asin(std::min(1.0, t / d));
        if (!level.coneSet) {
            level.coneSet = true;
            level.coneCentre = dir;
            level.lo = -halfWidth;
            level.hi = halfWidth;
            level.pending = p;
            level.havePending = true;
            level.maxDist = d;
            return;
        }
        const double off = wrap(dir - level.coneCentre);
        if (off >= level.lo && off <= level.hi && d >= level.maxDist - t) {
            level.lo = std::max(level.lo, off - halfWidth);
            level.hi = std::min(level.hi, off + halfWidth);
            level.pending = p;
            level.maxDist = std::max(level.maxDist, d);
            return;
        }
    }
    // The run ends at the previous point; start a new one from it.
    if (level.havePending) {
        keep(level, level.pending);
        feed(level, p);
    } else {
        keep(level, p);
    }
}

void IncrementalPolylineLod::append(QPointF p)
{
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        return;
    bounds_ = count_ == 0 ? pointRect(p) : unite(bounds_, p);
    last_ = p;
    ++count_;
    for (Level& l : levels_)
        feed(l, p);
}

QPointF IncrementalPolylineLod::lastKept(int level) const
{
    if (level < 0 || level >= levelCount())
        return last_;
    const Level& l = levels_[static_cast<std::size_t>(level)];
    return l.kept.empty() ? last_ : l.kept.back();
}

const QPointF* IncrementalPolylineLod::keptPoints(int level) const
{
    if (level < 0 || level >= levelCount())
        return nullptr;
    const Level& l = levels_[static_cast<std::size_t>(level)];
    return l.kept.empty() ? nullptr : l.kept.data();
}

std::size_t IncrementalPolylineLod::visit(int level, const QRectF& rect, const std::function<void(const QPointF*, int)>& draw) const
{
    if (count_ == 0 || level < 0 || level >= levelCount())
        return 0;
    const Level& l = levels_[static_cast<std::size_t>(level)];
    std::size_t handed = 0;
    const std::size_t n = l.kept.size();
    for (std::size_t c = 0; c < l.chunkBounds.size(); ++c) {
        if (!touches(l.chunkBounds[c], rect))
            continue;
        const std::size_t first = c == 0 ? 0 : c * kChunkPoints - 1;
        const std::size_t end = std::min(n, (c + 1) * kChunkPoints);
        // Within the chunk, only the runs of segments that meet the rect: stroking a wide
        // antialiased pen costs per point even where the line is off screen.
        std::size_t runStart = first;
        for (std::size_t i = first; i + 1 < end; ++i) {
            const QPointF a = l.kept[i];
            const QPointF b = l.kept[i + 1];
            const QRectF seg(QPointF(std::min(a.x(), b.x()), std::min(a.y(), b.y())), QPointF(std::max(a.x(), b.x()), std::max(a.y(), b.y())));
            if (touches(seg, rect))
                continue;
            if (i > runStart) {
                draw(l.kept.data() + runStart, static_cast<int>(i - runStart + 1));
                handed += i - runStart + 1;
            }
            runStart = i + 1;
        }
        if (end > runStart + 1) {
            draw(l.kept.data() + runStart, static_cast<int>(end - runStart));
            handed += end - runStart;
        }
    }
    // The open end: last kept point to the newest point.
    if (n > 0 && l.kept.back() != last_) {
        const QPointF tail[2] = {l.kept.back(), last_};
        if (touches(unite(pointRect(tail[0]), tail[1]), rect)) {
            draw(tail, 2);
            handed += 2;
        }
    }
    return handed;
}

} // namespace parkbot::ui::livemap
