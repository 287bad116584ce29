#pragma once
// `parkbot-station --demo` in one object: starts `parkbot-onboard --sim` through OnboardProcess
// on a free loopback UDP port (the real process and protocol), connects the ConnectionManager to
// it, uploads the field through RunController (parameters, fence, digest check), arms and starts
// by itself, then leaves the operator in control (the robot does not quit when the mission is
// done). The speed-up defaults to one that ends the field in about two minutes of wall time.

#include "parkbot/comms/station/onboard_process.hpp"
#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

namespace parkbot::comms::station {

class ConnectionManager;
class RunController;

struct DemoOptions {
    QString fieldPath;          ///< empty: $PARKBOT_SHARED_DATA or /work/shared/data, fields/paper-trial-field.geojson
    double speedUp = 0;         ///< 0: suggestedSpeedUp() for the field
    double targetWall_s = 120;  ///< what the suggested speed-up aims at
    int trash = 10;
    std::uint64_t seed = 1;
    double truthRate_Hz = 0;    ///< live simulation truth (tests, benchmarks)
    QString onboardExecutable;  ///< empty: OnboardProcess::findOnboardExecutable()
    /// The planner parameters uploaded with the field; empty: autonomy::defaultMissionPlanner().
    std::optional<planning::PlannerParams> params;
};

/// The default demo field (the paper's trial field).
QString defaultDemoField();
/// The speed-up that runs a path of pathLength_m at the mission speed (0.2 m/s) plus a pickup
/// allowance in about targetWall_s, never below 1.
double suggestedSpeedUp(double pathLength_m, int trash, double targetWall_s);

class DemoController : public QObject {
    Q_OBJECT
public:
    DemoController(ConnectionManager& connection, RunController& run, DemoOptions options, QObject* parent = nullptr);
    ~DemoController() override;

    /// Loads the field, starts the robot and goes on by itself; failures come as failed().
    void start();
    void stop();
    const Field* field() const { return field_.get(); }
    double speedUp() const { return speedUp_; }
    /// The simulated robot's process id (0 when none runs), e.g. for a test that kills it.
    qint64 robotProcessId() const;
    OnboardProcess* robotProcess() const { return robot_.get(); }
    /// The field as the demo loaded it (for the map), valid after start().
    QString fieldPath() const { return options_.fieldPath; }

signals:
    void progress(const QString& line);
    /// The field is loaded (the map can show it) before the robot starts.
    void fieldLoaded(const QString& path);
    /// The mission was started: the operator is in control from here.
    void running();
    void failed(const QString& reason);
    /// The simulated robot's process ended after the demo handed over (a crash: code -1): the
    /// operator has no robot any more (it was an INFO line among the progress).
    void robotExited(int exitCode, const QString& why);

private:
    void fail(const QString& why);
    ConnectionManager& connection_;
    RunController& run_;
    DemoOptions options_;
    std::unique_ptr<Field> field_;
    std::unique_ptr<OnboardProcess> robot_;
    double speedUp_ = 1;
    bool started_ = false, done_ = false;
    QList<QMetaObject::Connection> connections_;
};

} // namespace parkbot::comms::station
