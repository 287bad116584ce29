// Localisation benchmark: the EKF against the paper's two-fix dead reckoning on the same
// simulated lane drives (one simulation per seed, every sample handed to both), in three
// cases: clean RTK fixed, a 30 s GNSS outage, a 0.5 m glitch. Prints tables; with --png DIR
// renders the figures of docs/localization.md (Fig. 3A/3B of the paper, outage, glitch).
//
//   localization_bench [--seeds N] [--png DIR] [--plot-seed S]
#include "localization_plot.hpp"
#include "localization_scenario.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/localization/ekf_localizer.hpp"
#include "parkbot/localization/two_fix_dead_reckoning.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

using namespace parkbot;
using namespace parkbot::localization;
using parkbot::bench::Plot;
using parkbot::bench::Series;
using parkbot::test::EpochRecord;
using parkbot::test::ScenarioConfig;
using parkbot::test::ScenarioResult;
using parkbot::test::TracePoint;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kOutage_s = 30.0;
constexpr double kGlitch_m = 0.5;
constexpr double kGlitchLength_s = 3.0;

/// Gyro and wheels integrated from the known start pose, GNSS ignored: the paper's Fig. 3A,
/// what the IMU alone makes of the lanes.
class GyroOdometryDeadReckoning final : public PoseEstimator {
public:
    GyroOdometryDeadReckoning(Point2 start_m, double yaw_rad)
        : position_m_(start_m)
        , yaw_rad_(yaw_rad)
    {
    }
    std::string name() const override { return "gyro+odometry"; }
    void addGyro(const GyroSample& s) override
    {
        if (last_s_ >= 0.0 && s.t_s > last_s_)
            yaw_rad_ = wrapAngle_rad(yaw_rad_ + s.yawRate_radps * (s.t_s - last_s_));
        last_s_ = s.t_s;
        t_s_ = s.t_s;
    }
    void addOdometry(const OdometrySample& s) override
    {
        const double d = 0.5 * (s.left_m + s.right_m);
        position_m_ = position_m_ + d * Point2{std::cos(yaw_rad_), std::sin(yaw_rad_)};
    }
    void addGnss(const GnssFix&) override {}
    PoseEstimate estimate() const override
    {
        PoseEstimate e;
        e.t_s = t_s_;
        e.valid = true;
        e.position_m = position_m_;
        e.yaw_rad = yaw_rad_;
        return e;
    }
    LocalizationHealth health() const override { return {}; }

private:
    Point2 position_m_;
    double yaw_rad_;
    double last_s_ = -1.0, t_s_ = 0.0;
};

struct Options {
    int seeds = 20;
    int plotSeed = 1;
    std::string pngDir;
};

Options parse(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                throw Error("localization_bench: " + a + " needs a value");
            return argv[++i];
        };
        if (a == "--seeds")
            o.seeds = std::stoi(value());
        else if (a == "--png")
            o.pngDir = value();
        else if (a == "--plot-seed")
            o.plotSeed = std::stoi(value());
        else
            throw Error("localization_bench: unknown argument '" + a + "' (use --seeds N, --png DIR, --plot-seed S)");
    }
    if (o.seeds < 1)
        throw Error("localization_bench: --seeds must be at least 1");
    return o;
}

// The cases, all on the scenario's 6 lanes of 12 m at 0.4 m/s (about 210 s) with RTK fixed.
ScenarioConfig cleanCase(int seed)
{
    ScenarioConfig c;
    c.seed = std::uint64_t(seed);
    return c;
}

/// 30 s without any solution, starting 50-68 s in (a lane end and its point turns fall inside).
ScenarioConfig outageCase(int seed)
{
    ScenarioConfig c = cleanCase(seed);
    const double from = 50.0 + 2.0 * (seed % 10);
    c.outages.push_back({from, from + kOutage_s});
    return c;
}

/// A 0.5 m jump for three epochs (reported with RTK-fixed accuracy), its direction by seed.
ScenarioConfig glitchCase(int seed)
{
    ScenarioConfig c = cleanCase(seed);
    const double from = 70.5 + seed % 7, dir = 0.7 * seed;
    c.glitches.push_back({from, from + kGlitchLength_s, {kGlitch_m * std::cos(dir), kGlitch_m * std::sin(dir)}});
    return c;
}

