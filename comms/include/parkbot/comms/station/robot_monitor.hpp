#pragma once
// The live state of one robot for the station's panels: VehicleSession's telemetry gathered into
// one RobotSnapshot (emitted at most kSnapshot_Hz, so the panels repaint at a steady pace however
// fast the streams come), and the robot's events as signals with plain types (pose, per-frame
// verdict, detection, its JPEG thumbnail, pickup, status text, plan digest, simulation truth).
// Qt Core only: the widgets (ui/live) and the map layers connect to it; nothing here paints.
//
// Units: degrees WGS84, heading in degrees clockwise from north (compass), metres, m/s, seconds.

#include "parkbot/comms/vehicle/image_transfer.hpp"
#include "parkbot/comms/vehicle/vehicle_session.hpp"

#include <QByteArray>
#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

namespace parkbot::comms::station {

/// Radio budget of a 57,600 baud telemetry radio, both directions together (DESIGN.md §5).
inline constexpr double kRadioBudget_Bps = 5000.0;

/// The failsafes a robot holds for, from the STATUSTEXT announcing that it entered holding:
/// "holding: holding: localisation lost" and "holding: started, holding: geofence" give what
/// follows the last "holding: "; any other text (another state's) gives an empty string.
QString holdReasonFromStatusText(const QString& text);

struct RobotSnapshot {
    int sysid = 0;
    bool linkAlive = false;
    // Mission state (HEARTBEAT custom_mode: mission::MissionState), -1 unknown
    int missionState = -1;
    bool armed = false;
    // Pose (GLOBAL_POSITION_INT)
    bool hasPose = false;
    double lat_deg = 0, lon_deg = 0;
    double heading_deg = 0; ///< clockwise from north
    double speed_mps = 0;
    double poseAge_s = -1; ///< seconds since that GLOBAL_POSITION_INT came; -1 none yet
    // GNSS (GPS_RAW_INT): fix_type 0 none .. 3 3D, 4 DGPS, 5 RTK float, 6 RTK fixed; -1 unknown
    int fixType = -1;
    double hAcc_m = -1;          ///< -1 unknown
    int satellites = -1;         ///< -1 unknown (GPS_RAW_INT sends 255)
    double correctionAge_s = -1; ///< PARKBOT_GNSS_STATUS; -1: not reported (or none received)
    int correctionSource = 0;    ///< PARKBOT_GNSS_STATUS: 0 unknown, 1 relayed by the station, 2 the robot's own
    // SYS_STATUS
    double battery_pct = -1; ///< -1 unknown
    double battery_V = 0;
    // NAV_CONTROLLER_OUTPUT / MISSION_CURRENT
    bool hasCrossTrack = false; ///< a NAV_CONTROLLER_OUTPUT has come (else crossTrack_m means nothing)
    double crossTrack_m = 0;
    int missionSeq = 0, missionTotal = 0;
    // Link (MavlinkLink statistics; RADIO_STATUS when a radio sends it)
    double loss = 0;           ///< 0..1, from sequence gaps
    int rssi = -1, remoteRssi = -1; ///< radio units, -1 no RADIO_STATUS
    double roundTrip_ms = -1;  ///< last command answered at the first attempt; -1 none yet
    double in_Bps = 0, out_Bps = 0;
    double budget_Bps = kRadioBudget_Bps;
    double lastHeard_s = -1;   ///< seconds since the last frame from the robot
    /// Why the robot holds, from its last STATUSTEXT naming it ("holding: localisation lost":
    /// the failsafes); empty while it does not hold or has not said.
    QString holdReason;
    // Plan digest the robot reports (PARKBOT_PLAN_DIGEST)
    QString robotDigest;
    int robotWaypoints = 0;
    /// Mission progress 0..1 from MISSION_CURRENT (legs done / legs).
    double progress() const { return missionTotal > 0 ? double(missionSeq) / missionTotal : 0.0; }
};

class RobotMonitor : public QObject {
    Q_OBJECT
public:
    static constexpr int kSnapshot_Hz = 5;
    /// The robot counts as lost after this long without any frame (its telemetry comes at
    /// 5 Hz, so this answers sooner than the 3 s heartbeat watch, whose last heartbeat may be
    /// a second old when the robot dies).
    static constexpr int kSilence_ms = 3000;
    RobotMonitor(link::MavlinkLink& link, QObject* parent = nullptr);

    /// Follows another robot (nullptr: none); the snapshot starts afresh.
    void setVehicle(vehicle::VehicleSession* vehicle);
    vehicle::VehicleSession* vehicle() const { return vehicle_; }
    const RobotSnapshot& snapshot() const { return snap_; }
    /// A command answered at its first attempt took this long (the link's round trip).
    void noteRoundTrip(double ms);

signals:
    void snapshotChanged(const parkbot::comms::station::RobotSnapshot& snapshot);
    void linkLost();
    void linkRegained();
    /// Every GLOBAL_POSITION_INT. heading_deg clockwise from north; hAcc_m the latest GPS_RAW_INT
    /// h_acc (-1 unknown); robotTime_s since the robot's boot (time_boot_ms).
    void pose(double lat_deg, double lon_deg, double heading_deg, double hAcc_m, double robotTime_s);
    /// PARKBOT_FRAME_CLASSIFICATION: robotTime_s since the robot's boot.
    void frameVerdict(double robotTime_s, int frameIndex, double pTrash, double movingAverage, bool isTrash);
    /// PARKBOT_DETECTION; hasThumbnail: a JPEG follows as thumbnail(detectionId, ...).
    void detection(int detectionId, double robotTime_s, double lat_deg, double lon_deg, double confidence, bool hasThumbnail);
    /// The JPEG of a detection (ImageTransfer), when it completes.
    void thumbnail(int detectionId, const QByteArray& jpeg, int width, int height);
    /// PARKBOT_PICKUP_RESULT. result: 0 picked, 1 missed, 2 aborted, 3 too large.
    void pickup(int detectionId, bool success, int result, double lat_deg, double lon_deg, double duration_s,
                double robotTime_s);
    /// STATUSTEXT (MAV_SEVERITY 0 emergency .. 7 debug).
    void statusText(int severity, const QString& text);
    void planDigest(const QString& digest, int waypoints);
    /// PARKBOT_SIM_TRUTH (simulated robots only). monotonic_us: the robot computer's CLOCK_MONOTONIC.
    void simTruth(double x_m, double y_m, double cmdSpeed_mps, double cmdYawRate_radps, int missionState,
                  qint64 monotonic_us, bool live);

private:
    void onFrame(const mavlink::Frame& f);
    void publish();
    void watchSilence();

    link::MavlinkLink& link_;
    QPointer<vehicle::VehicleSession> vehicle_;
    vehicle::ImageReceiver* images_ = nullptr;
    QList<QMetaObject::Connection> connections_;
    RobotSnapshot snap_;
    QTimer publish_;
    QTimer silence_;
    QElapsedTimer heard_;
    QElapsedTimer poseHeard_; ///< since the last GLOBAL_POSITION_INT
    int pendingThumbnail_ = 0;  ///< a detection whose image has not come yet
    QByteArray unclaimedImage_; ///< an image that came before its detection message
    int unclaimedW_ = 0, unclaimedH_ = 0;
};

} // namespace parkbot::comms::station

Q_DECLARE_METATYPE(parkbot::comms::station::RobotSnapshot)
