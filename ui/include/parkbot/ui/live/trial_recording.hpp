#pragma once
// The trials of the live station (RunController, DemoController) into the records database: the
// hooks RunController calls at a run's start and end, on the records' TrialRecorder (the same
// recorder `parkbot trial` uses, so the station's trial row and its streams are one trial).

#include "parkbot/comms/station/run_controller.hpp"

#include <functional>

namespace parkbot::records {
class TrialRecorder;
struct TrialHeader;
} // namespace parkbot::records

namespace parkbot::ui::live {

/// recorder must be open and outlive the hooks. describe, when set, adds what the caller knows
/// to the trial's header (robot, field version) before the row is written. begin throws
/// parkbot::Error when the recorder is not open or refuses (RunController reports it).
comms::station::TrialRecordHooks recordTrialsIn(records::TrialRecorder& recorder, const QString& softwareVersion,
                                                std::function<void(records::TrialHeader&)> describe = {});

} // namespace parkbot::ui::live
