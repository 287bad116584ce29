// Map rendering benchmark (issue 10): the 50 ha lawn of bench_planning planned (0.3 m
// cells, its whole path), its layers (clearance band, grid cells shown, unreachable cells,
// warnings, path with arrows and start) and a 100 000-point trail through the live map's
// TrailLayer (ui/livemap: incremental LOD, the layer the operator sees), rendered through a real MapView of 1920 x 1080 into a QImage (QWidget::render:
// the view's own paint path: background grid, items, scale bar), at whole-field zoom and
// at cell zoom (a 0.3 m cell 40 px wide). Each case: 10 warm-up frames, then N frames,
// each after a small pan (so nothing is a repeat of the frame before); prints ms per frame
// (median, p95, max) and what the layers drew. Run with QT_QPA_PLATFORM=offscreen.
//   station_render_bench [--frames N]
#include "station_bench_support.hpp"

#include "parkbot/ui/livemap/trail_layer.hpp"
#include "parkbot/ui/map/grid_background_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/planning/cell_raster_layer.hpp"
#include "parkbot/ui/planning/plan_layers.hpp"
#include "parkbot/ui/planning/plan_scene.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <random>

using namespace parkbot;
using namespace parkbot::ui;

namespace {

// CPU time of this thread, ms: on a shared machine less noisy than wall time.
double threadCpu_ms()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

double msSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A robot's trail: along the planned path every 0.1 m with 2 cm GNSS-like noise (seeded).
QVector<QPointF> trailAlong(const QVector<QPointF>& path, int count)
{
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.02);
    QVector<QPointF> out;
    out.reserve(count);
    for (int k = 1; k < path.size() && out.size() < count; ++k) {
        const QPointF a = path[k - 1], b = path[k];
        const double len = std::hypot(b.x() - a.x(), b.y() - a.y());
        for (double s = 0; s < len && out.size() < count; s += 0.1) {
            const QPointF p = a + (b - a) * (s / len);
            out.push_back(p + QPointF(noise(rng), noise(rng)));
        }
    }
    return out;
}

// Layers shown in a case (bits).
enum : unsigned { Clearance = 1, Cells = 2, Unreachable = 4, Warnings = 8, Path = 16, Trail = 32, Plan = 31 };

