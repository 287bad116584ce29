#pragma once
// The robot's camera through OpenCV's VideoCapture (videoio only, never highgui): a device
// index ("0"), a video file, or a stream URL ("rtsp://...", "http://..."). Frames are read on a
// thread of their own and delivered on the owner's thread as 300x300 BGR images, at most one
// per 100 ms (10 frames/s): a live source is read continuously and the newest frame is kept; a
// file is read one frame per 100 ms, so a recording plays at 10 frames/s.

#include <QObject>
#include <QString>

#include <opencv2/core/mat.hpp>

#include <atomic>
#include <memory>
#include <thread>

namespace cv {
class VideoCapture;
}

namespace parkbot::onboard {

class CameraSource : public QObject {
    Q_OBJECT
public:
    static constexpr int kFrameSide_px = 300;
    static constexpr int kFrameInterval_ms = 100;

    explicit CameraSource(QString source, QObject* parent = nullptr);
    ~CameraSource() override;

    /// Opens the source and reads its first frame (on the calling thread, so a bad source fails
    /// the start); throws parkbot::Error saying which source and why.
    void open();
    /// Starts the reading thread (after open()).
    void start();
    void stop();
    QString describe() const { return QStringLiteral("camera ") + source_; }
    /// True for a device index or URL, false for a file.
    bool live() const { return live_; }

signals:
    /// One 300x300 BGR frame (CV_8UC3); index counts frames delivered since start.
    void frame(const cv::Mat& bgr, quint64 index);
    /// The source stopped giving frames (end of a file, a device unplugged, a stream cut); the
    /// thread has ended.
    void stopped(const QString& message);

private:
    void run();
    cv::Mat normalise(const cv::Mat& raw) const;

    QString source_;
    bool live_ = true;
    std::unique_ptr<cv::VideoCapture> capture_;
    cv::Mat first_;
    std::thread thread_;
    std::atomic<bool> running_{false};
};

} // namespace parkbot::onboard
