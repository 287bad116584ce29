// Records benchmark (issue 12): prints, does not judge.
//  1. ingest: a 2-hour trial at the station's rates (50 Hz poses, two raw frames per pose,
//     10 Hz classifications, 1 Hz link statistics, an event every 10 s) handed to the
//     RecordWriter as fast as the calling thread can, until committed: sustained rows/s;
//  2. open for replay: a fresh reader connection, the trial's row, counts, time span, the
//     whole track (360 000 poses), events and detections;
//  3. seeks: "latest at or before t" of pose, classification, link statistics plus the events
//     of the 10 s before t, at 1000 random t: median, 99th percentile, worst;
//  4. the calling (GUI) thread: a 5 ms QTimer on it while a TrialRecorder records at the
//     default rates for --gui-seconds, with a durable command every second: the worst and the
//     99th percentile of the timer's lateness, and the longest recordCommand() call.
//   records_bench [--hours H] [--gui-seconds S] [--db FILE]
#include "parkbot/records/record_writer.hpp"
#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/records/utc_time.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace parkbot::records;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double percentile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size())))];
}

PoseRow poseAt(std::int64_t t, long i)
{
    PoseRow p;
    p.t_us = t;
    p.lat_deg = 52.52 + 1e-7 * double(i % 5000);
    p.lon_deg = 13.40 + 1e-7 * double(i / 5000);
    p.heading_deg = double(i % 360);
    p.speed_mps = 0.2;
    p.fixType = 6;
    p.hAcc_m = 0.014;
    p.crossTrack_m = 0.01;
    return p;
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    double hours = 2.0, guiSeconds = 20.0;
    std::string dbPath;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--hours"))
            hours = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--gui-seconds"))
            guiSeconds = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--db"))
            dbPath = argv[i + 1];
    }
    QTemporaryDir dir;
    if (dbPath.empty())
        dbPath = dir.filePath(QStringLiteral("bench.db")).toStdString();

    // 1. ingest
    const long poses = static_cast<long>(hours * 3600 * 50);
    const std::int64_t t0 = 1'765'000'000'000'000;
    TrialId id = 0;
    std::uint64_t rows = 0;
    double ingest_ms = 0, handover_ms = 0;
    {
        RecordWriter writer(std::make_unique<SqliteTrialStore>(dbPath));
        TrialHeader h;
        h.fieldName = "bench";
        h.robotName = "bench robot";
        id = writer.beginTrial(h);
        const auto start = Clock::now();
        const std::clock_t cpu0 = std::clock();
        std::vector<std::uint8_t> frame(44, 0x33);
        frame[0] = 0xFD;
        for (long i = 0; i < poses; ++i) {
            const std::int64_t t = t0 + i * 20'000;
            writer.add(poseAt(t, i));
            writer.add(FrameRow{t, Direction::FromRobot, 33, 1, frame});
            writer.add(FrameRow{t + 1000, Direction::FromRobot, 52000, 1, frame});
            if (i % 5 == 0)
                writer.add(ClassificationRow{t, i / 5, 0.1, 0.05, false, 52.5, 13.4, 1});
            if (i % 50 == 0)
                writer.add(LinkStatsRow{t, 1500, 400, i, i / 50, 0, 0, 0.0, 200, 190});
            if (i % 500 == 0)
                writer.add(EventRow{t, "state", 6, "running"});
            if (i % 30000 == 0)
                writer.add(DetectionRow{t, i, 52.5, 13.4, 0.95, std::vector<std::uint8_t>(3000, 0xAB)});
        }
        handover_ms = msSince(start);
        writer.commitNow();
        ingest_ms = msSince(start);
        const double cpu_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC; // both threads
        rows = writer.committedRows();
        writer.endTrial({"", "completed", "", std::nullopt, double(hours * 3600), "{}"});
        std::printf("ingest: %llu rows (%ld poses = %.1f h at 50 Hz) in %.0f ms: %.0f rows/s sustained "
                    "(calling thread handed them over in %.0f ms); %llu commits; %.1f s of CPU (both threads) = %.0f rows per CPU second\n",
                    static_cast<unsigned long long>(rows), poses, hours, ingest_ms, double(rows) / (ingest_ms / 1000.0),
                    handover_ms, static_cast<unsigned long long>(writer.commits()), cpu_s, double(rows) / cpu_s);
    }

    // 2. open for replay
    {
        const auto start = Clock::now();
        SqliteTrialStore reader(dbPath, {true});
        const auto trial = reader.trial(id);
        const TrialCounts c = reader.counts(id);
        const auto span = reader.timeSpan(id);
        const auto track = reader.track(id, span->first, span->second);
        const auto events = reader.events(id, span->first, span->second);
        const auto detections = reader.detections(id);
        const double open_ms = msSince(start);
        std::printf("open for replay: trial row, counts, span, the track of %zu poses, %zu events, %zu detections in %.0f ms "
                    "(%lld frames in the trial)\n",
                    track.size(), events.size(), detections.size(), open_ms, static_cast<long long>(c.frames));
        if (!trial)
            return 1;

        // 3. seeks
        std::mt19937_64 rng(7);
        std::uniform_int_distribution<std::int64_t> when(span->first, span->second);
        std::vector<double> seeks;
        for (int i = 0; i < 1000; ++i) {
            const std::int64_t t = when(rng);
            const auto s = Clock::now();
            const auto p = reader.poseAt(id, t);
            const auto k = reader.classificationAt(id, t);
            const auto l = reader.linkStatsAt(id, t);
            const auto e = reader.events(id, t - 10'000'000, t);
            seeks.push_back(msSince(s));
            if (!p || !k || !l)
                return 1;
        }
        std::printf("seek (pose + classification + link stats at or before t, events of the 10 s before): "
                    "median %.3f ms, p99 %.3f ms, worst %.3f ms over 1000 random t\n",
                    percentile(seeks, 0.5), percentile(seeks, 0.99), *std::max_element(seeks.begin(), seeks.end()));
    }

    // 4. the calling thread while recording at the default rates: telemetry only, then with a
    // durable command every second (it waits for its commit on the disk).
    for (const int mode : {0, 1, 2}) { // 0 telemetry only, 1 + recordCommand (waits), 2 + recordCommandThen
        const bool commands = mode != 0;
        const std::string guiDb = dir.filePath(QStringLiteral("gui%1.db").arg(mode)).toStdString();
        TrialRecorder recorder;
        if (!recorder.open(QString::fromStdString(guiDb)))
            return 1;
        recorder.beginTrial({});
        std::vector<double> lateness, commandCalls, ticks, sendDelay;
        QElapsedTimer since;
        since.start();
        QTimer probe;
        probe.setTimerType(Qt::PreciseTimer);
        qint64 last = since.nsecsElapsed();
        QObject::connect(&probe, &QTimer::timeout, [&] {
            const qint64 now = since.nsecsElapsed();
            lateness.push_back(std::max(0.0, double(now - last) / 1e6 - 5.0));
            last = now;
        });
        long tick = 0;
        QTimer telemetry;
        telemetry.setTimerType(Qt::PreciseTimer);
        QObject::connect(&telemetry, &QTimer::timeout, [&] {
            const auto tickStart = Clock::now();
            const std::int64_t t = nowUtcMicros();
            recorder.recordPose(poseAt(t, tick));
            recorder.recordFrame(Direction::FromRobot, t, 33, 1, std::vector<std::uint8_t>(44, 0x33));
            recorder.recordFrame(Direction::FromRobot, t, 24, 1, std::vector<std::uint8_t>(52, 0x34));
            if (tick % 5 == 0)
                recorder.recordClassification({t, tick / 5, 0.1, 0.05, false, 52.5, 13.4, 1});
            if (tick % 50 == 0)
                recorder.recordLinkStats({t, 1500, 400, tick, tick / 50, 0, 0, 0.0, 200, 190});
            if (commands && tick % 50 == 25) {
                const auto s = Clock::now();
                if (mode == 1)
                    recorder.recordCommand({t, 193, "pause", "[0]", "operator"}); // durable: waits for its commit
                else // durable without waiting: "send" when it is on the disk
                    recorder.recordCommandThen({t, 193, "pause", "[0]", "operator"},
                                               [&sendDelay, s](bool) { sendDelay.push_back(msSince(s)); });
                commandCalls.push_back(msSince(s));
            }
            ticks.push_back(msSince(tickStart));
            ++tick;
        });
        probe.start(5);
        telemetry.start(20);
        QTimer::singleShot(static_cast<int>(guiSeconds * 1000), &app, &QCoreApplication::quit);
        app.exec();
        recorder.endTrial({"", "completed", "", std::nullopt, std::nullopt, "{}"});
        const char* what[] = {"", ", 1 Hz recordCommand (waits for the disk)", ", 1 Hz recordCommandThen (never waits)"};
        std::printf("calling thread, %.0f s at 50 Hz poses + 2 frames, 10 Hz classifications, 1 Hz link stats%s: 5 ms timer "
                    "late by p99 %.2f ms, worst %.2f ms (%zu ticks); longest recording tick %.2f ms; command call median "
                    "%.2f ms, worst %.2f ms; command on disk after median %.2f ms; %llu rows committed\n",
                    guiSeconds, what[mode], percentile(lateness, 0.99), *std::max_element(lateness.begin(), lateness.end()),
                    lateness.size(), *std::max_element(ticks.begin(), ticks.end()), percentile(commandCalls, 0.5),
                    commandCalls.empty() ? 0.0 : *std::max_element(commandCalls.begin(), commandCalls.end()),
                    percentile(sendDelay, 0.5), static_cast<unsigned long long>(recorder.writer()->committedRows()));
    }
    return 0;
}
