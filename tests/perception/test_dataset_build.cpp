// parkbot dataset build (app/dataset) on a handful of the real grass photos: deterministic for a
// seed, split by photo, negatives clear of every box, manifest and files agree, clear errors.
#include "dataset_builder.hpp"
#include "patch_sampler.hpp"
#include "yolo_labels.hpp"

#include "parkbot/core/error.hpp"

#include "process_run.hpp"
#include "test_data.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <QCryptographicHash>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QHash>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

namespace {

namespace ds = parkbot::dataset;

// Photos of every family the shared set has (hard shadow, weather, dry, artificial turf, empty lawns).
const char* const kPhotos[] = {
    "Complex_0009_jpg.jpg", "Complex_0021_jpg.jpg", "Complex_0057_jpg.jpg", "captured_image_0_png.jpg",
    "captured_image_129_png.jpg", "captured_image_130_png.jpg", "captured_image_10_png.jpg", "IMG_7148_png.jpg",
    "IMG_7150_png.jpg", "shadow_0846_jpg.jpg", "weather_conditions_0048_jpg.jpg",
};

QString readAll(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll());
}

QList<QStringList> csvRows(const QString& path)
{
    QList<QStringList> rows;
    const QStringList lines = readAll(path).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    for (int i = 1; i < lines.size(); ++i) // skip the header
        rows << lines[i].split(QLatin1Char(','));
    return rows;
}

QByteArray treeDigest(const QString& root)
{
    QStringList files;
    QDirIterator it(root, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        files << QDir(root).relativeFilePath(it.next());
    files.sort();
    QCryptographicHash h(QCryptographicHash::Sha256);
    for (const QString& f : files) {
        h.addData(f.toUtf8());
        QFile file(QDir(root).absoluteFilePath(f));
        if (file.open(QIODevice::ReadOnly))
            h.addData(file.readAll());
    }
    return h.result().toHex();
}

} // namespace

class TestDatasetBuild : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void sameSeedSameBytesOtherSeedOtherDataset();
    void splitIsByPhotoAndWrittenDown();
    void negativesClearOfEveryBoxPositivesHoldOne();
    void manifestMatchesFiles();
    void shadowTagFollowsLuminance();
    void simulatorItemsAndDistractorsOnGrassCrops();
    void missingSourceIsAClearError();
    void badLabelLineNamesFileAndLine();
    void commandLineBuildsAndFailsWithOneLine();

private:
    QString build(const QString& name, std::uint64_t seed);
    QTemporaryDir tmp_;
    QString src_; // a folder of links to the chosen shared photos and their labels
    QString built_;
};

void TestDatasetBuild::initTestCase()
{
    QVERIFY(tmp_.isValid());
    src_ = tmp_.filePath(QStringLiteral("src"));
    QVERIFY(QDir().mkpath(src_ + QStringLiteral("/images")));
    QVERIFY(QDir().mkpath(src_ + QStringLiteral("/labels")));
    for (const char* photo : kPhotos) {
        const QString name = QString::fromLatin1(photo);
        const QString image = parkbot::test::sharedData(QStringLiteral("images/grass-objects/images/") + name);
        QVERIFY(!image.isEmpty());
        QVERIFY(QFile::link(image, src_ + QStringLiteral("/images/") + name));
        const QString stem = name.left(name.lastIndexOf(QLatin1Char('.')));
        const QString label = parkbot::test::sharedData(QStringLiteral("images/grass-objects/labels/") + stem + QStringLiteral(".txt"));
        QVERIFY(!label.isEmpty());
        QVERIFY(QFile::link(label, src_ + QStringLiteral("/labels/") + stem + QStringLiteral(".txt")));
    }
    built_ = build(QStringLiteral("a"), 7);
}

QString TestDatasetBuild::build(const QString& name, std::uint64_t seed)
{
    ds::BuildOptions o;
    o.seed = seed;
    o.size_px = 128; // smaller crops keep the test quick; the layout and draws are the same
    // Every set gets synthetic positives here, so the test sees them wherever they land.
    o.syntheticSets = {ds::Subset::Train, ds::Subset::Val, ds::Subset::Test};
    o.fractions = {0.5, 0.25};
    const QString out = tmp_.filePath(name);
    ds::buildDataset(src_.toStdString(), out.toStdString(), o);
    return out;
}

void TestDatasetBuild::sameSeedSameBytesOtherSeedOtherDataset()
{
    const QString again = build(QStringLiteral("b"), 7);
    QCOMPARE(treeDigest(again), treeDigest(built_));
    const QString other = build(QStringLiteral("c"), 8);
    QVERIFY(readAll(other + QStringLiteral("/manifest.csv")) != readAll(built_ + QStringLiteral("/manifest.csv")));
}

