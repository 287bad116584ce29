#pragma once
// Turns the autonomy's status and events into MAVLink for the station: standard messages at
// their stream rates (so the operator can lower them), and the Parkbot dialect for every
// frame's verdict, detections (with a JPEG thumbnail through image transfer) and pickups.

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/vehicle/image_transfer.hpp"
#include "parkbot/comms/vehicle/robot_endpoint.hpp"
#include "parkbot/field/field.hpp"

#include <QStringList>

#include <optional>

namespace parkbot::onboard {

/// The robot's own HEARTBEAT before any state is known: a generic ground rover with custom modes
/// (TelemetryPublisher::updateHeartbeat fills in the mission state).
comms::mavlink::msg::Heartbeat robotHeartbeat();

class TelemetryPublisher {
public:
    TelemetryPublisher(comms::vehicle::RobotEndpoint& endpoint, comms::link::MavlinkLink& link, const Field& field);
    /// Periodic streams (called every control step; each goes out when its rate says so).
    void publishStatus(const autonomy::AutonomyStatus& status);
    /// Everything the autonomy queued since the last call.
    void publishEvents(const std::vector<autonomy::AutonomyEvent>& events);
    /// What the GNSS receiver says beyond the fix the autonomy uses: satellites in the solution
    /// (GPS_RAW_INT satellites_visible; empty: unknown, sent as 255) and the age of its newest
    /// corrections, s (PARKBOT_GNSS_STATUS; empty: none received or unknown). source: 1 relayed
    /// by the station, 2 the robot's own (docs/protocol.md).
    void setReceiverStatus(std::optional<int> satellites, std::optional<double> correctionAge_s, std::uint8_t source);
    /// The heartbeat's mode and state follow the mission.
    void updateHeartbeat(const autonomy::AutonomyStatus& status);
    /// The STATUSTEXTs naming the classifier and its rule (OnboardClassifier::reports), sent again
    /// at every arming: by then the station listens, and each trial's record gets them (docs/protocol.md).
    void setModelReports(const QStringList& texts) { modelReports_ = texts; }

private:
    void publish(const autonomy::MissionChange& e);
    void publish(const autonomy::FrameVerdict& e);
    void publish(const autonomy::Detection& e);
    void publish(const autonomy::PickupReport& e);
    void publish(const autonomy::StatusLine& e);
    GeoPoint toGeo(Point2 p) const;

    comms::vehicle::RobotEndpoint& endpoint_;
    comms::vehicle::ImageSender images_;
    const Field& field_;
    Point2 lastPatch_m_;
    std::optional<int> satellites_;
    std::optional<double> correctionAge_s_;
    std::uint8_t correctionSource_ = 0;
    std::uint16_t nextThumbnailId_ = 1;
    QStringList modelReports_;
};

} // namespace parkbot::onboard
