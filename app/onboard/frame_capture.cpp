#include "frame_capture.hpp"

#include "capture_index.hpp"

#include "parkbot/core/error.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

namespace parkbot::onboard {

namespace fs = std::filesystem;

namespace {

using dataset::kCaptureIndexName;

/// "20261217T224835Z": the session stamp in file names.
std::string compactUtc(std::int64_t utc_ms)
{
    const std::time_t s = static_cast<std::time_t>(utc_ms / 1000);
    std::tm tm{};
    gmtime_r(&s, &tm);
    char buf[24];
    std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
    return buf;
}

std::int64_t nowUtc_ms()
{
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::optional<std::uint64_t> freeBytes(const fs::path& dir)
{
    std::error_code ec;
    const fs::space_info s = fs::space(dir, ec);
    if (ec)
        return std::nullopt;
    return s.available;
}

} // namespace

const char* captureLabelName(CaptureLabel label)
{
    switch (label) {
    case CaptureLabel::Trash:
        return "trash";
    case CaptureLabel::NoTrash:
        return "no-trash";
    case CaptureLabel::Off:
        break;
    }
    return "off";
}

FrameCapture::FrameCapture(fs::path dir, Options options)
    : dir_(std::move(dir))
    , options_(options)
    , session_(compactUtc(nowUtc_ms()))
{
    for (const fs::path& d : {dir_, dir_ / "trash", dir_ / "no-trash"}) {
        std::error_code ec;
        fs::create_directories(d, ec);
        if (ec || !fs::is_directory(d))
            throw Error(d.string() + ": cannot create the capture folder" + (ec ? " (" + ec.message() + ")" : ""));
    }
    readIndex();
    // File names go on from the rows already there: a restart within the same second (same
    // session stamp) never overwrites a frame.
    sequence_ = counts_.trash + counts_.noTrash;
    const bool fresh = !fs::exists(dir_ / kCaptureIndexName) || fs::file_size(dir_ / kCaptureIndexName) == 0;
    index_.open(dir_ / kCaptureIndexName, std::ios::app | std::ios::binary);
    if (!index_)
        throw Error((dir_ / kCaptureIndexName).string() + ": cannot open for writing");
    if (fresh)
        index_ << dataset::kCaptureIndexHeader << '\n' << std::flush;
    counts_.free_bytes = freeBytes(dir_);
    worker_ = std::thread([this] { run(); });
}

FrameCapture::~FrameCapture()
{
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    worker_.join();
}

void FrameCapture::readIndex()
{
    for (const dataset::CaptureRow& row : dataset::readCaptureIndex(dir_, true))
        (row.label == "trash" ? counts_.trash : counts_.noTrash) += 1;
}

void FrameCapture::setLabel(CaptureLabel label)
{
    std::lock_guard lock(mutex_);
    if (label != CaptureLabel::Off && failed_) { // the operator asks again: try again
        failed_ = false;
        error_.clear();
    }
    label_ = label;
}

CaptureLabel FrameCapture::label() const
{
    std::lock_guard lock(mutex_);
    return label_;
}

void FrameCapture::setEvery(int every)
{
    std::lock_guard lock(mutex_);
    every_ = std::max(1, every);
}

int FrameCapture::every() const
{
    std::lock_guard lock(mutex_);
    return every_;
}

bool FrameCapture::takesFrame()
{
    std::lock_guard lock(mutex_);
    if (label_ == CaptureLabel::Off || failed_)
        return false;
    return framesSeen_++ % static_cast<std::uint64_t>(every_) == 0;
}

void FrameCapture::save(const cv::Mat& bgr, const dataset::CaptureRow& where)
{
    std::lock_guard lock(mutex_);
    if (label_ == CaptureLabel::Off || failed_)
        return;
    if (queue_.size() >= kQueueFrames) {
        ++counts_.dropped;
        return;
    }
    queue_.push_back({bgr.clone(), where, label_, ++sequence_});
    wake_.notify_one();
}

CaptureCounts FrameCapture::counts() const
{
    std::lock_guard lock(mutex_);
    return counts_;
}

std::string FrameCapture::takeError()
{
    std::lock_guard lock(mutex_);
    return std::exchange(error_, std::string());
}

bool FrameCapture::failed() const
{
    std::lock_guard lock(mutex_);
    return failed_;
}

void FrameCapture::flush()
{
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [this] { return queue_.empty() && !writing_; });
}

bool FrameCapture::writing() const
{
    std::lock_guard lock(mutex_);
    return !queue_.empty() || writing_;
}

void FrameCapture::fail(const std::string& message)
{
    failed_ = true;
    error_ = message;
    label_ = CaptureLabel::Off;
    queue_.clear();
}

void FrameCapture::run()
{
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
        if (queue_.empty()) {
            if (stopping_)
                return;
            continue;
        }
        Job job = std::move(queue_.front());
        queue_.pop_front();
        writing_ = true;
        lock.unlock();
        write(job);
        lock.lock();
        writing_ = false;
        if (queue_.empty())
            idle_.notify_all();
    }
}

void FrameCapture::write(const Job& job)
{
    const std::optional<std::uint64_t> free = freeBytes(dir_);
    {
        std::lock_guard lock(mutex_);
        counts_.free_bytes = free;
        if (failed_)
            return;
        if (free && *free < options_.minFree_bytes) {
            fail("only " + std::to_string(*free >> 20) + " MiB free (floor " + std::to_string(options_.minFree_bytes >> 20) +
                 " MiB) in " + dir_.string());
            return;
        }
    }
    const std::string label = captureLabelName(job.label);
    char seq[16];
    std::snprintf(seq, sizeof seq, "%06llu", static_cast<unsigned long long>(job.sequence));
    const std::string relative = label + "/cap-" + session_ + "-" + seq + ".jpg";
    bool ok = false;
    std::string why;
    try {
        ok = cv::imwrite((dir_ / relative).string(), job.bgr, {cv::IMWRITE_JPEG_QUALITY, options_.jpegQuality});
    } catch (const cv::Exception& e) {
        why = e.what();
    }
    if (!ok) {
        std::lock_guard lock(mutex_);
        fail("cannot write " + (dir_ / relative).string() + (why.empty() ? "" : " (" + why + ")"));
        return;
    }
    // How the frame was lit: its mean luma and the share in shade.
    cv::Mat grey;
    cv::cvtColor(job.bgr, grey, cv::COLOR_BGR2GRAY);
    dataset::CaptureRow row = job.where;
    row.file = relative;
    row.label = label;
    row.lumaMean = cv::mean(grey)[0];
    row.darkShare = grey.empty() ? 0.0 : static_cast<double>(cv::countNonZero(grey < dataset::kCaptureDarkLuma)) / grey.total();
    index_ << dataset::formatCaptureRow(row) << std::flush;
    std::lock_guard lock(mutex_);
    if (!index_) {
        fail("cannot append to " + (dir_ / kCaptureIndexName).string() + " (" + relative + " has no row)");
        return;
    }
    (job.label == CaptureLabel::Trash ? counts_.trash : counts_.noTrash) += 1;
}

} // namespace parkbot::onboard
