#include "parkbot/planning/coverage_grid.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace parkbot::planning {
namespace {

// Squares may touch the region's edge by this much (metres): grids aligned with a
// boundary edge would otherwise lose the cells along it to rounding.
constexpr double kTouch_m = 1e-6;

struct Edge {
    Point2 a; // grid frame (u, v), metres
    Point2 b;
};

struct UvBox {
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
};

void transformRings(const PolygonSet& region, const GridSpec& spec, std::vector<Edge>& edges, UvBox& box)
{
    const double c = std::cos(spec.angle_rad);
    const double s = std::sin(spec.angle_rad);
    auto uv = [&](Point2 p) { return Point2{c * p.x + s * p.y, -s * p.x + c * p.y}; };
    for (const Ring& r : ringsOf(region)) {
        const std::size_t n = r.size();
        for (std::size_t k = 0; k < n; ++k) {
            const Point2 a = uv(r[k]);
            const Point2 b = uv(r[(k + 1) % n]);
            edges.push_back({a, b});
            box.umin = std::min(box.umin, a.x);
            box.umax = std::max(box.umax, a.x);
            box.vmin = std::min(box.vmin, a.y);
            box.vmax = std::max(box.vmax, a.y);
        }
    }
}

// Grid placement: lines at offset + k * cell, covering the box.
void placeGrid(const UvBox& box, const GridSpec& spec, double& u0, double& v0, double& nxd, double& nyd)
{
    const double d = spec.cell_m;
    u0 = spec.offsetU_m + d * std::floor((box.umin - spec.offsetU_m) / d);
    v0 = spec.offsetV_m + d * std::floor((box.vmin - spec.offsetV_m) / d);
    nxd = std::max(1.0, std::ceil((box.umax - u0) / d));
    nyd = std::max(1.0, std::ceil((box.vmax - v0) / d));
}

void checkSpec(const GridSpec& spec)
{
    if (!(spec.cell_m > 0.0) || !std::isfinite(spec.cell_m))
        throw Error("grid: cell size " + std::to_string(spec.cell_m) + " m must be a positive number");
    if (!std::isfinite(spec.angle_rad) || !std::isfinite(spec.offsetU_m) || !std::isfinite(spec.offsetV_m))
        throw Error("grid: angle and offsets must be finite");
}

} // namespace

std::size_t CoverageGrid::freeCount() const
{
    return static_cast<std::size_t>(
        std::count_if(cells.begin(), cells.end(), [](CellState s) { return s != CellState::Blocked; }));
}

Point2 CoverageGrid::toGridFrame(Point2 p) const
{
    const double c = std::cos(spec.angle_rad);
    const double s = std::sin(spec.angle_rad);
    return {c * p.x + s * p.y, -s * p.x + c * p.y};
}

Point2 CoverageGrid::toLocal(Point2 uv) const
{
    const double c = std::cos(spec.angle_rad);
    const double s = std::sin(spec.angle_rad);
    return {c * uv.x - s * uv.y, s * uv.x + c * uv.y};
}

Point2 CoverageGrid::cellCentre(int i, int j) const
{
    return toLocal({u0_m + (i + 0.5) * spec.cell_m, v0_m + (j + 0.5) * spec.cell_m});
}

void CoverageGrid::cellOf(Point2 local, int& i, int& j) const
{
    const Point2 uv = toGridFrame(local);
    i = static_cast<int>(std::floor((uv.x - u0_m) / spec.cell_m));
    j = static_cast<int>(std::floor((uv.y - v0_m) / spec.cell_m));
}

double estimateGridCells(const PolygonSet& region, const GridSpec& spec)
{
    checkSpec(spec);
    std::vector<Edge> edges;
    UvBox box;
    transformRings(region, spec, edges, box);
    if (edges.empty())
        return 0.0;
    double u0 = 0, v0 = 0, nx = 0, ny = 0;
    placeGrid(box, spec, u0, v0, nx, ny);
    return nx * ny;
}

