#include "camera_source.hpp"

#include "parkbot/core/error.hpp"

#include <QFileInfo>
#include <QMetaObject>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>

namespace parkbot::onboard {

namespace {

bool isDeviceIndex(const QString& s)
{
    bool ok = false;
    const int i = s.toInt(&ok);
    return ok && i >= 0 && i < 64;
}

} // namespace

CameraSource::CameraSource(QString source, QObject* parent) : QObject(parent), source_(std::move(source))
{
    live_ = isDeviceIndex(source_) || source_.contains(QStringLiteral("://"));
}

CameraSource::~CameraSource() { stop(); }

void CameraSource::open()
{
    const std::string where = describe().toStdString();
    if (!live_ && !QFileInfo(source_).isFile())
        throw Error(where + ": no such file (the camera is a device index such as 0, a video file or a stream URL)");
    capture_ = std::make_unique<cv::VideoCapture>();
    bool opened = false;
    try {
        if (isDeviceIndex(source_)) {
            opened = capture_->open(source_.toInt(), cv::CAP_ANY);
        } else {
            // A stream that never answers must not hang the start (FFmpeg backend; others ignore it).
            opened = capture_->open(source_.toStdString(), cv::CAP_ANY,
                                    {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, 5000, cv::CAP_PROP_READ_TIMEOUT_MSEC, 5000});
        }
    } catch (const cv::Exception& e) {
        throw Error(where + ": cannot open (" + e.what() + ")");
    }
    if (!opened || !capture_->isOpened())
        throw Error(where + ": cannot open (" +
                    (live_ ? std::string("no such device or stream, or no backend for it")
                           : std::string("not a video file OpenCV can decode")) +
                    ")");
    cv::Mat raw;
    if (!capture_->read(raw) || raw.empty())
        throw Error(where + ": opened, but gives no frame");
    first_ = normalise(raw);
}

void CameraSource::start()
{
    if (!capture_ || running_)
        return;
    running_ = true;
    thread_ = std::thread([this] { run(); });
}

void CameraSource::stop()
{
    running_ = false;
    if (thread_.joinable())
        thread_.join();
}

cv::Mat CameraSource::normalise(const cv::Mat& raw) const
{
    cv::Mat bgr;
    if (raw.channels() == 1)
        cv::cvtColor(raw, bgr, cv::COLOR_GRAY2BGR);
    else if (raw.channels() == 4)
        cv::cvtColor(raw, bgr, cv::COLOR_BGRA2BGR);
    else
        bgr = raw;
    if (bgr.depth() != CV_8U)
        bgr.convertTo(bgr, CV_8U);
    cv::Mat out;
    cv::resize(bgr, out, {kFrameSide_px, kFrameSide_px}, 0, 0, cv::INTER_AREA);
    return out;
}

void CameraSource::run()
{
    using Clock = std::chrono::steady_clock;
    const auto interval = std::chrono::milliseconds(kFrameInterval_ms);
    quint64 index = 0;
    auto deliver = [this, &index](cv::Mat f) {
        // Delivered on the owner's thread; the Mat is reference counted, so this is no copy.
        QMetaObject::invokeMethod(this, [this, f, i = index] { emit frame(f, i); }, Qt::QueuedConnection);
        ++index;
    };
    deliver(first_);
    first_.release();
    auto lastDelivered = Clock::now();
    cv::Mat raw;
    QString why;
    while (running_) {
        if (!live_)
            std::this_thread::sleep_until(lastDelivered + interval);
        bool ok = false;
        try {
            ok = capture_->read(raw) && !raw.empty();
        } catch (const cv::Exception& e) {
            why = QStringLiteral(" (%1)").arg(QString::fromUtf8(e.what()));
        }
        if (!running_)
            break;
        if (!ok) {
            const QString message =
                live_ ? describe() + QStringLiteral(": frames stopped after %1 (the device or stream gives no more)%2").arg(index).arg(why)
                      : describe() + QStringLiteral(": the video ended after %1 frames").arg(index);
            QMetaObject::invokeMethod(this, [this, message] { emit stopped(message); }, Qt::QueuedConnection);
            break;
        }
        const auto now = Clock::now();
        if (live_ && now - lastDelivered < interval)
            continue; // a live camera is drained at its own rate; only the newest frame counts
        lastDelivered = now;
        deliver(normalise(raw));
    }
    running_ = false;
}

} // namespace parkbot::onboard