struct Case {
    const char* name;
    unsigned layers;
    bool cellZoom;
};

} // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    int frames = 50;
    for (int k = 1; k + 1 < argc; ++k)
        if (QString::fromLatin1(argv[k]) == QLatin1String("--frames"))
            frames = std::max(1, QString::fromLatin1(argv[k + 1]).toInt());

    const Field field = bench::lawn50ha();
    auto t0 = std::chrono::steady_clock::now();
    const parkbot::planning::CoveragePlan plan = parkbot::planning::planCoverage(field, parkbot::planning::PlannerParams{});
    const double planMs = msSince(t0);
    map::MapView view;
    view.resize(1920, 1080);
    view.setOrigin(field.frame().origin());
    t0 = std::chrono::steady_clock::now();
    const ui::planning::PlanScene scene = ui::planning::buildPlanScene(field, plan, view.frame());
    const double sceneMs = msSince(t0);
    t0 = std::chrono::steady_clock::now();
    const QVector<QPointF> trailPoints = trailAlong(scene.path->points(), 100000);
    // As a live run feeds it: one WGS84 fix at a time (10 Hz robot time).
    auto* trail = new livemap::TrailLayer(view.frame());
    for (qsizetype k = 0; k < trailPoints.size(); ++k)
        trail->append(view.frame().toGeo(trailPoints[k]), 0.1 * static_cast<double>(k));
    const double trailLodMs = msSince(t0);
    std::printf("50 ha lawn: %zu free cells, grid %d x %d, %zu waypoints; plan %.0f ms, scene (LOD, rasters, "
                "warnings) %.0f ms; trail %zu fixes appended in %.0f ms (%d levels)\n",
                plan.report.free_cells, plan.grid.nx, plan.grid.ny, plan.waypoints_local.size(), planMs, sceneMs,
                trail->pointCount(), trailLodMs, trail->lod().levelCount());

    auto* background = new map::GridBackgroundLayer;
    // The grid background reads option->exposedRect; without this flag Qt passes its whole
    // bounding rect (the +-100 km scene), which at cell zoom means 400 000 grid lines a frame.
    background->setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true);
    view.addLayer(background);
    auto* clearance = new ui::planning::ClearanceLayer;
    auto* cells = new ui::planning::CellRasterLayer(QStringLiteral("cells"), QStringLiteral("cells"), map::z::kCells);
    auto* unreachable = new ui::planning::CellRasterLayer(QStringLiteral("unreachable"), QStringLiteral("unreachable"), map::z::kUnreachable);
    auto* warnings = new ui::planning::WarningsLayer;
    auto* path = new ui::planning::PlanPathLayer;
    for (map::MapLayer* l : std::initializer_list<map::MapLayer*>{clearance, cells, unreachable, warnings, path, trail})
        view.addLayer(l);
    clearance->setBand(scene.clearanceBand, scene.clearance_m);
    cells->setRaster(scene.cells, plan.report.cell_m);
    unreachable->setRaster(scene.unreachable, plan.report.cell_m);
    unreachable->setCellOutlines(false);
    warnings->setWarnings(scene.warnings);
    path->setPath(scene.path, scene.start);
    path->setLaneSpacing(plan.report.cell_m);
    path->setCoverage(scene.covered, plan.report.cell_m);

    QImage image(1920, 1080, QImage::Format_ARGB32_Premultiplied);
    view.show();
    app.processEvents();
    const Case cases[] = {
        {"background only, field", 0, false},        {"background only, cell", 0, true},
        {"clearance, field", Clearance, false},      {"clearance, cell", Clearance, true},
        {"cells, field", Cells, false},              {"cells, cell", Cells, true},
        {"unreachable+warnings, field", Unreachable | Warnings, false},
        {"unreachable+warnings, cell", Unreachable | Warnings, true},
        {"path, field", Path, false},                {"path, cell", Path, true},
        {"trail, field", Trail, false},              {"trail, cell", Trail, true},
        {"default (cells off), field", Plan & ~Cells, false}, {"default (cells off), cell", Plan & ~Cells, true},
        {"cells+path, cell", Cells | Path, true}, {"cells+clearance, cell", Cells | Clearance, true},
        {"cells+warnings, cell", Cells | Warnings | Unreachable, true},
        {"ALL plan layers, field", Plan, false},     {"ALL plan layers, cell", Plan, true},
        {"ALL + trail, field", Plan | Trail, false}, {"ALL + trail, cell", Plan | Trail, true},
    };
    std::printf("%-30s %23s | %23s\n", "", "wall ms/frame", "CPU ms/frame (this thread)");
    std::printf("%-30s %7s %7s %7s | %7s %7s %7s   %s\n", "case (1920x1080)", "median", "p95", "max", "median", "p95", "max",
                "drawn (last frame)");
    for (const Case& c : cases) {
        clearance->setVisible(c.layers & Clearance);
        cells->setVisible(c.layers & Cells);
        unreachable->setVisible(c.layers & Unreachable);
        warnings->setVisible(c.layers & Warnings);
        path->setVisible(c.layers & Path);
        trail->setVisible(c.layers & Trail);
        if (c.cellZoom) {
            // Where the trail runs (its middle), on the path, near the field's edge at the
            // start of the tour: clearance band, cells, path and trail all in view.
            view.setPixelsPerMetre(40.0 / 0.3);
            view.centerOn(trailPoints[trailPoints.size() / 2]);
        } else {
            view.fitSceneRect(scene.fieldRect, 10);
        }
        std::vector<double> ms, cpu;
        for (int f = -10; f < frames; ++f) {
            // A small pan each frame, back and forth, so each frame is new.
            const QPointF centre = view.mapToScene(view.viewport()->rect().center());
            const double step = 3.0 / view.pixelsPerMetre() * ((f & 1) ? 1 : -1);
            view.centerOn(centre + QPointF(step, step));
            const auto t = std::chrono::steady_clock::now();
            const double c0 = threadCpu_ms();
            // The viewport's own paint event (QWidget::render): what the screen gets.
            view.viewport()->render(&image);
            if (f >= 0) {
                ms.push_back(msSince(t));
                cpu.push_back(threadCpu_ms() - c0);
            }
        }
        const bench::Stats s = bench::stats(ms), sc = bench::stats(cpu);
        std::printf("%-30s %7.2f %7.2f %7.2f | %7.2f %7.2f %7.2f   ppm %.3f", c.name, s.median, s.p95, s.max, sc.median,
                    sc.p95, sc.max, view.pixelsPerMetre());
        if (c.layers & Path)
            std::printf("; path %s level %d: %d points, %d chunks, %d arrows (exposed %.0f x %.0f m)",
                        path->lastPaintUsedCoverage() ? "as coverage raster" : "as line", path->lastPaint().level,
                        path->lastPaint().points, path->lastPaint().chunks, path->lastPaint().arrows,
                        path->lastPaint().exposed.width(), path->lastPaint().exposed.height());
        if (c.layers & Trail)
            std::printf("; trail level %d: %zu points", trail->levelForScale(view.pixelsPerMetre()),
                        trail->lastPaintedPoints());
        if (c.layers & Cells)
            std::printf("; cells level %d", cells->levelFor(view.pixelsPerMetre()));
        std::printf("\n");
        std::fflush(stdout);
    }
    if (argc > 1 && QString::fromLatin1(argv[argc - 1]).endsWith(QLatin1String(".png"))) {
        view.fitSceneRect(scene.fieldRect, 10);
        view.viewport()->render(&image);
        image.save(QString::fromLocal8Bit(argv[argc - 1]));
    }
    return 0;
}
