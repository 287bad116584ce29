#include "parkbot/comms/station/robot_monitor.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/mission/mission_state_machine.hpp"

#include <cmath>

namespace parkbot::comms::station {

namespace msg = mavlink::msg;

RobotMonitor::RobotMonitor(link::MavlinkLink& link, QObject* parent)
    : QObject(parent)
    , link_(link)
{
    qRegisterMetaType<RobotSnapshot>();
    publish_.setInterval(1000 / kSnapshot_Hz);
    connect(&publish_, &QTimer::timeout, this, &RobotMonitor::publish);
    silence_.setInterval(50);
    connect(&silence_, &QTimer::timeout, this, &RobotMonitor::watchSilence);
}

void RobotMonitor::watchSilence()
{
    if (vehicle_ && snap_.linkAlive && heard_.elapsed() > kSilence_ms) {
        snap_.linkAlive = false;
        publish();
        emit linkLost();
    }
}

void RobotMonitor::setVehicle(vehicle::VehicleSession* v)
{
    for (const auto& c : connections_)
        disconnect(c);
    connections_.clear();
    delete images_;
    images_ = nullptr;
    vehicle_ = v;
    snap_ = {};
    pendingThumbnail_ = 0;
    unclaimedImage_.clear();
    if (!v) {
        publish_.stop();
        silence_.stop();
        emit snapshotChanged(snap_);
        return;
    }
    snap_.sysid = v->sysid();
    snap_.linkAlive = v->state().linkAlive;
    snap_.missionState = static_cast<int>(v->state().customMode);
    snap_.armed = v->state().armed;
    heard_.start();
    images_ = new vehicle::ImageReceiver(link_, v->sysid(), this);
    connect(images_, &vehicle::ImageReceiver::image, this, [this](const QByteArray& jpeg, int w, int h) {
        if (pendingThumbnail_ != 0) {
            emit thumbnail(pendingThumbnail_, jpeg, w, h);
            pendingThumbnail_ = 0;
        } else { // the image came first (it is sent before its detection message)
            unclaimedImage_ = jpeg;
            unclaimedW_ = w;
            unclaimedH_ = h;
        }
    });
    connections_ << connect(v, &vehicle::VehicleSession::frameFromVehicle, this, &RobotMonitor::onFrame);
    connections_ << connect(v, &vehicle::VehicleSession::stateChanged, this, [this](const vehicle::VehicleState& s) {
        snap_.missionState = static_cast<int>(s.customMode);
        snap_.armed = s.armed;
        if (snap_.missionState != static_cast<int>(mission::MissionState::Holding))
            snap_.holdReason.clear();
    });
    connections_ << connect(v, &vehicle::VehicleSession::linkLost, this, [this] {
        if (!snap_.linkAlive)
            return; // the silence watch said so already
        snap_.linkAlive = false;
        publish();
        emit linkLost();
    });
    connections_ << connect(v, &vehicle::VehicleSession::statusText, this,
                            [this](std::uint8_t severity, const QString& text) {
                                if (const QString why = holdReasonFromStatusText(text); !why.isEmpty())
                                    snap_.holdReason = why;
                                emit statusText(severity, text);
                            });
    publish_.start();
    silence_.start();
    publish();
}

QString holdReasonFromStatusText(const QString& text)
{
    // The robot announces each state it enters as "<state>: <reason>" (TelemetryPublisher).
    static const QString kHolding = QStringLiteral("holding: ");
    if (!text.startsWith(kHolding))
        return {};
    return text.mid(text.lastIndexOf(kHolding) + kHolding.size()).trimmed();
}

void RobotMonitor::noteRoundTrip(double ms) { snap_.roundTrip_ms = ms; }

void RobotMonitor::onFrame(const mavlink::Frame& f)
{
    heard_.start();
    if (!snap_.linkAlive && vehicle_ && vehicle_->state().linkAlive) { // frames again, and heartbeats
        snap_.linkAlive = true;
        emit linkRegained();
    }
    switch (f.msgid) {
    case msg::GlobalPositionInt::kId:
        if (auto m = mavlink::decode<msg::GlobalPositionInt>(f)) {
            snap_.hasPose = true;
            poseHeard_.start();
            snap_.poseAge_s = 0;
            snap_.lat_deg = m->lat * 1e-7;
            snap_.lon_deg = m->lon * 1e-7;
            snap_.heading_deg = m->hdg == 65535 ? 0.0 : m->hdg / 100.0;
            snap_.speed_mps = std::hypot(m->vx, m->vy) / 100.0;
            emit pose(snap_.lat_deg, snap_.lon_deg, snap_.heading_deg, snap_.hAcc_m, m->time_boot_ms / 1000.0);
        }
        break;
    case msg::GpsRawInt::kId:
        if (auto m = mavlink::decode<msg::GpsRawInt>(f)) {
            snap_.fixType = m->fix_type;
            snap_.hAcc_m = m->h_acc > 0 ? m->h_acc / 1000.0 : (m->eph != 65535 ? m->eph / 100.0 : -1.0);
            snap_.satellites = m->satellites_visible == 255 ? -1 : m->satellites_visible;
        }
        break;
    case msg::ParkbotGnssStatus::kId:
        if (auto m = mavlink::decode<msg::ParkbotGnssStatus>(f)) {
            snap_.correctionAge_s = m->correction_age_ms == msg::ParkbotGnssStatus::kAgeUnknown ? -1.0 : m->correction_age_ms / 1000.0;
            snap_.correctionSource = m->correction_source;
        }
        break;
    case msg::SysStatus::kId:
        if (auto m = mavlink::decode<msg::SysStatus>(f)) {
            snap_.battery_pct = m->battery_remaining < 0 ? -1.0 : m->battery_remaining;
            snap_.battery_V = m->voltage_battery == 65535 ? 0.0 : m->voltage_battery / 1000.0;
        }
        break;
    case msg::NavControllerOutput::kId:
        if (auto m = mavlink::decode<msg::NavControllerOutput>(f)) {
            snap_.crossTrack_m = m->xtrack_error;
            snap_.hasCrossTrack = true;
        }
        break;
    case msg::MissionCurrent::kId:
        if (auto m = mavlink::decode<msg::MissionCurrent>(f)) {
            snap_.missionSeq = m->seq;
            snap_.missionTotal = m->total;
        }
        break;
    case msg::ParkbotFrameClassification::kId:
        if (auto m = mavlink::decode<msg::ParkbotFrameClassification>(f))
            emit frameVerdict(m->time_usec * 1e-6, static_cast<int>(m->frame_index), m->p_trash, m->moving_average,
                              m->decision != 0);
        break;
    case msg::ParkbotDetection::kId:
        if (auto m = mavlink::decode<msg::ParkbotDetection>(f)) {
            const int id = static_cast<int>(m->detection_id);
            const bool thumb = m->thumbnail_id != 0;
            emit detection(id, m->time_usec * 1e-6, m->lat * 1e-7, m->lon * 1e-7, m->confidence, thumb);
            if (thumb && !unclaimedImage_.isEmpty()) {
                emit thumbnail(id, unclaimedImage_, unclaimedW_, unclaimedH_);
                unclaimedImage_.clear();
            } else if (thumb) {
                pendingThumbnail_ = id;
            }
        }
        break;
    case msg::ParkbotPickupResult::kId:
        if (auto m = mavlink::decode<msg::ParkbotPickupResult>(f))
            emit pickup(static_cast<int>(m->detection_id), m->result == 0, m->result, m->lat * 1e-7, m->lon * 1e-7,
                        m->duration_ms / 1000.0, m->time_usec * 1e-6);
        break;
    case msg::ParkbotPlanDigest::kId:
        if (auto m = mavlink::decode<msg::ParkbotPlanDigest>(f)) {
            QString d;
            for (std::uint8_t c : m->digest)
                if (c != 0)
                    d.append(QLatin1Char(static_cast<char>(c)));
            const bool changed = d != snap_.robotDigest || int(m->waypoint_count) != snap_.robotWaypoints;
            snap_.robotDigest = d;
            snap_.robotWaypoints = static_cast<int>(m->waypoint_count);
            if (changed)
                emit planDigest(d, snap_.robotWaypoints);
        }
        break;
    case msg::ParkbotSimTruth::kId:
        if (auto m = mavlink::decode<msg::ParkbotSimTruth>(f))
            emit simTruth(m->x_m, m->y_m, m->cmd_speed_mps, m->cmd_yaw_rate_radps, m->mission_state,
                          static_cast<qint64>(m->monotonic_usec), m->live != 0);
        break;
    default: break;
    }
}

void RobotMonitor::publish()
{
    if (!vehicle_)
        return;
    const link::LinkStats s = link_.statistics();
    snap_.loss = s.loss;
    snap_.in_Bps = s.in_Bps;
    snap_.out_Bps = s.out_Bps;
    snap_.rssi = s.radio.valid ? s.radio.rssi : -1;
    snap_.remoteRssi = s.radio.valid ? s.radio.remrssi : -1;
    snap_.lastHeard_s = double(heard_.elapsed()) / 1000.0;
    snap_.poseAge_s = snap_.hasPose ? double(poseHeard_.elapsed()) / 1000.0 : -1.0;
    emit snapshotChanged(snap_);
}

} // namespace parkbot::comms::station