void TestDatasetBuild::splitIsByPhotoAndWrittenDown()
{
    const QList<QStringList> split = csvRows(built_ + QStringLiteral("/split.csv"));
    QCOMPARE(split.size(), static_cast<qsizetype>(std::size(kPhotos)));
    QHash<QString, QString> setOf, groupOf;
    QSet<QString> sets;
    for (const QStringList& row : split) {
        QCOMPARE(row.size(), 3);
        QVERIFY2(!setOf.contains(row[0]), qPrintable(row[0] + QStringLiteral(" listed twice")));
        setOf.insert(row[0], row[1]);
        groupOf.insert(row[0], row[2]);
        sets.insert(row[1]);
    }
    QVERIFY2(sets.size() >= 2, "the photos are spread over the sets");
    // A near-duplicate group never straddles two sets (captured_image_129/130 are one scene).
    QCOMPARE(groupOf.value(QStringLiteral("captured_image_130_png.jpg")), QStringLiteral("captured_image_129_png.jpg"));
    for (auto it = groupOf.cbegin(); it != groupOf.cend(); ++it)
        QCOMPARE(setOf.value(it.key()), setOf.value(it.value()));
    // Every crop's set is its photo's set: no photo in two sets.
    const QList<QStringList> manifest = csvRows(built_ + QStringLiteral("/manifest.csv"));
    QVERIFY(manifest.size() > 50);
    for (const QStringList& row : manifest) {
        QVERIFY2(setOf.contains(row[3]), qPrintable(row[3]));
        QCOMPARE(row[2], setOf.value(row[3]));
        QVERIFY(row[0].startsWith(row[2] + QLatin1Char('/')));
    }
}

void TestDatasetBuild::negativesClearOfEveryBoxPositivesHoldOne()
{
    int negatives = 0, positives = 0;
    for (const QStringList& row : csvRows(built_ + QStringLiteral("/manifest.csv"))) {
        const QString stem = row[3].left(row[3].lastIndexOf(QLatin1Char('.')));
        const cv::Mat photo = cv::imread((src_ + QStringLiteral("/images/") + row[3]).toStdString());
        QVERIFY(!photo.empty());
        const auto boxes = ds::readYoloLabels((src_ + QStringLiteral("/labels/") + stem + QStringLiteral(".txt")).toStdString(),
                                              photo.cols, photo.rows);
        const cv::Rect2d crop(row[4].toInt(), row[5].toInt(), row[6].toInt(), row[6].toInt());
        QVERIFY(crop.x >= 0 && crop.y >= 0 && crop.x + crop.width <= photo.cols && crop.y + crop.height <= photo.rows);
        if (row[7] == QLatin1String("grass") || row[7] != QLatin1String("object")) {
            // Negatives, and the grass under synthetic items: no labelled object anywhere in it.
            for (const auto& b : boxes)
                QVERIFY2((crop & b.box_px).area() == 0, qPrintable(row[0] + QStringLiteral(" overlaps a box")));
            negatives += row[1] == QLatin1String("no-trash") ? 1 : 0;
            if (row[1] == QLatin1String("no-trash") && row[7] != QLatin1String("grass")) // a simulated distractor
                QVERIFY2(row[7].startsWith(QLatin1String("sim-")) && row[8].contains(QLatin1String("distractor")),
                         qPrintable(row.join(QLatin1Char(','))));
        } else {
            QCOMPARE(row[1], QStringLiteral("trash"));
            const bool holdsOne = std::any_of(boxes.begin(), boxes.end(), [&](const ds::LabelledBox& b) {
                return (crop & b.box_px).area() >= b.box_px.area() - 1e-6;
            });
            QVERIFY2(holdsOne, qPrintable(row[0] + QStringLiteral(" holds no whole object")));
            ++positives;
        }
    }
    QVERIFY2(negatives >= 20, qPrintable(QString::number(negatives)));
    QVERIFY2(positives >= 20, qPrintable(QString::number(positives)));
}

