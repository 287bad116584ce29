// The real `parkbot` executable: field check / convert, help, errors (DESIGN.md §8).
#include "process_run.hpp"
#include "test_data.hpp"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

using parkbot::test::runParkbot;
using Run = parkbot::test::ProcessResult;

} // namespace

class TestCliField : public QObject {
    Q_OBJECT
private slots:
    void helpListsEveryCommand();
    void checkPaperFieldJson();
    void malformedFieldFailsWithOneLine();
    void localOriginOption();
    void usageErrors();
    void convertThenCheck();
    void regressionSubcommandHelpNamesTheSubcommand();
    void regressionOutputsNeverOverwriteTheirInput();
    void regressionNanOptionsAreRefused();
    void regressionErrorsNameThePathOnce();
};

void TestCliField::helpListsEveryCommand()
{
    const Run r = runParkbot({QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    for (const char* cmd : {"field", "plan", "trial", "gnss", "rtcm", "ntrip", "mavlink", "trials", "classify",
                            "evaluate", "dataset", "train"})
        QVERIFY2(r.out.contains(QByteArray("\n  ") + cmd + ' '), cmd);
    const Run sub = runParkbot({QStringLiteral("field"), QStringLiteral("check"), QStringLiteral("--help")});
    QCOMPARE(sub.exitCode, 0);
    QVERIFY(sub.out.contains("--local-origin"));
    QVERIFY(sub.out.contains("--json"));
}

void TestCliField::checkPaperFieldJson()
{
    const Run r = runParkbot({QStringLiteral("field"), QStringLiteral("check"),
                           parkbot::test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")),
                           QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.out.count('\n'), 1); // exactly one JSON object on one line
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QVERIFY(std::abs(o[QStringLiteral("boundary_area_m2")].toDouble() - 44.79) < 0.01);
    QVERIFY(o[QStringLiteral("area_m2")].toDouble() < o[QStringLiteral("boundary_area_m2")].toDouble());
    QCOMPARE(o[QStringLiteral("boundary_vertices")].toInt(), 4);
    QCOMPARE(o[QStringLiteral("obstacles")].toInt(), 1);
    QVERIFY(o[QStringLiteral("problems")].isArray());
    QCOMPARE(o[QStringLiteral("valid")].toBool(), true);
}

void TestCliField::malformedFieldFailsWithOneLine()
{
    const QString strips = parkbot::test::sharedData(QStringLiteral("fields/f2c-strips.geojson"));
    const Run r = runParkbot({QStringLiteral("field"), QStringLiteral("check"), strips, QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 1);
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.contains("not closed"), r.err.constData());
    QVERIFY(r.err.contains(strips.toUtf8()));
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o[QStringLiteral("valid")].toBool(), false);
    QCOMPARE(o[QStringLiteral("problems")].toArray().size(), 3);
    QCOMPARE(o[QStringLiteral("problems")].toArray()[0].toObject()[QStringLiteral("code")].toString(),
             QStringLiteral("ring-not-closed"));

    const Run missing = runParkbot({QStringLiteral("field"), QStringLiteral("check"), QStringLiteral("/nonexistent/x.geojson")});
    QCOMPARE(missing.exitCode, 1);
    QVERIFY(missing.err.contains("/nonexistent/x.geojson: cannot open"));
}

void TestCliField::localOriginOption()
{
    const QString ring = parkbot::test::sharedData(QStringLiteral("fields/f2c-test_ring.json"));
    const Run refused = runParkbot({QStringLiteral("field"), QStringLiteral("check"), ring});
    QCOMPARE(refused.exitCode, 1);
    QVERIFY(refused.err.contains("--local-origin"));
    const Run ok = runParkbot({QStringLiteral("field"), QStringLiteral("check"), ring, QStringLiteral("--local-origin"),
                            QStringLiteral("52.0,5.0"), QStringLiteral("--json")});
    QCOMPARE(ok.exitCode, 0);
    const QJsonObject o = QJsonDocument::fromJson(ok.out).object();
    QVERIFY(std::abs(o[QStringLiteral("area_m2")].toDouble() - 36.0) < 1e-6);
    QCOMPARE(o[QStringLiteral("obstacles")].toInt(), 1);
    const Run bad = runParkbot({QStringLiteral("field"), QStringLiteral("check"), ring, QStringLiteral("--local-origin"),
                             QStringLiteral("95,5")});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY(bad.err.contains("'95,5' is not LAT,LON"));
}

void TestCliField::usageErrors()
{
    QCOMPARE(runParkbot({QStringLiteral("frobnicate")}).exitCode, 2);
    QCOMPARE(runParkbot({QStringLiteral("field"), QStringLiteral("check")}).exitCode, 2);
    const Run unknownOption = runParkbot({QStringLiteral("field"), QStringLiteral("check"), QStringLiteral("--nope"), QStringLiteral("x")});
    QCOMPARE(unknownOption.exitCode, 2);
    QVERIFY(unknownOption.err.contains("nope"));
}

void TestCliField::convertThenCheck()
{
    QTemporaryDir dir;
    const QString kml = dir.filePath(QStringLiteral("park.kml"));
    const Run c = runParkbot({QStringLiteral("field"), QStringLiteral("convert"),
                           parkbot::test::sharedData(QStringLiteral("fields/demo-park.geojson")), kml});
    QCOMPARE(c.exitCode, 0);
    const Run r = runParkbot({QStringLiteral("field"), QStringLiteral("check"), kml, QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o[QStringLiteral("obstacles")].toInt(), 4);
    QVERIFY(std::abs(o[QStringLiteral("area_m2")].toDouble() - 4166.78) < 0.01);
}

void TestCliField::regressionSubcommandHelpNamesTheSubcommand()
{
    // The usage line used to name the program by its build path (./build/bin/parkbot).
    const Run r = runParkbot({QStringLiteral("field"), QStringLiteral("check"), QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.startsWith("Usage: parkbot field check [options]"), r.out.left(80).constData());
}

// Found by a bad-input audit: `plan F --out F` (or --qgc-plan F, even on a read-only file) and
// `field convert F F` replaced the field by their output.
void TestCliField::regressionOutputsNeverOverwriteTheirInput()
{
    QTemporaryDir dir;
    const QString field = dir.filePath(QStringLiteral("lawn.geojson"));
    QVERIFY(QFile::copy(parkbot::test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")), field));
    QFile f(field);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();
    const QString viaDots = dir.filePath(QStringLiteral("sub/../lawn.geojson"));
    const QList<QStringList> runs{
        {QStringLiteral("plan"), field, QStringLiteral("--out"), field},
        {QStringLiteral("plan"), field, QStringLiteral("--qgc-plan"), viaDots},
        {QStringLiteral("plan"), field, QStringLiteral("--out"), dir.filePath(QStringLiteral("p.geojson")), QStringLiteral("--png"),
         dir.filePath(QStringLiteral("p.geojson"))},
        {QStringLiteral("field"), QStringLiteral("convert"), field, field},
    };
    for (const QStringList& args : runs) {
        const Run r = runParkbot(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("refusing to write over it"), r.err.constData());
    }
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
    QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("p.geojson"))));
}

// Found by a bad-input audit: "nan" parses as a number, and range checks such as v <= 0 let it
// through (`parkbot trial --speed-up nan` ran; parkbot-onboard started with it).
void TestCliField::regressionNanOptionsAreRefused()
{
    const QString field = parkbot::test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    for (const QStringList& args : QList<QStringList>{
             {QStringLiteral("plan"), field, QStringLiteral("--cell"), QStringLiteral("nan")},
             {QStringLiteral("plan"), field, QStringLiteral("--angle"), QStringLiteral("1e308")},
             {QStringLiteral("trial"), field, QStringLiteral("--speed-up"), QStringLiteral("nan")},
             {QStringLiteral("trial"), field, QStringLiteral("--battery-drain"), QStringLiteral("nan")}}) {
        const Run r = runParkbot(args, 20000);
        QVERIFY2(r.exitCode == 2, qPrintable(args.join(' ') + QStringLiteral(": ") + QString::fromUtf8(r.err)));
    }
    const Run onboard = parkbot::test::runProcess(parkbot::test::binary(QStringLiteral("parkbot-onboard")),
                                                  {QStringLiteral("--sim"), QStringLiteral("--field"), field,
                                                   QStringLiteral("--speed-up"), QStringLiteral("nan")},
                                                  20000);
    QVERIFY2(onboard.finished && onboard.exitCode == 2, onboard.err.constData());
    QVERIFY2(onboard.err.contains("--speed-up nan"), onboard.err.constData());
}

// Found by a bad-input audit: `plan` named the file twice ("f.geojson: f.geojson: feature 0:
// unknown role"), and a folder given as the field read "the file is empty".
void TestCliField::regressionErrorsNameThePathOnce()
{
    QTemporaryDir dir;
    const QString field = dir.filePath(QStringLiteral("f.geojson"));
    QFile f(field);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"role":"path"},)"
            R"("geometry":{"type":"Polygon","coordinates":[[[0,0],[0.001,0],[0.001,0.001],[0,0]]]}}]})");
    f.close();
    const Run r = runParkbot({QStringLiteral("plan"), field});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.count(field.toUtf8()) == 1 && r.err.contains("unknown role 'path'"), r.err.constData());
    for (const QStringList& args : {QStringList{QStringLiteral("plan"), dir.path()},
                                    QStringList{QStringLiteral("field"), QStringLiteral("check"), dir.path()}}) {
        const Run d = runParkbot(args);
        QCOMPARE(d.exitCode, 1);
        QVERIFY2(d.err.contains("is a folder, not a field file"), d.err.constData());
    }
}

QTEST_GUILESS_MAIN(TestCliField)
#include "test_cli_field.moc"
