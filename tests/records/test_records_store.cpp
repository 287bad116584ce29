// The records store on real SQLite files: the v1 -> v3 migration keeps today's trials, the
// streams and their "latest at or before t" seeks, commands and pickups, recovery of
// interrupted trials, the writer thread's durable commits, and a full disk / read-only file
// stopping recording with a clear message while the caller carries on.
#include "parkbot/core/error.hpp"
#include "parkbot/records/record_writer.hpp"
#include "migrations.hpp"
#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/records/utc_time.hpp"

#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <sqlite3.h>
#include <unistd.h>

using namespace parkbot::records;

namespace {

std::string scalar(const std::string& path, const std::string& sql)
{
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* s = nullptr;
    std::string out = "(error)";
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW) {
        const auto* t = sqlite3_column_text(s, 0);
        out = t ? reinterpret_cast<const char*>(t) : "NULL";
    }
    sqlite3_finalize(s);
    sqlite3_close(db);
    return out;
}

/// The schema today's (v1) code wrote, with two trials: one completed with its summary in
/// notes (as `parkbot trial` wrote it), one that never ended.
void writeV1File(const std::string& path)
{
    sqlite3* db = nullptr;
    QCOMPARE(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const char* sql =
        "PRAGMA journal_mode=WAL;"
        "CREATE TABLE trials (id INTEGER PRIMARY KEY, started_utc TEXT NOT NULL, ended_utc TEXT, field_name TEXT NOT NULL,"
        " field_geojson TEXT NOT NULL, software_version TEXT NOT NULL, notes TEXT NOT NULL DEFAULT '');"
        "INSERT INTO trials VALUES (1, '2026-12-13T09:00:00Z', '2026-12-13T09:20:00Z', 'paper lawn', '{\"type\":1}', '0.1.0',"
        " '{\"ok\":true,\"navigation\":0.9,\"detection\":1,\"pickup\":0.888,\"total\":0.8,\"items\":10,\"driven_over\":9,"
        "\"detected\":9,\"picked_of_detected\":8,\"duration_s\":1100.5}');"
        "INSERT INTO trials VALUES (2, '2026-12-13T10:00:00Z', NULL, 'paper lawn', '{}', '0.1.0', '');"
        "PRAGMA user_version=1;";
    char* err = nullptr;
    QVERIFY2(sqlite3_exec(db, sql, nullptr, nullptr, &err) == SQLITE_OK, err);
    sqlite3_close(db);
}

PoseRow pose(std::int64_t t_us, double lat)
{
    PoseRow p;
    p.t_us = t_us;
    p.lat_deg = lat;
    p.lon_deg = 13.4;
    p.speed_mps = 0.2;
    return p;
}

} // namespace

class TestRecordsStore : public QObject {
    Q_OBJECT
private slots:
    void migratesTodaysV1File();
    void streamsAndSeeks();
    void commandsDetectionsAndTruth();
    void recoveryMarksDeadRecordingsInterrupted();
    void writerCommitNowIsDurableAndVisibleToReaders();
    void fullDiskStopsRecordingWithAMessage();
    void readOnlyFileIsRefusedClearly();
    void listFiltersAndDelete();
    void readerMidQueryDoesNotBlockTheWriter();
    void commandThenRunsOnceCommitted();
    void regressionStationTrialsGetTheSimulationsFigures();
    void regressionOperatorTruthIsTheTrialsTableIv();
    void regressionADeletedTrialsIdIsNotGivenAgain();
    void regressionAMigrationAnotherProcessRanFirstIsNotRunAgain();
};

