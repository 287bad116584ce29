// The records database on a real SQLite file: creation, WAL, versioning, refusals.
#include "parkbot/core/error.hpp"
#include "parkbot/records/database.hpp"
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
    QCOMPARE(sqlite3_prepare_v2(again.handle(), "SELECT field_name, ended_utc, notes FROM trials ORDER BY id", -1, &s, nullptr),
             SQLITE_OK);
    QCOMPARE(sqlite3_step(s), SQLITE_ROW);
    QCOMPARE(QByteArray(reinterpret_cast<const char*>(sqlite3_column_text(s, 0))), QByteArray("lawn 'north'"));
    QCOMPARE(QByteArray(reinterpret_cast<const char*>(sqlite3_column_text(s, 1))), QByteArray("2026-12-13T09:20:00Z"));
    QCOMPARE(QByteArray(reinterpret_cast<const char*>(sqlite3_column_text(s, 2))), QByteArray(R"({"ok":true})"));
    QCOMPARE(sqlite3_step(s), SQLITE_ROW);
    QCOMPARE(sqlite3_column_type(s, 1), SQLITE_NULL); // the second trial never ended
    sqlite3_finalize(s);
}

QTEST_GUILESS_MAIN(TestRecords)
#include "test_records.moc"
