#pragma once
// An in-process simulated trial: the planner's path, the autonomy and the simulated rig in one
// loop, with the station's side reduced to heartbeats and commands. The onboard process runs
// the same loop with MAVLink in between; this harness is for testing the autonomy itself.

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/sim/sim_rig.hpp"

#include <functional>

namespace parkbot::test {

struct TrialSetup {
    std::uint64_t seed = 1;
    int trash = 10, distractors = 10;
    double maxTime_s = 3000;
    bool camera = true; ///< false: no frames at all (tests of navigation and failsafes only)
    autonomy::AutonomyConfig config;
    sim::RigParameters rig;
    /// Called every step before the autonomy: lets a test cut the link, stop corrections, ...
    std::function<void(double t_s, sim::SimRig&, bool& heartbeat)> disturb;
};

struct TrialOutcome {
    bool finished = false;
    double duration_s = 0;
    sim::TrialScore score;
    double positionRms_m = 0, crossTrackRms_m = 0;
    double trueCrossTrackRms_m = 0, trueCrossTrackMax_m = 0; ///< the true robot against the leg it is on
    double worstBodyOutside_m = 0; ///< how far the true robot centre came past the geofence's allowed area
    std::vector<mission::MissionState> statesSeen;
    std::vector<double> holdStarts_s, holdEnds_s;
    int detections = 0, pickupReports = 0, frameVerdicts = 0;
    std::size_t thumbnailBytes = 0;
    std::string planDigest;
    std::uint32_t finalFailsafes = 0;
    std::vector<std::string> statusLines;
};

TrialOutcome runTrial(const Field& field, const TrialSetup& setup);

} // namespace parkbot::test
