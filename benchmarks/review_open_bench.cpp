// Review benchmark (issue 12: "opening a 2-hour trial (360 000 poses at 50 Hz) for replay <= 1 s;
// a seek <= 50 ms"), at the GUI level: prints, does not judge.
//  0. writes a trial of --hours (default 2) through the RecordWriter at the station's rates
//     (50 Hz poses with two raw frames each, 10 Hz classifications, 1 Hz link statistics, an
//     event every 10 s, a command every minute, a detection every 10 min) with the paper field;
//  1. open: a fresh reader connection (as the review window gets one), then
//     ReplayController::open (trial row, span, the whole track, detections, the timeline's
//     events, the field, the first seek) and the map's first paint at the fitted zoom:
//     --opens times, each on a new connection and controller;
//  2. seeks: clock jumpTo at --seeks random times (forward and back: a jump back rebuilds
//     the trail from the start), each followed by a paint of the map's viewport: median, p99,
//     worst, split into forward and backward jumps;
//  3. playback: 600 frames at 50x (one 16 ms tick = 0.8 s of trial each), each with a paint.
//   review_open_bench [--hours H] [--seeks N] [--opens N] [--db FILE]
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/records/record_writer.hpp"
#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/ui/livemap/trail_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/review/replay_clock.hpp"
#include "parkbot/ui/review/replay_controller.hpp"

#include <QApplication>
#include <QFile>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

using namespace parkbot;
using namespace parkbot::records;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// CPU time of the calling (GUI) thread, ms: the machine is shared, wall time follows its load.
double threadCpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) / 1e6;
}

double percentile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size())))];
}

