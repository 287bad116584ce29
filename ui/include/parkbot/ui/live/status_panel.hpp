#pragma once
// The robot's state at a glance from two metres: fix type (colour AND words: RTK FIXED green,
// RTK FLOAT orange, DGPS yellow, none red), correction age, satellites, horizontal accuracy,
// battery, speed, cross-track error, mission progress, link quality (loss, RSSI, round trip)
// and bandwidth against the radio budget. Opaque, high contrast, large type.

#include "parkbot/comms/station/robot_monitor.hpp"

#include <QFrame>
#include <QMap>

class QLabel;
class QProgressBar;

namespace parkbot::ui::live {

class StatusPanel : public QFrame {
    Q_OBJECT
public:
    explicit StatusPanel(QWidget* parent = nullptr);
    /// The text shown for a field: "fix", "correction", "satellites", "hacc", "battery", "speed",
    /// "crosstrack", "progress", "link", "bandwidth", "digest", "mode" (for tests and tooltips).
    QString valueText(const QString& field) const;
    /// The fix badge's words for GPS_RAW_INT fix_type (e.g. 6 -> "RTK FIXED").
    static QString fixName(int fixType);
    /// The mission row's word for a HEARTBEAT custom_mode (mission::MissionState), translated
    /// (the core's missionStateName is the protocol's English, for logs and records).
    static QString missionStateText(int missionState);

public slots:
    void setSnapshot(const parkbot::comms::station::RobotSnapshot& s);
    /// The station's plan digest, shown beside the robot's (agreement in words).
    void setStationDigest(const QString& digest);

private:
    static constexpr double kStalePose_s = 3.0; ///< positions come at 1-10 Hz: 3 s without one is news
    QLabel* addRow(const QString& key, const QString& title, const QString& tip);
    void showDigest();
    QMap<QString, QLabel*> values_;
    QLabel* fix_ = nullptr;
    QProgressBar* bandwidth_ = nullptr;
    QString stationDigest_, robotDigest_;
    QString satellitesText_, correctionText_; ///< the fix badge's second line, in parts
    bool shownLost_ = false; ///< the values shown are a lost robot's last known
};

} // namespace parkbot::ui::live
