// parkbot trials export ID --format tlog|csv|geojson|mcap --out PATH [--db F] [--json]
// parkbot trials import FILE.tlog [--db F] [--json]
#include "cmd_trials.hpp"

#include "cli_support.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/records/mavlink/tlog_import.hpp"
#include "parkbot/records/trial_export.hpp"

#include <QJsonArray>

namespace parkbot::cli::trials {

int exportTrial(const QStringList& args)
{
    const QString command = QStringLiteral("trials export");
    QCommandLineParser parser;
    const QCommandLineOption db = databaseOption();
    const QCommandLineOption format(QStringLiteral("format"),
                                    QStringLiteral("tlog (QGroundControl), csv (a folder, one file per table), geojson "
                                                   "(track and detections), mcap (Foxglove)."),
                                    QStringLiteral("FORMAT"));
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("The file to write (csv: a folder)."),
                                 QStringLiteral("PATH"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print {\"files\",\"rows\"} as one JSON object."));
    parser.addOptions({db, format, out, json});
    parser.addPositionalArgument(QStringLiteral("ID"), QStringLiteral("The trial (parkbot trials list)."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one trial ID (see --help)"), kExitUsage);
    QString error;
    const records::TrialId id = parseTrialId(parser.positionalArguments()[0], &error);
    if (!id)
        return fail(command, error, kExitUsage);
    const QString fmt = parser.value(format);
    if (!QStringList{"tlog", "csv", "geojson", "mcap"}.contains(fmt))
        return fail(command, QStringLiteral("--format: '%1' is not one of tlog, csv, geojson, mcap").arg(fmt), kExitUsage);
    if (!parser.isSet(out))
        return fail(command, QStringLiteral("--out PATH is required"), kExitUsage);
    try {
        const auto store = openStore(parser.value(db), StoreAccess::Read);
        const std::string path = parser.value(out).toStdString();
        const records::ExportCounts c = fmt == "tlog"      ? records::exportTlog(*store, id, path)
                                        : fmt == "csv"     ? records::exportCsv(*store, id, path)
                                        : fmt == "geojson" ? records::exportGeoJson(*store, id, path)
                                                           : records::exportMcap(*store, id, path);
        QJsonObject rows;
        for (const auto& [name, n] : c.rows)
            rows.insert(QString::fromStdString(name), qint64(n));
        QJsonArray files;
        for (const auto& f : c.files)
            files.append(QString::fromStdString(f));
        if (parser.isSet(json))
            printJson({{QStringLiteral("files"), files}, {QStringLiteral("rows"), rows}});
        else
            progress(QStringLiteral("trial %1 exported as %2 to %3").arg(id).arg(fmt, parser.value(out)));
        return kExitOk;
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()));
    }
}

int importTrial(const QStringList& args)
{
    const QString command = QStringLiteral("trials import");
    QCommandLineParser parser;
    const QCommandLineOption db = databaseOption();
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({db, json});
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("A tlog (QGroundControl, Mission Planner, Parkbot)."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one FILE.tlog (see --help)"), kExitUsage);
    try {
        const auto store = openStore(parser.value(db), StoreAccess::Create);
        const auto r = records::mavlink_rows::importTlog(*store, parser.positionalArguments()[0].toStdString(),
                                                         PARKBOT_VERSION_STRING);
        if (parser.isSet(json))
            printJson({{QStringLiteral("trial_id"), qint64(r.trialId)},
                       {QStringLiteral("frames"), qint64(r.frames)},
                       {QStringLiteral("poses"), qint64(r.poses)}});
        else
            progress(QStringLiteral("trial %1: %2 frames, %3 poses, %4 events imported (%5 damaged records skipped%6)")
                         .arg(r.trialId)
                         .arg(r.frames)
                         .arg(r.poses)
                         .arg(r.events)
                         .arg(r.crcErrors)
                         .arg(r.implausibleTimes ? QStringLiteral(", %1 with an impossible time stamp").arg(r.implausibleTimes)
                                                 : QString()));
        return kExitOk;
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()));
    }
}

} // namespace parkbot::cli::trials
