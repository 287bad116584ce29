// A simulated trial recorded by the real `parkbot trial` (the real parkbot-onboard --sim child,
// loopback UDP) and read back through `parkbot trials`: list/show with exactly the contract's
// keys, the tlog export parsed by node-mavlink (zero CRC errors, the database's frame count),
// the MCAP export read by @mcap/core (the database's message counts), CSV with time first, and
// the exported tlog imported again as a trial whose GeoJSON export has its track.
#include "parkbot/records/sqlite_trial_store.hpp"
#include "process_run.hpp"
#include "test_data.hpp"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <limits>
#include <random>
#include <set>

using namespace parkbot;

namespace {

QJsonObject lastJson(const QByteArray& out)
{
    const QList<QByteArray> lines = out.trimmed().split('\n');
    return QJsonDocument::fromJson(lines.isEmpty() ? QByteArray() : lines.last()).object();
}

QJsonObject node(const QString& script, const QString& file)
{
    const QString path = test::sourceFile(QStringLiteral("tools/records/") + script);
    if (!QFile::exists(test::sourceFile(QStringLiteral("tools/node_modules/@mcap/core/package.json"))))
        QTest::qFail("@mcap/core is not installed in tools/node_modules: run scripts/bootstrap", __FILE__, __LINE__);
    const auto r = test::runProcess(QStringLiteral("node"), {path, file}, 60000);
    if (!r.finished || r.exitCode != 0)
        QTest::qFail(qPrintable(QStringLiteral("node %1 failed: %2").arg(script, QString::fromUtf8(r.err))), __FILE__, __LINE__);
    return lastJson(r.out);
}

QByteArray fileHash(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex();
}

std::set<QString> keys(const QJsonObject& o)
{
    std::set<QString> k;
    for (auto it = o.begin(); it != o.end(); ++it)
        k.insert(it.key());
    return k;
}

} // namespace

class TestRecordsExport : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void listAndShowKeepTheContract();
    void tlogExportParsesInNodeMavlink();
    void mcapExportReadsBackWithMcapCore();
    void csvHasOneFilePerTableTimeFirst();
    void importedTlogExportsItsTrack();
    void regressionExportOverTheDatabaseIsRefused();
    void regressionFailedExportLeavesNoFile();
    void regressionReadingCommandsLeaveTheDatabaseAlone();
    void regressionRandomBytesAreNoTlog();
    void badInputIsRefused();

private:
    QTemporaryDir dir_;
    QString db_;
    qint64 trial_ = 0;
    records::TrialCounts counts_;
};

void TestRecordsExport::initTestCase()
{
    db_ = dir_.filePath(QStringLiteral("records.db"));
    const auto r = test::runParkbot({QStringLiteral("trial"), test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")),
                                     QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--db"), db_,
                                     QStringLiteral("--json")},
                                    240000);
    QVERIFY2(r.finished && r.exitCode == 0, r.err.right(3000).constData());
    trial_ = lastJson(r.out).value(QLatin1String("trial_id")).toInteger();
    QVERIFY(trial_ > 0);
    records::SqliteTrialStore store(db_.toStdString(), {true});
    counts_ = store.counts(trial_);
    QVERIFY(counts_.frames > 1000);
    QVERIFY(counts_.poses > 10);
    QVERIFY(counts_.classifications > 100);
    QVERIFY(counts_.commands >= 2); // arm, start: recorded before they were sent
    QVERIFY(counts_.groundTruth >= 1); // the simulation truth
    const auto row = store.trial(trial_);
    QCOMPARE(row->outcome, std::string("completed"));
    // Table IV nests: driven over >= detected >= picked, total = navigation x detection x pickup.
    const auto& f = row->figures;
    QVERIFY(f.items >= f.drivenOver && f.drivenOver >= f.detected && f.detected >= f.pickedOfDetected);
    QCOMPARE(*f.total, double(f.pickedOfDetected) / f.items);
    QVERIFY(std::abs(*f.total - *f.navigation * *f.detection * *f.pickup) < 1e-9);
    // Commands have their acks and latency.
    for (const auto& c : store.commands(trial_)) {
        QVERIFY(c.result && c.result->acked);
        QCOMPARE(c.result->result, 0);
        QVERIFY(c.result->latency_s > 0 && c.result->latency_s < 5);
    }
}

