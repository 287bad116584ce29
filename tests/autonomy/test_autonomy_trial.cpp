// Whole simulated trials in one process: planner path, autonomy and the simulated rig.
#include "trial_harness.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "test_data.hpp"

#include <QTest>

using namespace parkbot;
using parkbot::test::runTrial;
using parkbot::test::TrialSetup;

namespace {

Field paperField()
{
    const auto r = loadFieldFile(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")).toStdString());
    if (!r.ok())
        throw Error("paper field does not load");
    return r.fields.at(0);
}

} // namespace

class TestAutonomyTrial : public QObject {
    Q_OBJECT
private slots:
    void paperFieldTrial();
    void linkLossHoldsAndResumes();
    void stoppedCorrectionsHoldTheRobot();
    void paperBaselineCanRunTheSameTrial();
};

void TestAutonomyTrial::paperFieldTrial()
{
    TrialSetup setup;
    setup.seed = 1;
    const auto o = runTrial(paperField(), setup);
    qInfo("paper field, seed 1: finished %d in %.0f s; navigation %d/%d, detection %d/%d, pickup %d/%d, total %.0f%%; "
          "false detections %d; position RMS %.3f m, cross-track RMS %.3f m; worst outside %.3f m; %d frames classified",
          o.finished, o.duration_s, o.score.drivenOver, o.score.trash, o.score.detected, o.score.drivenOver,
          o.score.pickedOfDetected, o.score.detected, 100 * o.score.total(), o.score.falseDetections, o.positionRms_m,
          o.crossTrackRms_m, o.worstBodyOutside_m, o.frameVerdicts);
    QVERIFY(o.finished);
    QVERIFY(o.score.navigation() >= 0.8);
    QVERIFY(o.score.detection() >= 0.6);
    // Rates are shares of the stage before (regression: picked litter the camera had not been
    // credited with once made the pickup rate 7/6).
    QVERIFY(o.score.pickedOfDetected <= o.score.detected && o.score.detected <= o.score.drivenOver);
    QVERIFY(o.score.pickup() <= 1.0);
    QVERIFY(o.positionRms_m < 0.05);
    QVERIFY(o.worstBodyOutside_m <= 0.0);
    QCOMPARE(o.detections, o.pickupReports);
    QVERIFY(o.thumbnailBytes > 500 && o.thumbnailBytes < 8000);
}

void TestAutonomyTrial::linkLossHoldsAndResumes()
{
    TrialSetup setup;
    setup.seed = 2;
    setup.trash = 0;
    setup.distractors = 0;
    setup.camera = false;
    setup.disturb = [](double t, sim::SimRig&, bool& heartbeat) { heartbeat = !(t >= 60 && t < 75); };
    const auto o = runTrial(paperField(), setup);
    QVERIFY(o.finished);
    bool sawLinkHold = false;
    for (std::size_t i = 0; i < o.holdStarts_s.size(); ++i)
        if (o.holdStarts_s[i] > 60 && o.holdStarts_s[i] < 64.5) {
            sawLinkHold = true;
            QVERIFY(i < o.holdEnds_s.size());
            QVERIFY(o.holdEnds_s[i] >= 75 && o.holdEnds_s[i] < 76.5);
        }
    QVERIFY(sawLinkHold);
}

void TestAutonomyTrial::stoppedCorrectionsHoldTheRobot()
{
    TrialSetup setup;
    setup.seed = 3;
    setup.trash = 0;
    setup.distractors = 0;
    setup.camera = false;
    setup.disturb = [](double t, sim::SimRig& rig, bool&) { rig.setCorrections(!(t >= 80 && t < 110)); };
    const auto o = runTrial(paperField(), setup);
    QVERIFY(o.finished);
    bool sawRtkHold = false;
    for (std::size_t i = 0; i < o.holdStarts_s.size(); ++i)
        if (o.holdStarts_s[i] > 84 && o.holdStarts_s[i] < 92) {
            sawRtkHold = true;
            QVERIFY(o.holdEnds_s.at(i) > 110); // fixed again only after the corrections return
        }
    QVERIFY(sawRtkHold);
}

void TestAutonomyTrial::paperBaselineCanRunTheSameTrial()
{
    // The paper's localisation on the same field and seeds: its yaw comes from two fixes 0.2 m
    // apart at 0.2 m/s, so 1 cm fix noise gives degrees of yaw noise and the robot wanders off
    // its lanes; the EKF's does not. The geofence must keep the true robot in either case.
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        TrialSetup setup;
        setup.seed = seed;
        setup.trash = 0;
        setup.distractors = 0;
        setup.camera = false;
        setup.maxTime_s = 1500;
        const auto ekf = runTrial(paperField(), setup);
        setup.config.localizer = autonomy::Localizer::PaperTwoFix;
        const auto paper = runTrial(paperField(), setup);
        qInfo("seed %d: true cross-track RMS ekf %.3f m (max %.3f) vs paper %.3f m (max %.3f); finished %d / %d; "
              "worst body outside %.3f / %.3f m",
              int(seed), ekf.trueCrossTrackRms_m, ekf.trueCrossTrackMax_m, paper.trueCrossTrackRms_m,
              paper.trueCrossTrackMax_m, ekf.finished, paper.finished, ekf.worstBodyOutside_m, paper.worstBodyOutside_m);
        QVERIFY(ekf.finished);
        QVERIFY(ekf.trueCrossTrackRms_m < paper.trueCrossTrackRms_m);
        QVERIFY(ekf.worstBodyOutside_m <= 0.0);
        // The fence stops the baseline with its body at most the fence tolerance plus a stop out.
        QVERIFY(paper.worstBodyOutside_m < 0.1);
    }
}

QTEST_GUILESS_MAIN(TestAutonomyTrial)
#include "test_autonomy_trial.moc"
