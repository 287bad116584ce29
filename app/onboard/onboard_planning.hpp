#pragma once
// The robot's plan (DESIGN.md §4 step 2): the field the robot works on and the coverage path
// it drives. The station sends the field as a MAVLink fence and the planner parameters as
// PARAM_SETs; the robot plans with the same planner and reports the plan digest
// (PARKBOT_PLAN_DIGEST) so the station can refuse to start when the two differ. A fence that
// cannot be read or planned is refused (MAV_MISSION_INVALID, the reason as STATUSTEXT) and
// the previous plan stays; so does the plan while a mission is under way.

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/vehicle/robot_endpoint.hpp"
#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <QObject>
#include <QString>

#include <functional>
#include <optional>

namespace parkbot::onboard {

class OnboardPlanning : public QObject {
    Q_OBJECT
public:
    /// initialField: a field to plan at once (--field), or none (wait for the station's fence).
    /// Registers the planner parameters (planner_parameters.hpp) with the endpoint's ParamServer,
    /// starting at defaults (the mission's: lanes a little narrower than the camera's patch).
    /// Throws parkbot::Error when the initial field cannot be planned.
    OnboardPlanning(comms::vehicle::RobotEndpoint& endpoint, std::optional<Field> initialField,
                    const planning::PlannerParams& defaults = autonomy::defaultMissionPlanner(), QObject* parent = nullptr);

    bool hasPlan() const { return field_.has_value(); }
    /// The field and plan in force (only when hasPlan()); the plan's local frame is the field's.
    const Field& field() const { return *field_; }
    const planning::CoveragePlan& plan() const { return plan_; }

    /// Asked before a new fence or parameter takes effect: false while a mission is under way.
    void setChangeAllowed(std::function<bool()> allowed) { changeAllowed_ = std::move(allowed); }

    /// Sends PARKBOT_PLAN_DIGEST now (the runner calls it every few seconds; it also goes out
    /// after each new plan).
    void reportDigest();

signals:
    /// A new field and plan are in force (after a fence upload or a parameter change).
    void planChanged();
    /// A fence or parameter change could not be planned; the previous plan stays.
    void planFailed(const QString& message);

private:
    std::optional<std::string> validateFence(const std::vector<comms::vehicle::MissionItem>& items);
    void onParameterChanged(const QString& name);
    void adopt(Field field, planning::CoveragePlan plan);
    planning::PlannerParams currentParams() const;

    comms::vehicle::RobotEndpoint& endpoint_;
    std::function<bool()> changeAllowed_ = [] { return true; };
    std::optional<Field> field_;
    planning::CoveragePlan plan_;
    /// Checked and planned by the validator, adopted when the upload completes.
    std::optional<std::pair<Field, planning::CoveragePlan>> pending_;
};

} // namespace parkbot::onboard
