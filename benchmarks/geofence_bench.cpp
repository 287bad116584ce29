// Geofence benchmark: many seeded noisy runs of the real Autonomy (EKF, path follower, RTK gate,
// geofence, mission states) on the simulated rig (camera off), each driving a path whose last
// leg runs across the field's boundary or into an obstacle, so only the fence can stop it.
// A breach is the TRUE robot body (a disc of the fence's half-width around the true reference
// point) getting further past the boundary or into an obstacle than the fence's documented
// tolerance; any poke past the boundary at all is counted too. Prints the counts, the worst
// margin, holds and time.
//
//   geofence_bench [--runs N] [--first-seed S] [--max-time S] [--fence-tolerance M] [--verbose]
// --fence-tolerance sets the fence's tolerance (default 0.05 m); a breach stays "more than the
// default tolerance past", so a smaller fence tolerance shows what a localisation margin buys.
#include "random_field.hpp"

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/perception/colour_classifier.hpp"
#include "parkbot/sim/sim_rig.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

using namespace parkbot;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Options {
    int runs = 1000;
    std::uint64_t firstSeed = 1;
    double maxTime_s = 240.0;
    double fenceTolerance_m = safety::GeofenceParameters{}.tolerance_m;
    bool verbose = false;
};

Options parse(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                throw Error("geofence_bench: " + a + " needs a value");
            return argv[++i];
        };
        if (a == "--runs")
            o.runs = std::stoi(value());
        else if (a == "--first-seed")
            o.firstSeed = std::stoull(value());
        else if (a == "--max-time")
            o.maxTime_s = std::stod(value());
        else if (a == "--fence-tolerance")
            o.fenceTolerance_m = std::stod(value());
        else if (a == "--verbose")
            o.verbose = true;
        else
            throw Error("geofence_bench: unknown argument '" + a +
                        "' (use --runs N, --first-seed S, --max-time S, --fence-tolerance M, --verbose)");
    }
    if (o.runs < 1 || !(o.maxTime_s > 10.0))
        throw Error("geofence_bench: --runs must be >= 1 and --max-time > 10 s");
    return o;
}

double segmentDistance_m(Point2 p, Point2 a, Point2 b)
{
    const Point2 d = b - a;
    const double len2 = dot(d, d);
    const double t = len2 > 0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    return distance_m(p, a + t * d);
}

/// How far a disc of radius r around p reaches past the field's free area (boundary minus
/// obstacles), metres: <= 0 when the whole disc is inside. Computed from the field's own rings,
/// independently of the geofence under test.
double bodyOutside_m(const Field& f, Point2 p, double r)
{
    double edge = std::numeric_limits<double>::infinity();
    auto ringEdge = [&](const Ring& ring) {
        for (std::size_t i = 0; i < ring.size(); ++i)
            edge = std::min(edge, segmentDistance_m(p, ring[i], ring[(i + 1) % ring.size()]));
    };
    ringEdge(f.boundary());
    bool inside = containsPoint(f.boundary(), p);
    for (const Obstacle& o : f.obstacles()) {
        ringEdge(o.ring);
        if (containsPoint(o.ring, p))
            inside = false;
    }
    return inside ? r - edge : r + edge;
}

struct FieldChoice {
    std::string kind;
    Field field;
};

std::vector<Field> loadShared(const std::string& file)
{
    const auto r = loadFieldFile(std::string(PARKBOT_SHARED_DATA_DIR) + "/fields/" + file);
    if (!r.ok() || r.fields.empty())
        throw Error("geofence_bench: cannot load the shared field file " + file);
    return r.fields;
}

struct RunResult {
    std::string field;
    bool pathLeaves = false;   ///< the path's reference line leaves the fence's allowed area
    bool fenceHeld = false;    ///< the geofence failsafe was raised at least once
    int fenceHolds = 0;        ///< times it was raised
    double worstOutside_m = -1e9; ///< the true body's furthest reach past the free area
    double worstAt_s = 0;
    double estimateErrorAtWorst_m = 0;
    double duration_s = 0;
    bool finished = false;
    double speed_mps = 0;
    int glitches = 0, outages = 0;
    bool correctionsDropped = false;
    double slipSigma = 0;
    std::string endState;      ///< mission state and failsafes at the end
    double driven_m = 0;       ///< true path length driven
};

