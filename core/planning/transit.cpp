#include "transit.hpp"

#include "diagonal_moves.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::planning::detail {

std::optional<TransitPath> findTransit(const PolygonSet& region, const CoverageGrid& g,
                                       const std::vector<std::int32_t>& pocket,
                                       const std::function<bool(std::int32_t)>& isTarget)
{
    if (pocket.empty())
        return std::nullopt;
    constexpr int k = kTransitSteps;
    const double d = g.spec.cell_m;
    const double step = d / k;
    // The window of cells around the pocket, clipped to the grid.
    int i0 = g.nx, i1 = -1, j0 = g.ny, j1 = -1;
    for (std::int32_t c : pocket) {
        i0 = std::min(i0, c % g.nx), i1 = std::max(i1, c % g.nx);
        j0 = std::min(j0, c / g.nx), j1 = std::max(j1, c / g.nx);
    }
    i0 = std::max(0, i0 - kTransitMargin_cells), j0 = std::max(0, j0 - kTransitMargin_cells);
    i1 = std::min(g.nx - 1, i1 + kTransitMargin_cells), j1 = std::min(g.ny - 1, j1 + kTransitMargin_cells);
    const Point2 lo{g.u0_m + i0 * d, g.v0_m + j0 * d};
    const Point2 hi{g.u0_m + (i1 + 1) * d, g.v0_m + (j1 + 1) * d};
    const Ring window{g.toLocal(lo), g.toLocal({hi.x, lo.y}), g.toLocal(hi), g.toLocal({lo.x, hi.y})};
    const PolygonSet clipped = intersectionOf(region, {window});
    if (clipped.empty())
        return std::nullopt;
    // Fine cells on the same grid lines (offset = the coarse grid's corner).
    const CoverageGrid f = rasterise(clipped, GridSpec{step, g.spec.angle_rad, g.u0_m, g.v0_m}, 4e7);
    if (f.nx < k || f.ny < k)
        return std::nullopt;
    const int au = static_cast<int>(std::lround((f.u0_m - g.u0_m) / step));
    const int av = static_cast<int>(std::lround((f.v0_m - g.v0_m) / step));
    // Square positions (lower-left fine cell (m, n)) whose k x k fine cells are all free.
    const int px = f.nx - k + 1, py = f.ny - k + 1;
    std::vector<std::uint8_t> rowOk(static_cast<std::size_t>(px) * f.ny, 0);
    for (int n = 0; n < f.ny; ++n) {
        int run = 0;
        for (int m = f.nx - 1; m >= 0; --m) {
            run = f.isFree(m, n) ? run + 1 : 0;
            if (m < px && run >= k)
                rowOk[static_cast<std::size_t>(n) * px + m] = 1;
        }
    }
    std::vector<std::uint8_t> ok(static_cast<std::size_t>(px) * py, 0);
    for (int m = 0; m < px; ++m) {
        int run = 0;
        for (int n = f.ny - 1; n >= 0; --n) {
            run = rowOk[static_cast<std::size_t>(n) * px + m] ? run + 1 : 0;
            if (n < py && run >= k)
                ok[static_cast<std::size_t>(n) * px + m] = 1;
        }
    }
    rowOk.clear();
    // The position of coarse cell (i, j), and back (-1 when not a cell position).
    auto posOf = [&](std::int32_t c, int& m, int& n) {
        m = (c % g.nx) * k - au;
        n = (c / g.nx) * k - av;
        return m >= 0 && n >= 0 && m < px && n < py;
    };
    auto cellAt = [&](int m, int n) -> std::int32_t {
        const int mu = m + au, nv = n + av;
        if (mu % k != 0 || nv % k != 0)
            return -1;
        const int i = mu / k, j = nv / k;
        return g.inside(i, j) ? j * g.nx + i : -1;
    };
    // Multi-source breadth-first search from the pocket's cells.
    std::vector<std::int32_t> parent(ok.size(), -2); // -2 unseen, -1 source
    std::vector<std::int32_t> queue;
    for (std::int32_t c : pocket) {
        int m = 0, n = 0;
        if (!posOf(c, m, n))
            continue;
        const std::size_t p = static_cast<std::size_t>(n) * px + m;
        if (ok[p] && parent[p] == -2) {
            parent[p] = -1;
            queue.push_back(static_cast<std::int32_t>(p));
        }
    }
    // Axis steps, then diagonal ones (a slanted passage): a diagonal step also sweeps two
    // small triangles beside the squares; allowed when the fine cell holding each is free
    // or, failing that, when no edge of free space meets the triangle.
    static constexpr int kDm[8] = {1, 0, -1, 0, 1, -1, -1, 1};
    static constexpr int kDn[8] = {0, 1, 0, -1, 1, 1, -1, -1};
    const DiagonalMoves exact(clipped, f);
    const double h = d / 2.0;
    auto triangleOk = [&](Point2 c0, Point2 c1, Point2 c2) {
        const double cu = (c0.x + c1.x + c2.x) / 3.0, cv = (c0.y + c1.y + c2.y) / 3.0;
        const int fi = static_cast<int>(std::floor((cu - f.u0_m) / step));
        const int fj = static_cast<int>(std::floor((cv - f.v0_m) / step));
        return f.isFree(fi, fj) || exact.triangleClear(c0, c1, c2);
    };
    auto diagonalOk = [&](int m, int n, int dm, int dn) {
        const Point2 c{f.u0_m + m * step + h, f.v0_m + n * step + h};
        const Point2 move{dm * step, dn * step};
        const Point2 c1{c.x + dm * h, c.y - dn * h};
        const Point2 c2{c.x - dm * h, c.y + dn * h};
        return triangleOk(c1, c1 + move, {c1.x, c1.y + dn * step}) &&
               triangleOk(c2, c2 + move, {c2.x + dm * step, c2.y});
    };
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const std::int32_t p = queue[q];
        const int m = p % px, n = p / px;
        const std::int32_t cell = cellAt(m, n);
        if (cell >= 0 && parent[static_cast<std::size_t>(p)] != -1 && isTarget(cell)) {
            // Walk back to the pocket: that is the path from the target to the pocket.
            TransitPath t;
            t.fromCell = cell;
            std::int32_t cur = parent[static_cast<std::size_t>(p)];
            std::int32_t last = p;
            while (cur >= 0) {
                const int cm = cur % px, cn = cur / px;
                t.uv.push_back({f.u0_m + cm * step + d / 2.0, f.v0_m + cn * step + d / 2.0});
                last = cur;
                cur = parent[static_cast<std::size_t>(cur)];
            }
            // The last position is the pocket cell itself, not an intermediate point.
            t.uv.pop_back();
            t.toCell = cellAt(last % px, last / px);
            return t;
        }
        for (int o = 0; o < 8; ++o) {
            const int m2 = m + kDm[o], n2 = n + kDn[o];
            if (m2 < 0 || n2 < 0 || m2 >= px || n2 >= py)
                continue;
            const std::size_t p2 = static_cast<std::size_t>(n2) * px + m2;
            if (!ok[p2] || parent[p2] != -2 || (o >= 4 && !diagonalOk(m, n, kDm[o], kDn[o])))
                continue;
            parent[p2] = p;
            queue.push_back(static_cast<std::int32_t>(p2));
        }
    }
    return std::nullopt;
}

} // namespace parkbot::planning::detail
