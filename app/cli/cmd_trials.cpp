// parkbot trials list [--db F] [--json]
// parkbot trials show ID [--db F] [--json]
// parkbot trials delete ID [--db F] [--yes]
// parkbot trials note ID TEXT [--db F]
// (export and import: cmd_trials_export.cpp). The records database of DESIGN.md §7.
#include "cmd_trials.hpp"

#include "cli_support.hpp"
#include "command_registry.hpp"

#include "parkbot/core/error.hpp"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QStandardPaths>
#include <QTextStream>

#include <unistd.h>

namespace parkbot::cli::trials {

QString defaultDatabasePath()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation))
        .filePath(QStringLiteral("parkbot/records.db"));
}

QCommandLineOption databaseOption()
{
    return QCommandLineOption(QStringLiteral("db"), QStringLiteral("Records database (default %1).").arg(defaultDatabasePath()),
                              QStringLiteral("FILE"), defaultDatabasePath());
}

std::unique_ptr<records::SqliteTrialStore> openStore(const QString& path, StoreAccess access)
{
    const QFileInfo info(path);
    if (access != StoreAccess::Create) {
        if (!info.exists())
            throw Error("records database " + path.toStdString() + ": no such file (--db FILE names it)");
        if (info.isDir())
            throw Error("records database " + path.toStdString() + ": is a folder, not a file");
        if (info.size() == 0)
            throw Error("records database " + path.toStdString() + ": the file is empty, not a records database");
    } else {
        QDir().mkpath(info.absolutePath());
    }
    records::SqliteStoreOptions o;
    o.synchronousFull = true;
    if (access == StoreAccess::Read) {
        // A reader never creates, migrates or converts the file; it opens it for writing only to
        // mark the trials whose recorder has died as interrupted (what a writing store does when
        // it opens), and only where the file is a writable WAL database already.
        o.readOnly = true;
        auto reader = std::make_unique<records::SqliteTrialStore>(path.toStdString(), o);
        bool unfinished = false;
        for (const records::TrialRow& t : reader->listTrials())
            unfinished = unfinished || t.outcome.empty();
        if (!unfinished || !info.isWritable() || reader->database().journalMode() != "wal")
            return reader;
        reader.reset();
        o.readOnly = false;
    }
    return std::make_unique<records::SqliteTrialStore>(path.toStdString(), o);
}

records::TrialId parseTrialId(const QString& text, QString* error)
{
    bool ok = false;
    const qint64 id = text.toLongLong(&ok);
    if (!ok || id <= 0) {
        *error = QStringLiteral("'%1' is not a trial id (a positive integer; parkbot trials list shows them)").arg(text);
        return 0;
    }
    return id;
}

namespace {

QJsonValue optional(const std::optional<double>& v) { return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null); }
QJsonValue text(const std::string& s) { return s.empty() ? QJsonValue(QJsonValue::Null) : QJsonValue(QString::fromStdString(s)); }
QJsonValue jsonOrNull(const std::string& s)
{
    const QJsonDocument d = QJsonDocument::fromJson(QByteArray::fromStdString(s));
    return d.isObject() ? QJsonValue(d.object()) : QJsonValue(QJsonValue::Null);
}

/// The contract's keys of `trials list` (DESIGN.md §8), exactly.
QJsonObject listEntry(const records::TrialRow& t)
{
    return {{QStringLiteral("id"), qint64(t.id)},
            {QStringLiteral("field"), QString::fromStdString(t.fieldName)},
            {QStringLiteral("robot"), text(t.robotName)},
            {QStringLiteral("started_utc"), QString::fromStdString(t.startedUtc)},
            {QStringLiteral("ended_utc"), text(t.endedUtc)},
            {QStringLiteral("outcome"), text(t.outcome)},
            {QStringLiteral("navigation"), optional(t.figures.navigation)},
            {QStringLiteral("detection"), optional(t.figures.detection)},
            {QStringLiteral("pickup"), optional(t.figures.pickup)},
            {QStringLiteral("total"), optional(t.figures.total)},
            {QStringLiteral("duration_s"), optional(t.duration_s)}};
}

