// The learned-classifier backend on a real (tiny) ONNX network: loading, the card's checks with
// their one-line errors, forward passes against the closed form the fixture was built with
// (tests/perception/data/make_fixture_model.py), tiling and shadow normalisation, the factory,
// the model's identity and its STATUSTEXT, and the evaluation metrics on a folder made here.
#include "test_data.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/perception/classifier_factory.hpp"
#include "parkbot/perception/evaluation.hpp"
#include "parkbot/perception/frame_preprocessing.hpp"
#include "parkbot/perception/model_card.hpp"
#include "parkbot/perception/onnx_classifier.hpp"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <functional>
#include <random>

using namespace parkbot;
using namespace parkbot::perception;

namespace {

QString fixture(const char* name) { return test::sourceFile(QStringLiteral("tests/perception/data/") + name); }

QByteArray readAll(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

void writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly | QIODevice::Truncate), qPrintable(path));
    f.write(bytes);
}

/// The fixture's p(trash) for a frame of mean channels r, g, b in [0, 1] (its closed form).
double closedForm(double r, double g, double b)
{
    const double d = 10.0 * (r - g) + 10.0 * (b - g) + 2.0;
    return 1.0 / (1.0 + std::exp(-d));
}

cv::Mat solid(int b, int g, int r) { return cv::Mat(kFrameSize_px, kFrameSize_px, CV_8UC3, cv::Scalar(b, g, r)); }

