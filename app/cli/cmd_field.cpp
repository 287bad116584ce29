// parkbot field check FIELD [--local-origin LAT,LON] [--json]
// parkbot field convert FIELD OUT [--format geojson|kml|openmower] [--local-origin LAT,LON]
#include "cli_support.hpp"
#include "command_registry.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"

#include <QJsonArray>
#include <QTextStream>

namespace parkbot::cli {
namespace {

QJsonObject problemJson(const Problem& p)
{
    return {{QStringLiteral("severity"), QString::fromLatin1(severityName(p.severity))},
            {QStringLiteral("code"), QString::fromStdString(p.code)},
            {QStringLiteral("where"), QString::fromStdString(p.where)},
            {QStringLiteral("message"), QString::fromStdString(p.message)}};
}

QJsonObject fieldJson(const Field& f)
{
    std::size_t obstacleVertices = 0;
    for (const Obstacle& o : f.obstacles())
        obstacleVertices += o.ring.size();
    const GeoPoint origin = f.frame().origin();
    return {{QStringLiteral("name"), QString::fromStdString(f.name())},
            {QStringLiteral("area_m2"), f.area_m2()},
            {QStringLiteral("boundary_area_m2"), f.boundaryArea_m2()},
            {QStringLiteral("perimeter_m"), perimeter_m(f.boundary())},
            {QStringLiteral("boundary_vertices"), static_cast<qint64>(f.boundary().size())},
            {QStringLiteral("obstacles"), static_cast<qint64>(f.obstacles().size())},
            {QStringLiteral("obstacle_vertices"), static_cast<qint64>(obstacleVertices)},
            {QStringLiteral("origin"), QJsonArray{origin.lat_deg, origin.lon_deg}}};
}

struct Loaded {
    FieldBuildResult result;
    QString file;
};

// Shared by the field subcommands: the FIELD argument and --local-origin.
bool loadFromArgs(const QCommandLineParser& parser, const QCommandLineOption& originOption, const QString& command,
                  const QString& file, Loaded& out, int* exitCode)
{
    FieldBuildOptions options;
    if (parser.isSet(originOption)) {
        QString error;
        const auto origin = parseLatLon(parser.value(originOption), &error);
        if (!origin) {
            *exitCode = fail(command, QStringLiteral("--local-origin: ") + error, kExitUsage);
            return false;
        }
        options.localOrigin = *origin;
    }
    try {
        out.result = loadFieldFile(file.toStdString(), options);
        out.file = file;
    } catch (const Error& e) {
        *exitCode = fail(command, QString::fromUtf8(e.what()));
        return false;
    }
    return true;
}

int check(const QStringList& args)
{
    const QString command = QStringLiteral("field check");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Checks a field file (GeoJSON, KML, GML, OpenMower map.json) and summarises it: area, vertices, "
        "obstacles, and every problem found (errors, warnings for changes made, notes). Exits 1 when the "
        "file has errors."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    const QCommandLineOption origin(QStringLiteral("local-origin"),
                                    QStringLiteral("Read coordinates as local metres around LAT,LON."),
                                    QStringLiteral("LAT,LON"));
    parser.addOptions({json, origin});
    parser.addPositionalArgument(QStringLiteral("FIELD"), QStringLiteral("Field file."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one FIELD file (see --help)"), kExitUsage);
    Loaded loaded;
    if (!loadFromArgs(parser, origin, command, parser.positionalArguments()[0], loaded, &code))
        return code;
    const FieldBuildResult& r = loaded.result;

    QJsonArray problems;
    for (const Problem& p : r.problems)
        problems.append(problemJson(p));
    QJsonObject summary;
    if (!r.fields.empty())
        summary = fieldJson(r.fields.front());
    else
        summary = {{QStringLiteral("area_m2"), 0.0},
                   {QStringLiteral("boundary_vertices"), 0},
                   {QStringLiteral("obstacles"), 0}};
    summary.insert(QStringLiteral("valid"), r.ok());
    summary.insert(QStringLiteral("problems"), problems);
    QJsonArray fields;
    for (const Field& f : r.fields)
        fields.append(fieldJson(f));
    summary.insert(QStringLiteral("fields"), fields);

    if (parser.isSet(json)) {
        printJson(summary);
    } else {
        QTextStream out(stdout);
        for (const Field& f : r.fields)
            out << QString::fromStdString(f.name()) << ": " << QString::number(f.area_m2(), 'f', 2) << " m^2, "
                << f.boundary().size() << " boundary vertices, " << f.obstacles().size() << " obstacles\n";
        for (const Problem& p : r.problems)
            out << "  " << severityName(p.severity) << ": " << QString::fromStdString(describe(p)) << '\n';
        out << (r.ok() ? "OK\n" : "INVALID\n");
    }
    if (!r.ok()) {
        for (const Problem& p : r.problems)
            if (p.severity == Severity::Error)
                return fail(command, loaded.file + QStringLiteral(": ") + QString::fromStdString(describe(p)));
        return fail(command, loaded.file + QStringLiteral(": no usable field"));
    }
    return kExitOk;
}

int convert(const QStringList& args)
{
    const QString command = QStringLiteral("field convert");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Converts a field file to GeoJSON, KML or OpenMower map.json."));
    const QCommandLineOption format(QStringLiteral("format"),
                                    QStringLiteral("geojson, kml or openmower (default: from OUT's extension)."),
                                    QStringLiteral("FORMAT"));
    const QCommandLineOption origin(QStringLiteral("local-origin"),
                                    QStringLiteral("Read coordinates as local metres around LAT,LON."),
                                    QStringLiteral("LAT,LON"));
    parser.addOptions({format, origin});
    parser.addPositionalArgument(QStringLiteral("FIELD"), QStringLiteral("Input field file."));
    parser.addPositionalArgument(QStringLiteral("OUT"), QStringLiteral("Output file."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 2)
        return fail(command, QStringLiteral("expected FIELD and OUT (see --help)"), kExitUsage);
    const QString clash = clashingOutput(parser.positionalArguments()[0], {{QStringLiteral("OUT"), parser.positionalArguments()[1]}});
    if (!clash.isEmpty())
        return fail(command, clash, kExitUsage);
    Loaded loaded;
    if (!loadFromArgs(parser, origin, command, parser.positionalArguments()[0], loaded, &code))
        return code;
    if (!loaded.result.ok())
        return fail(command, loaded.file + QStringLiteral(": has errors; run parkbot field check"));
    const QString out = parser.positionalArguments()[1];
    try {
        const FieldFormat f = parser.isSet(format)
            ? fieldFormatFromName(parser.value(format).toStdString())
            : detectFieldFormat(out.toStdString(), "{}");
        saveFieldFile(out.toStdString(), f, loaded.result.fields);
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()));
    }
    return kExitOk;
}

int fieldCommand(const QStringList& args)
{
    return dispatchSubcommand(QStringLiteral("field"), args,
                              {{"check", "parkbot field check FIELD [--local-origin LAT,LON] [--json]", check},
                               {"convert", "parkbot field convert FIELD OUT [--format geojson|kml|openmower]", convert}});
}

const CommandRegistration registration("field", fieldCommand);

} // namespace
} // namespace parkbot::cli
