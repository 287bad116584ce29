#pragma once
// Getting a robot ready to run a field (DESIGN.md §4, step 2), the part of a trial before arming:
// set the planner parameters (PARAM_SET, each checked against the value the robot kept), send the
// field as a fence, and wait until the robot's plan digest is the station's own. Used by
// TrialSupervisor (`parkbot trial`) and by the station GUI's RunController, so both prepare a
// robot in exactly the same way. Each step has its own message on failure, naming what the
// robot did; finished() comes exactly once.

#include "parkbot/comms/vehicle/vehicle_session.hpp"
#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <QObject>
#include <QString>
#include <QTimer>

#include <string>

namespace parkbot::comms::vehicle {
class ParamClient;
}

namespace parkbot::comms::station {

class RobotPreparation : public QObject {
    Q_OBJECT
public:
    enum class Step { SettingParameters, UploadingFence, CheckingDigest, Done, Failed };
    static QString stepName(Step step);

    /// field: as the operator has it (sent as a fence); stationDigest / stationWaypoints: the
    /// station's own plan on fieldAsTheRobotSeesIt(field) with asSentOverMavlink(params).
    RobotPreparation(link::MavlinkLink& link, vehicle::VehicleSession& vehicle, Field field, planning::PlannerParams params,
                     std::string stationDigest, std::size_t stationWaypoints, double digestWait_s,
                     QObject* parent = nullptr);

    void start();
    Step step() const { return step_; }
    /// The last digest the robot reported (empty before the first).
    const std::string& robotDigest() const { return robotDigest_; }

signals:
    /// step: Step as int (plain type for queued connections and widgets); name: stepName().
    void stepEntered(int step, const QString& name);
    void progress(const QString& line);
    /// Each digest the robot reports while the station waits for it.
    void digestReport(const QString& robotDigest, int robotWaypoints, bool agrees);
    void finished(bool ok, const QString& error);

private:
    void enter(Step s);
    void setNextParameter();
    void uploadFence();
    void onFrame(const mavlink::Frame& f);
    void fail(const QString& why);

    link::MavlinkLink& link_;
    vehicle::VehicleSession& vehicle_;
    Field field_;
    planning::PlannerParams params_;
    std::string stationDigest_;
    std::size_t stationWaypoints_;
    double digestWait_s_;
    vehicle::ParamClient* paramClient_ = nullptr;
    std::size_t nextParameter_ = 0;
    Step step_ = Step::SettingParameters;
    bool started_ = false;
    QTimer digestTimeout_;
    QString mismatch_; ///< the last differing digest, in words
    std::string robotDigest_;
};

} // namespace parkbot::comms::station
