#include "parkbot/planning/coverage_planner.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/planning/path_checker.hpp"
#include "boustrophedon_walk.hpp"
#include "diagonal_moves.hpp"
#include "stc_tour.hpp"
#include "transit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

namespace parkbot::planning {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string fmt(double v, int decimals = 3)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

void checkParams(const PlannerParams& p)
{
    if (!std::isfinite(p.cell_m) || p.cell_m <= kMinCell_m)
        throw Error("plan: cell size " + fmt(p.cell_m) + " m is too small (it must be more than " + fmt(kMinCell_m, 2) +
                    " m)");
    if (!std::isfinite(p.clearance_m) || p.clearance_m < 0.0)
        throw Error("plan: clearance " + fmt(p.clearance_m) + " m must be zero or more");
    if (!std::isfinite(p.angle_deg))
        throw Error("plan: the grid angle must be a finite number of degrees");
    if (!(p.speed_mps > 0.0) || !(p.turnTime_s >= 0.0))
        throw Error("plan: speed must be > 0 m/s and turn time >= 0 s");
}

bool insideField(const Field& f, Point2 p)
{
    if (!containsPoint(f.boundary(), p))
        return false;
    for (const Obstacle& o : f.obstacles())
        if (containsPoint(o.ring, p))
            return false;
    return true;
}

// Boustrophedon reference and the Full Spiral STC boundary count, over covered cells.
void referenceCounts(const CoverageGrid& g, std::size_t& runs, std::size_t& boundary)
{
    runs = 0;
    boundary = 0;
    auto covered = [&](int i, int j) { return g.inside(i, j) && g.at(i, j) == CellState::Covered; };
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            if (g.at(i, j) == CellState::Blocked)
                continue;
            if (covered(i, j) && !covered(i - 1, j))
                ++runs;
            bool edge = false;
            for (int dj = -1; dj <= 1 && !edge; ++dj)
                for (int di = -1; di <= 1 && !edge; ++di)
                    edge = !g.isFree(i + di, j + dj);
            boundary += edge;
        }
}

std::size_t rowRuns(const CoverageGrid& g)
{
    std::size_t runs = 0;
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
            runs += g.at(i, j) != CellState::Blocked && !g.isFree(i - 1, j);
    return runs;
}

// The cells' grid: refuses oversized grids with the estimate and a cell size that fits.
CoverageGrid makeGrid(const PolygonSet& region, const GridSpec& spec, double maxCells)
{
    const double estimate = estimateGridCells(region, spec);
    if (estimate > maxCells) {
        // Cells scale with 1 / cell^2: start just below that (whole millimetres), step up until
        // the grid really fits, so the suggestion is the smallest size that works.
        double fits = std::floor(spec.cell_m * std::sqrt(estimate / maxCells) * 1000.0) / 1000.0 - 0.001;
        for (GridSpec s = spec;; fits += 0.001) {
            s.cell_m = fits;
            if (estimateGridCells(region, s) <= maxCells)
                break;
        }
        throw Error("plan: a " + fmt(spec.cell_m) + " m grid over this field has about " +
                    std::to_string(static_cast<long long>(estimate)) + " cells, more than the limit of " +
                    std::to_string(static_cast<long long>(maxCells)) + "; use --cell " + fmt(fits) +
                    " or larger (the smallest cell size that fits)");
    }
    return rasterise(region, spec, maxCells);
}

// Mask of the largest 4-connected part of the free cells (ties: the first in row order).
std::vector<std::uint8_t> largestPart(const CoverageGrid& g, const std::function<void()>& poll)
{
    std::vector<std::uint8_t> seen(g.cells.size(), 0);
    std::vector<std::int32_t> queue;
    std::size_t bestSize = 0;
    std::int32_t bestSeed = -1;
    auto flood = [&](std::int32_t seed, std::uint8_t mark) {
        queue.clear();
        queue.push_back(seed);
        seen[static_cast<std::size_t>(seed)] = mark;
        for (std::size_t q = 0; q < queue.size(); ++q) {
            if ((q & 0xfffff) == 0xfffff)
                poll();
            const int i = queue[q] % g.nx, j = queue[q] / g.nx;
            const int ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
            for (int o = 0; o < 4; ++o) {
                if (!g.isFree(ni[o], nj[o]))
                    continue;
                const std::size_t c = static_cast<std::size_t>(nj[o]) * g.nx + ni[o];
                if (seen[c] != mark) {
                    seen[c] = mark;
                    queue.push_back(static_cast<std::int32_t>(c));
                }
            }
        }
        return queue.size();
    };
    for (std::size_t c = 0; c < g.cells.size(); ++c)
        if (g.cells[c] != CellState::Blocked && seen[c] == 0) {
            const std::size_t size = flood(static_cast<std::int32_t>(c), 1);
            if (size > bestSize) {
                bestSize = size;
                bestSeed = static_cast<std::int32_t>(c);
            }
        }
    flood(bestSeed, 2);
    for (std::uint8_t& v : seen)
        v = v == 2;
    return seen;
}

