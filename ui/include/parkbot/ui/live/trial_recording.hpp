#pragma once
// The trials of the live station (RunController, DemoController) into the records database: the
// hooks RunController calls at a run's start and end, on the records' TrialRecorder (the same
// recorder `parkbot trial` uses, so the station's trial row and its streams are one trial).

#include "parkbot/comms/station/run_controller.hpp"
#include "parkbot/perception/decision_rule.hpp"

#include <functional>

namespace parkbot::records {
class TrialRecorder;
struct TrialHeader;
} // namespace parkbot::records

namespace parkbot::ui::live {

/// The operator recorded with a trial: the login name the station runs under (empty: unknown).
QString operatorUserName();
/// The decision thresholds recorded with a trial: {"frame_p","moving_average","window"}. recordTrialsIn
/// fills in the rule's defaults (the paper's 0.5); the station replaces them with the rule the robot
/// reported ("rule p>=0.620 avg>0.90 of 10" STATUSTEXT: a learned model runs at its card's threshold).
QString thresholdsJson(const perception::DecisionParameters& d = {});

/// recorder must be open and outlive the hooks. describe, when set, adds what the caller knows
/// to the trial's header (robot, field version) before the row is written. begin throws
/// parkbot::Error when the recorder is not open or refuses (RunController reports it).
/// plans, when set, gives the plan of each trial (RunController::stationPlan, the one the robot
/// runs): recorded in the plans table and named by the trial (must outlive the hooks).
comms::station::TrialRecordHooks recordTrialsIn(records::TrialRecorder& recorder, const QString& softwareVersion,
                                                std::function<void(records::TrialHeader&)> describe = {},
                                                const comms::station::RunController* plans = nullptr);

} // namespace parkbot::ui::live
