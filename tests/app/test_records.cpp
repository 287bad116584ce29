// The records database on a real SQLite file: creation, WAL, versioning, refusals.
#include "parkbot/core/error.hpp"
#include "parkbot/records/database.hpp"
#include "parkbot/records/field_library.hpp"
#include "parkbot/records/trial_rows.hpp"

#include <QFile>
#include <sqlite3.h>
#include <QTemporaryDir>
#include <QTest>

using parkbot::records::Database;

class TestRecords : public QObject {
    Q_OBJECT
private slots:
    void createsAndMigrates();
    void reopenKeepsData();
    void refusesNonDatabase();
    void refusesNewerSchema();
    void trialRowsBeginAndEnd();
    void fieldLibraryVersions();
    void fieldLibraryMissingVersionThrows();
};

void TestRecords::createsAndMigrates()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("station.db")).toStdString();
    Database db(path);
    QCOMPARE(db.userVersion(), Database::schemaVersion());
    QCOMPARE(db.journalMode(), std::string("wal"));
    QVERIFY(QFile::exists(QString::fromStdString(path)));
}

void TestRecords::reopenKeepsData()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("station.db")).toStdString();
    {
        Database db(path);
        db.exec("INSERT INTO trials(started_utc, field_name, field_geojson, software_version) "
                "VALUES ('2026-12-13T00:00:00Z', 'lawn', '{}', '0.1.0')");
    }
    Database again(path);
    QCOMPARE(again.userVersion(), Database::schemaVersion());
    // A second migration must not have run: the row is still there.
    QVERIFY_THROWS_EXCEPTION(parkbot::Error, again.exec("INSERT INTO trials(id, started_utc, field_name, field_geojson, "
                                                        "software_version) VALUES (1, 'x', 'y', 'z', 'v')"));
}

void TestRecords::refusesNonDatabase()
{
    QTemporaryDir dir;
    QFile f(dir.filePath(QStringLiteral("junk.db")));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray(4096, 'x'));
    f.close();
    try {
        Database db(f.fileName().toStdString());
        QFAIL("opened a file that is not a database");
    } catch (const parkbot::Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(f.fileName()), e.what());
    }
    // Nothing was written over it.
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray(4096, 'x'));
}

void TestRecords::refusesNewerSchema()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("future.db")).toStdString();
    {
        Database db(path);
        db.exec("PRAGMA user_version=" + std::to_string(Database::schemaVersion() + 5));
    }
    try {
        Database db(path);
        QFAIL("opened a newer schema");
    } catch (const parkbot::Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("newer")), e.what());
    }
}

void TestRecords::trialRowsBeginAndEnd()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("station.db")).toStdString();
    std::int64_t first = 0, second = 0;
    {
        Database db(path);
        // Text with quotes and a NUL-free JSON body goes in as it is (bound, never pasted into SQL).
        first = parkbot::records::beginTrial(db, {"2026-12-13T09:00:00Z", "lawn 'north'", R"({"type":"x"})", "0.1.0"});
        second = parkbot::records::beginTrial(db, {"2026-12-13T09:30:00Z", "lawn", "{}", "0.1.0"});
        QCOMPARE(second, first + 1);
        parkbot::records::endTrial(db, first, "2026-12-13T09:20:00Z", R"({"ok":true})");
        QVERIFY_THROWS_EXCEPTION(parkbot::Error, parkbot::records::endTrial(db, second + 10, "x", "y"));
    }
    Database again(path);
    sqlite3_stmt* s = nullptr;
    QCOMPARE(sqlite3_prepare_v2(again.handle(), "SELECT field_name, ended_utc, summary_json, outcome FROM trials ORDER BY id", -1,
                                &s, nullptr),
             SQLITE_OK);
    QCOMPARE(sqlite3_step(s), SQLITE_ROW);
    QCOMPARE(QByteArray(reinterpret_cast<const char*>(sqlite3_column_text(s, 0))), QByteArray("lawn 'north'"));
    QCOMPARE(QByteArray(reinterpret_cast<const char*>(sqlite3_column_text(s, 1))), QByteArray("2026-12-13T09:20:00Z"));
    QCOMPARE(QByteArray(reinterpret_cast<const char*>(sqlite3_column_text(s, 2))), QByteArray(R"({"ok":true})"));
    QCOMPARE(QByteArray(reinterpret_cast<const char*>(sqlite3_column_text(s, 3))), QByteArray("completed"));
    QCOMPARE(sqlite3_step(s), SQLITE_ROW);
    QCOMPARE(sqlite3_column_type(s, 1), SQLITE_NULL); // the second trial never ended
    sqlite3_finalize(s);
}

void TestRecords::fieldLibraryVersions()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("station.db")).toStdString();
    std::int64_t northId = 0;
    {
        Database db(path);
        parkbot::records::FieldLibrary lib(db);
        QVERIFY(lib.list().empty());
        const auto n1 = lib.saveVersion("north lawn", R"({"v":1})", 1200.5);
        QCOMPARE(n1.version, 1);
        QCOMPARE(n1.name, std::string("north lawn"));
        QVERIFY(n1.fieldId > 0);
        QVERIFY(n1.savedUtc.size() >= 20 && n1.savedUtc.back() == 'Z');
        const auto a1 = lib.saveVersion("allotments", R"({"v":"a"})", 50);
        const auto n2 = lib.saveVersion("north lawn", R"({"v":2})", 1300.0);
        QCOMPARE(n2.fieldId, n1.fieldId);
        QCOMPARE(n2.version, 2);
        QVERIFY(a1.fieldId != n1.fieldId);
        northId = n1.fieldId;
    }
    // Reopened: versions persist, list() gives the latest of each by name.
    Database db(path);
    parkbot::records::FieldLibrary lib(db);
    const auto all = lib.list();
    QCOMPARE(all.size(), std::size_t(2));
    QCOMPARE(all[0].name, std::string("allotments"));
    QCOMPARE(all[0].version, 1);
    QCOMPARE(all[1].name, std::string("north lawn"));
    QCOMPARE(all[1].version, 2);
    QCOMPARE(all[1].area_m2, 1300.0);
    const auto vs = lib.versions(northId);
    QCOMPARE(vs.size(), std::size_t(2));
    QCOMPARE(vs[0].version, 1);
    QCOMPARE(vs[0].area_m2, 1200.5);
    QCOMPARE(lib.geojson(northId, 1), std::string(R"({"v":1})"));
    QCOMPARE(lib.geojson(northId, 2), std::string(R"({"v":2})"));
    QCOMPARE(lib.latest("north lawn").version, 2);
    QCOMPARE(lib.latest("nowhere").fieldId, std::int64_t(0));
    QVERIFY(lib.versions(northId + 100).empty());
}

void TestRecords::fieldLibraryMissingVersionThrows()
{
    QTemporaryDir dir;
    Database db(dir.filePath(QStringLiteral("station.db")).toStdString());
    parkbot::records::FieldLibrary lib(db);
    const auto f = lib.saveVersion("lawn", "{}", 1);
    try {
        (void)lib.geojson(f.fieldId, 7);
        QFAIL("a missing version was returned");
    } catch (const parkbot::Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("no version 7")), e.what());
    }
    QVERIFY_THROWS_EXCEPTION(parkbot::Error, lib.saveVersion("", "{}", 1));
}

QTEST_GUILESS_MAIN(TestRecords)
#include "test_records.moc"
