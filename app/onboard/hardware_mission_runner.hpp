#pragma once
// parkbot-onboard on the real robot: the autonomy (Autonomy) fed by the real devices and
// stepped at 50 Hz on the wall clock, the station on the other side of a real MAVLink link.
//   GNSS receiver (GnssReceiver, serial / TCP)  -> fixes in the field's local frame
//   camera (CameraSource, VideoCapture)          -> 300x300 frames at up to 10/s
//   actuator bridge (ActuatorBridge, serial)     -> odometry, gyro, battery, rake, e-stop button
//   station (RobotEndpoint)                      -> commands, heartbeats, RTCM for the receiver
// A device that cannot be opened fails the start; one that goes quiet later is reported
// (stderr and STATUSTEXT) and, while the mission runs, pauses it (camera, bridge).

#include "actuator_bridge.hpp"
#include "camera_source.hpp"
#include "capture_service.hpp"
#include "manual_pickup.hpp"
#include "onboard_classifier.hpp"
#include "onboard_options.hpp"
#include "onboard_planning.hpp"
#include "telemetry_publisher.hpp"

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/gnss/gnss_receiver.hpp"
#include "parkbot/comms/vehicle/robot_endpoint.hpp"
#include "parkbot/comms/vehicle/rtcm_relay.hpp"

#include <QElapsedTimer>
#include <QHash>
#include <QObject>
#include <QTimer>

#include <memory>

namespace parkbot::onboard {

class HardwareMissionRunner : public QObject {
    Q_OBJECT
public:
    /// Throws parkbot::Error when the field cannot be planned or an option is unusable.
    HardwareMissionRunner(const OnboardOptions& options, const Field& field, comms::link::MavlinkLink& link,
                          QObject* parent = nullptr);
    ~HardwareMissionRunner() override;
    /// Opens the devices and starts the control loop; throws parkbot::Error naming the device
    /// that cannot be opened.
    void start();

private:
    void buildAutonomy();
    /// The bridge's rake and brush as the operator's MAV_CMD_USER_2 works them.
    ManualPickup::Hardware pickupHardware();
    void adoptPlan();
    void tick();
    void onFix(const gnss::GnssFix& fix);
    void onFrame(const cv::Mat& bgr);
    void checkDevices(double t_s);
    void followEStop();
    void pauseForDevice(const QString& why);
    /// stderr and STATUSTEXT; the same message at most once every 5 s.
    void report(std::uint8_t severity, const QString& message);
    double now_s() const { return static_cast<double>(clock_.nsecsElapsed()) * 1e-9; }

    OnboardOptions options_;
    OnboardClassifier classifier_{options_.model}; ///< loaded at boot; throws for a model that cannot load
    Field field_; ///< the plan's field (planning_.field()); its local frame is the estimator's
    QElapsedTimer clock_;
    comms::vehicle::RobotEndpoint endpoint_;
    OnboardPlanning planning_;
    ActuatorBridge bridge_;
    MissionRakeActuator missionRake_{bridge_}; ///< the bridge's rake as the autonomy holds it
    gnss::GnssReceiver gnss_;
    CameraSource camera_;
    std::unique_ptr<autonomy::Autonomy> autonomy_;
    TelemetryPublisher telemetry_;
    comms::vehicle::RtcmReceiver rtcm_;
    ManualPickup manualPickup_; ///< MAV_CMD_USER_2: the rake and brush by hand
    CaptureService capture_;    ///< --capture-dir: frames saved under the station's label
    QTimer timer_;

    QHash<QString, double> lastReported_s_;
    double lastPlanReport_s_ = -1e9;
    double lastFrame_s_ = 0.0, lastFix_s_ = 0.0, lastGnssBytes_s_ = 0.0;
    std::uint64_t gnssBytesSeen_ = 0;
    bool cameraStopped_ = false, cameraQuiet_ = false, gnssQuiet_ = false, gnssNoFix_ = false;
    bool eStopSent_ = false;
    std::optional<int> satellites_;        ///< of the latest fix (GGA / NAV-PVT)
    std::optional<double> correctionAge_s_; ///< of the latest fix (GGA field 13), s
    double lastLinkRtcm_s_ = -1e9;          ///< robot time of the last RTCM relayed over the link
};

} // namespace parkbot::onboard