/// A random point of the field at least `clear_m` from every edge, within `within_m` of `near`
/// when given (so legs stay short on a large park), or nullopt after many tries.
std::optional<Point2> clearPoint(const Field& f, std::mt19937_64& rng, double clear_m,
                                 std::optional<Point2> near = std::nullopt, double within_m = 12.0)
{
    Box2 box = boundingBox(f.boundary());
    if (near) {
        box.min = {std::max(box.min.x, near->x - within_m), std::max(box.min.y, near->y - within_m)};
        box.max = {std::min(box.max.x, near->x + within_m), std::min(box.max.y, near->y + within_m)};
    }
    std::uniform_real_distribution<double> ux(box.min.x, box.max.x), uy(box.min.y, box.max.y);
    for (int k = 0; k < 2000; ++k) {
        const Point2 p{ux(rng), uy(rng)};
        if (bodyOutside_m(f, p, 0.0) <= -clear_m)
            return p;
    }
    return std::nullopt;
}

RunResult runOne(const Field& field, const std::string& fieldName, std::uint64_t seed, const Options& o)
{
    std::mt19937_64 rng(seed * 7919 + 13);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
    RunResult out;
    out.field = fieldName;

    autonomy::AutonomyConfig config;
    config.geofence.tolerance_m = o.fenceTolerance_m;
    config.follower.cruiseSpeed_mps = between(0.2, 0.5); // mission speed up to the follower's default 0.4 and beyond
    out.speed_mps = config.follower.cruiseSpeed_mps;
    sim::RigParameters rp;
    rp.seed = seed;
    rp.gyro.initialBiasSigma_radps = between(0.002, 0.01);
    rp.body.slipSigma = between(0.01, 0.08);
    rp.body.turnSlip = between(0.03, 0.2);
    rp.encoders.scaleErrorSigma = between(0.01, 0.05);
    // Lever arms beyond ~0.1 m keep the robot from ever starting (docs/benchmarks.md, Geofence).
    rp.gnss.antennaLeverArm_m = {between(0.0, 0.06), between(-0.04, 0.04)};
    config.ekf.antennaLeverArm_m = rp.gnss.antennaLeverArm_m;
    out.slipSigma = rp.body.slipSigma;

    // The path: a start well inside, one to three legs inside, then a leg across the boundary
    // or into an obstacle ending 0.5-4 m beyond it.
    const std::optional<Point2> start = clearPoint(field, rng, 1.5);
    if (!start)
        throw Error("geofence_bench: no clear start on field " + fieldName);
    std::vector<Point2> path{*start};
    const int inner = 1 + static_cast<int>(unit(rng) * 3);
    for (int k = 0; k < inner; ++k)
        if (const auto p = clearPoint(field, rng, 0.6, path.back()))
            path.push_back(*p);
    const bool intoObstacle = !field.obstacles().empty() && unit(rng) < 0.35;
    const Ring& target = intoObstacle
                             ? field.obstacles()[static_cast<std::size_t>(unit(rng) * field.obstacles().size())].ring
                             : field.boundary();
    // A point on one of its edges, preferably within 20 m of the last inner point (a long last
    // leg across a large park would run out of time before it reaches the fence).
    Point2 a, b, onEdge;
    double best = std::numeric_limits<double>::infinity();
    for (int tries = 0; tries < 20 && best > 20.0; ++tries) {
        const std::size_t i = static_cast<std::size_t>(unit(rng) * target.size()) % target.size();
        const Point2 pa = target[i], pb = target[(i + 1) % target.size()];
        const Point2 q = pa + between(0.1, 0.9) * (pb - pa);
        if (distance_m(q, path.back()) < best) {
            best = distance_m(q, path.back());
            a = pa;
            b = pb;
            onEdge = q;
        }
    }
    // Beyond the edge: out of the boundary, or into the obstacle. The right side of an edge is
    // outside a counter-clockwise ring and inside a clockwise one.
    const Point2 along = (1.0 / std::max(1e-9, distance_m(a, b))) * (b - a);
    const Point2 rightNormal{along.y, -along.x};
    const bool rightIsInside = signedArea_m2(target) < 0.0;
    const double side = (intoObstacle == rightIsInside) ? 1.0 : -1.0;
    const double beyond = intoObstacle ? between(0.2, 1.0) : between(0.5, 4.0);
    path.push_back(onEdge + (side * beyond) * rightNormal);

    // Drop consecutive duplicates (a failed clearPoint leaves none, but be safe).
    path.erase(std::unique(path.begin(), path.end(),
                           [](Point2 p, Point2 q) { return distance_m(p, q) < 0.05; }),
               path.end());
    if (path.size() < 2)
        throw Error("geofence_bench: degenerate path on field " + fieldName);

    sim::WorldParameters wp;
    wp.seed = seed;
    wp.trashCount = 0;
    wp.distractorCount = 0;
    // The colour classifier runs here: the flat lawn it was tuned on (on photo grass it calls most
    // lawn frames trash; docs/benchmarks.md "Simulated camera and camera rate").
    wp.photoGrass = false;
    const sim::SimWorld world(field, wp);
    const double yaw0 = std::atan2(path[1].y - path[0].y, path[1].x - path[0].x);
    sim::SimRig rig(world, rp, path[0], yaw0 + between(-0.15, 0.15));
    autonomy::Autonomy robot(field, path, config, std::make_unique<perception::ColourClassifier>(), rig);
    const safety::Geofence fence(field, config.geofence);
    for (double s = 0; s <= 1.0; s += 0.002) {
        // Sample the whole path for whether it leaves the allowed area.
        const double u = s * double(path.size() - 1);
        const std::size_t k = std::min(path.size() - 2, static_cast<std::size_t>(u));
        const Point2 p = path[k] + (u - double(k)) * (path[k + 1] - path[k]);
        out.pathLeaves = out.pathLeaves || fence.check(p, 0.0, 0.0).breach;
    }

    // Disturbances: glitches shorter than the EKF's 5 s reset, outages, the relay going away.
    const int glitches = static_cast<int>(unit(rng) * 3);
    for (int k = 0; k < glitches; ++k) {
        const double t0 = between(8.0, 120.0), len = between(1.0, 4.0), mag = between(0.2, 3.0), dir = between(-kPi, kPi);
        rig.addGnssGlitch({t0, t0 + len, {mag * std::cos(dir), mag * std::sin(dir)}});
    }
    const int outages = static_cast<int>(unit(rng) * 3);
    for (int k = 0; k < outages; ++k) {
        const double t0 = between(8.0, 120.0);
        rig.addGnssOutage({t0, t0 + between(2.0, 30.0)});
    }
    out.glitches = glitches;
    out.outages = outages;
    double dropFrom = 1e9, dropTo = 1e9;
    if (unit(rng) < 0.3) {
        dropFrom = between(10.0, 100.0);
        dropTo = dropFrom + between(5.0, 60.0);
        out.correctionsDropped = true;
    }

    const double halfWidth = config.geofence.bodyHalfWidth_m;
    double t = 0.0, lastHeartbeat = -1.0, firstHold_s = -1.0;
    bool started = false, wasHeld = false;
    autonomy::DriveCommand cmd;
    while (t < o.maxTime_s) {
        rig.setCorrections(!(t >= dropFrom && t < dropTo));
        const sim::RigSamples s = rig.step(cmd.speed_mps, cmd.yawRate_radps);
        t = rig.now_s();
        if (t - lastHeartbeat >= 1.0) {
            robot.stationHeartbeat(t);
            lastHeartbeat = t;
        }
        robot.addGyro(s.gyro);
        robot.addOdometry(s.odometry);
        if (s.gnss)
            robot.addGnss(*s.gnss);
        robot.batteryLevel(t, s.battery_percent);
        if (!started && t > 0.5) {
            robot.command(t, mission::Command::Arm);
            robot.command(t, mission::Command::Start);
            started = true;
        }
        cmd = robot.step(t);
        robot.takeEvents(); // nobody reads them here; keep the queue empty
        const bool held = (robot.mission().failsafes() & static_cast<std::uint32_t>(mission::Failsafe::Geofence)) != 0;
        if (held && !wasHeld) {
            ++out.fenceHolds;
            if (firstHold_s < 0)
                firstHold_s = t;
        }
        wasHeld = held;
        const double outside = bodyOutside_m(field, rig.truth().position_m, halfWidth);
        if (outside > out.worstOutside_m) {
            out.worstOutside_m = outside;
            out.worstAt_s = t;
            out.estimateErrorAtWorst_m = distance_m(robot.status().pose.position_m, rig.truth().position_m);
        }
        if (robot.mission().state() == mission::MissionState::Done) {
            out.finished = true;
            break;
        }
        // Once the fence has stopped it, give the robot 30 s to creep or wander further.
        if (firstHold_s >= 0 && t - firstHold_s > 30.0)
            break;
    }
    out.fenceHeld = firstHold_s >= 0;
    out.duration_s = t;
    out.endState = mission::missionStateName(robot.mission().state()) + " [" + mission::failsafeNames(robot.mission().failsafes()) + "]";
    out.driven_m = rig.truth().distance_m;
    return out;
}