void TestRecordsStore::migratesTodaysV1File()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath("v1.db").toStdString();
    writeV1File(path);
    {
        SqliteTrialStore store(path);
        QCOMPARE(store.database().userVersion(), Database::schemaVersion());
        QCOMPARE(Database::schemaVersion(), 4);
        // The trial that never ended is found at the open and marked interrupted, its end its start (no rows).
        QCOMPARE(store.recoveredOnOpen(), std::vector<TrialId>{2});
        const auto first = store.trial(1);
        QVERIFY(first);
        QCOMPARE(first->fieldName, std::string("paper lawn"));
        QCOMPARE(first->outcome, std::string("completed"));
        QCOMPARE(first->endedUtc, std::string("2026-12-13T09:20:00Z"));
        QCOMPARE(first->figures.items, 10);
        QCOMPARE(first->figures.drivenOver, 9);
        QCOMPARE(*first->figures.navigation, 0.9);
        QCOMPARE(*first->figures.total, 0.8);
        QCOMPARE(*first->duration_s, 1100.5);
        QVERIFY(first->notes.empty()); // the summary moved out of the operator's notes
        QVERIFY(first->summaryJson.find("\"ok\":true") != std::string::npos);
        const auto second = store.trial(2);
        QCOMPARE(second->outcome, std::string("interrupted"));
        QCOMPARE(second->endedUtc, std::string("2026-12-13T10:00:00Z"));
        QCOMPARE(store.listTrials().size(), std::size_t(2));
    }
    QCOMPARE(scalar(path, "PRAGMA integrity_check"), std::string("ok"));
}

