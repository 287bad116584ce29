#include "capture_service.hpp"

#include "parkbot/comms/mavlink/messages_parkbot.hpp"

#include <QDateTime>
#include <QTextStream>

#include <algorithm>
#include <cmath>

namespace parkbot::onboard {

namespace msg = comms::mavlink::msg;

namespace {
constexpr const char* kLabelParam = "CAP_LABEL";
constexpr const char* kEveryParam = "CAP_EVERY";
constexpr const char* kStillParam = "CAP_STILL_S";
constexpr std::uint8_t kWarning = 4;
constexpr std::uint8_t kInfo = 6;
} // namespace

dataset::CaptureRow captureContext(double t_s, const autonomy::Autonomy& autonomy, const Field& field)
{
    const autonomy::AutonomyStatus s = autonomy.status();
    const Point2 patch = autonomy.patchCentre(s.pose);
    const GeoPoint g = field.frame().toGeo2(patch);
    dataset::CaptureRow c;
    c.robotTime_s = t_s;
    c.utc_ms = QDateTime::currentMSecsSinceEpoch();
    c.lat_deg = g.lat_deg;
    c.lon_deg = g.lon_deg;
    c.east_m = patch.x;
    c.north_m = patch.y;
    c.heading_deg = s.pose.yaw_rad * 180.0 / M_PI;
    c.fix = localization::fixTypeName(s.fix);
    return c;
}

CaptureService::CaptureService(comms::vehicle::RobotEndpoint& endpoint, const QString& dir, QObject* parent)
    : QObject(parent)
    , endpoint_(endpoint)
{
    if (!dir.isEmpty())
        capture_ = std::make_unique<FrameCapture>(dir.toStdString());
    if (capture_)
        capture_->setEvery(kDefaultEvery);
    endpoint_.params().add({kLabelParam, 0, comms::vehicle::kParamUint8, 0, capture_ ? 2.0f : 0.0f});
    endpoint_.params().add({kEveryParam, float(kDefaultEvery), comms::vehicle::kParamInt32, 1, 100});
    endpoint_.params().add({kStillParam, float(kDefaultStill_s), comms::vehicle::kParamReal32, 0, 600});
    endpoint_.rates().setDefault(msg::ParkbotCaptureStatus::kId, 1000000);
    connect(&endpoint_.params(), &comms::vehicle::ParamServer::changed, this, &CaptureService::onParameter);
    connect(&endpoint_.params(), &comms::vehicle::ParamServer::refused, this, [this](const QString& why) {
        if (!why.startsWith(QStringLiteral("PARAM_SET CAP_")))
            return;
        endpoint_.statusText(kWarning, capture_ ? why : QStringLiteral("capture not enabled here: no --capture-dir"));
    });
}

CaptureService::~CaptureService() = default;

void CaptureService::onParameter(const QString& name, float value)
{
    if (!capture_)
        return;
    const int v = static_cast<int>(std::lround(value));
    if (name == QLatin1String(kEveryParam)) {
        capture_->setEvery(v);
        return;
    }
    if (name == QLatin1String(kStillParam)) {
        still_s_ = std::max(0.0, double(value));
        return;
    }
    if (name != QLatin1String(kLabelParam))
        return;
    const auto label = static_cast<CaptureLabel>(std::clamp(v, 0, 2));
    if (label == capture_->label())
        return;
    capture_->setLabel(label);
    lastSaved_.reset(); // a new label's first frame is kept at once
    standing_ = false;
    offReportDue_ = label == CaptureLabel::Off; // the counts once the queue is written (poll)
    if (label != CaptureLabel::Off) {
        endpoint_.statusText(kInfo, QStringLiteral("capture: 1 in %1 frames as %2")
                                        .arg(capture_->every())
                                        .arg(QString::fromLatin1(captureLabelName(label))));
    }
}

bool CaptureService::worthSaving(const dataset::CaptureRow& where)
{
    if (still_s_ > 0 && lastSaved_) {
        const double moved_m = std::hypot(where.east_m - lastSaved_->east_m, where.north_m - lastSaved_->north_m);
        const double turned_deg = std::abs(std::remainder(where.heading_deg - lastSaved_->heading_deg, 360.0));
        const bool still = moved_m < kStillMove_m && turned_deg < kStillTurn_deg;
        const double since_s = where.robotTime_s - lastSaved_->robotTime_s;
        if (still && since_s < still_s_) {
            // Said when the robot has stood a while, once a standstill and at most every 30 s:
            // a slow robot's frames between two kept ones (under 5 cm apart) are not a standstill.
            if (!standing_ && since_s >= std::min(1.0, still_s_ / 2) && where.robotTime_s - lastSaid_s_ >= 30.0) {
                standing_ = true;
                lastSaid_s_ = where.robotTime_s;
                endpoint_.statusText(kInfo, QStringLiteral("capture: standing still, 1 frame in %1 s").arg(still_s_, 0, 'g', 3));
            }
            return false;
        }
        if (!still)
            standing_ = false;
    }
    lastSaved_ = where;
    return true;
}

void CaptureService::save(const cv::Mat& bgr, const dataset::CaptureRow& where)
{
    if (capture_)
        capture_->save(bgr, where);
}

void CaptureService::poll(double robotTime_s)
{
    if (capture_) {
        const std::string error = capture_->takeError();
        if (!error.empty()) {
            // The parameter follows the capture: a station that reads it sees the stop too.
            // STATUSTEXT holds 50 bytes: the cause comes first; the whole line goes to the robot's log.
            QTextStream(stderr) << "parkbot-onboard: capture stopped: " << QString::fromStdString(error) << Qt::endl;
            endpoint_.statusText(kWarning, QStringLiteral("capture stopped: ") + QString::fromStdString(error));
            endpoint_.params().setOwn(kLabelParam, 0);
        }
    }
    if (capture_ && offReportDue_ && !capture_->writing()) {
        // Regression: said at once, the counts left out the frames still queued.
        offReportDue_ = false;
        const CaptureCounts c = capture_->counts();
        endpoint_.statusText(kInfo, QStringLiteral("capture off: %1 trash, %2 no-trash").arg(c.trash).arg(c.noTrash));
    }
    msg::ParkbotCaptureStatus s;
    s.time_usec = static_cast<std::uint64_t>(std::max(0.0, robotTime_s) * 1e6);
    if (capture_) {
        const CaptureCounts c = capture_->counts();
        s.frames_trash = c.trash;
        s.frames_no_trash = c.noTrash;
        s.frames_dropped = c.dropped;
        if (c.free_bytes)
            s.free_mb = static_cast<std::uint32_t>(std::min<std::uint64_t>(*c.free_bytes >> 20, msg::ParkbotCaptureStatus::kFreeUnknown - 1));
        s.every = static_cast<std::uint16_t>(capture_->every());
        // Off with frames still queued reads as capturing under the last label until they are
        // written, so "ready" always comes with the final counts.
        const CaptureLabel label = capture_->label();
        if (label != CaptureLabel::Off)
            lastLabel_ = label;
        const bool draining = label == CaptureLabel::Off && capture_->writing();
        s.label = static_cast<std::uint8_t>(draining ? lastLabel_ : label);
        s.state = capture_->failed()                      ? msg::ParkbotCaptureStatus::kFailed
                  : label != CaptureLabel::Off || draining ? msg::ParkbotCaptureStatus::kCapturing
                                                           : msg::ParkbotCaptureStatus::kReady;
    }
    endpoint_.sendTelemetry(s);
}

} // namespace parkbot::onboard
