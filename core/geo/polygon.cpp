#include "parkbot/geo/polygon.hpp"

#include <algorithm>
#include <numeric>

namespace parkbot {

double signedArea_m2(const Ring& ring)
{
    const std::size_t n = ring.size();
    if (n < 3)
        return 0.0;
    // Relative to the first vertex: keeps precision for rings far from the origin.
    const Point2 o = ring[0];
    double twice = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i)
        twice += cross(ring[i] - o, ring[i + 1] - o);
    return 0.5 * twice;
}

double area_m2(const PolygonWithHoles& polygon)
{
    double a = std::abs(signedArea_m2(polygon.outer));
    for (const Ring& h : polygon.holes)
        a -= std::abs(signedArea_m2(h));
    return a;
}

double perimeter_m(const Ring& ring)
{
    double len = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i)
        len += distance_m(ring[i], ring[(i + 1) % ring.size()]);
    return len;
}

void orient(Ring& ring, bool counterClockwise)
{
    if ((signedArea_m2(ring) > 0.0) != counterClockwise)
        std::reverse(ring.begin(), ring.end());
}

bool containsPoint(const Ring& ring, Point2 p)
{
    bool inside = false;
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Point2 a = ring[i];
        const Point2 b = ring[j];
        if ((a.y > p.y) != (b.y > p.y)) {
            const double xCross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (p.x < xCross)
                inside = !inside;
        }
    }
    return inside;
}

void Box2::extend(Point2 p)
{
    min.x = std::min(min.x, p.x);
    min.y = std::min(min.y, p.y);
    max.x = std::max(max.x, p.x);
    max.y = std::max(max.y, p.y);
}

Box2 boundingBox(const Ring& ring)
{
    Box2 b;
    for (Point2 p : ring)
        b.extend(p);
    return b;
}

namespace {

int orientationSign(Point2 a, Point2 b, Point2 c)
{
    const double v = cross(b - a, c - a);
    // Relative tolerance: collinearity at the scale of the segments.
    const double scale = std::max({std::abs(b.x - a.x), std::abs(b.y - a.y), std::abs(c.x - a.x),
                                   std::abs(c.y - a.y), 1e-300});
    if (std::abs(v) <= 1e-12 * scale * scale)
        return 0;
    return v > 0 ? 1 : -1;
}

bool onSegment(Point2 a, Point2 b, Point2 p)
{
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y
        && p.y <= std::max(a.y, b.y);
}

std::optional<Point2> segmentsIntersect(Point2 a, Point2 b, Point2 c, Point2 d)
{
    const int o1 = orientationSign(a, b, c);
    const int o2 = orientationSign(a, b, d);
    const int o3 = orientationSign(c, d, a);
    const int o4 = orientationSign(c, d, b);
    if (o1 != o2 && o3 != o4 && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) {
        const Point2 r = b - a;
        const Point2 s = d - c;
        const double t = cross(c - a, s) / cross(r, s);
        return a + t * r;
    }
    if (o1 == 0 && onSegment(a, b, c))
        return c;
    if (o2 == 0 && onSegment(a, b, d))
        return d;
    if (o3 == 0 && onSegment(c, d, a))
        return a;
    if (o4 == 0 && onSegment(c, d, b))
        return b;
    if (o1 != o2 && o3 != o4) {
        const Point2 r = b - a;
        const Point2 s = d - c;
        const double den = cross(r, s);
        if (den != 0.0)
            return a + (cross(c - a, s) / den) * r;
    }
    return std::nullopt;
}

} // namespace

namespace {

struct SweepEdge {
    double minX, maxX;
    std::size_t index; // edge index within its ring
    int ring;          // 0 or 1
};

void addEdges(const Ring& r, int tag, std::vector<SweepEdge>& edges)
{
    const std::size_t n = r.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Point2 a = r[i];
        const Point2 b = r[(i + 1) % n];
        edges.push_back({std::min(a.x, b.x), std::max(a.x, b.x), i, tag});
    }
}

// Calls visit(e, f) for every pair of edges whose x-ranges overlap, until it returns true.
template <typename Visit>
void sweepPairs(std::vector<SweepEdge>& edges, Visit&& visit)
{
    std::sort(edges.begin(), edges.end(), [](const SweepEdge& l, const SweepEdge& r) { return l.minX < r.minX; });
    for (std::size_t k = 0; k < edges.size(); ++k)
        for (std::size_t m = k + 1; m < edges.size() && edges[m].minX <= edges[k].maxX; ++m)
            if (visit(edges[k], edges[m]))
                return;
}

} // namespace

std::optional<SelfIntersection> findSelfIntersection(const Ring& ring)
{
    const std::size_t n = ring.size();
    if (n < 4)
        return std::nullopt;
    std::vector<SweepEdge> edges;
    addEdges(ring, 0, edges);
    std::optional<SelfIntersection> first;
    sweepPairs(edges, [&](const SweepEdge& e, const SweepEdge& f) {
        const std::size_t i = std::min(e.index, f.index);
        const std::size_t j = std::max(e.index, f.index);
        if (j == i + 1 || (i == 0 && j == n - 1))
            return false; // neighbours share a vertex by construction
        const auto hit = segmentsIntersect(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n]);
        if (hit && (!first || i < first->edgeA || (i == first->edgeA && j < first->edgeB)))
            first = SelfIntersection{i, j, *hit};
        return false;
    });
    return first;
}

bool ringsCross(const Ring& a, const Ring& b)
{
    std::vector<SweepEdge> edges;
    addEdges(a, 0, edges);
    addEdges(b, 1, edges);
    bool crossed = false;
    sweepPairs(edges, [&](const SweepEdge& e, const SweepEdge& f) {
        if (e.ring == f.ring)
            return false;
        const Ring& re = e.ring == 0 ? a : b;
        const Ring& rf = f.ring == 0 ? a : b;
        crossed = segmentsIntersect(re[e.index], re[(e.index + 1) % re.size()], rf[f.index],
                                    rf[(f.index + 1) % rf.size()])
                      .has_value();
        return crossed;
    });
    return crossed;
}

} // namespace parkbot