/// The message of the parkbot::Error fn throws ("" when it throws none).
QString errorOf(const std::function<void()>& fn)
{
    try {
        fn();
    } catch (const Error& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestOnnxClassifier : public QObject {
    Q_OBJECT

private slots:
    void loadsAndMatchesTheClosedForm()
    {
        const QString model = fixture("fixture_tiny.onnx");
        OnnxClassifier c(model.toStdString());
        QCOMPARE(c.name(), std::string("fixture-tiny"));
        QCOMPARE(c.card().inputWidth_px, 32);
        std::mt19937 rng(13);
        std::uniform_int_distribution<int> channel(0, 255);
        for (int i = 0; i < 25; ++i) {
            const int b = channel(rng), g = channel(rng), r = channel(rng);
            const double p = c.trashProbability(solid(b, g, r));
            QVERIFY2(std::abs(p - closedForm(r / 255.0, g / 255.0, b / 255.0)) < 1e-4,
                     qPrintable(QStringLiteral("bgr %1 %2 %3: p %4").arg(b).arg(g).arg(r).arg(p)));
        }
        // Same frame, same p, bit for bit (no state carried between frames).
        cv::Mat noisy(kFrameSize_px, kFrameSize_px, CV_8UC3);
        cv::randu(noisy, 0, 255);
        const double first = c.trashProbability(noisy);
        c.trashProbability(solid(255, 255, 255));
        QCOMPARE(c.trashProbability(noisy), first);
        // The card's own record of torch's answer for grass green agrees with OpenCV's.
        const auto metrics = QJsonDocument::fromJson(QByteArray::fromStdString(c.card().metricsJson)).object();
        QVERIFY(std::abs(c.trashProbability(solid(51, 153, 51)) - metrics.value("p_trash_rgb_0.2_0.6_0.2").toDouble()) < 1e-4);
        QVERIFY(!c.lastTrashOffset());
    }

    void identityIsTheSha256OfTheBytes()
    {
        const QString model = fixture("fixture_tiny.onnx");
        const OnnxClassifier c(model.toStdString());
        const QByteArray expected = QCryptographicHash::hash(readAll(model), QCryptographicHash::Sha256).toHex();
        QCOMPARE(QString::fromStdString(c.identity().hash), QStringLiteral("sha256:") + QString::fromLatin1(expected));
        QCOMPARE(c.identity().name, std::string("fixture-tiny"));

        const std::string text = modelStatusText(c.identity());
        QVERIFY(text.size() <= kStatusTextMax);
        QCOMPARE(QString::fromStdString(text), QStringLiteral("model fixture-tiny sha256:") + expected.left(16));
        const auto heard = parseModelStatusText(text);
        QVERIFY(heard);
        QCOMPARE(heard->name, std::string("fixture-tiny"));
        QCOMPARE(QString::fromStdString(heard->hash), QStringLiteral("sha256:") + expected.left(16));
        QCOMPARE(parseModelStatusText("model colour")->describe(), std::string("colour"));
        QVERIFY(!parseModelStatusText("mission started"));
        QVERIFY(!parseModelStatusText("model x sha256:NOTHEX"));
        // A long name is cut so that the hash still fits.
        const std::string longText = modelStatusText({std::string(80, 'n'), c.identity().hash});
        QCOMPARE(longText.size(), kStatusTextMax);
        QVERIFY(parseModelStatusText(longText));
    }

    void brokenCardsGiveOneLineNamingTheField_data()
    {
        QTest::addColumn<QString>("find");
        QTest::addColumn<QString>("replace");
        QTest::addColumn<QString>("expected");
        QTest::newRow("missing threshold") << "\"threshold\": 0.5," << "" << "threshold: missing";
        QTest::newRow("missing input.std") << "\"std\": [" << "\"spread\": [" << "input.std: missing";
        QTest::newRow("bad JSON") << "\"name\": \"fixture-tiny\"," << "\"name\": \"fixture-tiny\"" << "not valid JSON";
        QTest::newRow("wrong input size") << "\"width\": 32" << "\"width\": 64" << "input.width/height: the card says 64x32 but the network takes 1x3x32x32";
        QTest::newRow("channel order") << "\"RGB\"" << "\"YUV\"" << "input.channel_order";
        QTest::newRow("layout") << "\"softmax\"" << "\"sigmoid\"" << "output.layout: the network gives 2 value(s)";
        QTest::newRow("trash index") << "\"trash_index\": 1" << "\"trash_index\": 2" << "output.trash_index";
        QTest::newRow("zero std") << "\"std\": [\n      1.0" << "\"std\": [\n      0.0" << "input.std[0]: must be > 0";
        QTest::newRow("threshold range") << "\"threshold\": 0.5" << "\"threshold\": 1.5" << "threshold: value 1.5 is outside";
    }
    void brokenCardsGiveOneLineNamingTheField()
    {
        QFETCH(QString, find);
        QFETCH(QString, replace);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        const QString model = dir.filePath("m.onnx"), card = dir.filePath("m.card.json");
        writeAll(model, readAll(fixture("fixture_tiny.onnx")));
        QByteArray text = readAll(fixture("fixture_tiny.card.json"));
        QVERIFY2(text.contains(find.toUtf8()), qPrintable(find));
        text.replace(find.toUtf8(), replace.toUtf8());
        writeAll(card, text);
        const QString message = errorOf([&] { OnnxClassifier c(model.toStdString()); });
        QVERIFY2(message.contains(expected), qPrintable(message));
        QVERIFY2(!message.contains('\n'), qPrintable(message));
        QVERIFY2(message.contains(expected.startsWith("input.width") ? card : QStringLiteral("m.card.json")), qPrintable(message));
    }

    void modelsThatCannotLoadAreRefusedInOneLine()
    {
        QTemporaryDir dir;
        // No card beside the model.
        const QString bare = dir.filePath("bare.onnx");
        writeAll(bare, readAll(fixture("fixture_tiny.onnx")));
        QString m = errorOf([&] { OnnxClassifier c(bare.toStdString()); });
        QVERIFY2(m.contains("bare.card.json: cannot read the model card"), qPrintable(m));
        // Not an ONNX file at all (with a good card), and an empty one.
        const QString text = dir.filePath("text.onnx");
        writeAll(text, "this is not a protobuf\n");
        writeAll(dir.filePath("text.card.json"), readAll(fixture("fixture_tiny.card.json")));
        m = errorOf([&] { OnnxClassifier c(text.toStdString()); });
        QVERIFY2(m.contains("text.onnx: OpenCV cannot import this ONNX model"), qPrintable(m));
        QVERIFY(!m.contains('\n'));
        const QString empty = dir.filePath("empty.onnx");
        writeAll(empty, "");
        writeAll(dir.filePath("empty.card.json"), readAll(fixture("fixture_tiny.card.json")));
        m = errorOf([&] { OnnxClassifier c(empty.toStdString()); });
        QVERIFY2(m.startsWith(empty + ": "), qPrintable(m));
        QVERIFY(!m.contains('\n'));
        // A real export OpenCV 4.6 refuses: ReLU6 at opset 11 is a 3-input Clip.
        const QString relu6 = fixture("fixture_relu6_opset11.onnx");
        m = errorOf([&] { OnnxClassifier c(relu6.toStdString()); });
        QVERIFY2(m.contains("OpenCV cannot import this ONNX model"), qPrintable(m));
        QVERIFY(!m.contains('\n'));
        // A missing file is a missing file, not a missing card.
        m = errorOf([&] { OnnxClassifier c(dir.filePath("none.onnx").toStdString()); });
        QVERIFY2(m.contains("none.onnx: cannot read the model file"), qPrintable(m));
    }

    void wrongFramesAreRefused()
    {
        OnnxClassifier c(fixture("fixture_tiny.onnx").toStdString());
        const QString m = errorOf([&] { c.trashProbability(cv::Mat(100, 100, CV_8UC3, cv::Scalar(0))); });
        QVERIFY2(m.contains("300x300"), qPrintable(m));
    }

    void tilingFindsASmallItemAndWhereItIs()
    {
        OnnxClassifier c(fixture("fixture_tiny.onnx").toStdString());
        // A grass frame with a small red square near its top-right corner: too small a share of
        // the whole frame to pass the threshold, most of one crop.
        cv::Mat frame = solid(51, 153, 51);
        cv::rectangle(frame, cv::Rect(220, 20, 60, 60), cv::Scalar(0, 0, 255), cv::FILLED);
        const double whole = c.trashProbability(frame);
        QVERIFY2(whole < 0.5, qPrintable(QString::number(whole)));
        c.setTiling({2, 0.3});
        const double tiled = c.trashProbability(frame);
        QVERIFY2(tiled > 0.5 && tiled > whole, qPrintable(QString::number(tiled)));
        const auto offset = c.lastTrashOffset();
        QVERIFY(offset);
        QVERIFY2(offset->x > 0.2 && offset->y > 0.2, qPrintable(QStringLiteral("%1 %2").arg(offset->x).arg(offset->y)));
        // A network exported with its batch fixed at 1 gets the crops one at a time: same answer.
        OnnxClassifier one(fixture("fixture_batch1.onnx").toStdString());
        one.setTiling({2, 0.3});
        QVERIFY(std::abs(one.trashProbability(frame) - tiled) < 1e-6);
        QVERIFY(one.lastTrashOffset() && *one.lastTrashOffset() == *offset);
        QVERIFY(std::abs(one.trashProbability(frame) - tiled) < 1e-6);
        // The regions: the whole frame, then the crops, inside the frame and overlapping.
        const auto regions = classificationRegions({300, 300}, {3, 0.5});
        QCOMPARE(regions.size(), std::size_t(10));
        QCOMPARE(regions[0], cv::Rect(0, 0, 300, 300));
        QCOMPARE(regions[1], cv::Rect(0, 0, 150, 150));
        QCOMPARE(regions[9], cv::Rect(150, 150, 150, 150));
        QCOMPARE(regions[2], cv::Rect(75, 0, 150, 150));
    }

    void shadowNormalisationFlattensAShadow()
    {
        // Half the grass in shadow, with a small pale item in the lit half.
        cv::Mat frame = solid(60, 160, 70);
        frame(cv::Rect(0, 0, 150, 300)).setTo(cv::Scalar(25, 70, 30));
        cv::circle(frame, {225, 150}, 15, cv::Scalar(230, 230, 230), cv::FILLED);
        const cv::Mat flat = normaliseShadows(frame);
        QCOMPARE(flat.size(), frame.size());
        QCOMPARE(flat.type(), CV_8UC3);
        cv::Mat grayBefore, grayAfter;
        cv::cvtColor(frame, grayBefore, cv::COLOR_BGR2GRAY);
        cv::cvtColor(flat, grayAfter, cv::COLOR_BGR2GRAY);
        const double shadeGapBefore = cv::mean(grayBefore(cv::Rect(180, 20, 100, 60)))[0] - cv::mean(grayBefore(cv::Rect(20, 20, 100, 60)))[0];
        const double shadeGapAfter = cv::mean(grayAfter(cv::Rect(180, 20, 100, 60)))[0] - cv::mean(grayAfter(cv::Rect(20, 20, 100, 60)))[0];
        QVERIFY2(std::abs(shadeGapAfter) < 0.5 * std::abs(shadeGapBefore),
                 qPrintable(QStringLiteral("%1 -> %2").arg(shadeGapBefore).arg(shadeGapAfter)));
        // The item still stands out of its surroundings.
        QVERIFY(grayAfter.at<std::uint8_t>(150, 225) > grayAfter.at<std::uint8_t>(150, 270) + 40);
        QVERIFY(!errorOf([] { normaliseShadows(cv::Mat()); }).isEmpty());
    }

    void factoryNamesColourDefaultAndFiles()
    {
        const LoadedClassifier colour = makeClassifier("colour");
        QCOMPARE(colour.identity.describe(), std::string("colour"));
        QVERIFY(colour.classifier);
        const LoadedClassifier file = makeClassifier(fixture("fixture_tiny.onnx").toStdString());
        QCOMPARE(file.identity.name, std::string("fixture-tiny"));
        QVERIFY(QString::fromStdString(file.identity.describe()).startsWith("fixture-tiny sha256:"));
        // "default" looks in PARKBOT_MODEL_DIR first.
        QTemporaryDir dir;
        writeAll(dir.filePath("parkbot-default.onnx"), readAll(fixture("fixture_tiny.onnx")));
        writeAll(dir.filePath("parkbot-default.card.json"), readAll(fixture("fixture_tiny.card.json")));
        qputenv("PARKBOT_MODEL_DIR", dir.path().toUtf8());
        QCOMPARE(QString::fromStdString(defaultModelPath()), dir.filePath("parkbot-default.onnx"));
        QCOMPARE(makeClassifier("default").identity, file.identity);
        qunsetenv("PARKBOT_MODEL_DIR");
        QVERIFY(!errorOf([] { makeClassifier(""); }).isEmpty());
    }

    void metricsAndIntervals()
    {
        // Wilson 95 %: 8 of 10 -> [0.490, 0.943] (Newcombe 1998's worked values), 0 of 10 -> [0, 0.278].
        Interval i = wilsonInterval(8, 10);
        QVERIFY(std::abs(i.low - 0.4902) < 5e-4 && std::abs(i.high - 0.9433) < 5e-4);
        i = wilsonInterval(0, 10);
        QVERIFY(i.low == 0.0 && std::abs(i.high - 0.2775) < 5e-4);
        // AUC from ranks, ties half: scores of positives {0.9, 0.4, 0.4}, negatives {0.4, 0.1}.
        const BinaryMetrics m = binaryMetrics({true, true, true, false, false}, {0.9, 0.4, 0.4, 0.4, 0.1}, 0.5);
        QCOMPARE(m.tp, 1);
        QCOMPARE(m.fn, 2);
        QCOMPARE(m.tn, 2);
        QCOMPARE(m.fp, 0);
        // Pairs: 0.9 beats both (2); each 0.4 ties one and beats one (1.5 each) -> 5 / 6.
        QVERIFY(std::abs(m.auc - 5.0 / 6.0) < 1e-12);
        QVERIFY(std::abs(m.balancedAccuracy() - 0.5 * (1.0 / 3.0 + 1.0)) < 1e-12);
        QCOMPARE(m.precision(), 1.0);
    }

    void evaluationCountsAFolderMadeHere()
    {
        QTemporaryDir dir;
        QDir root(dir.path());
        for (const char* sub : {"trash", "trash/small", "no-trash", "no-trash/shadow"})
            QVERIFY(root.mkpath(sub));
        // Colours with known fixture scores: red and white are trash, green is not.
        const auto save = [&](const char* rel, const cv::Mat& m) { QVERIFY(cv::imwrite(root.filePath(rel).toStdString(), m)); };
        save("trash/red.png", solid(0, 0, 255));
        save("trash/white.png", solid(255, 255, 255));
        save("trash/small/red-small.jpg", cv::Mat(64, 80, CV_8UC3, cv::Scalar(0, 0, 250)));
        save("trash/grass-labelled-trash.png", solid(51, 153, 51));          // a false negative
        save("no-trash/grass.png", solid(51, 153, 51));
        save("no-trash/shadow/dark-grass.png", solid(20, 70, 25));
        save("no-trash/shadow/pale.png", solid(240, 240, 240));                // a false positive
        save("no-trash/magenta.bmp", solid(200, 40, 200));                     // R + B - 2G high: a false positive
        writeAll(root.filePath("no-trash/readme.txt"), "not an image");
        writeAll(root.filePath("manifest.csv"), "path,label,tags\nno-trash/grass.png,no-trash,lawn;sunny\ntrash/red.png,trash,\n");
        const auto images = loadLabelledFolder(dir.path().toStdString());
        QCOMPARE(images.size(), std::size_t(8));
        OnnxClassifier c(fixture("fixture_tiny.onnx").toStdString());
        int calls = 0;
        const Evaluation e = evaluateClassifier(c, images, 0.5, [&](int done, int total) {
            ++calls;
            QCOMPARE(total, 8);
            QCOMPARE(done, calls);
        });
        QCOMPARE(calls, 8);
        QCOMPARE(e.all.tn, 2);
        QCOMPARE(e.all.fp, 2);
        QCOMPARE(e.all.fn, 1);
        QCOMPARE(e.all.tp, 3);
        QVERIFY(e.msPerImage > 0);
        QCOMPARE(e.byTag.size(), std::size_t(4)); // shadow, small, lawn, sunny
        QCOMPARE(e.byTag.at("shadow").fp, 1);
        QCOMPARE(e.byTag.at("shadow").tn, 1);
        QCOMPARE(e.byTag.at("small").tp, 1);
        QCOMPARE(e.byTag.at("lawn").tn, 1);

        // Bad folders say what is missing.
        QTemporaryDir empty;
        QVERIFY(errorOf([&] { loadLabelledFolder(empty.path().toStdString()); }).contains("no no-trash/ subfolder"));
        QVERIFY(errorOf([&] { loadLabelledFolder(dir.filePath("nothing").toStdString()); }).contains("not a folder"));
        writeAll(root.filePath("no-trash/broken.png"), "not a png");
        const auto withBroken = loadLabelledFolder(dir.path().toStdString());
        const QString m = errorOf([&] { evaluateClassifier(c, withBroken, 0.5); });
        QVERIFY2(m.contains("broken.png: cannot read as an image"), qPrintable(m));
        writeAll(root.filePath("manifest.csv"), "name,tags\na.png,x\n");
        QVERIFY(errorOf([&] { loadLabelledFolder(dir.path().toStdString()); }).contains("manifest.csv: line 1"));

        // `parkbot dataset build`'s layout: one manifest above train/ val/ test/, a "file" column.
        QTemporaryDir built;
        QDir b(built.path());
        QVERIFY(b.mkpath("test/trash") && b.mkpath("test/no-trash"));
        QVERIFY(cv::imwrite(b.filePath("test/trash/r.png").toStdString(), solid(0, 0, 255)));
        QVERIFY(cv::imwrite(b.filePath("test/no-trash/g.png").toStdString(), solid(51, 153, 51)));
        writeAll(b.filePath("manifest.csv"), "file,label,set,photo,x_px,y_px,side_px,item,tags\n"
                                             "test/no-trash/g.png,no-trash,test,p.jpg,1,2,3,grass,shadow\n"
                                             "test/trash/r.png,trash,test,p.jpg,1,2,3,object,small;synthetic\n");
        const auto split = loadLabelledFolder(b.filePath("test").toStdString());
        QCOMPARE(split.size(), std::size_t(2));
        QCOMPARE(split[0].tags, std::vector<std::string>{"shadow"});
        QCOMPARE(split[1].tags, (std::vector<std::string>{"small", "synthetic"}));
    }
};

QTEST_GUILESS_MAIN(TestOnnxClassifier)
#include "test_onnx_classifier.moc"
