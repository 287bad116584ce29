// The plan's report as JSON and the plan as GeoJSON (plan_export.hpp). The cells are
// streamed as text: at 50 ha there are millions, too many for a JSON tree in memory.
#include "parkbot/planning/plan_export.hpp"

#include "text_file.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <charconv>
#include <utility>

namespace parkbot::planning {
namespace {

using nlohmann::json;

json lonLat(GeoPoint g) { return json::array({g.lon_deg, g.lat_deg}); }

json reportObject(const PlanReport& r)
{
    return json{{"free_cells", r.free_cells},
                {"covered_cells", r.covered_cells},
                {"coverage", r.coverage},
                {"area_coverage", r.area_coverage},
                {"length_m", r.length_m},
                {"lower_bound_m", r.lower_bound_m},
                {"turns", r.turns},
                {"invalid_segments", r.invalid_segments},
                {"unreachable_cells", r.unreachable_cells},
                {"waypoints", r.waypoints},
                {"plan_ms", r.plan_ms},
                {"digest", r.digest},
                {"length_ratio", r.lower_bound_m > 0 ? r.length_m / r.lower_bound_m : 0.0},
                {"guarantee_m", r.guarantee_m},
                {"boundary_cells", r.boundary_cells},
                {"reversals", r.reversals},
                {"reference_turns", r.reference_turns},
                {"boustrophedon_turns", r.boustrophedon_turns},
                {"revisited_cells", r.revisited_cells},
                {"redundant_moves", r.redundant_moves},
                {"redundancy", r.covered_cells > 0 ? static_cast<double>(r.redundant_moves) /
                                                         static_cast<double>(r.covered_cells)
                                                   : 0.0},
                {"estimated_time_s", r.estimated_time_s},
                {"angle_deg", r.angle_deg},
                {"offset_m", json::array({r.offsetU_m, r.offsetV_m})},
                {"cell_m", r.cell_m},
                {"clearance_m", r.clearance_m},
                {"blocks", r.blocks},
                {"dominoes", r.dominoes},
                {"singles", r.singles},
                {"excursions", r.excursions},
                {"diagonal_links", r.diagonal_links},
                {"transit_links", r.transit_links},
                {"pattern", patternName(r.pattern)}};
}

void appendNumber(std::string& out, double v)
{
    std::array<char, 32> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    out.append(buf.data(), res.ptr);
}

// Cell squares of one state as a GeoJSON MultiPolygon feature, appended as text.
void appendCells(std::string& out, const Field& field, const CoveragePlan& plan, CellState state, const char* role)
{
    const CoverageGrid& g = plan.grid;
    const double d = g.spec.cell_m;
    out += R"({"type":"Feature","properties":{"role":")";
    out += role;
    out += R"("},"geometry":{"type":"MultiPolygon","coordinates":[)";
    bool first = true;
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            if (g.at(i, j) != state)
                continue;
            out += first ? "[[" : ",[[";
            first = false;
            const double u = g.u0_m + i * d, v = g.v0_m + j * d;
            bool firstPoint = true;
            for (const auto& [du, dv] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}) {
                const GeoPoint p = field.frame().toGeo2(g.toLocal({u + du * d, v + dv * d}));
                out += firstPoint ? "[" : ",[";
                firstPoint = false;
                appendNumber(out, p.lon_deg);
                out += ',';
                appendNumber(out, p.lat_deg);
                out += ']';
            }
            out += "]]";
        }
    out += "]}}";
}

} // namespace

std::string planReportJson(const PlanReport& report) { return reportObject(report).dump(); }

std::string planGeoJson(const Field& field, const CoveragePlan& plan, bool withCells)
{
    json line = json::array();
    for (const GeoPoint& g : plan.waypoints_geo)
        line.push_back(lonLat(g));
    json props = reportObject(plan.report);
    props["role"] = "path";
    props["field"] = field.name();
    const json path{{"type", "Feature"},
                    {"properties", props},
                    {"geometry", {{"type", "LineString"}, {"coordinates", line}}}};
    const json start{{"type", "Feature"},
                     {"properties", {{"role", "start"}}},
                     {"geometry", {{"type", "Point"}, {"coordinates", lonLat(field.frame().toGeo2(plan.start))}}}};
    std::string out = R"({"type":"FeatureCollection","features":[)";
    out += path.dump();
    out += ',';
    out += start.dump();
    if (withCells) {
        out += ',';
        appendCells(out, field, plan, CellState::Covered, "covered-cells");
        out += ',';
        appendCells(out, field, plan, CellState::Free, "unreachable-cells");
    }
    out += "]}";
    return out;
}

void writePlanGeoJson(const std::string& path, const Field& field, const CoveragePlan& plan, bool withCells)
{
    detail::writeTextFileAtomically(path, planGeoJson(field, plan, withCells));
}

} // namespace parkbot::planning
