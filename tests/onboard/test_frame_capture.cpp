// FrameCapture (app/onboard/frame_capture): the robot's dataset capture writer, on real files in
// a temporary folder: one frame in N under the label's folder with its index row, a capture
// folder continued after a restart, a malformed index refused with its line, a write error and
// low free space stopping the capture with a message, a full queue counting its drops.
#include "frame_capture.hpp"

#include "capture_index.hpp"

#include "parkbot/core/error.hpp"

#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace parkbot;
using namespace parkbot::onboard;
namespace fs = std::filesystem;

namespace {

cv::Mat frame(int grey, int side = 300) { return cv::Mat(side, side, CV_8UC3, cv::Scalar(grey, grey, grey)); }

dataset::CaptureRow at(double t_s)
{
    dataset::CaptureRow c;
    c.robotTime_s = t_s;
    c.utc_ms = 1797000000000 + static_cast<std::int64_t>(t_s * 1000);
    c.lat_deg = 37.5;
    c.lon_deg = -122.25;
    c.east_m = 1.5;
    c.north_m = -2.25;
    c.heading_deg = 90;
    c.fix = "rtk-fixed";
    return c;
}

/// Offers n camera frames the way a runner does: each counted, the chosen ones saved.
int offer(FrameCapture& c, int n, int grey, double t0_s = 0)
{
    int saved = 0;
    for (int i = 0; i < n; ++i)
        if (c.takesFrame()) {
            c.save(frame(grey), at(t0_s + i * 0.05));
            ++saved;
        }
    return saved;
}

} // namespace

