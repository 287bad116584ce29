// Localisation: the EKF and the paper's two-fix baseline, fed by the simulator's sensors on
// seeded lawn runs and scored against the ground truth.
#include "localization_scenario.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/localization/ekf_localizer.hpp"
#include "parkbot/localization/two_fix_dead_reckoning.hpp"

#include <QTest>

#include <cmath>

using namespace parkbot;
using namespace parkbot::localization;
using parkbot::test::ScenarioConfig;
using parkbot::test::runScenario;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr int kSeeds = 8;
} // namespace

class TestLocalization : public QObject {
    Q_OBJECT
private slots:
    void ekfTracksAnRtkFixedRun();
    void ekfBeatsThePaperBaseline();
    void ekfLearnsGyroBiasAndOdometryScale();
    void antennaLeverArmIsCompensated();
    void glitchIsRejectedByTheGate();
    void persistentJumpIsAcceptedByGlitchReset();
    void outageIsBridgedByDeadReckoning();
    void thirtySecondOutageDriftsLessThan15cm();
    void stoppedCorrectionsDegradeTheFix();
    void gyroAloneDriftsInYaw();
    void sameSeedSameEstimate();
    void invalidParametersAreRefused();
};

void TestLocalization::ekfTracksAnRtkFixedRun()
{
    double worstRms = 0, worstMax = 0, worstYaw = 0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
        ScenarioConfig c;
        c.seed = std::uint64_t(seed);
        EkfLocalizer ekf;
        const auto r = runScenario(c, ekf);
        worstRms = std::max(worstRms, r.positionRms_m);
        worstMax = std::max(worstMax, r.positionMax_m);
        worstYaw = std::max(worstYaw, r.yawRms_rad);
        QVERIFY(r.finalHealth.initialised);
        QCOMPARE(r.finalHealth.gnssRejectedInARow, 0);
    }
    qInfo("EKF over %d seeds, RTK fixed: worst position RMS %.4f m, max %.4f m, yaw RMS %.3f deg", kSeeds,
          worstRms, worstMax, worstYaw / kDeg);
    QVERIFY2(worstRms < 0.03, qPrintable(QString::number(worstRms)));
    QVERIFY2(worstMax < 0.10, qPrintable(QString::number(worstMax)));
    QVERIFY2(worstYaw < 2.0 * kDeg, qPrintable(QString::number(worstYaw / kDeg)));
}

void TestLocalization::ekfBeatsThePaperBaseline()
{
    // With clean RTK fixed the paper's "position = last fix" is already within the fix's own
    // centimetre (both are then ~1.5 cm RMS), so the comparison that matters is the yaw, and the
    // position when the receiver misbehaves: a 2.5 m glitch and a 10 s outage in every run.
    for (int seed = 1; seed <= kSeeds; ++seed) {
        ScenarioConfig c;
        c.seed = std::uint64_t(seed);
        c.glitches.push_back({60.0, 63.0, {2.0, -1.5}});
        c.outages.push_back({90.0, 100.0});
        EkfLocalizer ekf;
        TwoFixDeadReckoning paper;
        const auto a = runScenario(c, ekf);
        const auto b = runScenario(c, paper);
        qInfo("seed %d: position max ekf %.3f m vs paper %.3f m; yaw RMS ekf %.2f vs paper %.2f deg", seed,
              a.positionMax_m, b.positionMax_m, a.yawRms_rad / kDeg, b.yawRms_rad / kDeg);
        QVERIFY(a.yawRms_rad < b.yawRms_rad);
        QVERIFY(a.positionMax_m < 0.15);
        QVERIFY(b.positionMax_m > 2.0); // the baseline takes the glitch at face value
    }
}

void TestLocalization::ekfLearnsGyroBiasAndOdometryScale()
{
    ScenarioConfig c;
    c.seed = 3;
    c.lanes = 10;
    c.gyro.initialBiasSigma_radps = 0.01;
    EkfLocalizer ekf;
    const auto r = runScenario(c, ekf);
    const double biasError = std::abs(r.finalEstimate.gyroBias_radps - r.trueGyroBias_radps);
    qInfo("true bias %.5f rad/s, estimated %.5f rad/s, odometry scale %.4f", r.trueGyroBias_radps,
          r.finalEstimate.gyroBias_radps, r.finalEstimate.odometryScale);
    QVERIFY2(biasError < 0.002, qPrintable(QString::number(biasError)));
    QVERIFY(std::abs(r.finalEstimate.odometryScale - 1.0) < 0.1);
}