// Progress and cancel (PlannerParams::progress): the stages' shares of the work, measured
// on the 50 ha lawn. Calls are throttled (a step of 0.5 % or 20 ms since the last call), as
// the callback may post to a GUI thread and some stages report from tight loops.
class Progress {
public:
    explicit Progress(const std::function<bool(double)>& callback)
        : callback_(callback)
    {
    }
    /// Fraction done; throws PlanCancelled when the callback says stop.
    void at(double fraction)
    {
        if (!callback_)
            return;
        fraction = std::clamp(fraction, last_, 1.0);
        last_ = fraction;
        const auto now = std::chrono::steady_clock::now();
        if (called_ && fraction < 1.0 && fraction < lastCalled_ + 0.005 && now - lastCall_ < std::chrono::milliseconds(20))
            return;
        called_ = true;
        lastCalled_ = fraction;
        lastCall_ = now;
        if (!callback_(fraction))
            throw PlanCancelled();
    }
    /// A stage [from, to): maps the stage's own 0..1 into it.
    std::function<void(double)> stage(double from, double to)
    {
        if (!callback_)
            return {};
        return [this, from, to](double f) { at(from + (to - from) * f); };
    }

private:
    const std::function<bool(double)>& callback_;
    double last_ = 0.0;
    double lastCalled_ = 0.0;
    bool called_ = false;
    std::chrono::steady_clock::time_point lastCall_{};
};

struct Candidate {
    GridSpec spec;
    std::size_t free = 0;
    std::size_t runs = 0;
};

// --angle auto: the boundary's longest edge directions and a 15 degree sweep, each with
// four offsets; keeps the grid with most free cells (within 0.2 %), then fewest row runs.
GridSpec chooseGrid(const Field& field, const PolygonSet& region, const PlannerParams& p, Progress& progress,
                    double from, double to)
{
    std::vector<double> angles;
    for (int a = 0; a < 90; a += 15)
        angles.push_back(a * kDegToRad);
    const Ring& b = field.boundary();
    std::vector<std::pair<double, double>> edges; // length, direction mod 90 degrees
    for (std::size_t k = 0; k < b.size(); ++k) {
        const Point2 d = b[(k + 1) % b.size()] - b[k];
        double a = std::atan2(d.y, d.x);
        a = std::fmod(a + 4.0 * std::numbers::pi, std::numbers::pi / 2.0);
        edges.emplace_back(norm(d), a);
    }
    std::sort(edges.begin(), edges.end(), [](auto x, auto y) { return x.first > y.first; });
    for (std::size_t k = 0; k < edges.size() && k < 8; ++k) {
        const double a = edges[k].second;
        const bool dup = std::any_of(angles.begin(), angles.end(), [&](double x) {
            const double diff = std::fabs(x - a);
            return diff < 0.5 * kDegToRad || std::fabs(diff - std::numbers::pi / 2.0) < 0.5 * kDegToRad;
        });
        if (!dup)
            angles.push_back(a);
    }
    std::vector<Candidate> cands;
    const double total = static_cast<double>(angles.size() * 4);
    for (double a : angles)
        for (int o = 0; o < 4; ++o) {
            progress.at(from + (to - from) * static_cast<double>(cands.size()) / total);
            Candidate c;
            c.spec = {p.cell_m, a, (o & 1) * p.cell_m / 2.0, (o >> 1) * p.cell_m / 2.0};
            const CoverageGrid g = makeGrid(region, c.spec, p.maxCells);
            c.free = g.freeCount();
            c.runs = rowRuns(g);
            cands.push_back(c);
        }
    std::size_t best = 0;
    for (const Candidate& c : cands)
        best = std::max(best, c.free);
    const Candidate* pick = nullptr;
    for (const Candidate& c : cands)
        if (static_cast<double>(c.free) >= 0.998 * static_cast<double>(best) && (!pick || c.runs < pick->runs))
            pick = &c;
    return pick->spec;
}

} // namespace

PlanCancelled::PlanCancelled()
    : Error("plan: cancelled")
{
}

const char* patternName(Pattern p) { return p == Pattern::Scan ? "scan" : "spiral"; }

Pattern patternFromName(const std::string& name)
{
    if (name == "scan")
        return Pattern::Scan;
    if (name == "spiral")
        return Pattern::Spiral;
    throw Error("plan: unknown pattern '" + name + "' (scan or spiral)");
}