class TestFrameCapture : public QObject {
    Q_OBJECT
private slots:
    void savesOneFrameInNUnderItsLabelWithARow()
    {
        QTemporaryDir tmp;
        const fs::path dir = fs::path(tmp.path().toStdString()) / "cap";
        FrameCapture c(dir);
        c.setEvery(3);
        QCOMPARE(offer(c, 9, 100), 0); // off: nothing
        c.setLabel(CaptureLabel::Trash);
        QCOMPARE(offer(c, 9, 100), 3);
        c.setLabel(CaptureLabel::NoTrash);
        QCOMPARE(offer(c, 6, 30, 10), 2);
        c.flush();
        QCOMPARE(c.counts().trash, 3u);
        QCOMPARE(c.counts().noTrash, 2u);
        QCOMPARE(c.counts().dropped, 0u);
        QVERIFY(c.counts().free_bytes.has_value());

        std::ifstream raw(dir / "capture.csv");
        std::string header;
        std::getline(raw, header);
        QCOMPARE(header, std::string(dataset::kCaptureIndexHeader));
        const auto rows = dataset::readCaptureIndex(dir); // the reader the dataset tools use
        QCOMPARE(rows.size(), std::size_t(5));
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const auto& r = rows[i];
            const std::string label = i < 3 ? "trash" : "no-trash";
            QCOMPARE(r.label, label);
            QVERIFY2(r.file.rfind(label + "/cap-", 0) == 0, r.file.c_str());
            const cv::Mat img = cv::imread((dir / r.file).string());
            QCOMPARE(img.cols, 300);
            QCOMPARE(img.rows, 300);
            QCOMPARE(r.lat_deg, 37.5);
            QCOMPARE(r.lon_deg, -122.25);
            QCOMPARE(r.east_m, 1.5);
            QCOMPARE(r.north_m, -2.25);
            QCOMPARE(r.heading_deg, 90.0);
            QCOMPARE(r.fix, std::string("rtk-fixed"));
            // Light: grey 100 is lit lawn, grey 30 is all in shade.
            QVERIFY2(std::abs(r.lumaMean - (i < 3 ? 100 : 30)) < 1.5, std::to_string(r.lumaMean).c_str());
            QCOMPARE(r.darkShare, i < 3 ? 0.0 : 1.0);
        }
        QCOMPARE(rows[0].utc_ms, at(0).utc_ms);
        QCOMPARE(rows[1].robotTime_s, 0.15);
    }

    void aRestartContinuesTheFolder()
    {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        {
            FrameCapture c(dir);
            c.setEvery(1);
            c.setLabel(CaptureLabel::Trash);
            offer(c, 4, 80);
        } // the destructor writes what was queued
        FrameCapture again(dir);
        QCOMPARE(again.counts().trash, 4u);
        again.setEvery(1);
        again.setLabel(CaptureLabel::Trash);
        offer(again, 2, 90);
        again.flush();
        QCOMPARE(again.counts().trash, 6u);
        // Same second, same session stamp: the names go on, nothing is overwritten.
        QCOMPARE(static_cast<int>(std::distance(fs::directory_iterator(dir / "trash"), fs::directory_iterator())), 6);
        QCOMPARE(dataset::readCaptureIndex(dir).size(), std::size_t(6));
    }

    void aForeignIndexIsRefusedWithItsLine()
    {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        {
            FrameCapture c(dir);
        }
        std::ofstream(dir / "capture.csv", std::ios::app) << "trash/x.jpg,maybe,2026,1,2,3,4,5,6,none,7,0.1\n";
        try {
            FrameCapture c(dir);
            QFAIL("a bad label was accepted");
        } catch (const Error& e) {
            QVERIFY2(std::string(e.what()).find("capture.csv:2: label 'maybe'") != std::string::npos, e.what());
        }
        std::ofstream(dir / "capture.csv", std::ios::trunc) << "name,kind\n";
        try {
            FrameCapture c(dir);
            QFAIL("a foreign header was accepted");
        } catch (const Error& e) {
            QVERIFY2(std::string(e.what()).find("capture.csv:1: not a Parkbot capture index") != std::string::npos, e.what());
        }
    }

    void aWriteErrorStopsTheCaptureAndSaysWhere()
    {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        FrameCapture c(dir);
        c.setEvery(1);
        c.setLabel(CaptureLabel::Trash);
        offer(c, 2, 80);
        c.flush();
        fs::remove_all(dir / "trash"); // the card's folder is gone (a file in its place)
        std::ofstream(dir / "trash") << "not a folder";
        offer(c, 3, 80);
        c.flush();
        QVERIFY(c.failed());
        QCOMPARE(c.label(), CaptureLabel::Off);
        const std::string error = c.takeError();
        QVERIFY2(error.rfind("cannot write " + (dir / "trash").string(), 0) == 0, error.c_str());
        QVERIFY(c.takeError().empty()); // said once
        QCOMPARE(c.counts().trash, 2u);
        QCOMPARE(dataset::readCaptureIndex(dir).size(), std::size_t(2)); // no row without its frame
        QVERIFY(!c.takesFrame());
        // The operator fixes it and asks again.
        fs::remove(dir / "trash");
        fs::create_directory(dir / "trash");
        c.setLabel(CaptureLabel::Trash);
        QVERIFY(!c.failed());
        offer(c, 1, 80);
        c.flush();
        QCOMPARE(c.counts().trash, 3u);
    }

    void lowFreeSpaceStopsBeforeTheCardIsFull()
    {
        QTemporaryDir tmp;
        FrameCapture::Options o;
        o.minFree_bytes = std::uint64_t(1) << 62; // more than any disk here has
        FrameCapture c(tmp.path().toStdString(), o);
        c.setEvery(1);
        c.setLabel(CaptureLabel::NoTrash);
        offer(c, 1, 80);
        c.flush();
        QVERIFY(c.failed());
        const std::string error = c.takeError();
        QVERIFY2(error.rfind("only ", 0) == 0 && error.find(" MiB free (floor ") != std::string::npos, error.c_str());
        QCOMPARE(c.counts().noTrash, 0u);
    }

    void aFullQueueDropsFramesAndCountsThem()
    {
        QTemporaryDir tmp;
        FrameCapture c(tmp.path().toStdString());
        c.setEvery(1);
        c.setLabel(CaptureLabel::Trash);
        // Large frames offered back to back: the writer cannot keep up with a loop that only copies.
        const cv::Mat big = frame(120, 1500);
        cv::randu(big, 0, 255); // noise: slow to encode
        const int n = 400;
        for (int i = 0; i < n; ++i)
            if (c.takesFrame())
                c.save(big, at(i));
        c.flush();
        const CaptureCounts k = c.counts();
        QVERIFY2(k.dropped > 0, "no frame was dropped");
        QCOMPARE(k.trash + k.dropped, std::uint32_t(n));
        QVERIFY(k.trash >= FrameCapture::kQueueFrames);
    }

    void captureFolderThatCannotBeMadeIsAnError()
    {
        QTemporaryDir tmp;
        const fs::path file = fs::path(tmp.path().toStdString()) / "a-file";
        std::ofstream(file) << "x";
        try {
            FrameCapture c(file / "cap");
            QFAIL("a folder under a file was accepted");
        } catch (const Error& e) {
            QVERIFY2(std::string(e.what()).find("cannot create the capture folder") != std::string::npos, e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestFrameCapture)
#include "test_frame_capture.moc"