void TestRecordsExport::listAndShowKeepTheContract()
{
    auto r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("list"), QStringLiteral("--db"), db_, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonArray trials = lastJson(r.out).value(QLatin1String("trials")).toArray();
    QCOMPARE(trials.size(), 1);
    const QJsonObject t = trials[0].toObject();
    QCOMPARE(keys(t), (std::set<QString>{"id", "field", "robot", "started_utc", "ended_utc", "outcome", "navigation",
                                         "detection", "pickup", "total", "duration_s"}));
    QCOMPARE(t.value(QLatin1String("outcome")).toString(), QStringLiteral("completed"));
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("show"), QString::number(trial_), QStringLiteral("--db"), db_,
                          QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject c = lastJson(r.out).value(QLatin1String("counts")).toObject();
    QCOMPARE(keys(c), (std::set<QString>{"frames", "poses", "classifications", "detections", "commands", "events"}));
    QCOMPARE(c.value(QLatin1String("frames")).toInteger(), counts_.frames);
    QCOMPARE(c.value(QLatin1String("poses")).toInteger(), counts_.poses);
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("note"), QString::number(trial_), QStringLiteral("windy, dew"),
                          QStringLiteral("--db"), db_});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.contains("note saved"), r.err.constData()); // regression (audit): it said nothing
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("note"), QString::number(trial_), QStringLiteral("windy, dew, wet"),
                          QStringLiteral("--db"), db_});
    QVERIFY2(r.err.contains("it replaced: windy, dew"), r.err.constData()); // the old note was replaced without a trace
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("show"), QString::number(trial_), QStringLiteral("--db"), db_,
                          QStringLiteral("--json")});
    QCOMPARE(lastJson(r.out).value(QLatin1String("notes")).toString(), QStringLiteral("windy, dew, wet"));
    // The text view names what --json does: duration, operator, model (regression: it left them out).
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("show"), QString::number(trial_), QStringLiteral("--db"), db_});
    QVERIFY2(r.out.contains("duration ") && r.out.contains("operator ") && r.out.contains("model "), r.out.constData());
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("list"), QStringLiteral("--db"), db_});
    QVERIFY2(r.out.contains("1 trial in "), r.out.constData()); // not "1 trials"
}

void TestRecordsExport::tlogExportParsesInNodeMavlink()
{
    const QString out = dir_.filePath(QStringLiteral("trial.tlog"));
    const auto r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("export"), QString::number(trial_),
                                     QStringLiteral("--format"), QStringLiteral("tlog"), QStringLiteral("--out"), out,
                                     QStringLiteral("--db"), db_});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject check = node(QStringLiteral("tlog_check.js"), out);
    QCOMPARE(check.value(QLatin1String("crc_errors")).toInteger(), 0);
    QCOMPARE(check.value(QLatin1String("records")).toInteger(), counts_.frames);
    QCOMPARE(check.value(QLatin1String("valid")).toInteger(), counts_.frames);
    QVERIFY(check.value(QLatin1String("monotonic")).toBool());
    QVERIFY(!check.value(QLatin1String("truncated")).toBool());
    // Both directions: the station's COMMAND_LONGs (76) and the robot's acks (77) are in it.
    const QJsonObject byId = check.value(QLatin1String("by_id")).toObject();
    QVERIFY(byId.value(QLatin1String("76")).toInt() >= 2);
    QVERIFY(byId.value(QLatin1String("77")).toInt() >= 2);
    QVERIFY(byId.value(QLatin1String("52000")).toInt() > 100); // the dialect's classifications
}

void TestRecordsExport::mcapExportReadsBackWithMcapCore()
{
    const QString out = dir_.filePath(QStringLiteral("trial.mcap"));
    const auto r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("export"), QString::number(trial_),
                                     QStringLiteral("--format"), QStringLiteral("mcap"), QStringLiteral("--out"), out,
                                     QStringLiteral("--db"), db_});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject m = node(QStringLiteral("mcap_counts.js"), out);
    QVERIFY(m.value(QLatin1String("footer")).toBool());
    QCOMPARE(m.value(QLatin1String("bad_json")).toInt(), 0);
    const QJsonObject messages = m.value(QLatin1String("messages")).toObject();
    QCOMPARE(messages.value(QLatin1String("/pose")).toInteger(), counts_.poses);
    QCOMPARE(messages.value(QLatin1String("/classification")).toInteger(), counts_.classifications);
    QCOMPARE(messages.value(QLatin1String("/detection")).toInteger(), counts_.detections);
    QCOMPARE(messages.value(QLatin1String("/event")).toInteger(), counts_.events);
    QCOMPARE(m.value(QLatin1String("statistics")).toObject(), messages);
    QCOMPARE(m.value(QLatin1String("channels")).toObject().value(QLatin1String("/pose")).toObject().value(QLatin1String("encoding")).toString(),
             QStringLiteral("json"));
}

