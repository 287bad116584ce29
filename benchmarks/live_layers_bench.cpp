// Costs of the live map layers, offscreen on a 1280 x 800 MapView:
//  - appending one fix to a trail that already holds 100 000 (must not grow with the trail);
//  - painting that trail at whole-field zoom and at the closest zoom;
//  - sweeping one camera patch over a 2000 x 2000-cell grid (4 million cells, 36 ha);
//  - painting that grid, half covered, at whole-field and close zoom;
//  - the same frame with no layers, the floor every paint pays.
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/planning/coverage_grid.hpp"
#include "parkbot/ui/livemap/coverage_layer.hpp"
#include "parkbot/ui/livemap/trail_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"

#include <QApplication>
#include <QImage>
#include <QPainter>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

using namespace parkbot;
using namespace parkbot::ui;

namespace {

const GeoPoint kOrigin{48.137, 11.575, 520.0};
constexpr int kTrailPoints = 100000;
constexpr int kGridSide = 2000; // cells per side, 0.3 m

/// A boustrophedon over 60 m x 40 m, lanes 0.3 m apart, +-1 cm noise: the k-th of n fixes.
QPointF lanePoint(int k, int n, std::mt19937& rng)
{
    std::uniform_real_distribution<double> noise(-0.01, 0.01);
    const int lanes = 133;
    const double pathLength = lanes * 60.3;
    double s = std::fmod(pathLength * k / (n - 1), pathLength);
    const int lane = std::min(lanes - 1, static_cast<int>(s / 60.3));
    s -= lane * 60.3;
    double east = std::min(s, 60.0);
    const double north = lane * 0.3 + (s > 60.0 ? s - 60.0 : 0.0);
    if (lane % 2 == 1)
        east = 60.0 - east;
    return {east + noise(rng), north + noise(rng)};
}

struct TrailScene {
    map::MapView view;
    livemap::TrailLayer* trail = nullptr;
    std::mt19937 rng{11};
    int next = 0;
    TrailScene()
    {
        view.resize(1280, 800);
        view.setOrigin(kOrigin);
        trail = new livemap::TrailLayer(view.frame());
        view.addLayer(trail);
        for (; next < kTrailPoints; ++next)
            append();
    }
    void append()
    {
        // Parametrised over twice the trail, so appends past 100 000 continue the lanes.
        const QPointF p = lanePoint(next, 2 * kTrailPoints, rng);
        trail->append(view.frame().toGeo(map::MapFrame::localToScene({p.x(), p.y()})), next * 0.2);
    }
};

TrailScene& trailScene()
{
    static TrailScene s;
    return s;
}

struct CoverageScene {
    map::MapView view;
    livemap::CoverageLayer* coverage = nullptr;
    planning::CoverageGrid grid;
    LocalFrame field{kOrigin};
    CoverageScene()
    {
        view.resize(1280, 800);
        view.setOrigin(kOrigin);
        coverage = new livemap::CoverageLayer(view.frame());
        view.addLayer(coverage);
        grid.spec.cell_m = 0.3;
        grid.spec.angle_rad = 0.35;
        grid.nx = kGridSide;
        grid.ny = kGridSide;
        grid.cells.assign(static_cast<std::size_t>(kGridSide) * kGridSide, planning::CellState::Free);
        coverage->setGrid(grid, field);
        // Cover the lower half of the grid (2 million cells) in one polygon sweep.
        const double side = kGridSide * 0.3;
        coverage->sweepPolygon({grid.toLocal({0, 0}), grid.toLocal({side, 0}), grid.toLocal({side, side / 2}), grid.toLocal({0, side / 2})}, 0.0);
    }
};

CoverageScene& coverageScene()
{
    static CoverageScene s;
    return s;
}

/// Paints the viewport into an image through its paint event (the path a repaint takes,
/// exposed rect included).
void renderFrame(map::MapView& view, QImage& target)
{
    view.viewport()->render(&target);
}

void BM_TrailAppendAt100k(benchmark::State& state)
{
    TrailScene& s = trailScene();
    for (auto _ : state) {
        s.append();
        ++s.next;
    }
    state.counters["trail_points"] = static_cast<double>(s.trail->pointCount());
}
BENCHMARK(BM_TrailAppendAt100k)->Iterations(50000);

void BM_TrailPaint(benchmark::State& state)
{
    TrailScene& s = trailScene();
    const bool whole = state.range(0) == 0;
    if (whole) {
        s.view.fitSceneRect(s.trail->trackBounds(), 10);
    } else {
        s.view.setPixelsPerMetre(map::MapView::kMaxPixelsPerMetre);
        s.view.centerOn(map::MapFrame::localToScene({30.0, 10.0}));
    }
    QImage target(1280, 800, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state)
        renderFrame(s.view, target);
    state.counters["points_drawn"] = static_cast<double>(s.trail->lastPaintedPoints());
    state.counters["px_per_m"] = s.view.pixelsPerMetre();
    state.SetLabel(whole ? "whole field" : "closest zoom");
}
BENCHMARK(BM_TrailPaint)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_CoverageSweepPatch(benchmark::State& state)
{
    CoverageScene& s = coverageScene();
    double u = 1.0;
    double t = 1.0;
    const double v = kGridSide * 0.3 * 0.75; // in the uncovered half
    const double heading_deg = 90.0 - s.grid.spec.angle_rad * 180.0 / 3.14159265358979323846;
    for (auto _ : state) {
        s.coverage->sweepPatch(s.field.toGeo2(s.grid.toLocal({u, v})), heading_deg, t);
        u += 0.05;
        t += 0.1;
        if (u > kGridSide * 0.3 - 1.0)
            u = 1.0;
    }
    state.counters["cells"] = static_cast<double>(s.grid.cells.size());
    state.counters["covered"] = static_cast<double>(s.coverage->coveredCells());
}
BENCHMARK(BM_CoverageSweepPatch);

void BM_CoveragePaint(benchmark::State& state)
{
    CoverageScene& s = coverageScene();
    if (state.range(0) == 0) {
        s.view.fitSceneRect(s.coverage->boundingRect(), 10);
    } else {
        s.view.setPixelsPerMetre(40.0);
        s.view.centerOn(s.coverage->boundingRect().center());
    }
    QImage target(1280, 800, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state)
        renderFrame(s.view, target);
    state.counters["px_per_m"] = s.view.pixelsPerMetre();
    state.SetLabel(state.range(0) == 0 ? "whole grid, 4 M cells" : "40 px/m");
}
BENCHMARK(BM_CoveragePaint)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_EmptyMapPaint(benchmark::State& state)
{
    map::MapView view;
    view.resize(1280, 800);
    view.setOrigin(kOrigin);
    QImage target(1280, 800, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state)
        renderFrame(view, target);
}
BENCHMARK(BM_EmptyMapPaint)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
