// The records database on a real SQLite file: creation, WAL, versioning, refusals.
#include "parkbot/core/error.hpp"
#include "parkbot/records/database.hpp"

#include <QFile>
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

QTEST_GUILESS_MAIN(TestRecords)
#include "test_records.moc"
