#pragma once
// Turns the autonomy's status and events into MAVLink for the station: standard messages at
// their stream rates (so the operator can lower them), and the Parkbot dialect for every
// frame's verdict, detections (with a JPEG thumbnail through image transfer) and pickups.

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/vehicle/image_transfer.hpp"
#include "parkbot/comms/vehicle/robot_endpoint.hpp"
#include "parkbot/field/field.hpp"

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
    /// The heartbeat's mode and state follow the mission.
    void updateHeartbeat(const autonomy::AutonomyStatus& status);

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
    std::uint16_t nextThumbnailId_ = 1;
};

} // namespace parkbot::onboard
