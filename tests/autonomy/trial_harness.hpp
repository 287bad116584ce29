#pragma once
// An in-process simulated trial: the planner's path, the autonomy and the simulated rig in one
// loop, with the station's side reduced to heartbeats and commands. The onboard process runs
// the same loop with MAVLink in between; this harness is for testing the autonomy itself.

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "parkbot/sim/sim_rig.hpp"

#include <functional>

namespace parkbot::test {

/// The planner's defaults with lanes a little closer than the camera's 0.3 m patch, so the
/// patches of neighbouring lanes overlap and a centimetre or two of cross-track error leaves no
/// unseen seam between them (PARKBOT_TRIAL_CELL overrides it, for measuring). The clearance grows
/// by half the difference, so the outer lanes stay as far from the edges as with 0.3 m cells.
planning::PlannerParams trialPlanner();

struct TrialSetup {
    std::uint64_t seed = 1;
    int trash = 10, distractors = 10;
    double maxTime_s = 3000;
    bool camera = true; ///< false: no frames at all (tests of navigation and failsafes only)
    autonomy::AutonomyConfig config;
    planning::PlannerParams planner = trialPlanner();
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
    double worstBodyOutsideAt_s = 0;  ///< when, and where (true position)
    Point2 worstBodyOutsideWhere_m;
    std::vector<mission::MissionState> statesSeen;
    std::vector<double> holdStarts_s, holdEnds_s;
    int detections = 0, pickupReports = 0, frameVerdicts = 0;
    int pickupsTried = 0;   ///< rake cycles started (first attempts and retries)
    int pickupRetries = 0;  ///< of those, second or later attempts at the same detection
    int nothingUnderRake = 0; ///< cycles that found no item in reach
    std::vector<autonomy::PickupReport> pickups; ///< every rake cycle's report, in order
    std::vector<autonomy::Detection> detectionEvents; ///< with their thumbnails
    std::vector<sim::WorldItem> items;           ///< the world's items at the end (picked or not)
    std::set<int> drivenOverIds, detectedIds;    ///< the rig's scoring sets
    std::size_t thumbnailBytes = 0;
    std::string planDigest;
    std::vector<Point2> path;      ///< the planned path the robot followed, local ENU
    std::uint32_t finalFailsafes = 0;
    std::vector<std::string> statusLines;
};

TrialOutcome runTrial(const Field& field, const TrialSetup& setup);

} // namespace parkbot::test