std::string planDigest(const std::vector<Point2>& waypoints)
{
    std::uint64_t h = 14695981039346656037ULL; // FNV-1a 64 offset basis
    auto feed = [&](std::int64_t v) {
        const auto u = static_cast<std::uint64_t>(v);
        for (int b = 0; b < 8; ++b) {
            h ^= (u >> (8 * b)) & 0xffU;
            h *= 1099511628211ULL; // FNV prime
        }
    };
    feed(static_cast<std::int64_t>(waypoints.size()));
    for (Point2 p : waypoints) {
        feed(std::llround(p.x * 1000.0));
        feed(std::llround(p.y * 1000.0));
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

CoveragePlan planCoverage(const Field& field, const PlannerParams& params)
{
    checkParams(params);
    const auto t0 = std::chrono::steady_clock::now();
    Progress progress(params.progress);
    progress.at(0.0);
    CoveragePlan plan;
    const Point2 startPoint = params.start.value_or(field.boundary().front());
    if (params.start && !insideField(field, *params.start))
        throw Error("plan: the start (" + fmt(startPoint.x, 2) + ", " + fmt(startPoint.y, 2) +
                    ") m east/north of the field origin is outside the field '" + field.name() + "'");
    plan.freeRegion = params.clearance_m > 0.0 ? offsetOf({field.polygon()}, -params.clearance_m)
                                               : PolygonSet{field.polygon()};
    const double block_m2 = 4.0 * params.cell_m * params.cell_m;
    const double freeArea = area_m2(plan.freeRegion);
    if (freeArea < block_m2)
        throw Error("plan: the free area of field '" + field.name() + "' (" + fmt(freeArea, 2) + " m^2 after a " +
                    fmt(params.clearance_m, 2) + " m clearance) is smaller than one 2x2 block of " +
                    fmt(block_m2, 2) + " m^2");

    progress.at(0.01);
    GridSpec spec{params.cell_m, params.angle_deg * kDegToRad, params.offsetU_m, params.offsetV_m};
    // Shares of the work (fractions of the whole) with --angle auto: the candidate grids.
    const double gridEnd = params.autoAngle ? 0.5 : 0.02;
    if (params.autoAngle)
        spec = chooseGrid(field, plan.freeRegion, params, progress, 0.01, gridEnd - 0.04);
    plan.grid = makeGrid(plan.freeRegion, spec, params.maxCells);
    progress.at(gridEnd);
    CoverageGrid& g = plan.grid;
    const std::size_t freeCells = g.freeCount();
    if (freeCells == 0)
        throw Error("plan: no " + fmt(params.cell_m, 2) + " m cell fits in field '" + field.name() + "' with a " +
                    fmt(params.clearance_m, 2) + " m clearance");

    // The start: the free cell nearest the robot; without a robot position, the one
    // nearest the first boundary vertex in the largest 4-connected part of free space
    // (a pocket by the first vertex must not make the rest look unreachable).
    const std::vector<std::uint8_t> mainPart = params.start ? std::vector<std::uint8_t>{} : largestPart(g, [&] { progress.at(gridEnd); });
    const double tourStart = gridEnd + (1.0 - gridEnd) * 0.11;
    const double tourEnd = gridEnd + (1.0 - gridEnd) * 0.69;
    progress.at(tourStart);
    const Point2 su = g.toGridFrame(startPoint);
    std::int32_t startCell = -1;
    double bestD2 = 1e300;
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
            if (g.cells[c] == CellState::Blocked || (!mainPart.empty() && !mainPart[c]))
                continue;
            const double du = g.u0_m + (i + 0.5) * g.spec.cell_m - su.x;
            const double dv = g.v0_m + (j + 0.5) * g.spec.cell_m - su.y;
            if (du * du + dv * dv < bestD2) {
                bestD2 = du * du + dv * dv;
                startCell = static_cast<std::int32_t>(c);
            }
        }

    detail::TourStats stats;
    const detail::DiagonalMoves diagonalMoves(plan.freeRegion, g);
    const detail::DiagonalTest diagonalOk = [&](std::int32_t a, std::int32_t b) { return diagonalMoves.allowed(a, b); };
    const detail::TransitSearch transit = [&](const std::vector<std::int32_t>& pocket,
                                              const std::function<bool(std::int32_t)>& isTarget) {
        return detail::findTransit(plan.freeRegion, g, pocket, isTarget);
    };
    detail::Tour tour =
        detail::buildTour(g, params.pattern == Pattern::Scan ? detail::TreePattern::Scan : detail::TreePattern::Spiral,
                          startCell, diagonalOk, transit, stats, progress.stage(tourStart, tourEnd));
    progress.at(tourEnd);
    const std::vector<std::int32_t>& steps = tour.steps;

    // Waypoints: the tour's positions where the heading changes (collinear runs merged),
    // computed in the grid frame (u, v) metres.
    std::vector<std::uint8_t> visits(g.cells.size(), 0);
    PlanReport& r = plan.report;
    std::size_t gridSteps = 0;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        if (steps[k] < 0)
            continue;
        ++gridSteps;
        if (k + 1 == steps.size())
            break; // the closing return to the start is no revisit
        auto& v = visits[static_cast<std::size_t>(steps[k])];
        r.revisited_cells += (v == 1);
        v = static_cast<std::uint8_t>(std::min(2, v + 1));
    }
    visits.clear();
    visits.shrink_to_fit();
    const double d = g.spec.cell_m;
    auto uvOf = [&](std::int32_t c) {
        return c >= 0 ? Point2{g.u0_m + (c % g.nx + 0.5) * d, g.v0_m + (c / g.nx + 0.5) * d}
                      : tour.transitUv[static_cast<std::size_t>(-1 - c)];
    };
    double length_m = 0.0;
    plan.waypoints_local.push_back(g.toLocal(uvOf(steps.front())));
    for (std::size_t k = 1; k < steps.size(); ++k) {
        const Point2 a = uvOf(steps[k - 1]), b = uvOf(steps[k]);
        length_m += distance_m(a, b);
        if (k + 1 == steps.size())
            break;
        const Point2 in = b - a, out = uvOf(steps[k + 1]) - b;
        const double c = cross(in, out), dot = in.x * out.x + in.y * out.y;
        const bool straight = std::fabs(c) <= 1e-9 * norm(in) * norm(out) && dot > 0;
        if (!straight) {
            plan.waypoints_local.push_back(g.toLocal(b));
            ++r.turns;
            r.reversals += std::fabs(c) <= 1e-9 * norm(in) * norm(out) && dot < 0;
        }
    }
    if (steps.size() > 1)
        plan.waypoints_local.push_back(g.toLocal(uvOf(steps.back())));
    const auto t1 = std::chrono::steady_clock::now();
    progress.at(gridEnd + (1.0 - gridEnd) * 0.72);

    plan.start = g.toLocal(uvOf(startCell));
    // The waypoints hold the tour now; its steps (4 bytes a cell) go before the reference
    // walk below needs its own memory (peak memory at 50 ha).
    std::vector<std::int32_t>().swap(tour.steps);
    plan.waypoints_geo.reserve(plan.waypoints_local.size());
    for (Point2 p : plan.waypoints_local)
        plan.waypoints_geo.push_back(field.frame().toGeo2(p));

    r.free_cells = freeCells;
    r.covered_cells = static_cast<std::size_t>(std::count(g.cells.begin(), g.cells.end(), CellState::Covered));
    r.unreachable_cells = freeCells - r.covered_cells;
    r.coverage = static_cast<double>(r.covered_cells) / static_cast<double>(freeCells);
    r.area_coverage = std::min(1.0, static_cast<double>(r.covered_cells) * d * d / field.area_m2());
    const std::size_t moves = gridSteps > 0 ? gridSteps - 1 : 0;
    r.length_m = length_m;
    r.lower_bound_m = static_cast<double>(freeCells) * d;
    r.redundant_moves = moves > r.covered_cells ? moves - r.covered_cells : 0;
    std::size_t runs = 0;
    referenceCounts(g, runs, r.boundary_cells);
    progress.at(gridEnd + (1.0 - gridEnd) * 0.765);
    r.reference_turns = runs > 0 ? 2 * (runs - 1) : 0;
    const double walkAt = gridEnd + (1.0 - gridEnd) * 0.765;
    r.boustrophedon_turns = detail::boustrophedonTurns(g, [&] { progress.at(walkAt); });
    progress.at(gridEnd + (1.0 - gridEnd) * 0.98);
    r.guarantee_m = static_cast<double>(freeCells + r.boundary_cells) * d;
    r.waypoints = plan.waypoints_local.size();
    r.estimated_time_s = r.length_m / params.speed_mps + static_cast<double>(r.turns) * params.turnTime_s;
    r.plan_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    r.angle_deg = g.spec.angle_rad / kDegToRad;
    r.offsetU_m = g.spec.offsetU_m;
    r.offsetV_m = g.spec.offsetV_m;
    r.cell_m = d;
    r.clearance_m = params.clearance_m;
    r.pattern = params.pattern;
    r.blocks = stats.blocks;
    r.dominoes = stats.dominoes;
    r.singles = stats.singles;
    r.excursions = stats.excursions;
    r.diagonal_links = stats.diagonal_links;
    r.transit_links = stats.transit_links;
    r.digest = planDigest(plan.waypoints_local);
    r.invalid_segments =
        checkPath(field, params.clearance_m, d, g.spec.angle_rad, plan.waypoints_local).invalid_segments;
    progress.at(1.0);
    return plan;
}

} // namespace parkbot::planning
