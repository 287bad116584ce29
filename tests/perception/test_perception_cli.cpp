// The command-line contract of `parkbot classify` and `parkbot evaluate` (DESIGN.md §8), run as
// real processes on the committed fixture model and on image folders made here.
#include "process_run.hpp"
#include "test_data.hpp"

#include <QCryptographicHash>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QUdpSocket>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>

using parkbot::test::runParkbot;

namespace {

QString fixture(const char* name) { return parkbot::test::sourceFile(QStringLiteral("tests/perception/data/") + name); }

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

bool saveSolid(const QString& path, int b, int g, int r)
{
    return cv::imwrite(path.toStdString(), cv::Mat(200, 240, CV_8UC3, cv::Scalar(b, g, r)));
}

/// The fixture's p(trash) for mean channels in [0, 1].
double closedForm(double r, double g, double b) { return 1.0 / (1.0 + std::exp(-(10.0 * (r - g) + 10.0 * (b - g) + 2.0))); }

/// stderr is exactly one line starting with prefix.
bool oneLineError(const QByteArray& err, const QString& prefix)
{
    const QString text = QString::fromUtf8(err);
    return text.endsWith('\n') && text.count('\n') == 1 && text.startsWith(prefix);
}

} // namespace

class TestPerceptionCli : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        QDir root(dir_.path());
        QVERIFY(root.mkpath("ds/trash") && root.mkpath("ds/no-trash/shadow"));
        QVERIFY(saveSolid(root.filePath("ds/trash/red.png"), 0, 0, 255));
        QVERIFY(saveSolid(root.filePath("ds/trash/white.jpg"), 255, 255, 255));
        QVERIFY(saveSolid(root.filePath("ds/trash/grass.png"), 51, 153, 51));       // missed
        QVERIFY(saveSolid(root.filePath("ds/no-trash/grass.png"), 51, 153, 51));
        QVERIFY(saveSolid(root.filePath("ds/no-trash/shadow/dark.png"), 20, 70, 25));
        QVERIFY(saveSolid(root.filePath("ds/no-trash/shadow/pale.png"), 240, 240, 240)); // false alarm
    }

    void classifyPrintsOneLinePerImage()
    {
        const QString red = dir_.filePath("ds/trash/red.png"), grass = dir_.filePath("ds/no-trash/grass.png");
        const auto r = runParkbot({"classify", "--model", fixture("fixture_tiny.onnx"), red, grass});
        QCOMPARE(r.exitCode, 0);
        const QStringList lines = QString::fromUtf8(r.out).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 2);
        const QRegularExpression line(QStringLiteral("^(.+) p_trash=(\\d\\.\\d{4})$"));
        const QList<std::pair<QString, double>> expected{{red, closedForm(1, 0, 0)}, {grass, closedForm(0.2, 0.6, 0.2)}};
        for (int i = 0; i < 2; ++i) {
            const auto m = line.match(lines[i]);
            QVERIFY2(m.hasMatch(), qPrintable(lines[i]));
            QCOMPARE(m.captured(1), expected[i].first);
            QVERIFY2(std::abs(m.captured(2).toDouble() - expected[i].second) < 2e-4, qPrintable(lines[i]));
        }

        const auto j = runParkbot({"classify", "--model", fixture("fixture_tiny.onnx"), "--json", red});
        QCOMPARE(j.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(j.out).object();
        QCOMPARE(o["model"].toObject()["name"].toString(), QStringLiteral("fixture-tiny"));
        QVERIFY(o["model"].toObject()["hash"].toString().startsWith("sha256:"));
        QCOMPARE(o["images"].toArray().size(), 1);
        QVERIFY(o["images"].toArray()[0].toObject()["p_trash"].toDouble() > 0.99);
        QCOMPARE(o["images"].toArray()[0].toObject()["trash"].toBool(), true);
    }

    void evaluateFollowsTheContract()
    {
        const auto r = runParkbot({"evaluate", "--model", fixture("fixture_tiny.onnx"), dir_.filePath("ds"), "--json"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out.count('\n'), 1);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        for (const char* key : {"n", "accuracy", "balanced_accuracy", "precision", "recall", "f1", "auc", "confusion",
                                "ms_per_image", "model", "intervals", "majority_baseline", "subsets"})
            QVERIFY2(o.contains(key), key);
        QCOMPARE(o["n"].toInt(), 6);
        QCOMPARE(QJsonDocument(o["confusion"].toArray()).toJson(QJsonDocument::Compact), QByteArray("[[2,1],[1,2]]"));
        QCOMPARE(o["accuracy"].toDouble(), 4.0 / 6.0);
        const QJsonObject shadow = o["subsets"].toObject()["shadow"].toObject();
        QCOMPARE(shadow["n"].toInt(), 2);
        QCOMPARE(shadow["false_positive_rate"].toDouble(), 0.5);
        const QJsonArray ci = o["intervals"].toObject()["accuracy"].toArray();
        QVERIFY(ci[0].toDouble() < 4.0 / 6.0 && ci[1].toDouble() > 4.0 / 6.0);

        const auto text = runParkbot({"evaluate", "--model", fixture("fixture_tiny.onnx"), dir_.filePath("ds")});
        QCOMPARE(text.exitCode, 0);
        const QString t = QString::fromUtf8(text.out);
        QVERIFY2(t.contains("95 % CI") && t.contains("majority baseline") && t.contains("subset shadow"), qPrintable(t));
        QVERIFY2(t.contains("tn 2  fp 1  |  fn 1  tp 2"), qPrintable(t));

        const auto colour = runParkbot({"evaluate", "--model", "colour", dir_.filePath("ds"), "--json"});
        QCOMPARE(colour.exitCode, 0);
        const QJsonObject c = QJsonDocument::fromJson(colour.out).object();
        QCOMPARE(c["model"].toObject()["name"].toString(), QStringLiteral("colour"));
        QVERIFY(c["model"].toObject()["hash"].isNull());
        QCOMPARE(c["n"].toInt(), 6);
    }

    void badModelsAndInputsGiveOneLine()
    {
        QTemporaryDir bad;
        const QString image = dir_.filePath("ds/trash/red.png");
        // Not ONNX, with a good card beside it.
        QVERIFY(writeAll(bad.filePath("junk.onnx"), "GIF89a not a model"));
        QVERIFY(writeAll(bad.filePath("junk.card.json"), readAll(fixture("fixture_tiny.card.json"))));
        auto r = runParkbot({"classify", "--model", bad.filePath("junk.onnx"), image});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(oneLineError(r.err, "parkbot classify: ") && r.err.contains("OpenCV cannot import"), r.err.constData());
        QVERIFY(r.out.isEmpty());
        // A good model with a broken card.
        QVERIFY(writeAll(bad.filePath("m.onnx"), readAll(fixture("fixture_tiny.onnx"))));
        QByteArray card = readAll(fixture("fixture_tiny.card.json"));
        card.replace("\"threshold\": 0.5,", "");
        QVERIFY(writeAll(bad.filePath("m.card.json"), card));
        r = runParkbot({"evaluate", "--model", bad.filePath("m.onnx"), dir_.filePath("ds"), "--json"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(oneLineError(r.err, "parkbot evaluate: ") && r.err.contains("m.card.json: threshold: missing"), r.err.constData());
        QVERIFY(r.out.isEmpty());
        // Regression (found by a bad-input audit): a network that ends in scores under a card that
        // says "probabilities" had its scores clamped into p(trash) (0.0000 for every image).
        QByteArray probs = readAll(fixture("fixture_tiny.card.json"));
        QVERIFY(probs.contains("\"layout\": \"softmax\""));
        probs.replace("\"layout\": \"softmax\"", "\"layout\": \"probabilities\"");
        QVERIFY(writeAll(bad.filePath("p.onnx"), readAll(fixture("fixture_tiny.onnx"))));
        QVERIFY(writeAll(bad.filePath("p.card.json"), probs));
        r = runParkbot({"classify", "--model", bad.filePath("p.onnx"), image});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(oneLineError(r.err, "parkbot classify: ") && r.err.contains("p.card.json: output.layout: the card says probabilities")
                     && r.err.contains("scores, not probabilities"),
                 r.err.constData());
        // An ONNX export OpenCV 4.6 refuses.
        r = runParkbot({"classify", "--model", fixture("fixture_relu6_opset11.onnx"), image});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(oneLineError(r.err, "parkbot classify: "), r.err.constData());
        // A missing image, a folder that is no dataset, no --model, a bad --tiling.
        r = runParkbot({"classify", "--model", "colour", dir_.filePath("none.png")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(oneLineError(r.err, "parkbot classify: ") && r.err.contains("none.png: no such image file"), r.err.constData());
        r = runParkbot({"evaluate", "--model", "colour", bad.path()});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(oneLineError(r.err, "parkbot evaluate: ") && r.err.contains("no no-trash/ subfolder"), r.err.constData());
        r = runParkbot({"classify", image});
        QVERIFY(r.exitCode != 0);
        QVERIFY2(oneLineError(r.err, "parkbot classify: --model"), r.err.constData());
        r = runParkbot({"classify", "--model", fixture("fixture_tiny.onnx"), "--tiling", "2:1.5", image});
        QVERIFY(r.exitCode != 0);
        QVERIFY2(oneLineError(r.err, "parkbot classify: --tiling"), r.err.constData());
    }

    // Found by a bad-input audit: a PNG whose header claims 100 000 x 100 000 pixels aborted
    // classify and evaluate (OpenCV's exception through std::terminate); a JPEG cut in half was
    // classified as if whole (libjpeg fills the rest with grey and only warns); a dataset folder
    // linking back to its parent counted the no-trash photos as trash.
    void regressionHostileImagesGiveOneLine()
    {
        QTemporaryDir bad;
        // A 1 x 1 PNG, its IHDR then claiming 100 000 x 100 000 (with a correct CRC).
        std::vector<unsigned char> png;
        QVERIFY(cv::imencode(".png", cv::Mat(1, 1, CV_8UC3, cv::Scalar(0, 128, 0)), png));
        const auto put32 = [&](std::size_t at, std::uint32_t v) {
            for (int i = 0; i < 4; ++i)
                png[at + std::size_t(i)] = static_cast<unsigned char>(v >> (24 - 8 * i));
        };
        put32(16, 100000); // IHDR data starts at 16: width, height
        put32(20, 100000);
        std::uint32_t crc = 0xFFFFFFFFu; // CRC-32 over the chunk type and data (bytes 12..28)
        for (std::size_t i = 12; i < 29; ++i) {
            crc ^= png[i];
            for (int k = 0; k < 8; ++k)
                crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
        }
        put32(29, ~crc);
        QVERIFY(writeAll(bad.filePath("huge.png"), QByteArray(reinterpret_cast<const char*>(png.data()), qsizetype(png.size()))));
        auto r = runParkbot({"classify", "--model", "default", bad.filePath("huge.png")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(oneLineError(r.err, "parkbot classify: ") && r.err.contains("huge.png: cannot decode the image"), r.err.constData());

        // A real photo cut in half.
        const QByteArray photo = readAll(parkbot::test::sharedData("images/grass-objects/images/Complex_0009_jpg.jpg"));
        QVERIFY(photo.size() > 1000);
        QVERIFY(writeAll(bad.filePath("half.jpg"), photo.left(photo.size() / 2)));
        QVERIFY(writeAll(bad.filePath("whole.jpg"), photo));
        r = runParkbot({"classify", "--model", "default", bad.filePath("half.jpg")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(oneLineError(r.err, "parkbot classify: ") && r.err.contains("half.jpg: truncated JPEG"), r.err.constData());
        r = runParkbot({"classify", "--model", "default", bad.filePath("whole.jpg")});
        QVERIFY2(r.exitCode == 0 && r.out.contains("whole.jpg"), r.err.constData());

        // A dataset whose trash/ links back to the dataset.
        QVERIFY(QDir().mkpath(bad.filePath("ds/no-trash")) && QDir().mkpath(bad.filePath("ds/trash")));
        QVERIFY(QFile::copy(bad.filePath("whole.jpg"), bad.filePath("ds/no-trash/a.jpg")));
        QVERIFY(QFile::copy(bad.filePath("whole.jpg"), bad.filePath("ds/trash/b.jpg")));
        QVERIFY(QFile::link("..", bad.filePath("ds/trash/loop")));
        r = runParkbot({"evaluate", "--model", "colour", bad.filePath("ds")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(oneLineError(r.err, "parkbot evaluate: ") && r.err.contains("trash/loop: a linked folder that leads back"),
                 r.err.constData());
    }

    void onboardRunsAndReportsTheModel()
    {
        // The real daemon on a real UDP socket: its model STATUSTEXT names the fixture and its hash.
        QUdpSocket station;
        QVERIFY(station.bind(QHostAddress::LocalHost, 0));
        const QString model = fixture("fixture_tiny.onnx");
        const QByteArray hash = QCryptographicHash::hash(readAll(model), QCryptographicHash::Sha256).toHex().left(16);
        QProcess robot;
        robot.start(parkbot::test::binary("parkbot-onboard"),
                    {"--sim", "--field", parkbot::test::sharedData("fields/paper-trial-field.geojson"), "--model", model,
                     "--link", QStringLiteral("udp://127.0.0.1:%1").arg(station.localPort())});
        QVERIFY(robot.waitForStarted(5000));
        const QByteArray expected = "model fixture-tiny sha256:" + hash;
        bool heard = false;
        QElapsedTimer wait;
        wait.start();
        while (!heard && wait.elapsed() < 20000 && robot.state() == QProcess::Running) {
            if (!station.waitForReadyRead(200))
                continue;
            while (station.hasPendingDatagrams()) {
                QByteArray datagram(static_cast<int>(station.pendingDatagramSize()), 0);
                station.readDatagram(datagram.data(), datagram.size());
                heard = heard || datagram.contains(expected);
            }
        }
        robot.kill();
        robot.waitForFinished(5000);
        QVERIFY2(heard, robot.readAllStandardError().constData());

        // A model it cannot load stops it at boot with one line; `parkbot trial` refuses it before starting one.
        QTemporaryDir bad;
        QVERIFY(writeAll(bad.filePath("junk.onnx"), "junk"));
        const auto r = parkbot::test::runProcess(parkbot::test::binary("parkbot-onboard"),
                                                 {"--sim", "--field", parkbot::test::sharedData("fields/paper-trial-field.geojson"),
                                                  "--model", bad.filePath("junk.onnx"), "--link", "udp://127.0.0.1:9"},
                                                 20000);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(oneLineError(r.err, "parkbot-onboard: ") && r.err.contains("junk.card.json: cannot read the model card"),
                 r.err.constData());
        const auto t = runParkbot({"trial", parkbot::test::sharedData("fields/paper-trial-field.geojson"), "--model",
                                   bad.filePath("junk.onnx"), "--db", bad.filePath("r.db")});
        QCOMPARE(t.exitCode, 2);
        QVERIFY2(oneLineError(t.err, "parkbot trial: --model: ") && t.err.contains("junk.card.json"), t.err.constData());
        QVERIFY(!QFile::exists(bad.filePath("r.db")));
    }

private:
    QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(TestPerceptionCli)
#include "test_perception_cli.moc"