void TestLocalization::antennaLeverArmIsCompensated()
{
    ScenarioConfig c;
    c.seed = 5;
    c.gnss.antennaLeverArm_m = {0.35, 0.1};
    EkfParameters withArm;
    withArm.antennaLeverArm_m = c.gnss.antennaLeverArm_m;
    EkfLocalizer ekf(withArm);
    EkfLocalizer ignorant; // same run, lever arm unknown to the filter
    const auto a = runScenario(c, ekf);
    const auto b = runScenario(c, ignorant);
    qInfo("lever arm 0.35/0.10 m: RMS %.4f m compensated, %.4f m ignored", a.positionRms_m, b.positionRms_m);
    QVERIFY(a.positionRms_m < 0.03);
    QVERIFY(b.positionRms_m > 2 * a.positionRms_m);
}

void TestLocalization::glitchIsRejectedByTheGate()
{
    ScenarioConfig c;
    c.seed = 2;
    c.glitches.push_back({60.0, 63.0, {2.0, -1.5}}); // 2.5 m jump for three epochs
    EkfLocalizer ekf;
    const auto r = runScenario(c, ekf);
    QVERIFY(r.finalHealth.gnssRejectedTotal >= 3);
    QCOMPARE(r.finalHealth.glitchResets, 0);
    QVERIFY2(r.positionMax_m < 0.15, qPrintable(QString::number(r.positionMax_m)));
}

void TestLocalization::persistentJumpIsAcceptedByGlitchReset()
{
    // After 5 s of disagreement the receiver wins; from then on the filter follows it.
    ScenarioConfig c;
    c.seed = 2;
    c.glitches.push_back({60.0, 1e9, {3.0, 0.0}});
    EkfLocalizer ekf;
    const auto r = runScenario(c, ekf);
    QCOMPARE(r.finalHealth.glitchResets, 1);
    QCOMPARE(r.finalHealth.gnssRejectedInARow, 0);
    // The final error is the (persistent) offset itself, not a mix.
    double last = r.errorTrace.back().second;
    QVERIFY2(std::abs(last - 3.0) < 0.15, qPrintable(QString::number(last)));
}

void TestLocalization::outageIsBridgedByDeadReckoning()
{
    ScenarioConfig c;
    c.seed = 4;
    c.outages.push_back({50.0, 60.0});
    EkfLocalizer ekf;
    const auto r = runScenario(c, ekf);
    double duringMax = 0, afterMax = 0;
    for (const auto& [t, e] : r.errorTrace) {
        if (t >= 50.0 && t < 60.0)
            duringMax = std::max(duringMax, e);
        if (t >= 63.0)
            afterMax = std::max(afterMax, e);
    }
    qInfo("10 s outage: max error %.3f m during, %.3f m after", duringMax, afterMax);
    QVERIFY2(duringMax < 0.3, qPrintable(QString::number(duringMax)));
    QVERIFY2(afterMax < 0.1, qPrintable(QString::number(afterMax)));
}

void TestLocalization::thirtySecondOutageDriftsLessThan15cm()
{
    // Issue 4's target, as localization_bench measures it (seeds 1-8 here, more there): no GNSS
    // for 30 s across a lane end. The wheels' differential yaw rate and the correlated GNSS error
    // state are what bring it under 0.15 m; without the differential the drift is larger.
    double worst = 0, sumWith = 0, sumWithout = 0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
        ScenarioConfig c;
        c.seed = std::uint64_t(seed);
        const double from = 50.0 + 2.0 * (seed % 10);
        c.outages.push_back({from, from + 30.0});
        EkfLocalizer ekf;
        EkfParameters gyroOnly;
        gyroOnly.useOdometryYawRate = false;
        EkfLocalizer without(gyroOnly);
        const auto rs = runScenario(c, std::vector<PoseEstimator*>{&ekf, &without});
        double end[2] = {0, 0};
        for (int k = 0; k < 2; ++k)
            for (const auto& p : rs[std::size_t(k)].trace)
                if (p.t_s < from + 30.0 && p.valid)
                    end[k] = distance_m(p.estimate_m, p.truth_m);
        worst = std::max(worst, end[0]);
        sumWith += end[0];
        sumWithout += end[1];
    }
    qInfo("30 s outage, seeds 1-%d: worst drift %.3f m; mean %.3f m with the wheels' yaw rate, %.3f m without", kSeeds,
          worst, sumWith / kSeeds, sumWithout / kSeeds);
    QVERIFY2(worst <= 0.15, qPrintable(QString::number(worst)));
    QVERIFY(sumWith < sumWithout);
}

