#include "parkbot/planning/path_checker.hpp"

#include "parkbot/geo/polygon_ops.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace parkbot::planning {
namespace {

// The square is shrunk by this much per side (metres) so squares exactly touching the
// boundary (grid lines on a boundary edge) are not counted as leaving.
constexpr double kTolerance_m = 1e-5;

struct Seg {
    Point2 a;
    Point2 b;
    Box2 box;
};

double orient(Point2 a, Point2 b, Point2 c) { return cross(b - a, c - a); }

bool onSegment(Point2 a, Point2 b, Point2 p)
{
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}

bool segmentsIntersect(Point2 p1, Point2 p2, Point2 q1, Point2 q2)
{
    const double d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2);
    const double d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        return true;
    return (d1 == 0 && onSegment(q1, q2, p1)) || (d2 == 0 && onSegment(q1, q2, p2)) ||
           (d3 == 0 && onSegment(p1, p2, q1)) || (d4 == 0 && onSegment(p1, p2, q2));
}

// Convex hull (counter-clockwise, monotone chain) of a few points.
std::vector<Point2> hull(std::vector<Point2> pts)
{
    std::sort(pts.begin(), pts.end(), [](Point2 a, Point2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    std::vector<Point2> h(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && orient(h[k - 2], h[k - 1], pts[i]) <= 0)
            --k;
        h[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && orient(h[k - 2], h[k - 1], pts[i - 1]) <= 0)
            --k;
        h[k++] = pts[i - 1];
    }
    h.resize(k - 1);
    return h;
}

bool strictlyInsideConvex(const std::vector<Point2>& poly, Point2 p)
{
    for (std::size_t i = 0; i < poly.size(); ++i)
        if (orient(poly[i], poly[(i + 1) % poly.size()], p) <= 0)
            return false;
    return true;
}

bool insideRegion(const std::vector<Seg>& edges, Point2 p)
{
    bool in = false;
    for (const Seg& e : edges)
        if ((e.a.y <= p.y) != (e.b.y <= p.y) && p.x < e.a.x + (p.y - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y))
            in = !in;
    return in;
}

} // namespace

PathCheck checkPath(const Field& field, double clearance_m, double cell_m, double angle_rad,
                    const std::vector<Point2>& waypoints, bool countCells)
{
    PathCheck result;
    const PolygonSet region = clearance_m > 0.0 ? offsetOf({field.polygon()}, -clearance_m) : PolygonSet{field.polygon()};
    // Work in the square's own frame (u along angle_rad) so the square is axis-aligned.
    const double c = std::cos(angle_rad), s = std::sin(angle_rad);
    auto uv = [&](Point2 p) { return Point2{c * p.x + s * p.y, -s * p.x + c * p.y}; };
    std::vector<Seg> edges;
    for (const Ring& r : ringsOf(region))
        for (std::size_t k = 0; k < r.size(); ++k) {
            Seg e{uv(r[k]), uv(r[(k + 1) % r.size()]), {}};
            e.box.extend(e.a);
            e.box.extend(e.b);
            edges.push_back(e);
        }
    const double h = cell_m / 2.0 - kTolerance_m;
    bool knownInside = false;
    for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
        const Point2 a = uv(waypoints[k]);
        const Point2 b = uv(waypoints[k + 1]);
        ++result.segments;
        result.length_m += distance_m(a, b);
        const std::vector<Point2> swept = hull({{a.x - h, a.y - h}, {a.x + h, a.y - h}, {a.x + h, a.y + h},
                                                {a.x - h, a.y + h}, {b.x - h, b.y - h}, {b.x + h, b.y - h},
                                                {b.x + h, b.y + h}, {b.x - h, b.y + h}});
        Box2 box;
        for (Point2 p : swept)
            box.extend(p);
        bool bad = false;
        for (const Seg& e : edges) {
            if (e.box.max.x < box.min.x || e.box.min.x > box.max.x || e.box.max.y < box.min.y || e.box.min.y > box.max.y)
                continue;
            if (strictlyInsideConvex(swept, e.a) || strictlyInsideConvex(swept, e.b)) {
                bad = true;
                break;
            }
            for (std::size_t i = 0; i < swept.size() && !bad; ++i)
                bad = segmentsIntersect(e.a, e.b, swept[i], swept[(i + 1) % swept.size()]);
            if (bad)
                break;
        }
        // No edge touches the swept shape: it is wholly inside or wholly outside. Once a
        // segment is known inside, the next one (sharing its end) is too.
        if (!bad && !knownInside)
            bad = !insideRegion(edges, a);
        knownInside = !bad;
        result.invalid_segments += bad;
    }
    if (countCells && !waypoints.empty()) {
        // Square positions on the lattice of cell_m steps through the first waypoint that
        // the path passes, counted once each (off-lattice transit positions cover no cell).
        const Point2 o = uv(waypoints.front());
        auto lattice = [&](double x) {
            const double t = x / cell_m;
            return std::fabs(t - std::round(t)) < 1e-6;
        };
        std::vector<std::pair<long long, long long>> pos;
        for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
            const Point2 a = uv(waypoints[k]) - o, b = uv(waypoints[k + 1]) - o;
            const Point2 v = b - a;
            const double len = std::max(std::fabs(v.x), std::fabs(v.y));
            const bool axis = std::fabs(v.x) < 1e-9 || std::fabs(v.y) < 1e-9;
            const bool diagonal = std::fabs(std::fabs(v.x) - std::fabs(v.y)) < 1e-9;
            if (len < 1e-12 || !(axis || diagonal))
                continue;
            // Parameter steps at which the moving coordinate(s) cross lattice lines.
            const double along = std::fabs(v.x) >= std::fabs(v.y) ? a.x : a.y;
            const double dir = (std::fabs(v.x) >= std::fabs(v.y) ? v.x : v.y) > 0 ? 1.0 : -1.0;
            const double first = dir > 0 ? std::ceil(along / cell_m - 1e-6) : std::floor(along / cell_m + 1e-6);
            for (double t = first;; t += dir) {
                const double s_m = (t * cell_m - along) * dir; // distance along the moving axis
                if (s_m > len + 1e-6)
                    break;
                const Point2 p = a + (s_m / len) * v;
                if (lattice(p.x) && lattice(p.y))
                    pos.emplace_back(std::llround(p.x / cell_m), std::llround(p.y / cell_m));
            }
        }
        std::sort(pos.begin(), pos.end());
        result.distinct_cells = static_cast<std::size_t>(std::unique(pos.begin(), pos.end()) - pos.begin());
    }
    return result;
}

} // namespace parkbot::planning