/// Estimate vs truth at the last recorded instant before t_s.
double errorAtEnd(const ScenarioResult& r, double t_s)
{
    double e = 0.0;
    for (const TracePoint& p : r.trace)
        if (p.t_s < t_s && p.valid)
            e = distance_m(p.estimate_m, p.truth_m);
    return e;
}

double errorMaxIn(const ScenarioResult& r, double from_s, double to_s)
{
    double e = 0.0;
    for (const TracePoint& p : r.trace)
        if (p.t_s >= from_s && p.t_s < to_s && p.valid)
            e = std::max(e, distance_m(p.estimate_m, p.truth_m));
    return e;
}

struct Stat {
    double sum = 0, worst = 0;
    int n = 0;
    void add(double v)
    {
        sum += v;
        worst = std::max(worst, v);
        ++n;
    }
    double mean() const { return n ? sum / n : 0.0; }
};

// ---- figures ----

const cv::Scalar kTruth(40, 40, 40), kEkf(200, 110, 20), kPaper(30, 30, 220), kDr(20, 150, 240), kFixOk(60, 160, 60),
    kFixBad(200, 0, 200);

std::vector<Point2> truthPath(const ScenarioResult& r, double from_s = -1e9, double to_s = 1e9)
{
    std::vector<Point2> pts;
    for (const TracePoint& p : r.trace)
        if (p.t_s >= from_s && p.t_s <= to_s)
            pts.push_back(p.truth_m);
    return pts;
}

std::vector<Point2> estimatePath(const ScenarioResult& r, double from_s = -1e9, double to_s = 1e9)
{
    std::vector<Point2> pts;
    for (const TracePoint& p : r.trace)
        if (p.valid && p.t_s >= from_s && p.t_s <= to_s)
            pts.push_back(p.estimate_m);
    return pts;
}

std::vector<Point2> errorSeries(const ScenarioResult& r, double from_s = -1e9, double to_s = 1e9)
{
    std::vector<Point2> pts;
    for (const TracePoint& p : r.trace)
        if (p.valid && p.t_s >= from_s && p.t_s <= to_s)
            pts.push_back({p.t_s, distance_m(p.estimate_m, p.truth_m)});
    return pts;
}

std::vector<Point2> yawErrorSeries(const ScenarioResult& r)
{
    std::vector<Point2> pts;
    for (const TracePoint& p : r.trace)
        if (p.valid)
            pts.push_back({p.t_s, wrapAngle_rad(p.estimateYaw_rad - p.truthYaw_rad) / kDeg});
    return pts;
}

