// parkbot dataset split (app/dataset/capture_split): a capture folder in the robot's format
// (capture_index.hpp; frames cut from a real grass photo) made into a dataset: by time block,
// never by frame, guard bands left out, both labels in every set, seeded and repeatable, shade
// tagged, and the errors that say what and where.
#include "capture_index.hpp"
#include "capture_split.hpp"

#include "parkbot/core/error.hpp"
#include "test_data.hpp"

#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace parkbot;
using namespace parkbot::dataset;
namespace fs = std::filesystem;

namespace {

constexpr std::int64_t kStart_ms = 1797000000000; // a block edge at every block length used here

/// A capture of `seconds` per label at 5 frames/s, trash first then no-trash, frames from a real
/// photo (one in 7 darkened as if in shade). Returns the folder.
fs::path makeCapture(const fs::path& dir, double seconds, int* rowsWritten = nullptr)
{
    const cv::Mat photo = cv::imread(test::sharedData(QStringLiteral("images/grass-objects/images/Complex_0009_jpg.jpg")).toStdString());
    if (photo.empty())
        throw Error("the test photo does not decode");
    fs::create_directories(dir / "trash");
    fs::create_directories(dir / "no-trash");
    std::ofstream index(dir / kCaptureIndexName);
    index << kCaptureIndexHeader << '\n';
    int n = 0;
    std::int64_t t = kStart_ms;
    for (const std::string label : {"trash", "no-trash"})
        for (int i = 0; i < seconds * 5; ++i, t += 200) {
            const int x = (i * 7) % (photo.cols - 150), y = (i * 11) % (photo.rows - 150);
            cv::Mat frame;
            cv::resize(photo(cv::Rect(x, y, 150, 150)), frame, {300, 300});
            const bool dark = i % 7 == 0;
            if (dark)
                frame *= 0.2;
            CaptureRow r;
            r.file = label + "/cap-" + std::to_string(n) + ".jpg";
            r.label = label;
            r.utc_ms = t;
            r.robotTime_s = (t - kStart_ms) / 1000.0;
            r.fix = "rtk-fixed";
            r.lumaMean = dark ? 20 : 120;
            r.darkShare = dark ? 0.9 : 0.0;
            cv::imwrite((dir / r.file).string(), frame);
            index << formatCaptureRow(r);
            ++n;
        }
    if (rowsWritten)
        *rowsWritten = n;
    return dir;
}

struct ManifestRow {
    std::string file, label, set, block, tags;
};

std::vector<ManifestRow> readManifest(const fs::path& out)
{
    std::ifstream in(out / "manifest.csv");
    std::string line;
    std::getline(in, line);
    std::vector<ManifestRow> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> f(1);
        for (char c : line) {
            if (c == ',')
                f.emplace_back();
            else
                f.back() += c;
        }
        rows.push_back({f[0], f[1], f[2], f[3], f.size() > 8 ? f[8] : ""});
    }
    return rows;
}

