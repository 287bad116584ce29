// parkbot plan FIELD [--cell M] [--pattern scan|spiral] [--angle DEG|auto] [--clearance M]
//                    [--start LAT,LON] [--out PLAN.geojson] [--cells] [--qgc-plan FILE.plan]
//                    [--png FILE] [--json]
// Plans the coverage path of one field and reports it (DESIGN.md §8).
#include "cli_support.hpp"
#include "command_registry.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "parkbot/planning/plan_export.hpp"
#include "parkbot/planning/plan_render.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTextStream>

#include <cmath>

namespace parkbot::cli {
namespace {

using planning::CoveragePlan;
using planning::PlanReport;

// The report through the core's writer (the same keys in --json and in --out's GeoJSON).
QJsonObject reportJson(const PlanReport& r)
{
    return QJsonDocument::fromJson(QByteArray::fromStdString(planning::planReportJson(r))).object();
}

bool parseDouble(const QString& text, double& out)
{
    bool ok = false;
    out = toFiniteDouble(text, &ok);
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
    const QCommandLineOption qgcPlan(QStringLiteral("qgc-plan"),
                                     QStringLiteral("Write the path as a QGroundControl .plan waypoint mission (a "
                                                    "ground rover; the field as its geofence)."),
                                     QStringLiteral("FILE.plan"));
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
    parser.addOptions({cell, pattern, angle, clearance, start, out, cells, qgcPlan, png, json, origin, index, speed, turnTime});
    parser.addPositionalArgument(QStringLiteral("FIELD"), QStringLiteral("Field file (GeoJSON, KML, GML, OpenMower)."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one FIELD file (see --help)"), kExitUsage);
    const QString file = parser.positionalArguments()[0];
    const QString clash = clashingOutput(file, {{QStringLiteral("--out"), parser.value(out)},
                                                {QStringLiteral("--qgc-plan"), parser.value(qgcPlan)},
                                                {QStringLiteral("--png"), parser.value(png)}});
    if (!clash.isEmpty())
        return fail(command, clash, kExitUsage);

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
    else if (!parseDouble(parser.value(angle), params.angle_deg) || std::abs(params.angle_deg) > 360)
        return fail(command, QStringLiteral("--angle: '%1' is not degrees (-360..360) or auto").arg(parser.value(angle)),
                    kExitUsage);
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
        if (parser.isSet(out))
            planning::writePlanGeoJson(parser.value(out).toStdString(), field, plan, parser.isSet(cells));
        if (parser.isSet(qgcPlan)) {
            planning::QgcPlanOptions qgc;
            qgc.cruiseSpeed_mps = params.speed_mps;
            planning::writeQgcPlan(parser.value(qgcPlan).toStdString(), field, plan, qgc);
        }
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
        // The field reader's errors name the file already; the planner's and the writers' may not.
        const QString what = QString::fromUtf8(e.what());
        return fail(command, what.startsWith(file + QStringLiteral(": ")) ? what : file + QStringLiteral(": ") + what);
    }
    return kExitOk;
}

const CommandRegistration registration("plan", planCommand);

} // namespace
} // namespace parkbot::cli