CoverageGrid rasterise(const PolygonSet& region, const GridSpec& spec, double maxCells)
{
    checkSpec(spec);
    std::vector<Edge> edges;
    UvBox box;
    transformRings(region, spec, edges, box);
    CoverageGrid g;
    g.spec = spec;
    if (edges.empty())
        return g;
    double nxd = 0, nyd = 0;
    placeGrid(box, spec, g.u0_m, g.v0_m, nxd, nyd);
    if (nxd * nyd > maxCells)
        throw Error("grid: " + std::to_string(static_cast<long long>(nxd * nyd)) + " cells exceed the limit of " +
                    std::to_string(static_cast<long long>(maxCells)));
    g.nx = static_cast<int>(nxd);
    g.ny = static_cast<int>(nyd);
    g.cells.assign(static_cast<std::size_t>(g.nx) * g.ny, CellState::Blocked);

    const double d = g.spec.cell_m;
    const double eps = kTouch_m / d; // in cell units
    // Bucket edges by the rows their v-range spans (CSR), so each row sees only its edges.
    std::vector<std::uint32_t> rowStart(static_cast<std::size_t>(g.ny) + 1, 0);
    auto rowRange = [&](const Edge& e, int& jlo, int& jhi) {
        const double vlo = (std::min(e.a.y, e.b.y) - g.v0_m) / d;
        const double vhi = (std::max(e.a.y, e.b.y) - g.v0_m) / d;
        jlo = std::max(0, static_cast<int>(std::floor(vlo)));
        jhi = std::min(g.ny - 1, static_cast<int>(std::floor(vhi)));
    };
    for (const Edge& e : edges) {
        int jlo = 0, jhi = 0;
        rowRange(e, jlo, jhi);
        for (int j = jlo; j <= jhi; ++j)
            ++rowStart[static_cast<std::size_t>(j) + 1];
    }
    for (int j = 0; j < g.ny; ++j)
        rowStart[static_cast<std::size_t>(j) + 1] += rowStart[static_cast<std::size_t>(j)];
    std::vector<std::uint32_t> bucket(rowStart.back());
    {
        std::vector<std::uint32_t> fill(rowStart.begin(), rowStart.end() - 1);
        for (std::uint32_t k = 0; k < edges.size(); ++k) {
            int jlo = 0, jhi = 0;
            rowRange(edges[k], jlo, jhi);
            for (int j = jlo; j <= jhi; ++j)
                bucket[fill[static_cast<std::size_t>(j)]++] = k;
        }
    }

    std::vector<double> crossings;
    std::vector<std::pair<double, double>> blocked;
    for (int j = 0; j < g.ny; ++j) {
        const double vlo = g.v0_m + j * d + kTouch_m;
        const double vhi = g.v0_m + (j + 1) * d - kTouch_m;
        const double vmid = g.v0_m + (j + 0.5) * d;
        crossings.clear();
        blocked.clear();
        for (std::uint32_t b = rowStart[static_cast<std::size_t>(j)]; b < rowStart[static_cast<std::size_t>(j) + 1]; ++b) {
            const Edge& e = edges[bucket[b]];
            // Even-odd crossing of the centre line, half-open in v so vertices count once.
            if ((e.a.y <= vmid) != (e.b.y <= vmid))
                crossings.push_back(e.a.x + (vmid - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y));
            // The u-extent of the edge piece inside the open strip (vlo, vhi).
            const double ey0 = std::min(e.a.y, e.b.y);
            const double ey1 = std::max(e.a.y, e.b.y);
            if (ey1 < vlo || ey0 > vhi)
                continue;
            double ua = 0, ub = 0;
            if (ey1 - ey0 < 1e-12) {
                ua = e.a.x;
                ub = e.b.x;
            } else {
                const double t0 = (std::max(ey0, vlo) - e.a.y) / (e.b.y - e.a.y);
                const double t1 = (std::min(ey1, vhi) - e.a.y) / (e.b.y - e.a.y);
                ua = e.a.x + t0 * (e.b.x - e.a.x);
                ub = e.a.x + t1 * (e.b.x - e.a.x);
            }
            blocked.emplace_back(std::min(ua, ub), std::max(ua, ub));
        }
        if (crossings.size() < 2)
            continue;
        std::sort(crossings.begin(), crossings.end());
        CellState* row = g.cells.data() + static_cast<std::size_t>(j) * g.nx;
        for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
            const int ilo = std::max(0, static_cast<int>(std::ceil((crossings[k] - g.u0_m) / d - eps)));
            const int ihi = std::min(g.nx - 1, static_cast<int>(std::floor((crossings[k + 1] - g.u0_m) / d + eps)) - 1);
            for (int i = ilo; i <= ihi; ++i)
                row[i] = CellState::Free;
        }
        for (const auto& [c0, c1] : blocked) {
            const int ilo = std::max(0, static_cast<int>(std::floor((c0 - g.u0_m) / d + eps)));
            const int ihi = std::min(g.nx - 1, static_cast<int>(std::ceil((c1 - g.u0_m) / d - eps)) - 1);
            for (int i = ilo; i <= ihi; ++i)
                row[i] = CellState::Blocked;
        }
    }
    return g;
}

} // namespace parkbot::planning
