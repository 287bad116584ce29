// GUI responsiveness while planning (issue 10): the real PlanningPanel with a real MapView
// (1920 x 1080, shown on the platform, e.g. offscreen) plans the 50 ha lawn of bench_planning
// on its worker thread; a 5 ms QTimer on the GUI thread records the gap between its ticks.
// The largest gap is the longest time the GUI thread was blocked, including the hand-over
// of the result to the layers (the gap that spans planReady) and the first repaint of the
// map with the plan. Runs several plans (default 3) and prints each one's figures.
//   station_planning_bench [--runs N]
#include "station_bench_support.hpp"

#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/planning/plan_worker.hpp"
#include "parkbot/ui/planning/planning_panel.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <cstdio>
#include <ctime>

using namespace parkbot;
using namespace parkbot::ui;

namespace {
// CPU time of this (the GUI) thread, ms: a gap with little CPU in it was the scheduler on a
// loaded machine, not the GUI thread working.
double threadCpu_ms()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}
} // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    int runs = 3;
    for (int k = 1; k + 1 < argc; ++k)
        if (QString::fromLatin1(argv[k]) == QLatin1String("--runs"))
            runs = std::max(1, QString::fromLatin1(argv[k + 1]).toInt());

    const Field field = bench::lawn50ha();
    map::MapView view;
    view.resize(1920, 1080);
    view.setOrigin(field.frame().origin());
    ui::planning::PlanningPanel panel;
    panel.attachMap(&view);
    panel.setField(field);
    view.show();
    panel.show();
    QRectF fieldRect;
    for (Point2 p : field.boundary())
        fieldRect = fieldRect.united(QRectF(map::MapFrame::localToScene(p), QSizeF(1e-6, 1e-6)));
    view.fitSceneRect(fieldRect, 10);
    app.processEvents();

    std::printf("%-4s %8s %9s %9s %12s %13s %7s %6s %17s\n", "run", "plan_s", "max_gap", "p99_gap", "handoff_gap",
                "max_gap_cpu", "ticks", ">50ms", "digest");
    int failures = 0;
    for (int run = 1; run <= runs; ++run) {
        QElapsedTimer clock;
        std::vector<double> gaps, cpuGaps;
        double last = 0, handoffGap = 0, handoffCpu = 0, readyAt = -1, lastCpu = threadCpu_ms();
        bool done = false;
        QTimer timer;
        timer.setTimerType(Qt::PreciseTimer);
        timer.setInterval(5);
        QObject::connect(&timer, &QTimer::timeout, [&] {
            const double now = static_cast<double>(clock.nsecsElapsed()) / 1e6;
            const double cpu = threadCpu_ms();
            gaps.push_back(now - last);
            cpuGaps.push_back(cpu - lastCpu);
            if (readyAt >= 0 && readyAt <= now && readyAt > last) {
                handoffGap = now - last; // the gap in which the result went to the layers
                handoffCpu = cpu - lastCpu;
            }
            last = now;
            lastCpu = cpu;
        });
        QMetaObject::Connection c = QObject::connect(&panel, &ui::planning::PlanningPanel::planReady, [&] {
            readyAt = static_cast<double>(clock.nsecsElapsed()) / 1e6;
            // Keep measuring for a while: the map repaints with the plan.
            QTimer::singleShot(1000, [&] { done = true; });
        });
        clock.start();
        timer.start();
        panel.startPlanning();
        QEventLoop loop;
        QTimer poll;
        QObject::connect(&poll, &QTimer::timeout, [&] {
            if (done)
                loop.quit();
        });
        poll.start(20);
        loop.exec();
        timer.stop();
        QObject::disconnect(c);
        // Force a repaint with the plan now, as the screen would, and count it as GUI time.
        const double before = static_cast<double>(clock.nsecsElapsed()) / 1e6;
        view.viewport()->repaint();
        const double paint = static_cast<double>(clock.nsecsElapsed()) / 1e6 - before;
        const bench::Stats s = bench::stats(gaps);
        std::vector<double> sorted = gaps;
        std::sort(sorted.begin(), sorted.end());
        const double p99 = sorted.empty() ? 0 : sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)];
        const long over = std::count_if(gaps.begin(), gaps.end(), [](double g) { return g > 50.0; });
        failures += s.max > 50.0;
        const double maxCpu = cpuGaps.empty() ? 0 : *std::max_element(cpuGaps.begin(), cpuGaps.end());
        std::printf("%-4d %8.2f %7.1fms %7.1fms %5.1fms (cpu %4.1f) %9.1fms %7zu %6ld %17s  (repaint after: %.1f ms)\n", run,
                    readyAt / 1000.0, s.max, p99, handoffGap, handoffCpu, maxCpu, gaps.size(), over, qPrintable(panel.digest()),
                    paint);
        panel.setField(field); // stale: plan again
    }
    std::printf("target: GUI thread never blocked > 50 ms: %s\n", failures == 0 ? "met" : "NOT met");
    return 0;
}
