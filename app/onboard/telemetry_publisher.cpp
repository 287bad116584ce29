#include "telemetry_publisher.hpp"

#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::onboard {

namespace msg = comms::mavlink::msg;
using mission::MissionState;

namespace {

std::int32_t degE7(double deg) { return static_cast<std::int32_t>(std::lround(deg * 1e7)); }
std::uint64_t usec(double t_s) { return static_cast<std::uint64_t>(std::llround(t_s * 1e6)); }

/// GPS_RAW_INT fix_type: 0 no GPS, 1 no fix, 3 3D, 4 DGPS, 5 RTK float, 6 RTK fixed.
std::uint8_t gpsFixType(localization::FixType f)
{
    switch (f) {
    case localization::FixType::None: return 1;
    case localization::FixType::Single: return 3;
    case localization::FixType::Dgps: return 4;
    case localization::FixType::RtkFloat: return 5;
    case localization::FixType::RtkFixed: return 6;
    }
    return 0;
}

/// Compass heading in centidegrees (clockwise from north) from an ENU yaw.
std::uint16_t headingCdeg(double yaw_rad)
{
    double deg = 90.0 - yaw_rad * 180.0 / 3.14159265358979323846;
    deg = std::fmod(deg + 360.0, 360.0);
    return static_cast<std::uint16_t>(std::lround(deg * 100.0) % 36000);
}

} // namespace

msg::Heartbeat robotHeartbeat()
{
    msg::Heartbeat hb;
    hb.type = 10;     // MAV_TYPE_GROUND_ROVER
    hb.autopilot = 0; // MAV_AUTOPILOT_GENERIC
    hb.base_mode = 1; // CUSTOM_MODE_ENABLED
    hb.system_status = 3;
    hb.mavlink_version = 3;
    return hb;
}

TelemetryPublisher::TelemetryPublisher(comms::vehicle::RobotEndpoint& endpoint, comms::link::MavlinkLink& link,
                                       const Field& field)
    : endpoint_(endpoint)
    , images_(link)
    , field_(field)
{
    // Default rates (us); the station can change them with SET_MESSAGE_INTERVAL.
    auto& rates = endpoint_.rates();
    rates.setDefault(msg::GlobalPositionInt::kId, 200000);
    rates.setDefault(msg::GpsRawInt::kId, 1000000);
    rates.setDefault(msg::NavControllerOutput::kId, 500000);
    rates.setDefault(msg::SysStatus::kId, 1000000);
    rates.setDefault(msg::MissionCurrent::kId, 1000000);
    rates.setDefault(msg::ParkbotGnssStatus::kId, 1000000);
}

void TelemetryPublisher::setReceiverStatus(std::optional<int> satellites, std::optional<double> correctionAge_s,
                                           std::uint8_t source)
{
    satellites_ = satellites;
    correctionAge_s_ = correctionAge_s;
    correctionSource_ = source;
}

GeoPoint TelemetryPublisher::toGeo(Point2 p) const { return field_.frame().toGeo2(p); }

void TelemetryPublisher::publishStatus(const autonomy::AutonomyStatus& s)
{
    const GeoPoint g = toGeo(s.pose.position_m);
    msg::GlobalPositionInt pos;
    pos.time_boot_ms = static_cast<std::uint32_t>(std::llround(s.t_s * 1000));
    pos.lat = degE7(g.lat_deg);
    pos.lon = degE7(g.lon_deg);
    pos.vx = static_cast<std::int16_t>(std::lround(100 * s.pose.speed_mps * std::sin(s.pose.yaw_rad))); // north
    pos.vy = static_cast<std::int16_t>(std::lround(100 * s.pose.speed_mps * std::cos(s.pose.yaw_rad))); // east
    pos.hdg = headingCdeg(s.pose.yaw_rad);
    endpoint_.sendTelemetry(pos);

    msg::GpsRawInt gps;
    gps.time_usec = usec(s.t_s);
    gps.lat = pos.lat;
    gps.lon = pos.lon;
    gps.fix_type = gpsFixType(s.fix);
    gps.h_acc = static_cast<std::uint32_t>(std::lround(s.gnssHAcc_m * 1000));
    gps.eph = static_cast<std::uint16_t>(std::min(65535.0, s.gnssHAcc_m * 100));
    gps.epv = 65535;
    gps.satellites_visible = satellites_ ? static_cast<std::uint8_t>(std::clamp(*satellites_, 0, 254)) : 255;
    endpoint_.sendTelemetry(gps);

    msg::ParkbotGnssStatus corrections;
    corrections.time_usec = gps.time_usec;
    if (correctionAge_s_ && *correctionAge_s_ >= 0)
        corrections.correction_age_ms = static_cast<std::uint32_t>(std::min(4.0e9, std::round(*correctionAge_s_ * 1000.0)));
    corrections.correction_source = correctionSource_;
    endpoint_.sendTelemetry(corrections);

    msg::NavControllerOutput nav;
    nav.xtrack_error = static_cast<float>(s.crossTrack_m);
    endpoint_.sendTelemetry(nav);

    msg::SysStatus sys;
    sys.battery_remaining = static_cast<std::int8_t>(std::lround(s.battery_percent));
    sys.voltage_battery = static_cast<std::uint16_t>(std::lround(22000 + 3200 * s.battery_percent / 100));
    endpoint_.sendTelemetry(sys);

    msg::MissionCurrent mc;
    mc.seq = static_cast<std::uint16_t>(std::min<std::size_t>(s.leg, 65535));
    mc.total = static_cast<std::uint16_t>(std::min<std::size_t>(s.legs, 65535));
    // MISSION_STATE: 1 no mission, 2 not started, 3 active, 4 paused, 5 complete
    mc.mission_state = s.state == MissionState::Done       ? 5
                       : s.state == MissionState::Paused   ? 4
                       : s.state == MissionState::Idle || s.state == MissionState::Armed ? 2
                                                            : 3;
    endpoint_.sendTelemetry(mc);
}

