#pragma once
// Whether the robot may be started, in one line the operator reads at a glance: Not connected /
// Not ready (with every reason) / Ready / Running / Paused / Link lost / Done / E-stop latched /
// E-stop not delivered (pressed, not yet acknowledged: above every other state). A pure function of
// what the station knows (evaluateReadiness), and a QObject that re-evaluates it when an input
// changes and says so only when the line changes.

#include "parkbot/comms/station/robot_monitor.hpp"

#include <QObject>
#include <QString>
#include <QStringList>

namespace parkbot::comms::station {

enum class ReadinessState { NotConnected, NotReady, Ready, Running, Paused, LinkLost, Done, EStopLatched, EStopNotDelivered };
inline constexpr ReadinessState kAllReadinessStates[] = {
    ReadinessState::NotConnected, ReadinessState::NotReady, ReadinessState::Ready,
    ReadinessState::Running,      ReadinessState::Paused,   ReadinessState::LinkLost,
    ReadinessState::Done,         ReadinessState::EStopLatched, ReadinessState::EStopNotDelivered};

struct ReadinessInputs {
    bool linkOpen = false;
    bool robotKnown = false; ///< a robot's heartbeat has been heard on the link
    RobotSnapshot robot;
    bool fieldLoaded = false;   ///< the station has a field to run
    bool fieldUploaded = false; ///< parameters and fence accepted by the robot
    bool digestsAgree = false;  ///< the robot's plan digest is the station's own
    bool estopOwed = false;     ///< an e-stop pressed and not yet acknowledged (RunController)
    double minBattery_pct = 20.0;
    bool requireRtkFixed = true;
};

struct ReadinessReport {
    ReadinessState state = ReadinessState::NotConnected;
    QStringList reasons; ///< why not ready (or what qualifies the state), operator's words
    bool operator==(const ReadinessReport& o) const { return state == o.state && reasons == o.reasons; }
};

ReadinessReport evaluateReadiness(const ReadinessInputs& in);
/// "Not connected", "Ready", ... (translated).
QString readinessName(ReadinessState state);

class Readiness : public QObject {
    Q_OBJECT
public:
    explicit Readiness(QObject* parent = nullptr);
    const ReadinessReport& report() const { return report_; }
    const ReadinessInputs& inputs() const { return in_; }

public slots:
    void setLinkOpen(bool open);
    void setRobotKnown(bool known);
    void setSnapshot(const parkbot::comms::station::RobotSnapshot& snapshot);
    void setFieldLoaded(bool loaded);
    void setFieldUploaded(bool uploaded);
    void setDigestsAgree(bool agree);
    void setEStopOwed(bool owed);

signals:
    /// state: ReadinessState as int; text: readinessName(state); reasons: one line each.
    void changed(int state, const QString& text, const QStringList& reasons);

private:
    void update();
    ReadinessInputs in_;
    ReadinessReport report_;
    bool announced_ = false;
};

} // namespace parkbot::comms::station