void figures(const Options& o)
{
    std::filesystem::create_directories(o.pngDir);
    const int seed = o.plotSeed;
    char buf[160];
    {
        // Fig. 3A: gyro and wheels alone bend away from the lanes; 3B: corrected.
        ScenarioConfig c = cleanCase(seed);
        c.traceInterval_s = c.step_s; // every sample: the paper's jumps at the fixes show
        EkfLocalizer ekf;
        TwoFixDeadReckoning paper;
        GyroOdometryDeadReckoning dr(c.start_m, c.startYaw_rad);
        const auto rs = test::runScenario(c, {&ekf, &paper, &dr});
        std::snprintf(buf, sizeof buf, "Fig. 3A: gyro+odometry alone (seed %d, bias %.2f deg/s)", seed,
                      rs[0].trueGyroBias_radps / kDeg);
        Plot map(buf, "east (m)", "north (m)", true);
        map.add(bench::lineSeries("truth (lanes driven)", kTruth, truthPath(rs[2]), 2));
        map.add(bench::lineSeries("gyro + odometry dead reckoning", kDr, estimatePath(rs[2]), 2));
        Plot yaw("Yaw error", "time (s)", "yaw error (deg)", false);
        yaw.add(bench::lineSeries("gyro + odometry", kDr, yawErrorSeries(rs[2]), 2));
        yaw.add(bench::lineSeries("paper two-fix", kPaper, yawErrorSeries(rs[1]), 1));
        yaw.add(bench::lineSeries("EKF", kEkf, yawErrorSeries(rs[0]), 2));
        bench::writePanels(o.pngDir + "/fig3a-dead-reckoning.png", {&map, &yaw}, 640, 520);

        Plot full("Fig. 3B: corrected paths (seed " + std::to_string(seed) + ")", "east (m)", "north (m)", true);
        full.add(bench::lineSeries("truth", kTruth, truthPath(rs[0]), 3));
        full.add(bench::lineSeries("paper two-fix", kPaper, estimatePath(rs[1]), 1));
        full.add(bench::lineSeries("EKF", kEkf, estimatePath(rs[0]), 1));
        // Zoom on the second lane end (its hop between the two point turns): the paper's path
        // jumps to each fix, the EKF's is smooth.
        const double lane_s = c.laneLength_m / c.speed_mps, turn_s = (kPi / 2) / 0.8, hop_s = 0.3 / c.speed_mps;
        const double tHop = 2.0 + 2 * lane_s + 3 * turn_s + hop_s + 0.5 * hop_s;
        Point2 centre{};
        for (const TracePoint& p : rs[0].trace)
            if (p.t_s <= tHop)
                centre = p.truth_m;
        Plot zoom("Zoom: a lane end (0.5 m x 0.5 m)", "east (m)", "north (m)", true);
        zoom.limits({centre.x - 0.25, centre.x + 0.25, centre.y - 0.25, centre.y + 0.25});
        zoom.add(bench::lineSeries("truth", kTruth, truthPath(rs[0]), 3));
        zoom.add(bench::lineSeries("paper two-fix", kPaper, estimatePath(rs[1]), 2));
        zoom.add(bench::lineSeries("EKF", kEkf, estimatePath(rs[0]), 2));
        std::vector<Point2> fixes;
        for (const EpochRecord& e : rs[0].epochs)
            fixes.push_back(e.antenna_m);
        zoom.add(bench::markerSeries("GNSS fix (1 Hz)", kFixOk, fixes));
        Plot err("Position error", "time (s)", "position error (m)", false);
        err.add(bench::lineSeries("paper two-fix", kPaper, errorSeries(rs[1], c.settle_s), 1));
        err.add(bench::lineSeries("EKF", kEkf, errorSeries(rs[0], c.settle_s), 2));
        bench::writePanels(o.pngDir + "/fig3b-corrected.png", {&full, &zoom, &err}, 560, 520);
    }
    {
        ScenarioConfig c = outageCase(seed);
        c.traceInterval_s = c.step_s;
        const auto [from, to] = std::pair{c.outages[0].from_s, c.outages[0].to_s};
        EkfLocalizer ekf;
        TwoFixDeadReckoning paper;
        const auto rs = test::runScenario(c, {&ekf, &paper});
        std::snprintf(buf, sizeof buf, "30 s GNSS outage %.0f-%.0f s (seed %d): path", from, to, seed);
        Plot map(buf, "east (m)", "north (m)", true);
        map.add(bench::lineSeries("truth", kTruth, truthPath(rs[0], from - 3, to + 3), 3));
        map.add(bench::lineSeries("paper two-fix", kPaper, estimatePath(rs[1], from - 3, to + 3), 2));
        map.add(bench::lineSeries("EKF", kEkf, estimatePath(rs[0], from - 3, to + 3), 2));
        Plot err("Position error", "time (s)", "position error (m)", false);
        err.band({from, to, cv::Scalar(215, 235, 250), "no GNSS"});
        err.add(bench::lineSeries("paper two-fix", kPaper, errorSeries(rs[1], from - 15, to + 15), 2));
        err.add(bench::lineSeries("EKF", kEkf, errorSeries(rs[0], from - 15, to + 15), 2));
        Plot zoomErr("EKF error alone", "time (s)", "position error (m)", false);
        zoomErr.band({from, to, cv::Scalar(215, 235, 250), "no GNSS"});
        zoomErr.add(bench::lineSeries("EKF", kEkf, errorSeries(rs[0], from - 15, to + 15), 2));
        zoomErr.add(bench::lineSeries("target 0.15 m", cv::Scalar(0, 0, 180), {{from - 15, 0.15}, {to + 15, 0.15}}, 1));
        bench::writePanels(o.pngDir + "/outage-30s.png", {&map, &err, &zoomErr}, 560, 520);
    }
    {
        ScenarioConfig c = glitchCase(seed);
        c.traceInterval_s = c.step_s;
        const sim::GnssGlitch g = c.glitches[0];
        EkfLocalizer ekf;
        TwoFixDeadReckoning paper;
        const auto rs = test::runScenario(c, {&ekf, &paper});
        const double from = g.from_s - 4, to = g.to_s + 6;
        std::vector<Point2> used, refused;
        for (const EpochRecord& e : rs[0].epochs)
            if (e.t_s >= from && e.t_s <= to)
                (e.rejected ? refused : used).push_back(e.antenna_m);
        std::snprintf(buf, sizeof buf, "0.5 m glitch %.1f-%.1f s (seed %d): path", g.from_s, g.to_s, seed);
        Plot map(buf, "east (m)", "north (m)", true);
        map.add(bench::lineSeries("truth", kTruth, truthPath(rs[0], from, to), 3));
        map.add(bench::lineSeries("paper two-fix", kPaper, estimatePath(rs[1], from, to), 2));
        map.add(bench::lineSeries("EKF", kEkf, estimatePath(rs[0], from, to), 2));
        map.add(bench::markerSeries("fix used by the EKF", kFixOk, used));
        map.add(bench::markerSeries("fix refused by the EKF's gate", kFixBad, refused, true));
        Plot err("Position error", "time (s)", "position error (m)", false);
        err.band({g.from_s, g.to_s, cv::Scalar(230, 215, 245), "glitch epochs"});
        err.add(bench::lineSeries("paper two-fix", kPaper, errorSeries(rs[1], from - 6, to + 6), 2));
        err.add(bench::lineSeries("EKF", kEkf, errorSeries(rs[0], from - 6, to + 6), 2));
        bench::writePanels(o.pngDir + "/glitch-0.5m.png", {&map, &err}, 640, 520);
    }
    std::printf("figures written to %s\n", o.pngDir.c_str());
}

