// The real `parkbot plan` executable (DESIGN.md §8): JSON keys, GeoJSON and PNG output,
// determinism across processes, and each bad input as a one-line error with exit 1.
#include "process_run.hpp"
#include "test_data.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

using parkbot::test::runParkbot;
using Run = parkbot::test::ProcessResult;

QJsonObject parseOne(const QByteArray& out)
{
    QJsonParseError e{};
    const QJsonDocument d = QJsonDocument::fromJson(out, &e);
    if (e.error != QJsonParseError::NoError || !d.isObject() || out.trimmed().count('\n') != 0)
        return {};
    return d.object();
}

} // namespace

class TestCliPlan : public QObject {
    Q_OBJECT
private slots:
    void helpNamesEveryOption();
    void paperFieldJsonHasContractKeys();
    void sameDigestInTwoProcesses();
    void outWritesGeoJsonAndPng();
    void startOption();
    void badInput_data();
    void badInput();
};

void TestCliPlan::helpNamesEveryOption()
{
    const Run r = runParkbot({QStringLiteral("plan"), QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    for (const char* opt : {"--cell", "--pattern", "--angle", "--clearance", "--start", "--out", "--png", "--json"})
        QVERIFY2(r.out.contains(opt), opt);
}

void TestCliPlan::paperFieldJsonHasContractKeys()
{
    const QString field = parkbot::test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    const Run r = runParkbot({QStringLiteral("plan"), field, QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = parseOne(r.out);
    QVERIFY2(!o.isEmpty(), r.out.constData());
    for (const char* key : {"free_cells", "covered_cells", "coverage", "area_coverage", "length_m", "lower_bound_m",
                            "turns", "invalid_segments", "unreachable_cells", "waypoints", "plan_ms", "digest"})
        QVERIFY2(o.contains(QLatin1String(key)), key);
    QVERIFY(o.value(QStringLiteral("free_cells")).toInt() > 300);
    QCOMPARE(o.value(QStringLiteral("invalid_segments")).toInt(), 0);
    QVERIFY(o.value(QStringLiteral("coverage")).toDouble() >= 0.995);
    QCOMPARE(o.value(QStringLiteral("lower_bound_m")).toDouble(), o.value(QStringLiteral("free_cells")).toInt() * 0.3);
    QCOMPARE(o.value(QStringLiteral("digest")).toString().size(), 16);
}

void TestCliPlan::sameDigestInTwoProcesses()
{
    const QString field = parkbot::test::sharedData(QStringLiteral("fields/demo-park.geojson"));
    const QStringList args{QStringLiteral("plan"), field, QStringLiteral("--pattern"), QStringLiteral("spiral"),
                           QStringLiteral("--angle"), QStringLiteral("20"), QStringLiteral("--json")};
    const Run a = runParkbot(args);
    const Run b = runParkbot(args);
    QCOMPARE(a.exitCode, 0);
    QCOMPARE(b.exitCode, 0);
    QCOMPARE(parseOne(a.out).value(QStringLiteral("digest")), parseOne(b.out).value(QStringLiteral("digest")));
    QStringList scan = args;
    scan[3] = QStringLiteral("scan");
    QVERIFY(parseOne(runParkbot(scan).out).value(QStringLiteral("digest")) !=
            parseOne(a.out).value(QStringLiteral("digest")));
}

void TestCliPlan::outWritesGeoJsonAndPng()
{
    QTemporaryDir dir;
    const QString field = parkbot::test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    const QString out = dir.filePath(QStringLiteral("plan.geojson"));
    const QString png = dir.filePath(QStringLiteral("plan.png"));
    const Run r = runParkbot({QStringLiteral("plan"), field, QStringLiteral("--out"), out, QStringLiteral("--cells"),
                              QStringLiteral("--png"), png, QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject report = parseOne(r.out);
    QFile f(out);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
    const QJsonArray features = doc.value(QStringLiteral("features")).toArray();
    QVERIFY(features.size() >= 3);
    const QJsonObject path = features[0].toObject();
    QCOMPARE(path.value(QStringLiteral("properties")).toObject().value(QStringLiteral("role")).toString(),
             QStringLiteral("path"));
    const QJsonArray line = path.value(QStringLiteral("geometry")).toObject().value(QStringLiteral("coordinates")).toArray();
    QCOMPARE(line.size(), report.value(QStringLiteral("waypoints")).toInt());
    // [lon, lat] near the paper's field in Sunnyvale... wherever it is, a valid WGS84 pair.
    const QJsonArray first = line[0].toArray();
    QVERIFY(std::abs(first[0].toDouble()) <= 180.0 && std::abs(first[1].toDouble()) <= 90.0);
    QCOMPARE(line.first(), line.last()); // closed tour
    const QJsonArray covered = features[2].toObject().value(QStringLiteral("geometry")).toObject()
                                   .value(QStringLiteral("coordinates")).toArray();
    QCOMPARE(covered.size(), report.value(QStringLiteral("covered_cells")).toInt());
    QFile p(png);
    QVERIFY(p.open(QIODevice::ReadOnly));
    QVERIFY(p.read(8) == QByteArray("\x89PNG\r\n\x1a\n", 8));
}

void TestCliPlan::startOption()
{
    // The start is the free cell nearest the robot; the tour begins and ends there.
    const QString field = parkbot::test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("plan.geojson"));
    Run r = runParkbot({QStringLiteral("plan"), field, QStringLiteral("--out"), out, QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    QFile f(out);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonArray features = QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("features")).toArray();
    const QJsonArray line =
        features[0].toObject().value(QStringLiteral("geometry")).toObject().value(QStringLiteral("coordinates")).toArray();
    // Start at a waypoint in the middle of the tour: the new tour must start there.
    const QJsonArray mid = line[line.size() / 2].toArray();
    const QString latLon = QString::number(mid[1].toDouble(), 'f', 9) + QLatin1Char(',') + QString::number(mid[0].toDouble(), 'f', 9);
    r = runParkbot({QStringLiteral("plan"), field, QStringLiteral("--start"), latLon, QStringLiteral("--out"), out,
                    QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    f.close();
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonArray again = QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("features")).toArray()[0]
                                 .toObject().value(QStringLiteral("geometry")).toObject()
                                 .value(QStringLiteral("coordinates")).toArray();
    const QJsonArray s = again[0].toArray();
    QVERIFY(std::abs(s[0].toDouble() - mid[0].toDouble()) < 1e-8 && std::abs(s[1].toDouble() - mid[1].toDouble()) < 1e-8);
}

void TestCliPlan::badInput_data()
{
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("field");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("message");
    const QString paper = QStringLiteral("fields/paper-trial-field.geojson");
    QTest::newRow("cell 0.05") << QStringList{QStringLiteral("--cell"), QStringLiteral("0.05")} << paper << 1
                               << "is too small";
    QTest::newRow("cell not a number") << QStringList{QStringLiteral("--cell"), QStringLiteral("x")} << paper << 2
                                       << "--cell";
    QTest::newRow("too many cells") << QStringList{QStringLiteral("--cell"), QStringLiteral("0.051")}
                                    << QStringLiteral("fields/f2c-test1.xml") << 1 << "the smallest cell size that fits";
    QTest::newRow("start outside") << QStringList{QStringLiteral("--start"), QStringLiteral("10,10")} << paper << 1
                                   << "outside the field";
    QTest::newRow("smaller than a block") << QStringList{QStringLiteral("--cell"), QStringLiteral("4")} << paper << 1
                                          << "smaller than one 2x2 block";
    QTest::newRow("bad pattern") << QStringList{QStringLiteral("--pattern"), QStringLiteral("zigzag")} << paper << 2
                                 << "scan or spiral";
    QTest::newRow("refused field") << QStringList{} << QStringLiteral("fields/f2c-strips.geojson") << 1
                                   << "f2c-strips.geojson";
}

void TestCliPlan::badInput()
{
    QFETCH(QStringList, extra);
    QFETCH(QString, field);
    QFETCH(int, code);
    QFETCH(QString, message);
    const Run r = runParkbot(QStringList{QStringLiteral("plan"), parkbot::test::sharedData(field), QStringLiteral("--json")} + extra);
    QCOMPARE(r.exitCode, code);
    QVERIFY(r.out.isEmpty());
    QCOMPARE(r.err.trimmed().count('\n'), 0); // one line
    QVERIFY2(r.err.startsWith("parkbot plan: "), r.err.constData());
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
}

QTEST_GUILESS_MAIN(TestCliPlan)
#include "test_cli_plan.moc"
