// parkbot plan FIELD [--cell M] [--pattern scan|spiral] [--angle DEG|auto] [--clearance M]
//                    [--start LAT,LON] [--out PLAN.geojson] [--cells] [--png FILE] [--json]
// Plans the coverage path of one field and reports it (DESIGN.md §8).
#include "cli_support.hpp"
#include "command_registry.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "parkbot/planning/plan_render.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <QTextStream>

namespace parkbot::cli {
namespace {

using planning::CellState;
using planning::CoveragePlan;
using planning::PlanReport;

QJsonObject reportJson(const PlanReport& r)
{
    auto n = [](std::size_t v) { return static_cast<qint64>(v); };
    return {{QStringLiteral("free_cells"), n(r.free_cells)},
            {QStringLiteral("covered_cells"), n(r.covered_cells)},
            {QStringLiteral("coverage"), r.coverage},
            {QStringLiteral("area_coverage"), r.area_coverage},
            {QStringLiteral("length_m"), r.length_m},
            {QStringLiteral("lower_bound_m"), r.lower_bound_m},
            {QStringLiteral("turns"), n(r.turns)},
            {QStringLiteral("invalid_segments"), n(r.invalid_segments)},
            {QStringLiteral("unreachable_cells"), n(r.unreachable_cells)},
            {QStringLiteral("waypoints"), n(r.waypoints)},
            {QStringLiteral("plan_ms"), r.plan_ms},
            {QStringLiteral("digest"), QString::fromStdString(r.digest)},
            {QStringLiteral("length_ratio"), r.lower_bound_m > 0 ? r.length_m / r.lower_bound_m : 0.0},
            {QStringLiteral("guarantee_m"), r.guarantee_m},
            {QStringLiteral("boundary_cells"), n(r.boundary_cells)},
            {QStringLiteral("reversals"), n(r.reversals)},
            {QStringLiteral("reference_turns"), n(r.reference_turns)},
            {QStringLiteral("boustrophedon_turns"), n(r.boustrophedon_turns)},
            {QStringLiteral("revisited_cells"), n(r.revisited_cells)},
            {QStringLiteral("redundant_moves"), n(r.redundant_moves)},
            {QStringLiteral("redundancy"),
             r.covered_cells > 0 ? static_cast<double>(r.redundant_moves) / static_cast<double>(r.covered_cells) : 0.0},
            {QStringLiteral("estimated_time_s"), r.estimated_time_s},
            {QStringLiteral("angle_deg"), r.angle_deg},
            {QStringLiteral("offset_m"), QJsonArray{r.offsetU_m, r.offsetV_m}},
            {QStringLiteral("cell_m"), r.cell_m},
            {QStringLiteral("clearance_m"), r.clearance_m},
            {QStringLiteral("blocks"), n(r.blocks)},
            {QStringLiteral("dominoes"), n(r.dominoes)},
            {QStringLiteral("singles"), n(r.singles)},
            {QStringLiteral("excursions"), n(r.excursions)},
            {QStringLiteral("diagonal_links"), n(r.diagonal_links)},
            {QStringLiteral("transit_links"), n(r.transit_links)},
            {QStringLiteral("pattern"), QString::fromLatin1(planning::patternName(r.pattern))}};
}

QJsonArray lonLat(GeoPoint g) { return {g.lon_deg, g.lat_deg}; }

// Cell squares of one state as a GeoJSON MultiPolygon (WGS84).
QJsonObject cellsFeature(const Field& field, const CoveragePlan& plan, CellState state, const QString& role)
{
    const planning::CoverageGrid& g = plan.grid;
    const double d = g.spec.cell_m;
    QJsonArray polys;
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            if (g.at(i, j) != state)
                continue;
            const double u = g.u0_m + i * d, v = g.v0_m + j * d;
            QJsonArray ring;
            for (const auto& [du, dv] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}})
                ring.append(lonLat(field.frame().toGeo2(g.toLocal({u + du * d, v + dv * d}))));
            polys.append(QJsonArray{ring});
        }
    return {{QStringLiteral("type"), QStringLiteral("Feature")},
            {QStringLiteral("properties"), QJsonObject{{QStringLiteral("role"), role}}},
            {QStringLiteral("geometry"),
             QJsonObject{{QStringLiteral("type"), QStringLiteral("MultiPolygon")}, {QStringLiteral("coordinates"), polys}}}};
}