void TestDatasetBuild::manifestMatchesFiles()
{
    QSet<QString> listed;
    QSet<QString> tags;
    for (const QStringList& row : csvRows(built_ + QStringLiteral("/manifest.csv"))) {
        QCOMPARE(row.size(), 9);
        QVERIFY2(!listed.contains(row[0]), qPrintable(row[0]));
        listed.insert(row[0]);
        QCOMPARE(row[0].section(QLatin1Char('/'), 1, 1), row[1]); // the folder is the label
        for (const QString& t : row[8].split(QLatin1Char(';'), Qt::SkipEmptyParts))
            tags.insert(t);
        if (row[7] != QLatin1String("object") && row[7] != QLatin1String("grass"))
            QVERIFY(row[8].contains(QLatin1String("synthetic")));
    }
    QVERIFY2(tags.contains(QStringLiteral("synthetic")) && tags.contains(QStringLiteral("shadow")), "tags are used");
    QSet<QString> onDisk;
    for (const char* set : {"train", "val", "test"})
        for (const char* label : {"trash", "no-trash"}) {
            const QString folder = QStringLiteral("%1/%2/%3").arg(built_, QLatin1String(set), QLatin1String(label));
            QVERIFY2(QDir(folder).exists(), qPrintable(folder));
            for (const QString& f : QDir(folder).entryList(QDir::Files)) {
                onDisk.insert(QStringLiteral("%1/%2/%3").arg(QLatin1String(set), QLatin1String(label), f));
            }
        }
    QCOMPARE(onDisk, listed);
    const cv::Mat one = cv::imread((built_ + QLatin1Char('/') + *listed.cbegin()).toStdString());
    QCOMPARE(one.cols, 128);
    QCOMPARE(one.rows, 128);
}

void TestDatasetBuild::simulatorItemsAndDistractorsOnGrassCrops()
{
    // Every trash kind of the simulator as a positive, every distractor kind as a negative, each
    // pasted on one of the photo's grass crops (the same square as a written grass negative) and
    // visibly changing it.
    QHash<QString, QString> grassCropAt; // photo + square -> grass negative file
    const QList<QStringList> rows = csvRows(built_ + QStringLiteral("/manifest.csv"));
    for (const QStringList& row : rows)
        if (row[7] == QLatin1String("grass"))
            grassCropAt.insert(row.mid(3, 4).join(QLatin1Char(',')), row[0]);
    QSet<QString> trashKinds, distractorKinds;
    for (const QStringList& row : rows) {
        if (!row[7].startsWith(QLatin1String("sim-")))
            continue;
        QVERIFY(row[8].contains(QLatin1String("synthetic")));
        const bool distractor = row[8].contains(QLatin1String("distractor"));
        QCOMPARE(row[1], distractor ? QStringLiteral("no-trash") : QStringLiteral("trash"));
        (distractor ? distractorKinds : trashKinds).insert(row[7]);
        const QString grass = grassCropAt.value(row.mid(3, 4).join(QLatin1Char(',')));
        QVERIFY2(!grass.isEmpty(), qPrintable(row[0] + QStringLiteral(": not on a written grass crop")));
        const cv::Mat a = cv::imread((built_ + QLatin1Char('/') + row[0]).toStdString());
        const cv::Mat b = cv::imread((built_ + QLatin1Char('/') + grass).toStdString());
        cv::Mat diff;
        cv::absdiff(a, b, diff);
        cv::Mat grey;
        cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
        // Beyond JPEG noise on a few dozen pixels: a bottle cap, the smallest item, is a tenth of the
        // 128 px side (about 100 px), and drawn pale on pale grass it may differ by little.
        QVERIFY2(cv::countNonZero(grey > 25) >= 25, qPrintable(row[0] + QStringLiteral(" looks like its grass")));
    }
    QCOMPARE(trashKinds, (QSet<QString>{QStringLiteral("sim-bottle"), QStringLiteral("sim-can"), QStringLiteral("sim-wrapper"),
                                        QStringLiteral("sim-cup"), QStringLiteral("sim-paper-bag"),
                                        QStringLiteral("sim-bottle-cap"), QStringLiteral("sim-napkin")}));
    QCOMPARE(distractorKinds, (QSet<QString>{QStringLiteral("sim-leaf"), QStringLiteral("sim-twig"), QStringLiteral("sim-flower")}));
}

void TestDatasetBuild::shadowTagFollowsLuminance()
{
    // A uniform lawn, then the same lawn with its left half in shade (40 % of the light).
    cv::Mat lawn(200, 200, CV_8UC3, cv::Scalar(60, 150, 90));
    cv::randn(lawn, cv::Scalar(60, 150, 90), cv::Scalar(12, 12, 12));
    ds::PhotoLuminance lit = ds::analyseLuminance(lawn);
    ds::Patch p;
    p.rect_px = cv::Rect(50, 50, 100, 100);
    ds::measurePatch(lit, p);
    QVERIFY(!p.shadow);
    cv::Mat shaded = lawn.clone();
    // The left 40 % in shade: the photo's median (its reference) stays on the lit lawn.
    shaded(cv::Rect(0, 0, 80, 200)) *= 0.4;
    const ds::PhotoLuminance lum = ds::analyseLuminance(shaded);
    ds::Patch q;
    q.rect_px = cv::Rect(40, 50, 100, 100); // 40 % of it shaded
    ds::measurePatch(lum, q);
    QVERIFY2(q.shadow, qPrintable(QString::number(q.darkShare)));
    QVERIFY(q.darkShare > 0.3 && q.darkShare < 0.5);
}