void TestRecordsStore::streamsAndSeeks()
{
    QTemporaryDir dir;
    SqliteTrialStore store(dir.filePath("s.db").toStdString());
    const TrialId id = store.beginTrial({"", "lawn", "{}", 0, 0, "sim 1", 1, "ana", "0.2", "colour", "{\"p\":0.5}"});
    const std::int64_t t0 = 1'765'000'000'000'000;
    RowBatch b;
    b.trial = id;
    for (int i = 0; i < 1000; ++i)
        b.poses.push_back(pose(t0 + i * 20'000, 52.0 + i * 1e-6));
    for (int i = 0; i < 200; ++i)
        b.classifications.push_back({t0 + i * 100'000, i, i / 200.0, 0.5, i % 2 == 0, 52, 13, 3});
    b.events.push_back({t0 + 5'000'000, "state", 6, "running"});
    b.events.push_back({t0 + 15'000'000, "status", 4, "geofence hold"});
    b.linkStats.push_back({t0, 100, 50, 10, 5, 1, 0, 0.1, 200, 190});
    store.append(b);

    const auto exact = store.poseAt(id, t0 + 40'000);
    QVERIFY(exact);
    QCOMPARE(exact->t_us, t0 + 40'000);
    const auto between = store.poseAt(id, t0 + 59'999); // latest at or before: the 40 ms pose
    QCOMPARE(between->t_us, t0 + 40'000);
    QCOMPARE(between->lat_deg, 52.0 + 2e-6);
    QVERIFY(!store.poseAt(id, t0 - 1));
    QCOMPARE(store.poseAt(id, t0 + 1'000'000'000)->t_us, t0 + 999 * 20'000);
    QCOMPARE(store.classificationAt(id, t0 + 150'000)->frameIndex, std::int64_t(1));
    QCOMPARE(*store.linkStatsAt(id, t0 + 1)->rssi, 200);
    QCOMPARE(store.poses(id, t0, t0 + 99'999).size(), std::size_t(5));
    QCOMPARE(store.poses(id, t0, t0 + 10'000'000'000, 10).size(), std::size_t(100));
    const auto events = store.events(id, t0 + 1'000'000, t0 + 10'000'000);
    QCOMPARE(events.size(), std::size_t(1));
    QCOMPARE(events[0].text, std::string("running"));
    const auto span = store.timeSpan(id);
    QCOMPARE(span->first, t0);
    QCOMPARE(span->second, t0 + 999 * 20'000);
    const TrialCounts c = store.counts(id);
    QCOMPARE(c.poses, std::int64_t(1000));
    QCOMPARE(c.classifications, std::int64_t(200));
    QCOMPARE(c.events, std::int64_t(2));
    const auto row = store.trial(id);
    QCOMPARE(row->robotName, std::string("sim 1"));
    QCOMPARE(row->modelVersion, std::string("colour"));
    QCOMPARE(row->thresholdsJson, std::string("{\"p\":0.5}"));
    QVERIFY(row->outcome.empty()); // still recording
}

void TestRecordsStore::commandsDetectionsAndTruth()
{
    QTemporaryDir dir;
    SqliteTrialStore store(dir.filePath("c.db").toStdString());
    const TrialId id = store.beginTrial({});
    RowBatch b;
    b.trial = id;
    b.commands.push_back({1000, 400, "arm", "[1]", "operator"});
    b.commands.push_back({2000, 300, "start mission", "[]", "operator"});
    b.commandResults.push_back({2500, 400, 2, true, 0, 0.0015});
    b.detections.push_back({3000, 7, 52.1, 13.1, 0.95, {}});
    b.pickups.push_back({4000, 7, "picked", 3.5, 52.1, 13.1});
    b.thumbnails.push_back({7, {0xFF, 0xD8, 0xFF, 0xD9}});
    b.groundTruth.push_back({5000, "sim", 10, 8, 10, 9, 8, 1, 0, 1007, 0.01, 0.02, 52.1, 13.1, "end"});
    store.append(b);
    const auto cmds = store.commands(id);
    QCOMPARE(cmds.size(), std::size_t(2));
    QVERIFY(cmds[0].result);
    QCOMPARE(cmds[0].result->resends, 2);
    QCOMPARE(cmds[0].result->result, 0);
    QVERIFY(!cmds[1].result); // no ack yet
    const auto dets = store.detections(id);
    QCOMPARE(dets.size(), std::size_t(1));
    QCOMPARE(dets[0].outcome, std::string("picked"));
    QVERIFY(dets[0].hasThumbnail);
    QVERIFY(dets[0].row.thumbnailJpeg.empty()); // loaded lazily
    QCOMPARE(store.thumbnail(id, 7), (std::vector<std::uint8_t>{0xFF, 0xD8, 0xFF, 0xD9}));
    const auto truth = store.groundTruth(id);
    QCOMPARE(truth.size(), std::size_t(1));
    QCOMPARE(truth[0].pickedOfDetected, 8);
    store.setOperatorTruth(id, {0, "", 10, 9, 10, 10, 9, 0, 0, 0, 0, 0, {}, {}, "counted by hand"},
                           {{"bottle", 52.1, 13.1, true}, {"cap", std::nullopt, std::nullopt, false}});
    QCOMPARE(store.groundTruth(id).size(), std::size_t(2));
    QCOMPARE(store.groundTruthItems(id).size(), std::size_t(2));
    QVERIFY_THROWS_EXCEPTION(parkbot::Error, store.setOperatorTruth(id + 5, {}, {}));
}

// Found in an audit: a trial the station recorded (the demo) listed "-" for navigation,
// detection, pickup and total, and the review "Duration: -", although the simulation's
// end-of-trial truth (9 of 10 picked) was in its ground_truth rows: only `parkbot trial` wrote
// Table IV. The end-of-trial truth now sets the figures of a trial that has none, in either
// order with the trial's end; live truth rows do not, and figures already written stay.
void TestRecordsStore::regressionStationTrialsGetTheSimulationsFigures()
{
    QTemporaryDir dir;
    SqliteTrialStore store(dir.filePath("f.db").toStdString());
    const auto truthBatch = [](TrialId id, const char* notes) {
        RowBatch b;
        b.trial = id;
        b.groundTruth.push_back({5000, "sim", 10, 9, 10, 10, 9, 0, 0, 750.5, 0.01, 0.02, {}, {}, notes});
        return b;
    };
    TrialEnd plainEnd;
    plainEnd.outcome = "completed";
    // Truth first, then the station's end (no figures of its own).
    const TrialId a = store.beginTrial({});
    store.append(truthBatch(a, "live"));
    QVERIFY(!store.trial(a)->figures.navigation);
    store.append(truthBatch(a, "end of trial: mission done"));
    store.endTrial(a, plainEnd);
    auto row = store.trial(a);
    QCOMPARE(row->figures.items, 10);
    QCOMPARE(row->figures.pickedOfDetected, 9);
    QCOMPARE(*row->figures.navigation, 1.0);
    QCOMPARE(*row->figures.total, 0.9);
    QCOMPARE(*row->duration_s, 750.5);
    QCOMPARE(row->outcome, std::string("completed"));
    // The end first, then the truth.
    const TrialId b = store.beginTrial({});
    store.endTrial(b, plainEnd);
    store.append(truthBatch(b, "end of trial: simulation ended first"));
    QCOMPARE(*store.trial(b)->figures.total, 0.9);
    // Figures the recorder wrote itself stay.
    const TrialId c = store.beginTrial({});
    TrialEnd own = plainEnd;
    TableIv f;
    f.items = 10;
    f.navigation = f.detection = f.pickup = f.total = 0.5;
    own.figures = f;
    store.endTrial(c, own);
    store.append(truthBatch(c, "end of trial: mission done"));
    QCOMPARE(*store.trial(c)->figures.total, 0.5);
}

void TestRecordsStore::recoveryMarksDeadRecordingsInterrupted()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath("r.db").toStdString();
    TrialId dead = 0, live = 0;
    const std::int64_t t0 = 1'765'000'000'000'000;
    {
        SqliteTrialStore store(path);
        dead = store.beginTrial({"2026-12-14T08:00:00.000Z", "lawn", "{}", 0, 0, "", 0, "", "", "", ""});
        RowBatch b;
        b.trial = dead;
        b.poses.push_back(pose(t0, 52));
        b.events.push_back({t0 + 1'234'000, "state", 6, "running"});
        store.append(b);
        // A recorder process that is gone (pid that cannot exist on this machine).
        store.database().exec("UPDATE trials SET recorder_pid = 2147483000 WHERE id = " + std::to_string(dead));
    }
    SqliteTrialStore mine(path, {});
    QCOMPARE(mine.recoveredOnOpen(), std::vector<TrialId>{dead});
    const auto row = mine.trial(dead);
    QCOMPARE(row->outcome, std::string("interrupted"));
    QCOMPARE(row->endedUtc, isoUtcFromMicros(t0 + 1'234'000)); // from its last row
    QVERIFY(!row->error.empty());
    // A trial this (live) process records is never taken for an interrupted one.
    live = mine.beginTrial({});
    SqliteTrialStore other(path);
    QVERIFY(other.recoveredOnOpen().empty());
    QVERIFY(other.trial(live)->outcome.empty());
    mine.endTrial(live, {"", "completed", "", std::nullopt, std::nullopt, ""});
    QCOMPARE(other.trial(live)->outcome, std::string("completed"));
}

void TestRecordsStore::writerCommitNowIsDurableAndVisibleToReaders()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath("w.db").toStdString();
    RecordWriter writer(std::make_unique<SqliteTrialStore>(path));
    const TrialId id = writer.beginTrial({});
    QVERIFY(id > 0);
    SqliteTrialStore reader(path, {true});
    for (int i = 0; i < 500; ++i)
        writer.add(pose(1000 + i, 52));
    writer.add(CommandRow{2000, 400, "arm", "[1]", "operator"});
    QVERIFY(writer.commitNow());
    // Everything handed over before commitNow is in the file, seen by another connection.
    QCOMPARE(reader.counts(id).poses, std::int64_t(500));
    QCOMPARE(reader.counts(id).commands, std::int64_t(1));
    // Without commitNow the batch still commits by itself (every 100 ms).
    writer.add(EventRow{3000, "state", 6, "done"});
    QTRY_COMPARE_WITH_TIMEOUT(reader.counts(id).events, std::int64_t(1), 5000);
    QVERIFY(writer.commits() >= 2);
    QVERIFY(writer.endTrial({"", "completed", "", std::nullopt, std::nullopt, "{}"}));
    QCOMPARE(reader.trial(id)->outcome, std::string("completed"));
    // Rows without an open trial are dropped and counted, never written to another trial.
    writer.add(pose(5000, 1));
    QCOMPARE(writer.droppedRows(), std::uint64_t(1));
}

void TestRecordsStore::fullDiskStopsRecordingWithAMessage()
{
    QTemporaryDir dir;
    const QString path = dir.filePath("full.db");
    long long pages = 0;
    {
        SqliteTrialStore store(path.toStdString());
        pages = std::stoll(scalar(path.toStdString(), "PRAGMA page_count"));
    }
    TrialRecorder recorder;
    QSignalSpy failed(&recorder, &TrialRecorder::recordingFailed);
    TrialRecorder::Options options;
    options.store.maxPageCount = pages + 8; // a quota a few pages above the empty schema: SQLITE_FULL
    QVERIFY(recorder.open(path, options));
    const TrialId id = recorder.beginTrial({});
    QVERIFY(id > 0);
    QVERIFY(recorder.recordCommand({nowUtcMicros(), 400, "arm", "[1]", "operator"}));
    // Telemetry until the quota is reached; the caller's loop never stops or throws.
    QElapsedTimer clock;
    clock.start();
    int handed = 0;
    while (!recorder.hasFailed() && clock.elapsed() < 20000) {
        recorder.recordFrame(Direction::FromRobot, nowUtcMicros(), 33, 1, std::vector<std::uint8_t>(1000, 0x55));
        if (++handed % 100 == 0)
            recorder.commitNow();
    }
    QVERIFY(recorder.hasFailed());
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
    const QString message = failed.first().first().toString();
    QVERIFY2(message.contains(QLatin1String("full")) && message.contains(path), qPrintable(message));
    QVERIFY2(message.contains(QLatin1String("supervision continues")), qPrintable(message));
    // After the failure: calls return at once with false, nothing throws, no second signal.
    QElapsedTimer after;
    after.start();
    QVERIFY(!recorder.recordCommand({nowUtcMicros(), 300, "start", "[]", "operator"}));
    QVERIFY(!recorder.recordEvent({nowUtcMicros(), "state", 6, "x"}));
    for (int i = 0; i < 1000; ++i)
        recorder.recordPose(pose(nowUtcMicros(), 1));
    QVERIFY(after.elapsed() < 1000);
    QTest::qWait(300);
    QCOMPARE(failed.count(), 1);
    QVERIFY(recorder.writer()->droppedRows() >= 1000);
    // What was committed before is intact and readable.
    QCOMPARE(scalar(path.toStdString(), "PRAGMA integrity_check"), std::string("ok"));
    QCOMPARE(scalar(path.toStdString(), "SELECT COUNT(*) FROM commands WHERE name = 'arm'"), std::string("1"));
}

void TestRecordsStore::readOnlyFileIsRefusedClearly()
{
    QTemporaryDir dir;
    const QString path = dir.filePath("ro.db");
    { SqliteTrialStore store(path.toStdString()); }
    TrialRecorder recorder;
    QSignalSpy failed(&recorder, &TrialRecorder::recordingFailed);
    if (::geteuid() == 0) {
        // root writes through file permissions; a read-only open of the file stands in here (the
        // durability test mounts a real read-only filesystem when it can).
        TrialRecorder::Options o;
        o.store.readOnly = true;
        QVERIFY(recorder.open(path, o));
        QCOMPARE(recorder.beginTrial({}), TrialId(0));
        QTRY_COMPARE(failed.count(), 1);
        QVERIFY2(failed.first().first().toString().contains(QLatin1String("opened for reading")),
                 qPrintable(failed.first().first().toString()));
    } else {
        QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::ReadGroup);
        QVERIFY(!recorder.open(path));
        QCOMPARE(failed.count(), 1);
        QVERIFY2(failed.first().first().toString().contains(QLatin1String("read-only")), qPrintable(failed.first().first().toString()));
    }
    // Still usable as an object: nothing is recorded, nothing throws.
    recorder.recordPose(pose(1, 1));
    QVERIFY(!recorder.recordCommand({1, 400, "arm", "[1]", "operator"}));
}

void TestRecordsStore::listFiltersAndDelete()
{
    QTemporaryDir dir;
    SqliteTrialStore store(dir.filePath("l.db").toStdString());
    const TrialId a = store.beginTrial({"2026-12-01T10:00:00.000Z", "north", "{}", 0, 0, "sim 1", 1, "", "", "", ""});
    const TrialId b = store.beginTrial({"2026-12-02T10:00:00.000Z", "south", "{}", 0, 0, "rover 2", 2, "", "", "", ""});
    const TrialId c = store.beginTrial({"2026-12-03T10:00:00.000Z", "north", "{}", 0, 0, "rover 2", 2, "", "", "", ""});
    store.endTrial(a, {"2026-12-01T10:30:00.000Z", "completed", "", std::nullopt, 900.0, ""});
    store.endTrial(b, {"2026-12-02T10:30:00.000Z", "e-stopped", "e-stop", std::nullopt, std::nullopt, ""});
    QCOMPARE(store.listTrials().front().id, c); // newest first
    QCOMPARE(store.listTrials({"north", "", "", "", "", 0}).size(), std::size_t(2));
    QCOMPARE(store.listTrials({"north", "rover 2", "", "", "", 0}).size(), std::size_t(1));
    QCOMPARE(store.listTrials({"", "", "e-stopped", "", "", 0}).front().id, b);
    QCOMPARE(store.listTrials({"", "", "recording", "", "", 0}).front().id, c);
    QCOMPARE(store.listTrials({"", "", "", "2026-12-02T00:00:00Z", "2026-12-02T23:59:59Z", 0}).front().id, b);
    RowBatch rows;
    rows.trial = a;
    rows.poses.push_back(pose(1, 1));
    store.append(rows);
    store.setNote(a, "windy");
    // A trial's field version: the same GeoJSON reuses the latest version, a changed one adds one.
    const std::int64_t v1 = store.fieldVersionFor("north", "{\"a\":1}", 10);
    QCOMPARE(store.fieldVersionFor("north", "{\"a\":1}", 10), v1);
    const std::int64_t v2 = store.fieldVersionFor("north", "{\"a\":2}", 11);
    QVERIFY(v2 != v1);
    QCOMPARE(store.trial(a)->notes, std::string("windy"));
    // The rule the robot reported after the row was written replaces the defaults.
    store.setThresholds(a, R"({"frame_p":0.62,"moving_average":0.9,"window":10})");
    QCOMPARE(store.trial(a)->thresholdsJson, std::string(R"({"frame_p":0.62,"moving_average":0.9,"window":10})"));
    store.deleteTrial(a);
    QVERIFY(!store.trial(a));
    QCOMPARE(store.counts(a).poses, std::int64_t(0));
    QVERIFY_THROWS_EXCEPTION(parkbot::Error, store.deleteTrial(a));
    QVERIFY_THROWS_EXCEPTION(parkbot::Error, store.setNote(a, "x"));
    QVERIFY_THROWS_EXCEPTION(parkbot::Error, store.setThresholds(a, "{}"));
}

// Deleting the newest trial gave its id to the next one (SQLite's largest id + 1): a note or an
// export that named "trial 3" then named another trial. Ids are issued once now, also after a
// reopen, and a file migrated from v1 continues after its highest id.
void TestRecordsStore::regressionADeletedTrialsIdIsNotGivenAgain()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath("ids.db").toStdString();
    TrialId third = 0;
    {
        SqliteTrialStore store(path);
        store.beginTrial({"2026-12-01T10:00:00.000Z", "north", "{}", 0, 0, "sim 1", 1, "", "", "", ""});
        store.beginTrial({"2026-12-02T10:00:00.000Z", "north", "{}", 0, 0, "sim 1", 1, "", "", "", ""});
        third = store.beginTrial({"2026-12-03T10:00:00.000Z", "north", "{}", 0, 0, "sim 1", 1, "", "", "", ""});
        store.deleteTrial(third);
        const TrialId next = store.beginTrial({"2026-12-04T10:00:00.000Z", "south", "{}", 0, 0, "sim 1", 1, "", "", "", ""});
        QCOMPARE(next, third + 1);
        store.deleteTrial(next);
    }
    {
        SqliteTrialStore store(path);
        QCOMPARE(store.beginTrial({"2026-12-05T10:00:00.000Z", "south", "{}", 0, 0, "sim 1", 1, "", "", "", ""}), third + 2);
        QVERIFY(!store.trial(third));
    }
    const std::string v1 = dir.filePath("v1.db").toStdString();
    writeV1File(v1);
    SqliteTrialStore migrated(v1);
    migrated.deleteTrial(2);
    QCOMPARE(migrated.beginTrial({"2026-12-06T10:00:00.000Z", "lawn", "{}", 0, 0, "sim 1", 1, "", "", "", ""}), TrialId(3));
}

// Two processes opening an old file at once both read its version before either migrated; the
// second then ran the step again and failed ("table trial_ids already exists"). The version is
// read again under the write lock.
void TestRecordsStore::regressionAMigrationAnotherProcessRanFirstIsNotRunAgain()
{
    QTemporaryDir dir;
    Database db(dir.filePath("race.db").toStdString()); // migrated to the newest version
    QCOMPARE(db.userVersion(), Database::schemaVersion());
    migrate(db, Database::schemaVersion() - 1); // what the slower process had read
    QCOMPARE(db.userVersion(), Database::schemaVersion());
}

void TestRecordsStore::readerMidQueryDoesNotBlockTheWriter()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath("rw.db").toStdString();
    RecordWriter writer(std::make_unique<SqliteTrialStore>(path));
    const TrialId id = writer.beginTrial({});
    for (int i = 0; i < 100; ++i)
        writer.add(FrameRow{i, Direction::FromRobot, 0, 1, {0xFD}});
    QVERIFY(writer.commitNow());
    SqliteTrialStore reader(path, {true});
    int seen = 0;
    bool committedMeanwhile = false;
    qint64 commit_ms = -1;
    // The reader is in the middle of its query (a read transaction open) while the writer commits.
    reader.forEachFrame(id, [&](const FrameRow&) {
        if (seen++ == 0) {
            QElapsedTimer t;
            t.start();
            for (int i = 0; i < 1000; ++i)
                writer.add(pose(1000 + i, 52));
            committedMeanwhile = writer.commitNow();
            commit_ms = t.elapsed();
        }
    });
    QVERIFY(committedMeanwhile);
    QVERIFY2(commit_ms < 2000, qPrintable(QString::number(commit_ms))); // not the 5 s busy timeout
    QCOMPARE(seen, 100);                                               // the reader's snapshot
    QCOMPARE(reader.counts(id).poses, std::int64_t(1000));              // the next call sees the commit
}

void TestRecordsStore::commandThenRunsOnceCommitted()
{
    QTemporaryDir dir;
    const QString path = dir.filePath("then.db");
    TrialRecorder recorder;
    QVERIFY(recorder.open(path));
    const TrialId id = recorder.beginTrial({});
    SqliteTrialStore reader(path.toStdString(), {true});
    int calls = 0;
    std::int64_t seenByThen = -1;
    recorder.recordCommandThen({nowUtcMicros(), 400, "arm", "[1]", "operator"}, [&](bool committed) {
        ++calls;
        QVERIFY(committed);
        seenByThen = reader.counts(id).commands; // "send" here: it is already in the file
    });
    QCOMPARE(calls, 0); // never called from within: the caller's thread does not wait
    QTRY_COMPARE(calls, 1);
    QCOMPARE(seenByThen, std::int64_t(1));
}

// Found in an audit: the operator's count saved in the review window changed the figures shown
// there, but the trials table, `trials list` and `trials show` kept "-" (or the recorder's own).
void TestRecordsStore::regressionOperatorTruthIsTheTrialsTableIv()
{
    QTemporaryDir dir;
    SqliteTrialStore store(dir.filePath("f.db").toStdString());
    const GroundTruthRow counted{0, "", 5, 3, 5, 5, 3, 0, 0, 0, 0, 0, {}, {}, "counted by hand"};
    const TableIv expected = tableIvFromTruth(counted);
    QVERIFY(expected.total.has_value());
    // An interrupted trial without figures or duration.
    const TrialId a = store.beginTrial({});
    TrialEnd interrupted;
    interrupted.outcome = "interrupted";
    store.endTrial(a, interrupted);
    QVERIFY(!store.trial(a)->figures.total);
    store.setOperatorTruth(a, counted, {});
    auto row = store.trial(a);
    QCOMPARE(row->figures.items, 5);
    QCOMPARE(row->figures.pickedOfDetected, 3);
    QCOMPARE(*row->figures.total, *expected.total);
    QVERIFY(!row->duration_s); // the count has no duration: none invented
    // A trial with the recorder's own figures: the operator's count replaces them.
    const TrialId b = store.beginTrial({});
    TrialEnd own;
    own.outcome = "completed";
    own.duration_s = 700.0;
    TableIv f;
    f.items = 10;
    f.navigation = f.detection = f.pickup = f.total = 0.5;
    own.figures = f;
    store.endTrial(b, own);
    store.setOperatorTruth(b, counted, {});
    row = store.trial(b);
    QCOMPARE(row->figures.items, 5);
    QCOMPARE(*row->figures.total, *expected.total);
    QCOMPARE(*row->duration_s, 700.0);
}

QTEST_GUILESS_MAIN(TestRecordsStore)
#include "test_records_store.moc"
