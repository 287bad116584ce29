#include "diagonal_moves.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::planning::detail {
namespace {

// Triangles are shrunk towards their centroid by this much (metres), so an edge that only
// touches one (a boundary through the shared corner) does not forbid the move.
constexpr double kShrink_m = 1e-5;

double orient(Point2 a, Point2 b, Point2 c) { return cross(b - a, c - a); }

bool properCross(Point2 p1, Point2 p2, Point2 q1, Point2 q2)
{
    const double d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2);
    const double d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

bool insideTriangle(Point2 a, Point2 b, Point2 c, Point2 p)
{
    const double s = orient(a, b, c) > 0 ? 1.0 : -1.0;
    return s * orient(a, b, p) > 0 && s * orient(b, c, p) > 0 && s * orient(c, a, p) > 0;
}

} // namespace

DiagonalMoves::DiagonalMoves(const PolygonSet& region, const CoverageGrid& grid) : grid_(grid)
{
    for (const Ring& r : ringsOf(region))
        for (std::size_t k = 0; k < r.size(); ++k)
            edges_.push_back({grid.toGridFrame(r[k]), grid.toGridFrame(r[(k + 1) % r.size()])});
}

bool DiagonalMoves::triangleClear(Point2 p0, Point2 p1, Point2 p2) const
{
    const Point2 c = (1.0 / 3.0) * (p0 + p1 + p2);
    auto shrink = [&](Point2 p) {
        const Point2 v = c - p;
        return p + (kShrink_m / norm(v)) * v;
    };
    const Point2 t[3] = {shrink(p0), shrink(p1), shrink(p2)};
    const double umin = std::min({t[0].x, t[1].x, t[2].x}), umax = std::max({t[0].x, t[1].x, t[2].x});
    const double vmin = std::min({t[0].y, t[1].y, t[2].y}), vmax = std::max({t[0].y, t[1].y, t[2].y});
    for (const Edge& e : edges_) {
        if (std::max(e.a.x, e.b.x) < umin || std::min(e.a.x, e.b.x) > umax || std::max(e.a.y, e.b.y) < vmin ||
            std::min(e.a.y, e.b.y) > vmax)
            continue;
        if (insideTriangle(t[0], t[1], t[2], e.a) || insideTriangle(t[0], t[1], t[2], e.b))
            return false;
        for (int k = 0; k < 3; ++k)
            if (properCross(e.a, e.b, t[k], t[(k + 1) % 3]))
                return false;
    }
    return true;
}

bool DiagonalMoves::inside(Point2 p) const
{
    bool in = false;
    for (const Edge& e : edges_)
        if ((e.a.y > p.y) != (e.b.y > p.y) && p.x < e.a.x + (p.y - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y))
            in = !in;
    return in;
}

bool DiagonalMoves::allowed(std::int32_t fromCell, std::int32_t toCell) const
{
    const int i0 = fromCell % grid_.nx, j0 = fromCell / grid_.nx;
    const int i1 = toCell % grid_.nx, j1 = toCell / grid_.nx;
    if (std::abs(i1 - i0) != 1 || std::abs(j1 - j0) != 1)
        return false;
    const double d = grid_.spec.cell_m;
    // The shared corner P and the triangles in the cells (i1, j0) and (i0, j1).
    const Point2 P{grid_.u0_m + std::max(i0, i1) * d, grid_.v0_m + std::max(j0, j1) * d};
    const double su = i1 > i0 ? 1.0 : -1.0, sv = j1 > j0 ? 1.0 : -1.0;
    // Triangle in cell (i1, j0): P, the from-cell's corner below P and the to-cell's corner
    // beside P; the one in cell (i0, j1) likewise on the other side of the diagonal.
    const Point2 fromCorner1{P.x, P.y - sv * d}, toCorner1{P.x + su * d, P.y};
    const Point2 fromCorner2{P.x - su * d, P.y}, toCorner2{P.x, P.y + sv * d};
    // A triangle no edge meets lies wholly inside or wholly outside free space: outside
    // where the region's boundary runs along both of its legs (a reflex corner at P).
    auto clearInside = [&](Point2 a, Point2 b, Point2 c) {
        return triangleClear(a, b, c) && inside((1.0 / 3.0) * (a + b + c));
    };
    return clearInside(P, fromCorner1, toCorner1) && clearInside(P, fromCorner2, toCorner2);
}

} // namespace parkbot::planning::detail