void TestRecordsExport::csvHasOneFilePerTableTimeFirst()
{
    const QString out = dir_.filePath(QStringLiteral("csv"));
    const auto r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("export"), QString::number(trial_),
                                     QStringLiteral("--format"), QStringLiteral("csv"), QStringLiteral("--out"), out,
                                     QStringLiteral("--db"), db_, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    for (const char* table : {"poses", "classifications", "detections", "commands", "events", "link_stats", "ground_truth"}) {
        QFile f(QDir(out).filePath(QString::fromLatin1(table) + QStringLiteral(".csv")));
        QVERIFY2(f.open(QIODevice::ReadOnly), table);
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        QVERIFY2(lines.first().startsWith("t_s,"), table);
        if (QByteArray(table) == "poses")
            QCOMPARE(lines.size() - 1, qsizetype(counts_.poses));
    }
}

void TestRecordsExport::importedTlogExportsItsTrack()
{
    const QString tlog = dir_.filePath(QStringLiteral("trial.tlog"));
    QVERIFY(QFile::exists(tlog));
    const QString db2 = dir_.filePath(QStringLiteral("imported.db"));
    auto r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("import"), tlog, QStringLiteral("--db"), db2,
                               QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject o = lastJson(r.out);
    QCOMPARE(keys(o), (std::set<QString>{"trial_id", "frames", "poses"}));
    QCOMPARE(o.value(QLatin1String("frames")).toInteger(), counts_.frames);
    QCOMPARE(o.value(QLatin1String("poses")).toInteger(), counts_.poses);
    const QString geo = dir_.filePath(QStringLiteral("imported.geojson"));
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("export"), QString::number(o.value(QLatin1String("trial_id")).toInteger()),
                          QStringLiteral("--format"), QStringLiteral("geojson"), QStringLiteral("--out"), geo,
                          QStringLiteral("--db"), db2});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QFile f(geo);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonArray features = QJsonDocument::fromJson(f.readAll()).object().value(QLatin1String("features")).toArray();
    QVERIFY(!features.isEmpty());
    const QJsonObject track = features[0].toObject().value(QLatin1String("geometry")).toObject();
    QCOMPARE(track.value(QLatin1String("type")).toString(), QStringLiteral("LineString"));
    QCOMPARE(track.value(QLatin1String("coordinates")).toArray().size(), qsizetype(counts_.poses));
    const QJsonArray first = track.value(QLatin1String("coordinates")).toArray()[0].toArray();
    QVERIFY(std::abs(first[1].toDouble()) > 1 && std::abs(first[1].toDouble()) <= 90); // [lon, lat] degrees
    int detections = 0;
    for (const auto& feature : features)
        detections += feature.toObject().value(QLatin1String("properties")).toObject().value(QLatin1String("kind")).toString()
                      == QLatin1String("detection");
    QCOMPARE(detections, int(counts_.detections));
    // The import's trial has the robot's state changes and status texts as events.
    records::SqliteTrialStore store(db2.toStdString(), {true});
    const auto events = store.events(o.value(QLatin1String("trial_id")).toInteger(), std::numeric_limits<std::int64_t>::min(),
                                     std::numeric_limits<std::int64_t>::max());
    int states = 0, status = 0;
    for (const auto& e : events) {
        states += e.kind == "state";
        status += e.kind == "status";
    }
    QVERIFY(states >= 3);
    QVERIFY(status >= 1);
}

// Found by a bad-input audit: `trials export --out` naming the --db file truncated the database
// (tlog) or replaced it by the GeoJSON it had just read.
void TestRecordsExport::regressionExportOverTheDatabaseIsRefused()
{
    for (const QString& target : {db_, db_ + QStringLiteral("-wal"), dir_.filePath(QStringLiteral("./sub/../records.db"))}) {
        for (const QString& format : {QStringLiteral("tlog"), QStringLiteral("geojson")}) {
            const auto r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("export"), QString::number(trial_),
                                             QStringLiteral("--format"), format, QStringLiteral("--out"), target,
                                             QStringLiteral("--db"), db_});
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains("the records database's own file"), r.err.constData());
        }
    }
    records::SqliteTrialStore store(db_.toStdString(), {true});
    QCOMPARE(store.counts(trial_).frames, counts_.frames);
}

