#include "trial_harness.hpp"

#include "parkbot/perception/colour_classifier.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <cmath>

namespace parkbot::test {

TrialOutcome runTrial(const Field& field, const TrialSetup& setup)
{
    const planning::CoveragePlan plan = planning::planCoverage(field, {});
    TrialOutcome out;
    out.planDigest = plan.report.digest;
    const auto& path = plan.waypoints_local;

    sim::WorldParameters wp;
    wp.seed = setup.seed;
    wp.trashCount = setup.trash;
    wp.distractorCount = setup.distractors;
    const sim::SimWorld world(field, wp);
    sim::RigParameters rp = setup.rig;
    rp.seed = setup.seed;
    const double yaw0 = std::atan2(path[1].y - path[0].y, path[1].x - path[0].x);
    sim::SimRig rig(world, rp, path[0], yaw0 + 0.1);
    autonomy::Autonomy robot(field, path, setup.config, std::make_unique<perception::ColourClassifier>(), rig);
    const safety::Geofence fence(field, setup.config.geofence);

    double t = 0.0, lastHeartbeat = -1.0, sumPos2 = 0, sumXt2 = 0, sumTrueXt2 = 0;
    long n = 0;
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
            } else if (std::holds_alternative<autonomy::PickupReport>(e)) {
                ++out.pickupReports;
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
        const auto st = robot.status();
        if (state == mission::MissionState::Running && st.pose.valid) {
            const double e = distance_m(st.pose.position_m, rig.truth().position_m);
            sumPos2 += e * e;
            sumXt2 += st.crossTrack_m * st.crossTrack_m;
            const Point2 a = path[st.leg], b = path[st.leg + 1];
            const double trueXt = std::abs(cross((1.0 / distance_m(a, b)) * (b - a), rig.truth().position_m - a));
            sumTrueXt2 += trueXt * trueXt;
            out.trueCrossTrackMax_m = std::max(out.trueCrossTrackMax_m, trueXt);
            ++n;
        }
        const auto check = fence.check(rig.truth().position_m, rig.truth().yaw_rad, 0.0);
        out.worstBodyOutside_m = std::max(out.worstBodyOutside_m, -check.clearance_m);
    }
    out.duration_s = t;
    out.finalFailsafes = robot.mission().failsafes();
    out.score = rig.score();
    out.positionRms_m = n ? std::sqrt(sumPos2 / double(n)) : 0;
    out.crossTrackRms_m = n ? std::sqrt(sumXt2 / double(n)) : 0;
    out.trueCrossTrackRms_m = n ? std::sqrt(sumTrueXt2 / double(n)) : 0;
    return out;
}

} // namespace parkbot::test
