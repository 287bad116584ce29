// A recording process for the durability tests: records a 50 Hz telemetry stream (a pose and
// a raw frame per tick, a classification every 5th tick, link statistics once a second) and a
// command every --command-ms through the real TrialRecorder, until killed or --seconds pass.
// stdout, one line each, flushed at once (the parent compares them with the database after
// it SIGKILLs this process):
//   trial ID                         the trial was begun
//   committed POSES LAST_T_US        a commit finished: POSES poses in all, the newest t_us
//   command K T_US                   command K was committed (recordCommand returned)
//   failed MESSAGE                   recordingFailed
//   ticks N                          the 50 Hz loop ran N times (it keeps running after a failure)
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/records/utc_time.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>

using namespace parkbot::records;

namespace {
std::mutex outMutex;
void say(const std::string& line)
{
    std::lock_guard lock(outMutex);
    std::fputs((line + "\n").c_str(), stdout);
    std::fflush(stdout);
}
} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser p;
    p.addOption({"db", "database", "FILE"});
    p.addOption({"seconds", "stop after", "S", "3600"});
    p.addOption({"command-ms", "a command every", "MS", "200"});
    p.addOption({"max-pages", "PRAGMA max_page_count", "N", "0"});
    p.process(app);

    TrialRecorder recorder;
    QObject::connect(&recorder, &TrialRecorder::recordingFailed, [](const QString& m) { say("failed " + m.toStdString()); });
    TrialRecorder::Options options;
    options.store.maxPageCount = p.value("max-pages").toLongLong();
    std::atomic<std::int64_t> poses{0};
    if (recorder.open(p.value("db"), options)) {
        recorder.writer()->setCommitHandler([&poses](const RowBatch& b) {
            if (b.poses.empty())
                return;
            poses += static_cast<std::int64_t>(b.poses.size());
            say("committed " + std::to_string(poses.load()) + " " + std::to_string(b.poses.back().t_us));
        });
        TrialHeader h;
        h.fieldName = "durability";
        h.robotName = "child";
        h.softwareVersion = "test";
        const TrialId id = recorder.beginTrial(h);
        if (id)
            say("trial " + std::to_string(id));
    }

    long long tick = 0, command = 0;
    QTimer telemetry;
    telemetry.setTimerType(Qt::PreciseTimer);
    QObject::connect(&telemetry, &QTimer::timeout, [&] {
        const std::int64_t t = nowUtcMicros();
        PoseRow pose;
        pose.t_us = t;
        pose.lat_deg = 52.0 + 1e-6 * double(tick);
        pose.lon_deg = 13.0 + 1e-6 * std::sin(double(tick) * 0.01);
        pose.speed_mps = 0.2;
        pose.fixType = 6;
        recorder.recordPose(pose);
        std::vector<std::uint8_t> frame(40, static_cast<std::uint8_t>(tick & 0xFF));
        frame[0] = 0xFD;
        recorder.recordFrame(Direction::FromRobot, t, 33, 1, std::move(frame));
        if (tick % 5 == 0)
            recorder.recordClassification({t, tick / 5, 0.3, 0.1, false, pose.lat_deg, pose.lon_deg, 1});
        if (tick % 50 == 0)
            recorder.recordLinkStats({t, 1200, 300, tick, tick / 50, 0, 0, 0.0, std::nullopt, std::nullopt});
        ++tick;
    });
    QTimer commands;
    QObject::connect(&commands, &QTimer::timeout, [&] {
        const std::int64_t t = nowUtcMicros();
        if (recorder.recordCommand({t, 193, "pause", "[0]", "operator"}))
            say("command " + std::to_string(command) + " " + std::to_string(t));
        ++command;
    });
    telemetry.start(20);
    commands.start(p.value("command-ms").toInt());
    QTimer::singleShot(static_cast<int>(p.value("seconds").toDouble() * 1000), &app, [&] {
        say("ticks " + std::to_string(tick));
        recorder.endTrial({nowIsoUtc(), "completed", "", std::nullopt, std::nullopt, "{}"});
        app.quit();
    });
    return app.exec();
}
