// Benchmarks of the coverage planner (planCoverage: grid, tree, tour, waypoints, the
// independent check) on the paper field, the demo park and generated concave lawns of
// 10 ha and 50 ha with 20 round holes, at 0.3 m cells, Scan-STC. Counters: free cells,
// the planner's own plan_ms, turns per row-run reference turn (turn_ratio) and per turn of
// a real boustrophedon walk (bous_ratio), and the process's peak resident memory so far (getrusage;
// run one case alone with --benchmark_filter to read that case's peak).
#include "random_field.hpp"

#include "parkbot/field/field_io.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <stdexcept>
#include <string>

namespace {

using namespace parkbot;
using namespace parkbot::planning;

double peakRss_MB()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

Field fileField(const char* name)
{
    const FieldBuildResult r = loadFieldFile(std::string(PARKBOT_SHARED_DATA_DIR) + "/fields/" + name, {});
    if (!r.ok())
        throw std::runtime_error(std::string("cannot load ") + name);
    return r.fields.front();
}

Field generated(double hectares)
{
    parkbot::test::RandomFieldSpec spec;
    spec.seed = 2026;
    spec.area_m2 = hectares * 10000.0;
    spec.boundaryVertices = 60;
    spec.holes = 20;
    spec.holeRadius_m = 4.0;
    return parkbot::test::randomField(spec);
}

void runPlan(benchmark::State& state, const Field& field, Pattern pattern)
{
    PlannerParams p;
    p.pattern = pattern;
    PlanReport last;
    for (auto _ : state) {
        CoveragePlan plan = planCoverage(field, p);
        last = plan.report;
        benchmark::DoNotOptimize(plan.waypoints_local.data());
    }
    state.counters["free_cells"] = static_cast<double>(last.free_cells);
    state.counters["plan_ms"] = last.plan_ms;
    state.counters["coverage"] = last.coverage;
    state.counters["length_ratio"] = last.length_m / last.lower_bound_m;
    state.counters["turn_ratio"] = static_cast<double>(last.turns) / static_cast<double>(last.reference_turns);
    state.counters["bous_ratio"] = static_cast<double>(last.turns) / static_cast<double>(last.boustrophedon_turns);
    state.counters["invalid"] = static_cast<double>(last.invalid_segments);
    state.counters["peak_rss_MB"] = peakRss_MB();
}

void BM_PaperField(benchmark::State& s) { runPlan(s, fileField("paper-trial-field.geojson"), Pattern::Scan); }
void BM_DemoPark(benchmark::State& s) { runPlan(s, fileField("demo-park.geojson"), Pattern::Scan); }
void BM_DemoParkSpiral(benchmark::State& s) { runPlan(s, fileField("demo-park.geojson"), Pattern::Spiral); }
void BM_Lawn10ha(benchmark::State& s) { runPlan(s, generated(10.0), Pattern::Scan); }
void BM_Lawn50ha(benchmark::State& s) { runPlan(s, generated(50.0), Pattern::Scan); }

} // namespace

BENCHMARK(BM_PaperField)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DemoPark)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DemoParkSpiral)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lawn10ha)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Lawn50ha)->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_MAIN();