int run(const Options& o)
{
    const auto started = std::chrono::steady_clock::now();
    std::printf("Localisation benchmark: %d seeds, 6 lanes of 12 m at 0.4 m/s with point turns (~210 s each), "
                "50 Hz gyro and odometry, 1 Hz GNSS; errors scored after 20 s\n\n",
                o.seeds);

    // 1. Clean RTK fixed.
    std::printf("## Clean RTK fixed: EKF vs the paper's two-fix method vs gyro+odometry alone\n");
    std::printf("| seed | bias deg/s | EKF pos RMS m | EKF pos max m | EKF yaw RMS deg | EKF yaw max deg | paper pos RMS m | "
                "paper pos max m | paper yaw RMS deg | paper yaw max deg | gyro+odo pos max m | gyro+odo yaw max deg |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    Stat ePos, ePosMax, eYaw, eYawMax, pPos, pPosMax, pYaw, pYawMax, dPosMax, dYawMax;
    for (int seed = 1; seed <= o.seeds; ++seed) {
        ScenarioConfig c = cleanCase(seed);
        EkfLocalizer ekf;
        TwoFixDeadReckoning paper;
        GyroOdometryDeadReckoning dr(c.start_m, c.startYaw_rad);
        const auto rs = test::runScenario(c, {&ekf, &paper, &dr});
        const ScenarioResult &e = rs[0], &p = rs[1], &d = rs[2];
        std::printf("| %d | %.3f | %.4f | %.4f | %.2f | %.2f | %.4f | %.4f | %.2f | %.2f | %.2f | %.1f |\n", seed,
                    e.trueGyroBias_radps / kDeg, e.positionRms_m, e.positionMax_m, e.yawRms_rad / kDeg, e.yawMax_rad / kDeg,
                    p.positionRms_m, p.positionMax_m, p.yawRms_rad / kDeg, p.yawMax_rad / kDeg, d.positionMax_m,
                    d.yawMax_rad / kDeg);
        ePos.add(e.positionRms_m);
        ePosMax.add(e.positionMax_m);
        eYaw.add(e.yawRms_rad / kDeg);
        eYawMax.add(e.yawMax_rad / kDeg);
        pPos.add(p.positionRms_m);
        pPosMax.add(p.positionMax_m);
        pYaw.add(p.yawRms_rad / kDeg);
        pYawMax.add(p.yawMax_rad / kDeg);
        dPosMax.add(d.positionMax_m);
        dYawMax.add(d.yawMax_rad / kDeg);
    }
    std::printf("| mean | | %.4f | %.4f | %.2f | %.2f | %.4f | %.4f | %.2f | %.2f | %.2f | %.1f |\n", ePos.mean(),
                ePosMax.mean(), eYaw.mean(), eYawMax.mean(), pPos.mean(), pPosMax.mean(), pYaw.mean(), pYawMax.mean(),
                dPosMax.mean(), dYawMax.mean());
    std::printf("| worst | | %.4f | %.4f | %.2f | %.2f | %.4f | %.4f | %.2f | %.2f | %.2f | %.1f |\n\n", ePos.worst,
                ePosMax.worst, eYaw.worst, eYawMax.worst, pPos.worst, pPosMax.worst, pYaw.worst, pYawMax.worst,
                dPosMax.worst, dYawMax.worst);

    // 2. 30 s outage.
    std::printf("## 30 s GNSS outage: drift at its end (last estimate before the first fix) and the worst during it\n");
    std::printf("| seed | outage s | EKF at end m | EKF max during m | paper at end m | paper max during m |\n");
    std::printf("|---|---|---|---|---|---|\n");
    Stat eEnd, eDuring, pEnd, pDuring;
    for (int seed = 1; seed <= o.seeds; ++seed) {
        ScenarioConfig c = outageCase(seed);
        EkfLocalizer ekf;
        TwoFixDeadReckoning paper;
        const auto rs = test::runScenario(c, {&ekf, &paper});
        const double from = c.outages[0].from_s, to = c.outages[0].to_s;
        const double a = errorAtEnd(rs[0], to), b = errorMaxIn(rs[0], from, to);
        const double pa = errorAtEnd(rs[1], to), pb = errorMaxIn(rs[1], from, to);
        std::printf("| %d | %.0f-%.0f | %.3f | %.3f | %.3f | %.3f |\n", seed, from, to, a, b, pa, pb);
        eEnd.add(a);
        eDuring.add(b);
        pEnd.add(pa);
        pDuring.add(pb);
    }
    std::printf("| mean | | %.3f | %.3f | %.3f | %.3f |\n", eEnd.mean(), eDuring.mean(), pEnd.mean(), pDuring.mean());
    std::printf("| worst | | %.3f | %.3f | %.3f | %.3f |\n", eEnd.worst, eDuring.worst, pEnd.worst, pDuring.worst);
    std::printf("EKF drift after 30 s without GNSS: worst %.3f m (target <= 0.15 m: %s)\n\n", eEnd.worst,
                eEnd.worst <= 0.15 ? "met" : "MISSED");

    // 3. 0.5 m glitch.
    std::printf("## 0.5 m glitch for 3 epochs (reported as RTK fixed, hAcc ~1 cm)\n");
    std::printf("| seed | glitch s | EKF 1st epoch | EKF epochs refused | EKF max error m | paper max error m |\n");
    std::printf("|---|---|---|---|---|---|\n");
    int firstRejected = 0, allRejected = 0;
    Stat eGlitch, pGlitch;
    for (int seed = 1; seed <= o.seeds; ++seed) {
        ScenarioConfig c = glitchCase(seed);
        const sim::GnssGlitch g = c.glitches[0];
        EkfLocalizer ekf;
        TwoFixDeadReckoning paper;
        const auto rs = test::runScenario(c, {&ekf, &paper});
        int inGlitch = 0, refused = 0;
        bool first = false;
        for (const EpochRecord& e : rs[0].epochs) {
            if (e.t_s < g.from_s || e.t_s >= g.to_s)
                continue;
            if (inGlitch == 0)
                first = e.rejected;
            ++inGlitch;
            refused += e.rejected ? 1 : 0;
        }
        // Error while the glitch lasts and for 5 s after (the filter must not have been pulled).
        const double a = errorMaxIn(rs[0], g.from_s, g.to_s + 5), b = errorMaxIn(rs[1], g.from_s, g.to_s + 5);
        std::printf("| %d | %.1f-%.1f | %s | %d/%d | %.3f | %.3f |\n", seed, g.from_s, g.to_s,
                    first ? "refused" : "USED", refused, inGlitch, a, b);
        firstRejected += first ? 1 : 0;
        allRejected += (refused == inGlitch && inGlitch > 0) ? 1 : 0;
        eGlitch.add(a);
        pGlitch.add(b);
    }
    std::printf("glitch refused at its first epoch in %d/%d runs, every glitch epoch refused in %d/%d; "
                "EKF error worst %.3f m (paper %.3f m)\n\n",
                firstRejected, o.seeds, allRejected, o.seeds, eGlitch.worst, pGlitch.worst);

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::printf("wall time %.1f s for %d simulated drives\n", wall, 3 * o.seeds);
    if (!o.pngDir.empty())
        figures(o);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    try {
        return run(parse(argc, argv));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "localization_bench: %s\n", e.what());
        return 1;
    }
}