int list(const QStringList& args)
{
    const QString command = QStringLiteral("trials list");
    QCommandLineParser parser;
    const QCommandLineOption db = databaseOption();
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    const QCommandLineOption field(QStringLiteral("field"), QStringLiteral("Only trials on this field."), QStringLiteral("NAME"));
    const QCommandLineOption outcome(QStringLiteral("outcome"),
                                     QStringLiteral("Only trials with this outcome (completed, aborted, e-stopped, failed, "
                                                    "interrupted, recording)."),
                                     QStringLiteral("OUTCOME"));
    parser.addOptions({db, json, field, outcome});
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    const QStringList outcomes{"completed", "aborted", "e-stopped", "failed", "interrupted", "recording"};
    if (parser.isSet(outcome) && !outcomes.contains(parser.value(outcome)))
        return fail(command, QStringLiteral("--outcome: '%1' is not one of %2").arg(parser.value(outcome), outcomes.join(", ")),
                    kExitUsage);
    try {
        const auto store = openStore(parser.value(db), StoreAccess::Read);
        records::TrialFilter filter;
        filter.fieldName = parser.value(field).toStdString();
        filter.outcome = parser.value(outcome).toStdString();
        const auto rows = store->listTrials(filter);
        if (parser.isSet(json)) {
            QJsonArray a;
            for (const auto& t : rows)
                a.append(listEntry(t));
            printJson({{QStringLiteral("trials"), a}});
            return kExitOk;
        }
        QTextStream out(stdout);
        const auto pct = [](const std::optional<double>& v) { return v ? QString::number(100 * *v, 'f', 0) + "%" : QString("-"); };
        out << "  id  started (UTC)             outcome      nav  det  pick total  field / robot\n";
        for (const auto& t : rows)
            out << QString::number(t.id).rightJustified(4) << "  " << QString::fromStdString(t.startedUtc).leftJustified(25)
                << ' ' << QString::fromStdString(t.outcome.empty() ? "recording" : t.outcome).leftJustified(12) << ' '
                << pct(t.figures.navigation).rightJustified(4) << ' ' << pct(t.figures.detection).rightJustified(4) << ' '
                << pct(t.figures.pickup).rightJustified(4) << ' ' << pct(t.figures.total).rightJustified(5) << "  "
                << QString::fromStdString(t.fieldName) << " / " << QString::fromStdString(t.robotName) << '\n';
        out << rows.size() << (rows.size() == 1 ? " trial in " : " trials in ") << parser.value(db) << '\n';
        return kExitOk;
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()));
    }
}

int show(const QStringList& args)
{
    const QString command = QStringLiteral("trials show");
    QCommandLineParser parser;
    const QCommandLineOption db = databaseOption();
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({db, json});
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
    try {
        const auto store = openStore(parser.value(db), StoreAccess::Read);
        const auto t = store->trial(id);
        if (!t)
            return fail(command, QStringLiteral("no trial %1 in %2").arg(id).arg(parser.value(db)));
        const records::TrialCounts c = store->counts(id);
        QJsonObject o = listEntry(*t);
        o.insert(QStringLiteral("operator"), QString::fromStdString(t->operatorName));
        o.insert(QStringLiteral("error"), QString::fromStdString(t->error));
        o.insert(QStringLiteral("notes"), QString::fromStdString(t->notes));
        o.insert(QStringLiteral("software_version"), QString::fromStdString(t->softwareVersion));
        o.insert(QStringLiteral("model_version"), QString::fromStdString(t->modelVersion));
        o.insert(QStringLiteral("thresholds"), jsonOrNull(t->thresholdsJson));
        o.insert(QStringLiteral("field_version_id"), t->fieldVersionId ? QJsonValue(qint64(t->fieldVersionId)) : QJsonValue());
        o.insert(QStringLiteral("plan_id"), t->planId ? QJsonValue(qint64(t->planId)) : QJsonValue());
        o.insert(QStringLiteral("items"), t->figures.items);
        o.insert(QStringLiteral("driven_over"), t->figures.drivenOver);
        o.insert(QStringLiteral("detected"), t->figures.detected);
        o.insert(QStringLiteral("picked_of_detected"), t->figures.pickedOfDetected);
        o.insert(QStringLiteral("removed_outside_chain"), t->figures.removedOutsideChain);
        o.insert(QStringLiteral("false_detections"), t->figures.falseDetections);
        o.insert(QStringLiteral("distractors_picked"), t->figures.distractorsPicked);
        o.insert(QStringLiteral("summary"), jsonOrNull(t->summaryJson));
        o.insert(QStringLiteral("counts"), QJsonObject{{QStringLiteral("frames"), qint64(c.frames)},
                                                       {QStringLiteral("poses"), qint64(c.poses)},
                                                       {QStringLiteral("classifications"), qint64(c.classifications)},
                                                       {QStringLiteral("detections"), qint64(c.detections)},
                                                       {QStringLiteral("commands"), qint64(c.commands)},
                                                       {QStringLiteral("events"), qint64(c.events)}});
        if (parser.isSet(json)) {
            printJson(o);
            return kExitOk;
        }
        QTextStream out(stdout);
        out << "trial " << id << " on " << QString::fromStdString(t->fieldName) << " (" << QString::fromStdString(t->robotName)
            << ")\n  " << QString::fromStdString(t->startedUtc) << " .. " << QString::fromStdString(t->endedUtc) << "  "
            << QString::fromStdString(t->outcome.empty() ? "recording" : t->outcome) << '\n';
        if (!t->error.empty())
            out << "  " << QString::fromStdString(t->error) << '\n';
        // What --json says too: how long, by whom, with which model and rule.
        out << "  duration " << (t->duration_s ? QString::number(*t->duration_s, 'f', 1) + QStringLiteral(" s (robot time)") : QStringLiteral("unknown"))
            << ", operator " << (t->operatorName.empty() ? QStringLiteral("-") : QString::fromStdString(t->operatorName)) << ", model "
            << (t->modelVersion.empty() ? QStringLiteral("-") : QString::fromStdString(t->modelVersion)) << '\n';
        if (!t->thresholdsJson.empty())
            out << "  thresholds " << QString::fromStdString(t->thresholdsJson) << '\n';
        if (t->figures.navigation)
            out << "  Table IV: navigation " << t->figures.drivenOver << '/' << t->figures.items << ", detection "
                << t->figures.detected << '/' << t->figures.drivenOver << ", pickup " << t->figures.pickedOfDetected << '/'
                << t->figures.detected << ", total " << t->figures.pickedOfDetected << '/' << t->figures.items
                << "; removed outside the chain " << t->figures.removedOutsideChain << '\n';
        out << "  " << c.frames << " frames, " << c.poses << " poses, " << c.classifications << " classifications, "
            << c.detections << " detections, " << c.commands << " commands, " << c.events << " events\n";
        if (!t->notes.empty())
            out << "  note: " << QString::fromStdString(t->notes) << '\n';
        return kExitOk;
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()));
    }
}

