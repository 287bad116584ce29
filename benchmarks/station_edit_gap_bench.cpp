// The GUI thread while the station re-plans the robot's copy of a field after an edit: the
// whole station window (app/station Station, desk only, no robot) opens the 50 ha lawn of
// bench_planning, then steps the lane width N times by its spin box, as an operator does, and
// a 1 ms precise QTimer on the GUI thread records the gap between its ticks from each step
// until the run holds the new copy. The robot's copy was planned on the GUI thread at every
// step; the same plan made synchronously here (planRobotCopy) is what each step blocked for.
//   station_edit_gap_bench [--steps N]
#include "station.hpp"
#include "station_bench_support.hpp"
#include "station_live.hpp"

#include "parkbot/comms/station/live_station.hpp"
#include "parkbot/comms/station/robot_copy_planner.hpp"
#include "parkbot/comms/station/run_controller.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/ui/main_window.hpp"
#include "parkbot/ui/planning/planning_panel.hpp"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <fstream>

using namespace parkbot;

namespace {
double msOf(const QElapsedTimer& clock) { return static_cast<double>(clock.nsecsElapsed()) / 1e6; }

/// Runs the event loop until done() or timeout_ms; false on the timeout.
template <typename Done>
bool spinUntil(Done done, int timeout_ms)
{
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeout_ms)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    return true;
}
} // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true); // no settings or recent files of the operator's
    QCoreApplication::setApplicationName(QStringLiteral("station_edit_gap_bench"));
    int steps = 6;
    for (int k = 1; k + 1 < argc; ++k)
        if (QString::fromLatin1(argv[k]) == QLatin1String("--steps"))
            steps = std::max(1, QString::fromLatin1(argv[k + 1]).toInt());

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("lawn50ha.geojson"));
    const Field lawn = bench::lawn50ha();
    std::ofstream(path.toStdString()) << writeFieldDocument(FieldFormat::GeoJson, {lawn});

    station::StationOptions options;
    options.databasePath = dir.filePath(QStringLiteral("records.sqlite"));
    station::Station s(options);
    if (!s.start() || !s.openField(path)) {
        std::fprintf(stderr, "station_edit_gap_bench: the station did not open %s\n", qPrintable(path));
        return 1;
    }
    comms::station::RunController& run = s.live()->live().run();
    QElapsedTimer clock;
    clock.start();
    if (!spinUntil([&] { return run.hasField() && !run.planningField() && !s.planning()->isPlanning(); }, 300000)) {
        std::fprintf(stderr, "station_edit_gap_bench: no plan of the 50 ha lawn in 300 s\n");
        return 1;
    }
    std::printf("platform %s; 50 ha lawn opened, desk and robot's copy planned in %.1f s\n",
                qPrintable(QGuiApplication::platformName()), msOf(clock) / 1000.0);
    auto* cell = s.window()->findChild<QDoubleSpinBox*>(QStringLiteral("cellSpin"));
    if (!cell)
        return 1;
    cell->setFocus();

    std::printf("%-5s %7s %11s %13s %13s %12s\n", "step", "cell_m", "key_ms", "max_gap_ms", "copy_ready_s", "sync_copy_ms");
    double worstGap = 0, worstSync = 0;
    for (int k = 1; k <= steps; ++k) {
        std::vector<double> gaps;
        double last = 0;
        QTimer timer;
        timer.setTimerType(Qt::PreciseTimer);
        timer.setInterval(1);
        QObject::connect(&timer, &QTimer::timeout, [&] {
            const double now = msOf(clock);
            gaps.push_back(now - last);
            last = now;
        });
        clock.restart();
        last = 0;
        timer.start();
        QTest::keyClick(cell, k % 2 ? Qt::Key_Up : Qt::Key_Down); // the step (and its re-plan, once)
        const double key_ms = msOf(clock);
        gaps.push_back(key_ms); // the key press itself held the GUI thread this long
        if (!spinUntil([&] { return !run.planningField(); }, 300000))
            return 1;
        const double ready_ms = msOf(clock);
        timer.stop();
        const double gap = *std::max_element(gaps.begin(), gaps.end());
        // What the step held the GUI thread for before: the same copy, planned here and now.
        QElapsedTimer sync;
        sync.start();
        const comms::station::RobotCopy copy = comms::station::planRobotCopy(run.plannedField() ? *run.plannedField() : lawn,
                                                                             s.planning()->params());
        const double sync_ms = msOf(sync);
        if (QString::fromStdString(copy.plan->report.digest) != run.stationDigest())
            std::printf("  (the synchronous copy's digest %s is not the run's %s)\n", copy.plan->report.digest.c_str(),
                        qPrintable(run.stationDigest()));
        worstGap = std::max(worstGap, gap);
        worstSync = std::max(worstSync, sync_ms);
        std::printf("%-5d %7.2f %11.1f %13.1f %13.2f %12.1f\n", k, run.plannedParams().cell_m, key_ms, gap, ready_ms / 1000.0, sync_ms);
    }
    std::printf("GUI thread blocked at most %.1f ms per step (a synchronous re-plan: up to %.0f ms); target 50 ms: %s\n",
                worstGap, worstSync, worstGap <= 50.0 ? "met" : "NOT met");
    return 0;
}