bool writePlanGeoJson(const QString& path, const Field& field, const CoveragePlan& plan, bool withCells, QString* error)
{
    QJsonArray line;
    for (const GeoPoint& g : plan.waypoints_geo)
        line.append(lonLat(g));
    QJsonObject props = reportJson(plan.report);
    props.insert(QStringLiteral("role"), QStringLiteral("path"));
    props.insert(QStringLiteral("field"), QString::fromStdString(field.name()));
    QJsonArray features{QJsonObject{
        {QStringLiteral("type"), QStringLiteral("Feature")},
        {QStringLiteral("properties"), props},
        {QStringLiteral("geometry"),
         QJsonObject{{QStringLiteral("type"), QStringLiteral("LineString")}, {QStringLiteral("coordinates"), line}}}}};
    features.append(QJsonObject{
        {QStringLiteral("type"), QStringLiteral("Feature")},
        {QStringLiteral("properties"), QJsonObject{{QStringLiteral("role"), QStringLiteral("start")}}},
        {QStringLiteral("geometry"), QJsonObject{{QStringLiteral("type"), QStringLiteral("Point")},
                                                 {QStringLiteral("coordinates"), lonLat(field.frame().toGeo2(plan.start))}}}});
    if (withCells) {
        features.append(cellsFeature(field, plan, CellState::Covered, QStringLiteral("covered-cells")));
        features.append(cellsFeature(field, plan, CellState::Free, QStringLiteral("unreachable-cells")));
    }
    const QJsonObject doc{{QStringLiteral("type"), QStringLiteral("FeatureCollection")},
                          {QStringLiteral("features"), features}};
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        *error = path + QStringLiteral(": cannot write (") + file.errorString() + QLatin1Char(')');
        return false;
    }
    file.write(QJsonDocument(doc).toJson(QJsonDocument::Compact));
    if (!file.commit()) {
        *error = path + QStringLiteral(": cannot write (") + file.errorString() + QLatin1Char(')');
        return false;
    }
    return true;
}

bool parseDouble(const QString& text, double& out)
{
    bool ok = false;
    out = text.toDouble(&ok);
    return ok && std::isfinite(out);
}