// A failed export must leave nothing that looks like a finished file (it used to leave a
// truncated tlog when the database read failed midway): everything is written as
// PATH.partial and renamed over PATH at the end, so a failure at that last step (PATH is a
// folder here) leaves the folder as it was and no .partial behind.
void TestRecordsExport::regressionFailedExportLeavesNoFile()
{
    const QString target = dir_.filePath(QStringLiteral("a-folder.tlog"));
    QVERIFY(QDir().mkpath(target + QStringLiteral("/inside")));
    const auto r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("export"), QString::number(trial_),
                                     QStringLiteral("--format"), QStringLiteral("tlog"), QStringLiteral("--out"), target,
                                     QStringLiteral("--db"), db_});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("a-folder.tlog") && r.err.contains("cannot put the finished file in place"), r.err.constData());
    QVERIFY(QFileInfo(target).isDir());
    QVERIFY(QFileInfo::exists(target + QStringLiteral("/inside")));
    QVERIFY(!QFileInfo::exists(target + QStringLiteral(".partial")));
    // A good export over an existing file replaces it whole and leaves no .partial either.
    const QString good = dir_.filePath(QStringLiteral("good.tlog"));
    for (int i = 0; i < 2; ++i) {
        const auto ok = test::runParkbot({QStringLiteral("trials"), QStringLiteral("export"), QString::number(trial_),
                                          QStringLiteral("--format"), QStringLiteral("tlog"), QStringLiteral("--out"), good,
                                          QStringLiteral("--db"), db_});
        QCOMPARE(ok.exitCode, 0);
    }
    QVERIFY(QFileInfo(good).size() > 1000);
    QVERIFY(!QFileInfo::exists(good + QStringLiteral(".partial")));
}

// Found by a bad-input audit: list/show/export opened the database for writing, so a copy in
// rollback-journal mode was converted to WAL (and left -wal/-shm files), an empty file became a
// fresh records database, and an immutable one was refused. Reading commands now open it
// read-only.
void TestRecordsExport::regressionReadingCommandsLeaveTheDatabaseAlone()
{
    const QString copy = dir_.filePath(QStringLiteral("rollback-copy.db"));
    {
        records::Database d(db_.toStdString());
        d.exec("VACUUM INTO '" + copy.toStdString() + "'"); // a copy in rollback-journal mode
    }
    const QByteArray before = fileHash(copy);
    QVERIFY(!before.isEmpty());
    const QList<QStringList> reads{
        {QStringLiteral("trials"), QStringLiteral("list"), QStringLiteral("--json")},
        {QStringLiteral("trials"), QStringLiteral("show"), QString::number(trial_), QStringLiteral("--json")},
        {QStringLiteral("trials"), QStringLiteral("export"), QString::number(trial_), QStringLiteral("--format"),
         QStringLiteral("geojson"), QStringLiteral("--out"), dir_.filePath(QStringLiteral("copy.geojson"))},
    };
    for (QStringList args : reads) {
        args << QStringLiteral("--db") << copy;
        const auto r = test::runParkbot(args);
        QVERIFY2(r.exitCode == 0, r.err.constData());
    }
    QCOMPARE(fileHash(copy), before);
    QVERIFY(!QFileInfo::exists(copy + QStringLiteral("-wal")));
    QVERIFY(!QFileInfo::exists(copy + QStringLiteral("-shm")));

    // A file of the schema before trial_ids (v3) is read as it is, not refused ("open it
    // read-write once"), and stays v3: schema v4 made every existing database unreadable to
    // `trials list` until the station had opened it.
    const QString v3 = dir_.filePath(QStringLiteral("v3-copy.db"));
    {
        records::Database d(copy.toStdString());
        d.exec("VACUUM INTO '" + v3.toStdString() + "'");
    }
    {
        records::Database d(v3.toStdString());
        d.exec("DROP TRIGGER trial_ids_issued; DROP TABLE trial_ids; PRAGMA user_version=3; PRAGMA journal_mode=DELETE;");
    }
    const QByteArray v3Before = fileHash(v3);
    const auto listed = test::runParkbot({QStringLiteral("trials"), QStringLiteral("list"), QStringLiteral("--db"), v3});
    QVERIFY2(listed.exitCode == 0, listed.err.constData());
    QCOMPARE(fileHash(v3), v3Before);

    const QString empty = dir_.filePath(QStringLiteral("empty.db"));
    QFile f(empty);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.close();
    const auto r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("list"), QStringLiteral("--db"), empty});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("empty.db") && r.err.contains("the file is empty"), r.err.constData());
    QCOMPARE(QFileInfo(empty).size(), 0);
}

