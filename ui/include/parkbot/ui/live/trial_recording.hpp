#pragma once
// The trials of the live station (RunController, DemoController) into the records database:
// the hooks RunController calls at a run's start and end, on records::beginTrial / endTrial
// (the records issue's TrialRecorder can take their place without a change in comms).

#include "parkbot/comms/station/run_controller.hpp"

namespace parkbot::records {
class Database;
}

namespace parkbot::ui::live {

/// db must outlive the hooks. softwareVersion goes into the trial row.
comms::station::TrialRecordHooks recordTrialsIn(records::Database& db, const QString& softwareVersion);

} // namespace parkbot::ui::live