int run(const Options& o)
{
    std::vector<FieldChoice> fixed;
    for (Field& f : loadShared("paper-trial-field.geojson"))
        fixed.push_back({"paper-trial-field", std::move(f)});
    for (Field& f : loadShared("demo-park.geojson"))
        fixed.push_back({"demo-park", std::move(f)});
    const safety::GeofenceParameters fp; // the defaults: the breach threshold is their tolerance
    std::printf("Geofence benchmark: %d runs from seed %llu; fields: the paper's field, the demo park and seeded "
                "random lawns (concave, 2-6 holes); body half-width %.2f m, fence tolerance %.2f m (breach: body "
                "more than %.2f m past), reaction %.1f s, decel %.1f m/s^2, least look-ahead %.2f m\n",
                o.runs, static_cast<unsigned long long>(o.firstSeed), fp.bodyHalfWidth_m, o.fenceTolerance_m,
                fp.tolerance_m, fp.reaction_s, fp.decel_mps2, fp.minLookAhead_m);

    const auto started = std::chrono::steady_clock::now();
    int leaves = 0, held = 0, holds = 0, breaches = 0, touches = 0, finished = 0;
    double worst = -1e9, simulated_s = 0;
    std::vector<double> margins;
    RunResult worstRun;
    std::uint64_t worstSeed = 0;
    for (int i = 0; i < o.runs; ++i) {
        const std::uint64_t seed = o.firstSeed + std::uint64_t(i);
        RunResult r;
        if (i % 4 < 2) {
            const FieldChoice& f = fixed[std::size_t(i % 4) % fixed.size()];
            r = runOne(f.field, f.kind, seed, o);
        } else {
            test::RandomFieldSpec spec;
            spec.seed = static_cast<unsigned>(seed);
            std::mt19937 shape(static_cast<unsigned>(seed));
            spec.area_m2 = std::uniform_real_distribution<double>(150.0, 1500.0)(shape);
            spec.boundaryVertices = std::uniform_int_distribution<int>(8, 30)(shape);
            spec.holes = std::uniform_int_distribution<int>(2, 6)(shape);
            spec.holeRadius_m = std::uniform_real_distribution<double>(0.6, 2.0)(shape);
            spec.minHoleVertices = 3;
            r = runOne(test::randomField(spec), "random-" + std::to_string(seed), seed, o);
        }
        simulated_s += r.duration_s;
        leaves += r.pathLeaves ? 1 : 0;
        held += r.fenceHeld ? 1 : 0;
        holds += r.fenceHolds;
        finished += r.finished ? 1 : 0;
        const bool breach = r.worstOutside_m > fp.tolerance_m;
        breaches += breach ? 1 : 0;
        touches += r.worstOutside_m > 0.0 ? 1 : 0;
        margins.push_back(r.worstOutside_m);
        if (r.worstOutside_m > worst) {
            worst = r.worstOutside_m;
            worstRun = r;
            worstSeed = seed;
        }
        if (o.verbose || breach)
            std::printf("%s: seed %llu, field %s: speed %.2f m/s, slip %.3f, %d glitches, %d outages%s; fence held "
                        "%d times; body reached %+.3f m past the free area at %.1f s (estimate off by %.3f m); %s "
                        "after %.0f s, %.1f m driven, ending %s\n",
                        breach ? "BREACH" : "run", static_cast<unsigned long long>(seed), r.field.c_str(), r.speed_mps,
                        r.slipSigma, r.glitches, r.outages, r.correctionsDropped ? ", relay dropped" : "",
                        r.fenceHolds, r.worstOutside_m, r.worstAt_s, r.estimateErrorAtWorst_m,
                        r.finished ? "path done" : "stopped", r.duration_s, r.driven_m, r.endState.c_str());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::sort(margins.begin(), margins.end());
    auto pct = [&](double q) { return margins[std::min(margins.size() - 1, static_cast<std::size_t>(q * margins.size()))]; };

    std::printf("\n| runs | path leaves the allowed area | stopped by the fence | fence holds | path completed | "
                "breaches (body > %.2f m past) | body past the boundary at all | worst reach past the free area m | "
                "median m | 99th pct m |\n",
                fp.tolerance_m);
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    std::printf("| %d | %d | %d | %d | %d | %d | %d | %+.3f | %+.3f | %+.3f |\n", o.runs, leaves, held, holds, finished,
                breaches, touches, worst, pct(0.5), pct(0.99));
    std::printf("worst run: seed %llu, field %s, %+.3f m at %.1f s (estimate off by %.3f m), speed %.2f m/s\n",
                static_cast<unsigned long long>(worstSeed), worstRun.field.c_str(), worstRun.worstOutside_m,
                worstRun.worstAt_s, worstRun.estimateErrorAtWorst_m, worstRun.speed_mps);
    std::printf("simulated %.0f s in %.1f s wall (%.1f ms per run, %.0fx real time)\n", simulated_s, wall,
                1000.0 * wall / o.runs, simulated_s / std::max(1e-9, wall));
    return breaches == 0 ? 0 : 2;
}

} // namespace

int main(int argc, char** argv)
{
    try {
        return run(parse(argc, argv));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "geofence_bench: %s\n", e.what());
        return 1;
    }
}
