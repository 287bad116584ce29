#pragma once
// The robot's dataset capture on the link (docs/protocol.md "Dataset capture"): the station
// sets parameters CAP_LABEL (0 off, 1 trash, 2 no-trash), CAP_EVERY (one camera frame in N
// saved) and CAP_STILL_S (while the camera's patch stands still, one frame in that many seconds:
// a robot standing for a minute saved 300 near-copies of one picture); the robot answers with PARKBOT_CAPTURE_STATUS at 1 Hz (counts per label, drops, free
// space) and a STATUSTEXT when capture starts, stops or fails. Without --capture-dir the
// parameters exist but CAP_LABEL only takes 0, and the status says "not enabled", so the
// station can tell the operator why. Both mission runners feed it their camera frames.

#include "frame_capture.hpp"

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/vehicle/robot_endpoint.hpp"
#include "parkbot/field/field.hpp"

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

namespace parkbot::onboard {

/// Where the camera's patch is now by the robot's own estimate (the plan's field frame and
/// WGS84), its heading and fix, robot time t_s and the wall clock's UTC.
dataset::CaptureRow captureContext(double t_s, const autonomy::Autonomy& autonomy, const Field& field);

class CaptureService : public QObject {
    Q_OBJECT
public:
    static constexpr int kDefaultEvery = 4; ///< 5 frames/s at the default 20 frames/s
    static constexpr double kDefaultStill_s = 2.0; ///< CAP_STILL_S's default
    /// The patch stands still while it has moved less than this since the last saved frame...
    static constexpr double kStillMove_m = 0.05;
    /// ...and turned less than this.
    static constexpr double kStillTurn_deg = 5.0;

    /// dir: --capture-dir (empty: not enabled). Throws parkbot::Error when the folder cannot be
    /// used (frame_capture.hpp).
    CaptureService(comms::vehicle::RobotEndpoint& endpoint, const QString& dir, QObject* parent = nullptr);
    ~CaptureService() override;

    /// Counts one camera frame; true when it is one in CAP_EVERY (then ask worthSaving).
    bool takesFrame() { return capture_ && capture_->takesFrame(); }
    /// False for a frame of a patch standing still since the last one saved, kept sooner than
    /// CAP_STILL_S after it (0: every frame is kept). Asked before rendering the frame.
    bool worthSaving(const dataset::CaptureRow& where);
    void save(const cv::Mat& bgr, const dataset::CaptureRow& where);
    /// Status and errors out (call every control step; the status goes out at its stream rate).
    void poll(double robotTime_s);

private:
    void onParameter(const QString& name, float value);

    comms::vehicle::RobotEndpoint& endpoint_;
    std::unique_ptr<FrameCapture> capture_;
    CaptureLabel lastLabel_ = CaptureLabel::Off; ///< the label of the frames still being written
    bool offReportDue_ = false; ///< "capture off: counts" once the writer has drained its queue
    double still_s_ = kDefaultStill_s;
    std::optional<dataset::CaptureRow> lastSaved_; ///< where and when the last frame kept was taken
    bool standing_ = false; ///< frames are being skipped as the patch stands still (said once)
    double lastSaid_s_ = -1e9; ///< robot time "standing still" was last said
};

} // namespace parkbot::onboard