// What a trial is, in one line: which one a delete is about to remove (or removed).
QString trialLine(records::TrialId id, const records::TrialRow& t, const records::TrialCounts& c)
{
    return QStringLiteral("trial %1 (%2, started %3, %4; %5 frames, %6 detections)")
        .arg(id)
        .arg(QString::fromStdString(t.fieldName), QString::fromStdString(t.startedUtc),
             t.outcome.empty() ? QStringLiteral("recording") : QString::fromStdString(t.outcome))
        .arg(c.frames)
        .arg(c.detections);
}

int removeTrial(const QStringList& args)
{
    const QString command = QStringLiteral("trials delete");
    QCommandLineParser parser;
    const QCommandLineOption db = databaseOption();
    const QCommandLineOption yes(QStringLiteral("yes"), QStringLiteral("Do not ask first (it asks only when its input is a terminal)."));
    parser.addOptions({db, yes});
    parser.addPositionalArgument(QStringLiteral("ID"), QStringLiteral("The trial to delete with all its rows."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one trial ID (see --help)"), kExitUsage);
    QString error;
    const records::TrialId id = parseTrialId(parser.positionalArguments()[0], &error);
    if (!id)
        return fail(command, error, kExitUsage);
    try {
        auto store = openStore(parser.value(db), StoreAccess::Write);
        const std::optional<records::TrialRow> t = store->trial(id);
        const QString what = t ? trialLine(id, *t, store->counts(id)) : QStringLiteral("trial %1").arg(id);
        // A person at a terminal is asked (there is no undo); scripts and pipes are not.
        if (t && !parser.isSet(yes) && ::isatty(STDIN_FILENO)) {
            QTextStream err(stderr);
            err << "Delete " << what << " and all its rows? There is no undo. [y/N] " << Qt::flush;
            const QString answer = QTextStream(stdin).readLine().trimmed().toLower();
            if (answer != QLatin1String("y") && answer != QLatin1String("yes")) {
                progress(QStringLiteral("nothing deleted"));
                return kExitOk;
            }
        }
        store->deleteTrial(id);
        progress(QStringLiteral("%1 deleted").arg(what));
        return kExitOk;
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()));
    }
}

int note(const QStringList& args)
{
    const QString command = QStringLiteral("trials note");
    QCommandLineParser parser;
    const QCommandLineOption db = databaseOption();
    parser.addOptions({db});
    parser.addPositionalArgument(QStringLiteral("ID"), QStringLiteral("The trial."));
    parser.addPositionalArgument(QStringLiteral("TEXT"), QStringLiteral("The note (replaces the trial's note)."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 2)
        return fail(command, QStringLiteral("expected a trial ID and the note's TEXT (see --help)"), kExitUsage);
    QString error;
    const records::TrialId id = parseTrialId(parser.positionalArguments()[0], &error);
    if (!id)
        return fail(command, error, kExitUsage);
    try {
        auto store = openStore(parser.value(db), StoreAccess::Write);
        const std::optional<records::TrialRow> before = store->trial(id);
        store->setNote(id, parser.positionalArguments()[1].toStdString());
        // Said, as delete says it: a note replaces the one before without a trace otherwise.
        progress(before && !before->notes.empty() ? QStringLiteral("trial %1: note saved (it replaced: %2)").arg(id).arg(QString::fromStdString(before->notes))
                                                  : QStringLiteral("trial %1: note saved").arg(id));
        return kExitOk;
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()));
    }
}

int trialsCommand(const QStringList& args)
{
    return dispatchSubcommand(
        QStringLiteral("trials"), args,
        {{"list", "parkbot trials list [--db FILE] [--field NAME] [--outcome OUTCOME] [--json]", list},
         {"show", "parkbot trials show ID [--db FILE] [--json]", show},
         {"export", "parkbot trials export ID --format tlog|csv|geojson|mcap --out PATH [--db FILE] [--json]", exportTrial},
         {"import", "parkbot trials import FILE.tlog [--db FILE] [--json]", importTrial},
         {"delete", "parkbot trials delete ID [--db FILE]", removeTrial},
         {"note", "parkbot trials note ID TEXT [--db FILE]", note}});
}

const CommandRegistration registration("trials", trialsCommand);

} // namespace
} // namespace parkbot::cli::trials