void TestLocalization::stoppedCorrectionsDegradeTheFix()
{
    sim::GnssReceiverSim rx({}, sim::RandomSource(1, 4));
    for (double t = 0; t <= 20.0; t += 1.0)
        rx.correctionsReceived(t);
    QCOMPARE(rx.currentFixType(20.5), FixType::RtkFixed);
    QCOMPARE(rx.currentFixType(24.0), FixType::RtkFixed);   // 4 s old: still fixed
    QCOMPARE(rx.currentFixType(26.0), FixType::RtkFloat);   // 6 s old
    QCOMPARE(rx.currentFixType(60.0), FixType::Dgps);       // 40 s old
    QCOMPARE(rx.currentFixType(100.0), FixType::Single);
    rx.correctionsReceived(100.0); // the relay is back: float until the ambiguities are fixed again
    QCOMPARE(rx.currentFixType(101.0), FixType::RtkFloat);
    rx.correctionsReceived(102.0);
    rx.correctionsReceived(103.0);
    QCOMPARE(rx.currentFixType(103.5), FixType::RtkFixed);

    // In a run: the estimator's inputs degrade and its uncertainty grows.
    ScenarioConfig c;
    c.seed = 6;
    c.correctionsUntil_s = 40.0;
    EkfLocalizer ekf;
    const auto r = runScenario(c, ekf);
    QCOMPARE(r.fixTypes.at(30), FixType::RtkFixed);
    QVERIFY(r.fixTypes.back() < FixType::RtkFloat);
    QVERIFY(r.finalHealth.positionSigma_m > 0.1);
}

void TestLocalization::gyroAloneDriftsInYaw()
{
    // The paper's Fig. 3A: integrating the gyro alone drifts, so the yaw must be corrected.
    sim::RobotTruth still;
    sim::GyroModel gyro({}, sim::RandomSource(7, 2));
    double yaw = 0;
    for (int i = 1; i <= 300 * 50; ++i) {
        still.t_s = i * 0.02;
        yaw += gyro.read(still, 0.02).yawRate_radps * 0.02;
    }
    qInfo("standing still 300 s, gyro bias %.4f rad/s: integrated yaw %.1f deg", gyro.bias_radps(), yaw / kDeg);
    QVERIFY(std::abs(yaw) > 1.0 * kDeg);
}

void TestLocalization::sameSeedSameEstimate()
{
    ScenarioConfig c;
    c.seed = 11;
    c.lanes = 2;
    EkfLocalizer a, b, other;
    const auto ra = runScenario(c, a);
    const auto rb = runScenario(c, b);
    QCOMPARE(ra.finalEstimate.position_m.x, rb.finalEstimate.position_m.x);
    QCOMPARE(ra.finalEstimate.yaw_rad, rb.finalEstimate.yaw_rad);
    c.seed = 12;
    const auto rc = runScenario(c, other);
    QVERIFY(ra.finalEstimate.position_m.x != rc.finalEstimate.position_m.x);
}

void TestLocalization::invalidParametersAreRefused()
{
    EkfParameters p;
    p.gyroNoise_radps = 0.0;
    try {
        EkfLocalizer ekf(p);
        QFAIL("accepted a zero gyro noise");
    } catch (const Error& e) {
        QVERIFY(std::string(e.what()).find("gyroNoise_radps") != std::string::npos);
    }
    EkfParameters share;
    share.gnssWhiteShare = 0.0;
    QVERIFY_THROWS_EXCEPTION(Error, EkfLocalizer{share});
    EkfParameters track;
    track.odometryTrackWidth_m = -0.45;
    QVERIFY_THROWS_EXCEPTION(Error, EkfLocalizer{track});
    sim::GnssSimParameters g;
    g.rate_hz = 0;
    QVERIFY_THROWS_EXCEPTION(Error, sim::GnssReceiverSim(g, sim::RandomSource(1, 1)));
}

QTEST_GUILESS_MAIN(TestLocalization)
#include "test_localization.moc"