std::string slurp(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

class TestCaptureSplit : public QObject {
    Q_OBJECT
private slots:
    void splitsByTimeBlockNeverByFrame()
    {
        QTemporaryDir tmp;
        const fs::path root = tmp.path().toStdString();
        int frames = 0;
        const fs::path capture = makeCapture(root / "capture", 24, &frames); // 12 blocks of 2 s per label
        CaptureSplitOptions o;
        o.block_s = 2;
        o.guard_s = 0.2;
        const CaptureSplitSummary s = splitCapture(capture.string(), (root / "out").string(), o);
        QCOMPARE(s.frames, frames);
        // Frames at 0.0 and 1.8 s into each 2 s block are in the guard bands: 2 of every 10.
        QCOMPARE(s.leftOut, frames / 5);
        const auto rows = readManifest(root / "out");
        QCOMPARE(int(rows.size()), frames - s.leftOut);
        std::map<std::string, std::set<std::string>> setsOfBlock;
        std::map<std::string, std::set<std::string>> labelsOfSet;
        for (const auto& r : rows) {
            setsOfBlock[r.block].insert(r.set);
            labelsOfSet[r.set].insert(r.label);
            QVERIFY2(r.file.rfind(r.set + "/" + r.label + "/", 0) == 0, r.file.c_str());
            QVERIFY(fs::is_regular_file(root / "out" / r.file));
            // Frame n of the capture is the (n mod 120)th of its label; one in 7 of those was darkened.
            const int n = std::stoi(fs::path(r.file).stem().string().substr(4));
            QCOMPARE(r.tags == "shadow", (n % 120) % 7 == 0);
        }
        for (const auto& [block, sets] : setsOfBlock)
            QVERIFY2(sets.size() == 1, block.c_str()); // a block never straddles two sets
        for (const std::string set : {"train", "val", "test"})
            QCOMPARE(labelsOfSet[set], (std::set<std::string>{"trash", "no-trash"}));
        QCOMPARE(s.blocks.at("test/trash"), 2);  // 12 blocks: 15 % -> 2 to test, 2 to val
        QCOMPARE(s.blocks.at("val/no-trash"), 2);
        QCOMPARE(s.blocks.at("train/trash"), 8);
        // The frames are the capture's own bytes.
        const auto& first = rows.front();
        QCOMPARE(slurp(root / "out" / first.file), slurp(capture / first.label / fs::path(first.file).filename()));
        // Shade: one frame in 7 was darkened and says so in its row.
        int shadows = 0;
        for (const auto& r : rows)
            shadows += r.tags == "shadow" ? 1 : 0;
        QCOMPARE(shadows, s.shadowed);
        QVERIFY(shadows > 0 && shadows < int(rows.size()) / 4);
    }

    void theSameSeedGivesTheSameSplit()
    {
        QTemporaryDir tmp;
        const fs::path root = tmp.path().toStdString();
        const fs::path capture = makeCapture(root / "capture", 24);
        CaptureSplitOptions o;
        o.block_s = 2;
        o.guard_s = 0.2;
        splitCapture(capture.string(), (root / "a").string(), o);
        splitCapture(capture.string(), (root / "b").string(), o);
        QCOMPARE(slurp(root / "a" / "split.csv"), slurp(root / "b" / "split.csv"));
        QCOMPARE(slurp(root / "a" / "manifest.csv"), slurp(root / "b" / "manifest.csv"));
        o.seed = 2;
        splitCapture(capture.string(), (root / "c").string(), o);
        QVERIFY(slurp(root / "a" / "split.csv") != slurp(root / "c" / "split.csv"));
        // A folder made before is replaced only when asked.
        try {
            splitCapture(capture.string(), (root / "c").string(), o);
            QFAIL("a non-empty OUT was written over");
        } catch (const Error& e) {
            QVERIFY2(std::string(e.what()).find("folder is not empty") != std::string::npos, e.what());
        }
        o.replace = true;
        splitCapture(capture.string(), (root / "c").string(), o);
    }

    void badCapturesSayWhatAndWhere()
    {
        QTemporaryDir tmp;
        const fs::path root = tmp.path().toStdString();
        const fs::path capture = makeCapture(root / "capture", 24);
        CaptureSplitOptions o;
        o.block_s = 2;
        o.guard_s = 0.2;
        const auto expectError = [&](const fs::path& from, const std::string& part, const CaptureSplitOptions& options) {
            try {
                splitCapture(from.string(), (root / "out-err").string(), options);
                QFAIL(("no error for " + part).c_str());
            } catch (const Error& e) {
                QVERIFY2(std::string(e.what()).find(part) != std::string::npos, e.what());
            }
            QVERIFY(!fs::exists(root / "out-err")); // nothing half-written
        };
        fs::remove(capture / "trash" / "cap-3.jpg");
        expectError(capture, "capture.csv:5: trash/cap-3.jpg is not in the folder", o);
        const fs::path small = makeCapture(root / "small", 4);
        CaptureSplitOptions big = o;
        big.block_s = 3;
        expectError(small, "block(s) of trash frames; a split needs at least 3", big);
        std::ofstream(small / kCaptureIndexName, std::ios::app) << "trash/x.jpg,trash,yesterday,0,0,0,0,0,0,none,1,0\n";
        expectError(small, "capture.csv:42: utc 'yesterday' is not YYYY-MM-DDTHH:MM:SS.mmmZ", o);
        expectError(root / "nowhere", "nowhere/capture.csv: cannot read", o);
    }
};

QTEST_GUILESS_MAIN(TestCaptureSplit)
#include "test_capture_split.moc"