void printStats(const char* what, const std::vector<double>& ms)
{
    if (ms.empty())
        return;
    std::printf("%s: n %zu, median %.2f ms, p99 %.2f ms, worst %.2f ms\n", what, ms.size(), percentile(ms, 0.5), percentile(ms, 0.99),
                *std::max_element(ms.begin(), ms.end()));
}

} // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    double hours = 2.0;
    int seeks = 1000, opens = 3;
    std::string dbPath, fieldPath = "/work/shared/data/fields/paper-trial-field.geojson";
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--hours"))
            hours = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--seeks"))
            seeks = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--opens"))
            opens = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--db"))
            dbPath = argv[i + 1];
        else if (!std::strcmp(argv[i], "--field"))
            fieldPath = argv[i + 1];
    }
    QTemporaryDir dir;
    if (dbPath.empty())
        dbPath = dir.filePath(QStringLiteral("review-bench.db")).toStdString();
    QFile fieldFile(QString::fromStdString(fieldPath));
    const std::string fieldGeoJson = fieldFile.open(QIODevice::ReadOnly) ? fieldFile.readAll().toStdString() : std::string();

    // 0. the trial: a boustrophedon over a 60 m x 40 m lawn at 0.2 m/s, 50 Hz.
    const long poses = static_cast<long>(hours * 3600 * 50);
    const std::int64_t t0 = 1'765'000'000'000'000;
    const LocalFrame frame(GeoPoint{37.3688, -122.0363, 0});
    TrialId id = 0;
    {
        const auto start = Clock::now();
        RecordWriter writer(std::make_unique<SqliteTrialStore>(dbPath));
        TrialHeader h;
        h.startedUtc = "2025-12-06T05:46:40Z";
        h.fieldName = "paper-trial-field";
        h.fieldGeoJson = fieldGeoJson;
        h.robotName = "bench robot";
        id = writer.beginTrial(h);
        std::vector<std::uint8_t> bytes(44, 0x33);
        bytes[0] = 0xFD;
        for (long i = 0; i < poses; ++i) {
            const std::int64_t t = t0 + i * 20'000;
            const double s = 0.004 * double(i); // metres along the path
            const long lane = static_cast<long>(s / 60.0);
            const double along = std::fmod(s, 60.0);
            const double x = lane % 2 == 0 ? along : 60.0 - along, y = std::fmod(0.3 * double(lane), 40.0);
            const GeoPoint g = frame.toGeo2({x, y});
            PoseRow p;
            p.t_us = t;
            p.lat_deg = g.lat_deg;
            p.lon_deg = g.lon_deg;
            p.heading_deg = lane % 2 == 0 ? 90 : 270;
            p.speed_mps = 0.2;
            p.fixType = 6;
            p.hAcc_m = 0.014;
            writer.add(p);
            writer.add(FrameRow{t, Direction::FromRobot, 33, 1, bytes});
            writer.add(FrameRow{t + 1000, Direction::FromRobot, 52000, 1, bytes});
            if (i % 5 == 0)
                writer.add(ClassificationRow{t, i / 5, 0.1, 0.05, false, g.lat_deg, g.lon_deg, 1});
            if (i % 50 == 0)
                writer.add(LinkStatsRow{t, 1500, 400, i, i / 50, 0, 0, 0.0, 200, 190});
            if (i % 500 == 0)
                writer.add(EventRow{t, "state", 6, "running"});
            if (i % 3000 == 0)
                writer.add(CommandRow{t, 400, "arm", "[1,0,0,0,0,0,0]", "operator"});
            if (i % 30000 == 0)
                writer.add(DetectionRow{t, i, g.lat_deg, g.lon_deg, 0.95, {}});
        }
        writer.commitNow();
        writer.endTrial({"", "completed", "", std::nullopt, double(hours * 3600), "{}"});
        std::printf("wrote a %.1f h trial: %ld poses, %llu rows in %.0f ms\n", hours, poses,
                    static_cast<unsigned long long>(writer.committedRows()), msSince(start));
    }

    ui::map::MapView view;
    view.resize(1280, 800);
    view.show();
    QApplication::processEvents();

    // 1. open
    std::vector<double> openMs, openCpuMs, paintMs;
    std::unique_ptr<SqliteTrialStore> reader;
    std::unique_ptr<ui::review::ReplayController> replay;
    for (int k = 0; k < std::max(1, opens); ++k) {
        replay.reset();
        reader.reset();
        QApplication::processEvents();
        const auto start = Clock::now();
        const double cpu0 = threadCpuMs();
        reader = std::make_unique<SqliteTrialStore>(dbPath, SqliteStoreOptions{true});
        replay = std::make_unique<ui::review::ReplayController>(&view);
        QString error;
        if (!replay->open(*reader, id, &error)) {
            std::printf("open failed: %s\n", qPrintable(error));
            return 1;
        }
        replay->fitToTrial();
        openMs.push_back(msSince(start));
        openCpuMs.push_back(threadCpuMs() - cpu0);
        const auto paint = Clock::now();
        view.viewport()->repaint();
        paintMs.push_back(msSince(paint));
    }
    std::printf("open for replay (new connection, ReplayController::open: row, span, track of %zu poses, %zu timeline events, field, first seek):\n",
                replay->track().size(), replay->events().size());
    printStats("  open", openMs);
    printStats("  open, CPU of the GUI thread", openCpuMs);
    std::printf("  trail drawn from %zu of the %zu poses (thinned to 2 cm)\n", replay->trailTrack().size(), replay->track().size());
    printStats("  first paint of the map (1280 x 800) after open", paintMs);

    // 2. seeks
    ui::review::ReplayClock* clock = replay->clock();
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<std::int64_t> pick(clock->start_us(), clock->end_us());
    std::vector<double> forward, backward, all, allCpu, jumpOnly, paintOnly, trailDone;
    for (int k = 0; k < seeks; ++k) {
        const std::int64_t t = pick(rng);
        const bool back = t < clock->time_us();
        const auto s = Clock::now();
        const double cpu0 = threadCpuMs();
        clock->jumpTo(t);
        jumpOnly.push_back(msSince(s));
        const auto p = Clock::now();
        view.viewport()->repaint();
        paintOnly.push_back(msSince(p));
        const double ms = msSince(s);
        (back ? backward : forward).push_back(ms);
        all.push_back(ms);
        allCpu.push_back(threadCpuMs() - cpu0);
        while (!replay->trailComplete())
            QApplication::processEvents();
        trailDone.push_back(msSince(s));
        if (replay->currentPose() && replay->currentPose()->t_us > t) {
            std::printf("seek error: pose after t\n");
            return 1;
        }
    }
    std::printf("seeks (clock jumpTo at random t: pose at or before t from the database, trail to t, detections to t, then a paint):\n");
    printStats("  all", all);
    printStats("  all, CPU of the GUI thread", allCpu);
    printStats("  forward", forward);
    printStats("  backward (trail rebuilt from the start)", backward);
    printStats("  of which jumpTo (database seek, layers updated)", jumpOnly);
    printStats("  of which the paint", paintOnly);
    printStats("  until the trail has caught up (slices of ReplayController::kTrailSlice points between event-loop turns)", trailDone);

    // 3. playback at 50x
    clock->jumpToStart();
    std::vector<double> frames;
    for (int k = 0; k < 600; ++k) {
        const auto s = Clock::now();
        clock->jumpTo(clock->time_us() + 800'000);
        view.viewport()->repaint();
        frames.push_back(msSince(s));
    }
    printStats("playback frames at 50x (0.8 s of trial per 16 ms tick, with a paint)", frames);
    return 0;
}