void TestDatasetBuild::missingSourceIsAClearError()
{
    const QString missing = tmp_.filePath(QStringLiteral("no-such-photos"));
    try {
        ds::buildDataset(missing.toStdString(), tmp_.filePath(QStringLiteral("never")).toStdString(), {});
        QFAIL("a missing SRC must throw");
    } catch (const parkbot::Error& e) {
        const QString what = QString::fromStdString(e.what());
        QVERIFY2(what.contains(missing) && what.contains(QLatin1String("no such folder")), qPrintable(what));
    }
    QVERIFY(!QFileInfo::exists(tmp_.filePath(QStringLiteral("never"))));
}

void TestDatasetBuild::badLabelLineNamesFileAndLine()
{
    const QString bad = tmp_.filePath(QStringLiteral("bad"));
    QVERIFY(QDir().mkpath(bad + QStringLiteral("/images")));
    QVERIFY(QDir().mkpath(bad + QStringLiteral("/labels")));
    QVERIFY(QFile::link(src_ + QStringLiteral("/images/Complex_0009_jpg.jpg"), bad + QStringLiteral("/images/Complex_0009_jpg.jpg")));
    QFile label(bad + QStringLiteral("/labels/Complex_0009_jpg.txt"));
    QVERIFY(label.open(QIODevice::WriteOnly));
    label.write("0 0.5 0.5 0.2 0.2\n0 0.5 0.5 0.2\n");
    label.close();
    try {
        ds::buildDataset(bad.toStdString(), tmp_.filePath(QStringLiteral("bad-out")).toStdString(), {});
        QFAIL("a malformed label line must throw");
    } catch (const parkbot::Error& e) {
        const QString what = QString::fromStdString(e.what());
        QVERIFY2(what.contains(QLatin1String("Complex_0009_jpg.txt:2:")) && what.contains(QLatin1String("5 fields")),
                 qPrintable(what));
    }
    // A value that is not a number, and a box past the image, each name their line.
    QVERIFY_THROWS_EXCEPTION(parkbot::Error, ds::parseYoloLabels("0 0.5 x 0.1 0.1\n", "l.txt", 100, 100));
    try {
        ds::parseYoloLabels("\n0 0.5 0.5 0.1 0.1\n0 1.5 0.5 0.1 0.1\n", "l.txt", 100, 100);
        QFAIL("out of range");
    } catch (const parkbot::Error& e) {
        QVERIFY2(QString::fromStdString(e.what()).startsWith(QLatin1String("l.txt:3: box centre")), e.what());
    }
}

void TestDatasetBuild::commandLineBuildsAndFailsWithOneLine()
{
    const QString out = tmp_.filePath(QStringLiteral("cli"));
    const auto ok = parkbot::test::runParkbot({QStringLiteral("dataset"), QStringLiteral("build"), src_, out,
                                               QStringLiteral("--seed"), QStringLiteral("7"), QStringLiteral("--size"),
                                               QStringLiteral("64"), QStringLiteral("--json")},
                                              120000);
    QVERIFY2(ok.exitCode == 0, ok.err.constData());
    QVERIFY(ok.out.contains("\"crops\""));
    QVERIFY(QFileInfo::exists(out + QStringLiteral("/split.csv")));
    // Not empty now: refused without --replace, replaced with it.
    const auto again = parkbot::test::runParkbot({QStringLiteral("dataset"), QStringLiteral("build"), src_, out});
    QCOMPARE(again.exitCode, 1);
    QVERIFY2(again.err.contains("not empty"), again.err.constData());
    const auto missing = parkbot::test::runParkbot(
        {QStringLiteral("dataset"), QStringLiteral("build"), tmp_.filePath(QStringLiteral("nowhere")), tmp_.filePath(QStringLiteral("x"))});
    QCOMPARE(missing.exitCode, 1);
    QCOMPARE(missing.err.count('\n'), 1);
    QVERIFY2(missing.err.startsWith("parkbot dataset build: ") && missing.err.contains("nowhere"), missing.err.constData());
    const auto usage = parkbot::test::runParkbot({QStringLiteral("dataset"), QStringLiteral("build"), src_});
    QCOMPARE(usage.exitCode, 2);
}

QTEST_GUILESS_MAIN(TestDatasetBuild)
#include "test_dataset_build.moc"