int planCommand(const QStringList& args)
{
    const QString command = QStringLiteral("plan");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Plans the coverage path of a field with spanning-tree coverage (STC) and reports it: free and covered "
        "cells, coverage, length against its lower bound, turns, invalid segments (independent check), "
        "unreachable cells, waypoints, planning time and the plan digest."));
    const QCommandLineOption cell(QStringLiteral("cell"), QStringLiteral("Cell size = detection zone side, metres (default 0.3)."),
                                  QStringLiteral("M"), QStringLiteral("0.3"));
    const QCommandLineOption pattern(QStringLiteral("pattern"), QStringLiteral("scan (default: straight lanes) or spiral."),
                                     QStringLiteral("scan|spiral"), QStringLiteral("scan"));
    const QCommandLineOption angle(QStringLiteral("angle"),
                                   QStringLiteral("Lane direction, degrees counter-clockwise from east, or auto (default 0)."),
                                   QStringLiteral("DEG|auto"), QStringLiteral("0"));
    const QCommandLineOption clearance(QStringLiteral("clearance"),
                                       QStringLiteral("Extra distance kept from boundary and obstacles, metres (default 0.1)."),
                                       QStringLiteral("M"), QString::number(planning::kDefaultClearance_m));
    const QCommandLineOption start(QStringLiteral("start"),
                                   QStringLiteral("Robot position; the tour starts and ends at the free cell "
                                                  "nearest to it (default: nearest the first boundary vertex, "
                                                  "in the largest connected part)."),
                                   QStringLiteral("LAT,LON"));
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Write the path as GeoJSON."),
                                 QStringLiteral("PLAN.geojson"));
    const QCommandLineOption cells(QStringLiteral("cells"),
                                   QStringLiteral("With --out: also write covered and unreachable cells."));
    const QCommandLineOption png(QStringLiteral("png"), QStringLiteral("Render field, cells and path to a PNG picture."),
                                 QStringLiteral("FILE"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    const QCommandLineOption origin(QStringLiteral("local-origin"),
                                    QStringLiteral("Read the field's coordinates as local metres around LAT,LON."),
                                    QStringLiteral("LAT,LON"));
    const QCommandLineOption index(QStringLiteral("field"),
                                   QStringLiteral("Which field of the file to plan, from 0 (default 0)."),
                                   QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption speed(QStringLiteral("speed"), QStringLiteral("Speed for the time estimate, m/s (default 0.5)."),
                                   QStringLiteral("MPS"), QStringLiteral("0.5"));
    const QCommandLineOption turnTime(QStringLiteral("turn-time"),
                                      QStringLiteral("Seconds per turn for the time estimate (default 3)."),
                                      QStringLiteral("S"), QStringLiteral("3"));
    parser.addOptions({cell, pattern, angle, clearance, start, out, cells, png, json, origin, index, speed, turnTime});
    parser.addPositionalArgument(QStringLiteral("FIELD"), QStringLiteral("Field file (GeoJSON, KML, GML, OpenMower)."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one FIELD file (see --help)"), kExitUsage);
    const QString file = parser.positionalArguments()[0];

    planning::PlannerParams params;
    if (!parseDouble(parser.value(cell), params.cell_m))
        return fail(command, QStringLiteral("--cell: '%1' is not a number of metres").arg(parser.value(cell)), kExitUsage);
    if (!parseDouble(parser.value(clearance), params.clearance_m))
        return fail(command, QStringLiteral("--clearance: '%1' is not a number of metres").arg(parser.value(clearance)),
                    kExitUsage);
    if (!parseDouble(parser.value(speed), params.speed_mps) || params.speed_mps <= 0)
        return fail(command, QStringLiteral("--speed: '%1' is not a positive speed in m/s").arg(parser.value(speed)), kExitUsage);
    if (!parseDouble(parser.value(turnTime), params.turnTime_s) || params.turnTime_s < 0)
        return fail(command, QStringLiteral("--turn-time: '%1' is not a time in seconds").arg(parser.value(turnTime)),
                    kExitUsage);
    if (parser.value(angle) == QLatin1String("auto"))
        params.autoAngle = true;
    else if (!parseDouble(parser.value(angle), params.angle_deg))
        return fail(command, QStringLiteral("--angle: '%1' is not degrees or auto").arg(parser.value(angle)), kExitUsage);
    try {
        params.pattern = planning::patternFromName(parser.value(pattern).toStdString());
    } catch (const Error&) {
        return fail(command, QStringLiteral("--pattern: '%1' is not scan or spiral").arg(parser.value(pattern)), kExitUsage);
    }
    bool okIndex = false;
    const int fieldIndex = parser.value(index).toInt(&okIndex);
    if (!okIndex || fieldIndex < 0)
        return fail(command, QStringLiteral("--field: '%1' is not a field number").arg(parser.value(index)), kExitUsage);

    FieldBuildOptions options;
    QString error;
    if (parser.isSet(origin)) {
        const auto o = parseLatLon(parser.value(origin), &error);
        if (!o)
            return fail(command, QStringLiteral("--local-origin: ") + error, kExitUsage);
        options.localOrigin = *o;
    }
    std::optional<GeoPoint> startGeo;
    if (parser.isSet(start)) {
        startGeo = parseLatLon(parser.value(start), &error);
        if (!startGeo)
            return fail(command, QStringLiteral("--start: ") + error, kExitUsage);
    }
    try {
        const FieldBuildResult loaded = loadFieldFile(file.toStdString(), options);
        if (!loaded.ok()) {
            for (const Problem& p : loaded.problems)
                if (p.severity == Severity::Error)
                    return fail(command, file + QStringLiteral(": ") + QString::fromStdString(describe(p)));
            return fail(command, file + QStringLiteral(": no usable field"));
        }
        if (fieldIndex >= static_cast<int>(loaded.fields.size()))
            return fail(command, QStringLiteral("--field %1: %2 has only %3 field(s)")
                                     .arg(fieldIndex).arg(file).arg(loaded.fields.size()), kExitUsage);
        const Field& field = loaded.fields[static_cast<std::size_t>(fieldIndex)];
        if (startGeo)
            params.start = field.frame().toLocal2(*startGeo);
        const CoveragePlan plan = planning::planCoverage(field, params);
        if (parser.isSet(out) && !writePlanGeoJson(parser.value(out), field, plan, parser.isSet(cells), &error))
            return fail(command, error);
        if (parser.isSet(png))
            planning::renderPlanPng(field, plan, parser.value(png).toStdString());
        const PlanReport& r = plan.report;
        if (parser.isSet(json)) {
            printJson(reportJson(r));
        } else {
            QTextStream o(stdout);
            o << QString::fromStdString(field.name()) << ": " << r.covered_cells << " of " << r.free_cells
              << " free cells covered (" << QString::number(100.0 * r.coverage, 'f', 2) << " %), "
              << r.unreachable_cells << " unreachable\n"
              << "  length " << QString::number(r.length_m, 'f', 1) << " m (lower bound "
              << QString::number(r.lower_bound_m, 'f', 1) << " m, ratio "
              << QString::number(r.length_m / r.lower_bound_m, 'f', 3) << "), " << r.turns << " turns, "
              << r.waypoints << " waypoints, " << r.invalid_segments << " invalid segments\n"
              << "  estimated " << QString::number(r.estimated_time_s / 60.0, 'f', 1) << " min, planned in "
              << QString::number(r.plan_ms, 'f', 1) << " ms, digest " << QString::fromStdString(r.digest) << '\n';
        }
    } catch (const Error& e) {
        return fail(command, file + QStringLiteral(": ") + QString::fromUtf8(e.what()));
    }
    return kExitOk;
}

const CommandRegistration registration("plan", planCommand);

} // namespace
} // namespace parkbot::cli
