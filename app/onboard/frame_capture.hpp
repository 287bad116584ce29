#pragma once
// Dataset capture on the robot (issue 13, docs/perception.md "Capturing frames on the robot"):
// full camera frames saved onboard, never over the radio, under the label the operator set,
// in the paper's layout (DIR/trash/, DIR/no-trash/), each with a row in DIR/capture.csv
// (app/dataset/capture_index.hpp: time, the patch's position, heading, fix and light). A folder
// that already holds a capture is continued: its counts are read back.
//
// The JPEGs are written by one worker thread behind a queue of kQueueFrames: a slow card costs
// dropped frames (counted), never the control loop's time. Any write failure, or free space
// falling under the floor, stops the capture with a message (takeError) and keeps what was saved.
// No Qt: the onboard wiring (CaptureService) turns this into parameters and telemetry.

#include "capture_index.hpp"

#include <opencv2/core/mat.hpp>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace parkbot::onboard {

enum class CaptureLabel : std::uint8_t { Off = 0, Trash = 1, NoTrash = 2 };

/// "trash", "no-trash" (the folder names), "off".
const char* captureLabelName(CaptureLabel label);

struct CaptureCounts {
    std::uint32_t trash = 0, noTrash = 0; ///< frames in the folder (earlier runs included)
    std::uint32_t dropped = 0;            ///< not saved since this object was made
    std::optional<std::uint64_t> free_bytes;
};

class FrameCapture {
public:
    static constexpr std::size_t kQueueFrames = 32;
    struct Options {
        int jpegQuality = 95;
        std::uint64_t minFree_bytes = 200ull << 20; ///< stop before the card is full
    };

    /// Creates DIR, DIR/trash, DIR/no-trash and DIR/capture.csv as needed; throws parkbot::Error
    /// naming the path when they cannot be made, or DIR/capture.csv:LINE when an existing index
    /// is not one this class wrote.
    explicit FrameCapture(std::filesystem::path dir) : FrameCapture(std::move(dir), Options{}) {}
    FrameCapture(std::filesystem::path dir, Options options);
    ~FrameCapture(); ///< writes what is queued, then joins

    /// Off stops saving (queued frames are still written). A label after an error starts afresh.
    void setLabel(CaptureLabel label);
    CaptureLabel label() const;
    /// Saves one camera frame in `every` (>= 1) while a label is set.
    void setEvery(int every);
    int every() const;
    /// Counts this camera frame; true when it is one to save (then call save with it).
    bool takesFrame();
    /// Queues a copy of the 300 x 300 BGR frame; a full queue drops it (counted). where: its
    /// index row's time, position, heading and fix (file, label and light are filled in here).
    void save(const cv::Mat& bgr, const dataset::CaptureRow& where);
    CaptureCounts counts() const;
    /// The error that stopped the capture, once (empty when none since the last call).
    std::string takeError();
    bool failed() const;
    /// Blocks until the queue is empty (tests; the destructor does it too).
    void flush();
    /// Frames queued or being written.
    bool writing() const;

private:
    struct Job {
        cv::Mat bgr;
        dataset::CaptureRow where;
        CaptureLabel label;
        std::uint64_t sequence;
    };
    void readIndex();
    void run();
    void write(const Job& job);
    void fail(const std::string& message); ///< with mutex_ held

    std::filesystem::path dir_;
    Options options_;
    std::string session_; ///< UTC of this object's start, in every file name: runs never collide
    mutable std::mutex mutex_;
    std::condition_variable wake_, idle_;
    std::deque<Job> queue_;
    bool writing_ = false, stopping_ = false;
    CaptureLabel label_ = CaptureLabel::Off;
    int every_ = 4;
    std::uint64_t framesSeen_ = 0, sequence_ = 0;
    CaptureCounts counts_;
    std::string error_;
    bool failed_ = false;
    std::ofstream index_;
    std::thread worker_; ///< last: starts when everything above exists
};

} // namespace parkbot::onboard
