#include "trial_harness.hpp"

#include "parkbot/perception/colour_classifier.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "parkbot/sim/trial_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace parkbot::test {

planning::PlannerParams trialPlanner()
{
    planning::PlannerParams p = autonomy::defaultMissionPlanner();
    if (const char* cell = std::getenv("PARKBOT_TRIAL_CELL")) { // for experiments with the lane spacing
        p.cell_m = std::atof(cell);
        p.clearance_m = planning::kDefaultClearance_m + 0.5 * std::max(0.0, 0.3 - p.cell_m);
    }
    return p;
}

TrialOutcome runTrial(const Field& field, const TrialSetup& setup)
{
    const planning::CoveragePlan plan = planning::planCoverage(field, setup.planner);
    TrialOutcome out;
    out.planDigest = plan.report.digest;
    const auto& path = plan.waypoints_local;
    out.path = path;

    sim::WorldParameters wp;
    wp.seed = setup.seed;
    wp.trashCount = setup.trash;
    wp.distractorCount = setup.distractors;
    // The colour classifier runs here: the flat lawn it was tuned on (on photo grass it calls most
    // lawn frames trash; docs/benchmarks.md "Simulated camera and camera rate").
    wp.photoGrass = false;
    const sim::SimWorld world(field, wp);
    sim::RigParameters rp = setup.rig;
    rp.seed = setup.seed;
    const double yaw0 = std::atan2(path[1].y - path[0].y, path[1].x - path[0].x);
    sim::SimRig rig(world, rp, path[0], yaw0 + 0.1);
    autonomy::Autonomy robot(field, path, setup.config, std::make_unique<perception::ColourClassifier>(), rig);
    const safety::Geofence fence(field, setup.config.geofence);

    double t = 0.0, lastHeartbeat = -1.0;
    sim::TrialMetrics metrics;
    bool started = false;
    autonomy::DriveCommand cmd;
    mission::MissionState previous = mission::MissionState::Idle;
    while (t < setup.maxTime_s) {
        const sim::RigSamples s = rig.step(cmd.speed_mps, cmd.yawRate_radps);
        t = rig.now_s();
        bool heartbeat = true;
        if (setup.disturb)
            setup.disturb(t, rig, heartbeat);
        if (heartbeat && t - lastHeartbeat >= 1.0) {
            robot.stationHeartbeat(t);
            lastHeartbeat = t;
        }
        robot.addGyro(s.gyro);
        robot.addOdometry(s.odometry);
        if (s.gnss)
            robot.addGnss(*s.gnss);
        if (setup.camera && s.frameDue && robot.wantsFrames())
            robot.addFrame(t, rig.renderFrame());
        robot.batteryLevel(t, s.battery_percent);
        if (!started && t > 0.5) {
            robot.command(t, mission::Command::Arm);
            robot.command(t, mission::Command::Start);
            started = true;
        }
        cmd = robot.step(t);
        for (auto& e : robot.takeEvents()) {
            if (std::holds_alternative<autonomy::Detection>(e)) {
                rig.noteDetection(t);
                ++out.detections;
                out.thumbnailBytes = std::max(out.thumbnailBytes, std::get<autonomy::Detection>(e).thumbnailJpeg.size());
                out.detectionEvents.push_back(std::get<autonomy::Detection>(e));
            } else if (const auto* report = std::get_if<autonomy::PickupReport>(&e)) {
                ++out.pickupReports;
                out.nothingUnderRake += report->detail == "nothing under the rake" ? 1 : 0;
                out.pickups.push_back(*report);
            } else if (std::holds_alternative<autonomy::FrameVerdict>(e)) {
                ++out.frameVerdicts;
            } else if (const auto* line = std::get_if<autonomy::StatusLine>(&e)) {
                out.statusLines.push_back(line->text);
            } else if (const auto* change = std::get_if<autonomy::MissionChange>(&e)) {
                if (change->transition.accepted && change->transition.from != change->transition.to)
                    out.statusLines.push_back(std::to_string(change->t_s) + " " + change->transition.reason);
            }
        }
        const mission::MissionState state = robot.mission().state();
        if (state != previous) {
            out.statesSeen.push_back(state);
            if (state == mission::MissionState::Holding)
                out.holdStarts_s.push_back(t);
            if (previous == mission::MissionState::Holding)
                out.holdEnds_s.push_back(t);
            previous = state;
        }
        if (state == mission::MissionState::Done) {
            out.finished = true;
            break;
        }
        metrics.add(robot.status(), rig.truth().position_m, path);
        const auto check = fence.check(rig.truth().position_m, rig.truth().yaw_rad, 0.0);
        if (-check.clearance_m > out.worstBodyOutside_m) {
            out.worstBodyOutside_m = -check.clearance_m;
            out.worstBodyOutsideAt_s = t;
            out.worstBodyOutsideWhere_m = rig.truth().position_m;
        }
    }
    out.duration_s = t;
    out.pickupsTried = static_cast<int>(robot.status().pickupsTried);
    out.pickupRetries = static_cast<int>(robot.status().pickupRetries);
    out.finalFailsafes = robot.mission().failsafes();
    out.score = rig.score();
    out.items = rig.world().items();
    out.drivenOverIds = rig.drivenOverIds();
    out.detectedIds = rig.detectedIds();
    out.positionRms_m = metrics.positionRms_m();
    out.crossTrackRms_m = metrics.estimatedCrossTrackRms_m();
    out.trueCrossTrackRms_m = metrics.crossTrackRms_m();
    out.trueCrossTrackMax_m = metrics.crossTrackMax_m();
    return out;
}

} // namespace parkbot::test
