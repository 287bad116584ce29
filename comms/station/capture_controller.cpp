#include "parkbot/comms/station/capture_controller.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/vehicle/param_protocol.hpp"
#include "parkbot/comms/vehicle/vehicle_session.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::comms::station {

namespace msg = mavlink::msg;

QString captureLabelName(int label)
{
    switch (label) {
    case 1:
        return QStringLiteral("trash");
    case 2:
        return QStringLiteral("no-trash");
    default:
        return QStringLiteral("off");
    }
}

CaptureController::CaptureController(QObject* parent) : QObject(parent)
{
    stale_.setSingleShot(true);
    stale_.setInterval(kStale_ms);
    connect(&stale_, &QTimer::timeout, this, &CaptureController::markStale);
}

CaptureController::~CaptureController() = default;

void CaptureController::setVehicle(link::MavlinkLink* link, vehicle::VehicleSession* vehicle)
{
    if (vehicle_)
        vehicle_->disconnect(this);
    delete params_;
    params_ = nullptr;
    waiting_.clear();
    const bool wasBusy = inFlight_ && !inFlightRead_; // the automatic read is nobody's request
    inFlight_ = false;
    inFlightRead_ = false;
    link_ = link;
    vehicle_ = vehicle;
    if (link && vehicle) {
        params_ = new vehicle::ParamClient(*link, vehicle->sysid(), vehicle->compid(), this);
        connect(vehicle, &vehicle::VehicleSession::frameFromVehicle, this, &CaptureController::onFrame);
        connect(vehicle, &vehicle::VehicleSession::statusText, this, [this](std::uint8_t, const QString& text) {
            if (text.startsWith(QStringLiteral("capture")))
                emit robotSaid(text);
        });
    }
    if (wasBusy)
        emit requestFinished(false, tr("the robot changed before it answered"));
    markStale();
    if (params_ && still_s_) // the operator's choice, whatever this robot started with
        send({"CAP_STILL_S", static_cast<float>(*still_s_), vehicle::kParamReal32});
    else if (params_) // the panel shows what this robot does, not the usual default
        send({"CAP_STILL_S", 0.0f, vehicle::kParamReal32, true});
}

void CaptureController::setLabel(int label)
{
    send({"CAP_LABEL", static_cast<float>(label), vehicle::kParamUint8});
}

void CaptureController::setEvery(int every)
{
    send({"CAP_EVERY", static_cast<float>(every), vehicle::kParamInt32});
}

void CaptureController::setStillInterval(double seconds)
{
    still_s_ = seconds;
    send({"CAP_STILL_S", static_cast<float>(seconds), vehicle::kParamReal32});
}

void CaptureController::send(Request r)
{
    if (!params_) {
        emit requestFinished(false, tr("no robot to capture with"));
        return;
    }
    const auto same = std::find_if(waiting_.begin(), waiting_.end(), [&r](const Request& w) { return w.name == r.name; });
    if (same != waiting_.end())
        *same = std::move(r);
    else
        waiting_.push_back(std::move(r));
    if (!inFlight_)
        next();
}

void CaptureController::next()
{
    if (waiting_.empty() || !params_)
        return;
    const Request r = waiting_.front();
    waiting_.erase(waiting_.begin());
    inFlight_ = true; // this client is ours alone, and one request at a time: set() is never refused as busy
    if (r.read) {
        // Few retries: it is asked of every robot made active, and operator requests wait behind
        // it (a robot without the parameter never answers: 11 sends were 3.3 s).
        inFlightRead_ = true;
        params_->read(r.name, [this, r](const vehicle::ParamResult& result) {
            inFlight_ = false;
            inFlightRead_ = false;
            finishRead(r, result);
            next();
        }, kReadRetries);
        return;
    }
    params_->set(r.name, r.value, r.type, [this, r](const vehicle::ParamResult& result) {
        inFlight_ = false;
        const bool isLabel = r.name == "CAP_LABEL";
        if (result.ok) {
            emit requestFinished(true, isLabel                  ? tr("capture label: %1").arg(captureLabelName(int(r.value)))
                                       : r.name == "CAP_EVERY" ? tr("capture: 1 in %1 frames").arg(int(r.value))
                                       : r.value > 0           ? tr("capture standing still: 1 frame in %1 s").arg(double(r.value), 0, 'g', 3)
                                                               : tr("capture standing still: every frame"));
        } else if (isLabel && !result.values.empty() && status_.state == CaptureStatus::NotEnabled) {
            emit requestFinished(false, tr("capture is not enabled on this robot (start parkbot-onboard with --capture-dir DIR)"));
        } else {
            emit requestFinished(false, result.error);
        }
        next();
    });
}

void CaptureController::finishRead(const Request& r, const vehicle::ParamResult& result)
{
    if (still_s_ || r.name != "CAP_STILL_S")
        return; // the operator chose meanwhile: that value is on its way to the robot
    if (result.ok && !result.values.empty())
        emit stillIntervalRead(true, double(result.values.front().value), {});
    else
        emit stillIntervalRead(false, 0.0, tr("the robot did not report CAP_STILL_S (%1)").arg(result.error));
}

void CaptureController::onFrame(const mavlink::Frame& frame)
{
    const auto m = mavlink::decode<msg::ParkbotCaptureStatus>(frame);
    if (!m)
        return;
    CaptureStatus s;
    s.state = m->state <= msg::ParkbotCaptureStatus::kFailed ? int(m->state) : CaptureStatus::Unknown;
    s.label = m->label <= 2 ? int(m->label) : 0;
    s.trash = m->frames_trash;
    s.noTrash = m->frames_no_trash;
    s.dropped = m->frames_dropped;
    s.free_mb = m->free_mb == msg::ParkbotCaptureStatus::kFreeUnknown ? -1 : qint64(m->free_mb);
    s.every = m->every;
    stale_.start();
    const bool changed = s.state != status_.state || s.label != status_.label || s.trash != status_.trash ||
                         s.noTrash != status_.noTrash || s.dropped != status_.dropped || s.free_mb != status_.free_mb ||
                         s.every != status_.every;
    status_ = s;
    if (changed)
        emit statusChanged(status_);
}

void CaptureController::markStale()
{
    if (status_.state == CaptureStatus::Unknown)
        return;
    status_ = {};
    emit statusChanged(status_);
}

} // namespace parkbot::comms::station