void TelemetryPublisher::updateHeartbeat(const autonomy::AutonomyStatus& s)
{
    msg::Heartbeat hb = endpoint_.heartbeat().own();
    const bool armed = s.state != MissionState::Idle && s.state != MissionState::EStopped && s.state != MissionState::Done;
    hb.base_mode = static_cast<std::uint8_t>((armed ? 128 : 0) | 1); // SAFETY_ARMED | CUSTOM_MODE_ENABLED
    hb.custom_mode = static_cast<std::uint32_t>(s.state);             // docs/protocol.md: the mission state
    hb.system_status = s.state == MissionState::EStopped  ? 6          // MAV_STATE_EMERGENCY
                       : s.state == MissionState::Holding ? 5          // MAV_STATE_CRITICAL
                       : armed                            ? 4          // MAV_STATE_ACTIVE
                                                          : 3;         // MAV_STATE_STANDBY
    endpoint_.heartbeat().setOwn(hb);
}

void TelemetryPublisher::publishEvents(const std::vector<autonomy::AutonomyEvent>& events)
{
    for (const auto& e : events)
        std::visit([this](const auto& ev) { publish(ev); }, e);
}

void TelemetryPublisher::publish(const autonomy::MissionChange& e)
{
    const auto& t = e.transition;
    if (!t.accepted)
        endpoint_.statusText(4, QString::fromStdString(t.reason)); // MAV_SEVERITY_WARNING
    else if (t.from != t.to) {
        // A start that holds for localisation alone is the heading creep (no heading until the
        // robot has moved): a notice, not the CRITICAL every start logged. Any other failsafe at
        // the start, a hold from a running mission and an e-stop stay critical.
        const bool startCreep = t.to == MissionState::Holding && t.from == MissionState::Armed &&
                                t.reason == "started, holding: localisation lost";
        const std::uint8_t severity = startCreep ? 5 : t.to == MissionState::Holding || t.to == MissionState::EStopped ? 2 : 6;
        endpoint_.statusText(severity, QString::fromStdString(mission::missionStateName(t.to) + ": " + t.reason));
    }
    if (t.accepted && t.to == MissionState::Armed && t.from != MissionState::Armed)
        for (const QString& text : modelReports_)
            endpoint_.statusText(6, text); // MAV_SEVERITY_INFO
}

void TelemetryPublisher::publish(const autonomy::FrameVerdict& e)
{
    msg::ParkbotFrameClassification m;
    m.time_usec = usec(e.t_s);
    m.frame_index = e.frame;
    m.p_trash = static_cast<float>(e.pTrash);
    m.moving_average = static_cast<float>(e.movingAverage);
    m.decision = e.isTrash ? 1 : 0;
    // Regression: the patch's position was left at 0, 0, so every recorded verdict sat off Africa.
    const GeoPoint g = toGeo(e.patch_m);
    m.lat = degE7(g.lat_deg);
    m.lon = degE7(g.lon_deg);
    endpoint_.send(m);
}

void TelemetryPublisher::publish(const autonomy::Detection& e)
{
    const GeoPoint g = toGeo(e.position_m);
    msg::ParkbotDetection m;
    m.time_usec = usec(e.t_s);
    m.detection_id = e.id;
    m.lat = degE7(g.lat_deg);
    m.lon = degE7(g.lon_deg);
    m.x_m = static_cast<float>(e.position_m.x);
    m.y_m = static_cast<float>(e.position_m.y);
    m.confidence = static_cast<float>(e.pTrash);
    lastPatch_m_ = e.position_m;
    const QByteArray jpeg(reinterpret_cast<const char*>(e.thumbnailJpeg.data()), static_cast<qsizetype>(e.thumbnailJpeg.size()));
    if (!jpeg.isEmpty() && images_.send(jpeg, 96, 96, 70))
        m.thumbnail_id = nextThumbnailId_++;
    endpoint_.send(m);
}

void TelemetryPublisher::publish(const autonomy::PickupReport& e)
{
    const GeoPoint g = toGeo(lastPatch_m_);
    msg::ParkbotPickupResult m;
    m.time_usec = usec(e.t_s);
    m.detection_id = e.detectionId;
    m.duration_ms = static_cast<std::uint32_t>(std::lround(e.duration_s * 1000));
    m.lat = degE7(g.lat_deg);
    m.lon = degE7(g.lon_deg);
    m.result = e.success ? 0 : 1;
    endpoint_.send(m);
    // A missed item is something the operator should look at (MAV_SEVERITY_WARNING), a pickup news.
    endpoint_.statusText(e.success ? 6 : 4, QString::fromStdString((e.success ? "picked: " : "pickup failed: ") + e.detail));
}

void TelemetryPublisher::publish(const autonomy::StatusLine& e)
{
    const std::uint8_t severity = e.severity == autonomy::StatusLine::Severity::Critical ? 2
                                  : e.severity == autonomy::StatusLine::Severity::Warning ? 4
                                                                                           : 6;
    endpoint_.statusText(severity, QString::fromStdString(e.text));
}

} // namespace parkbot::onboard
