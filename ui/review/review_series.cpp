#include "parkbot/ui/review/review_series.hpp"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::review {

QList<QPointF> decimateMinMax(const std::vector<QPointF>& points, double x0, double x1, int buckets)
{
    QList<QPointF> out;
    const auto first = std::lower_bound(points.begin(), points.end(), x0, [](const QPointF& p, double x) { return p.x() < x; });
    const auto last = std::upper_bound(first, points.end(), x1, [](double x, const QPointF& p) { return x < p.x(); });
    const auto n = static_cast<std::size_t>(last - first);
    if (buckets < 1 || !(x1 > x0) || n <= static_cast<std::size_t>(2 * buckets)) {
        out.reserve(static_cast<qsizetype>(n));
        for (auto it = first; it != last; ++it)
            out.append(*it);
        return out;
    }
    out.reserve(2 * buckets + 2);
    const double perX = double(buckets) / (x1 - x0);
    auto bucketOf = [&](double x) { return std::min(buckets - 1, static_cast<int>((x - x0) * perX)); };
    auto it = first;
    while (it != last) {
        const int b = bucketOf(it->x());
        auto lo = it, hi = it;
        auto end = it;
        for (; end != last && bucketOf(end->x()) == b; ++end) {
            if (end->y() < lo->y())
                lo = end;
            if (end->y() > hi->y())
                hi = end;
        }
        // Time order inside the bucket keeps the line's shape (no backwards strokes).
        if (lo == hi) {
            out.append(*lo);
        } else if (lo < hi) {
            out.append(*lo);
            out.append(*hi);
        } else {
            out.append(*hi);
            out.append(*lo);
        }
        it = end;
    }
    return out;
}

QList<QPointF> stepLine(const std::vector<QPointF>& points, double x0, double x1, int maxPoints)
{
    const auto first = std::lower_bound(points.begin(), points.end(), x0, [](const QPointF& p, double x) { return p.x() < x; });
    const auto last = std::upper_bound(first, points.end(), x1, [](double x, const QPointF& p) { return x < p.x(); });
    QList<QPointF> out;
    if (first == last)
        return out;
    out.append(*first);
    double level = first->y();
    for (auto it = first + 1; it != last; ++it) {
        if (it->y() == level)
            continue;
        out.append({it->x(), level});
        out.append(*it);
        level = it->y();
        if (out.size() > maxPoints)
            return decimateMinMax(points, x0, x1, std::max(1, maxPoints / 2));
    }
    const QPointF& end = *(last - 1);
    if (out.back().x() != end.x())
        out.append({end.x(), level});
    return out;
}

FixLevel fixLevelOf(int gpsFixType)
{
    switch (gpsFixType) {
    case 2:
    case 3:
    case 7: // static: a surveyed position, no better than the receiver's own solution here
    case 8: // PPP
        return FixLevel::Single;
    case 4:
        return FixLevel::Dgps;
    case 5:
        return FixLevel::Float;
    case 6:
        return FixLevel::Fixed;
    default:
        return FixLevel::None;
    }
}

QString fixLevelName(FixLevel level)
{
    switch (level) {
    case FixLevel::None:
        return QCoreApplication::translate("parkbot::ui::review", "none");
    case FixLevel::Single:
        return QCoreApplication::translate("parkbot::ui::review", "single");
    case FixLevel::Dgps:
        return QCoreApplication::translate("parkbot::ui::review", "DGPS");
    case FixLevel::Float:
        return QCoreApplication::translate("parkbot::ui::review", "RTK float");
    case FixLevel::Fixed:
        return QCoreApplication::translate("parkbot::ui::review", "RTK fixed");
    }
    return {};
}

std::optional<QPointF> sampleAtOrBefore(const std::vector<QPointF>& points, double x)
{
    const auto it = std::upper_bound(points.begin(), points.end(), x, [](double v, const QPointF& p) { return v < p.x(); });
    if (it == points.begin())
        return std::nullopt;
    return *(it - 1);
}

} // namespace parkbot::ui::review