// Found by a bad-input audit: 200 KB of random bytes imported as a "completed" trial of 3 frames
// that started in the year 249192 and ended before it began; a tlog whose first time stamp was
// zeroed made a trial that started in 1970.
void TestRecordsExport::regressionRandomBytesAreNoTlog()
{
    const QString noise = dir_.filePath(QStringLiteral("noise.tlog"));
    {
        std::mt19937 rng(7);
        QByteArray bytes(200000, '\0');
        for (char& c : bytes)
            c = static_cast<char>(rng() & 0xFF);
        QFile f(noise);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(bytes);
    }
    const QString db = dir_.filePath(QStringLiteral("imports.db"));
    auto r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("import"), noise, QStringLiteral("--db"), db});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("noise.tlog") && (r.err.contains("no MAVLink frame") || r.err.contains("not a tlog")), r.err.constData());

    // A real export with its first record's time stamp zeroed: that record goes, the rest imports.
    const QString tlog = dir_.filePath(QStringLiteral("zeroed.tlog"));
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("export"), QString::number(trial_), QStringLiteral("--format"),
                          QStringLiteral("tlog"), QStringLiteral("--out"), tlog, QStringLiteral("--db"), db_});
    QCOMPARE(r.exitCode, 0);
    {
        QFile f(tlog);
        QVERIFY(f.open(QIODevice::ReadWrite));
        f.write(QByteArray(8, '\0'));
    }
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("import"), tlog, QStringLiteral("--db"), db, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.isEmpty() || !r.err.contains("error"), r.err.constData());
    const QJsonObject o = lastJson(r.out);
    QCOMPARE(o.value(QLatin1String("frames")).toInteger(), counts_.frames - 1);
    records::SqliteTrialStore store(db.toStdString(), {true});
    const auto row = store.trial(o.value(QLatin1String("trial_id")).toInteger());
    QVERIFY(row);
    QVERIFY2(row->startedUtc.rfind("20", 0) == 0 && row->startedUtc >= std::string("2026"), row->startedUtc.c_str());
}

void TestRecordsExport::badInputIsRefused()
{
    auto r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("show"), QStringLiteral("999"), QStringLiteral("--db"), db_});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("no trial 999"), r.err.constData());
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("export"), QString::number(trial_), QStringLiteral("--format"),
                          QStringLiteral("kml"), QStringLiteral("--out"), dir_.filePath(QStringLiteral("x")), QStringLiteral("--db"), db_});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--format: 'kml'"), r.err.constData());
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("list"), QStringLiteral("--db"), dir_.filePath(QStringLiteral("none.db"))});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("none.db") && r.err.contains("no such file"), r.err.constData());
    QVERIFY(!QFile::exists(dir_.filePath(QStringLiteral("none.db"))));
    const QString junk = dir_.filePath(QStringLiteral("junk.tlog"));
    QFile f(junk);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray(500, 'x'));
    f.close();
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("import"), junk, QStringLiteral("--db"), db_});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("junk.tlog") && r.err.contains("no MAVLink frame"), r.err.constData());
    // At a terminal (script(1) gives it one) delete asks first; "n" keeps the trial.
    const QString deleteLine = QStringLiteral("%1 trials delete %2 --db %3")
                                   .arg(test::binary(QStringLiteral("parkbot")), QString::number(trial_), db_);
    QFile no(dir_.filePath(QStringLiteral("no.txt")));
    QVERIFY(no.open(QIODevice::WriteOnly));
    no.write("n\n");
    no.close();
    r = test::runProcess(QStringLiteral("script"), {QStringLiteral("-qec"), deleteLine, QStringLiteral("/dev/null")}, 60000, no.fileName());
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("There is no undo") && r.out.contains("nothing deleted"), r.out.constData());
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("show"), QString::number(trial_), QStringLiteral("--db"), db_});
    QCOMPARE(r.exitCode, 0);
    // From a script or pipe it does not ask, and says what it deleted.
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("delete"), QString::number(trial_), QStringLiteral("--db"), db_});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.contains(QStringLiteral("trial %1 (").arg(trial_).toUtf8()) && r.err.contains("frames") && r.err.contains("deleted"),
             r.err.constData());
    r = test::runParkbot({QStringLiteral("trials"), QStringLiteral("delete"), QString::number(trial_), QStringLiteral("--db"), db_});
    QCOMPARE(r.exitCode, 1);
}

QTEST_GUILESS_MAIN(TestRecordsExport)
#include "test_records_export.moc"
