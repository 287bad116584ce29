// How long the station's GUI thread is ever blocked while a run streams: the whole station
// window (app/station Station, as parkbot-station builds it: map, live layers, panels, records
// with the link recorder) runs the demo against the real `parkbot-onboard --sim` child process
// on loopback UDP, and a 1 ms precise QTimer on the GUI thread records the gap between its
// ticks once the demo is running. Goal (issue 11): never blocked more than 16 ms (one frame at
// 60 Hz). Each gap's CPU time on the GUI thread is measured too: a long gap with little CPU in
// it was the scheduler (other processes on the machine), not the station's own work; and every
// event the GUI thread took over 8 ms of CPU to deliver is named (receiver class, object name,
// event type), with the nested deliveries over 1 ms inside it, to find the work behind a busy gap.
//
//   station_gui_gap_bench [--seconds S] [--speed-up K]
//     K 1 (default): the robot in real time, its streams at their default rates (docs/protocol.md
//     "Radio budget"); the demo's own speed-up (e.g. 20) multiplies the robot's event rates.
// Run under xvfb-run -a -s "-screen 0 1920x1080x24" (a real X server at a desk's size: the
// figures that count), or with QT_QPA_PLATFORM=offscreen (its small screen clamps the window,
// measured 796 x 796, and the map shrinks to 200 px wide, so it paints far less). The first line
// printed says which. Every resize of the map during the run is listed with the widgets whose
// size changed (a resize repaints every cached layer).
#include "station.hpp"
#include "station_live.hpp"

#include "parkbot/comms/station/demo_controller.hpp"

#include "parkbot/ui/main_window.hpp"
#include "parkbot/ui/map/map_view.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QEvent>
#include <QGuiApplication>
#include <QHash>
#include <QResizeEvent>
#include <QMetaEnum>
#include <QThread>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <vector>

namespace {

double threadCpu_ms()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size())))];
}

/// A slow delivery on the GUI thread: when it ended, its CPU and what it was.
struct SlowEvent {
    double at_ms, cpu_ms;
    int depth;
    QString what;
};

/// Who received an event: class names are static strings, object names shared copies.
struct Receiver {
    const char* className;
    QString objectName;
    const char* parentClassName;
    QString parentObjectName;
    int type;
    QString describe() const
    {
        return QStringLiteral("%1 '%2' (in %3 '%4') %5")
            .arg(QLatin1String(className), objectName, QLatin1String(parentClassName), parentObjectName,
                 QLatin1String(QMetaEnum::fromType<QEvent::Type>().valueToKey(type)));
    }
};

/// QApplication that times every event delivered on its own thread (QApplication::notify is the
/// one door every event goes through).
class TimingApplication : public QApplication {
public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override
    {
        if (!timing_ || QThread::currentThread() != thread())
            return QApplication::notify(receiver, event);
        // Only what is cheap to take is taken before delivering (the receiver may be deleted by its
        // own event); the text is made for slow deliveries alone, so timing does not slow the thread.
        const Receiver who{receiver->metaObject()->className(), receiver->objectName(),
                           receiver->parent() ? receiver->parent()->metaObject()->className() : "-",
                           receiver->parent() ? receiver->parent()->objectName() : QString(), event->type()};
        const double cpu0 = threadCpu_ms();
        ++depth_;
        const std::size_t partsBefore = parts_.size();
        const bool result = QApplication::notify(receiver, event);
        --depth_;
        const double cpu = threadCpu_ms() - cpu0;
        const double at = double(clock_->nsecsElapsed()) * 1e-6;
        if (cpu > 8.0) {
            slow_.push_back({at, cpu, depth_, who.describe()});
            // The parts of a slow delivery: the nested deliveries over 1 ms in it (each widget's paint).
            slow_.insert(slow_.end(), parts_.begin() + static_cast<std::ptrdiff_t>(partsBefore), parts_.end());
        }
        if (depth_ == 0)
            parts_.clear();
        else if (cpu > 1.0 && cpu <= 8.0)
            parts_.push_back({at, cpu, depth_, who.describe()});
        return result;
    }
    void startTiming(const QElapsedTimer* clock)
    {
        clock_ = clock;
        timing_ = true;
    }
    const std::vector<SlowEvent>& slow() const { return slow_; }

private:
    bool timing_ = false;
    int depth_ = 0;
    const QElapsedTimer* clock_ = nullptr;
    std::vector<SlowEvent> slow_, parts_;
};

/// Every resize of the map's viewport while measuring, with the widgets whose size changed since
/// the last look (a resize moves the view's device transform, and that repaints every
/// device-cached layer from scratch).
class ResizeLog : public QObject {
public:
    ResizeLog(QWidget* window, const QElapsedTimer* clock, const double* from)
        : window_(window), clock_(clock), from_(from)
    {
    }
    /// Remembers every visible widget's size (called when measuring starts and at each resize).
    void snapshot()
    {
        sizes_.clear();
        for (const QWidget* c : window_->findChildren<QWidget*>())
            if (c->isVisible())
                sizes_.insert(c, c->size());
    }
    bool eventFilter(QObject* o, QEvent* e) override
    {
        if (e->type() == QEvent::Resize && *from_ >= 0) {
            const auto* r = static_cast<QResizeEvent*>(e);
            lines_.push_back(QStringLiteral("map viewport resized at %1 s: %2 x %3 -> %4 x %5")
                                 .arg((double(clock_->nsecsElapsed()) * 1e-6 - *from_) * 1e-3, 0, 'f', 3)
                                 .arg(r->oldSize().width()).arg(r->oldSize().height())
                                 .arg(r->size().width()).arg(r->size().height()));
            for (const QWidget* c : window_->findChildren<QWidget*>()) {
                const auto it = sizes_.constFind(c);
                if (c->isVisible() && it != sizes_.cend() && *it != c->size())
                    lines_.push_back(QStringLiteral("   %1 '%2' (in %3) %4x%5 -> %6x%7")
                                         .arg(QLatin1String(c->metaObject()->className()), c->objectName(),
                                              c->parentWidget() ? c->parentWidget()->objectName() : QString())
                                         .arg(it->width()).arg(it->height()).arg(c->width()).arg(c->height()));
            }
            snapshot();
        }
        return QObject::eventFilter(o, e);
    }
    const QStringList& lines() const { return lines_; }

private:
    QWidget* window_;
    const QElapsedTimer* clock_;
    const double* from_;
    QStringList lines_;
    QHash<const QWidget*, QSize> sizes_;
};

} // namespace

int main(int argc, char** argv)
{
    TimingApplication app(argc, argv);
    // Settings of its own: the bench must not change an operator's remembered layout and links.
    QApplication::setOrganizationName(QStringLiteral("ParkbotBench"));
    QApplication::setApplicationName(QStringLiteral("station_gui_gap_bench"));
    QCommandLineParser parser;
    const QCommandLineOption seconds(QStringLiteral("seconds"), QStringLiteral("Wall seconds measured while the run streams."),
                                     QStringLiteral("S"), QStringLiteral("60"));
    const QCommandLineOption speedUp(QStringLiteral("speed-up"), QStringLiteral("The demo robot's speed-up."), QStringLiteral("K"),
                                     QStringLiteral("1"));
    parser.addOptions({seconds, speedUp});
    parser.addHelpOption();
    parser.process(app);
    const double measure_s = parser.value(seconds).toDouble();
    const double k = parser.value(speedUp).toDouble();
    if (!(measure_s > 0) || !(k > 0)) {
        std::fprintf(stderr, "station_gui_gap_bench: --seconds and --speed-up must be positive\n");
        return 2;
    }

    QTemporaryDir dir;
    parkbot::station::StationOptions options;
    options.demo = true;
    options.demoSpeedUp = k;
    options.databasePath = dir.filePath(QStringLiteral("bench.db"));
    parkbot::station::Station station(options);
    QString error;
    if (!station.start(&error)) {
        std::fprintf(stderr, "station_gui_gap_bench: %s\n", qPrintable(error));
        return 1;
    }
    station.window()->resize(1920, 1080);
    station.window()->show();

    // Measured from the moment the demo runs (robot up, uploaded, armed, started).
    std::vector<double> gaps, gapCpu, gapAt_s; // gapAt_s: when each gap ended, s since measuring began
    gaps.reserve(static_cast<std::size_t>(measure_s * 1100));
    gapCpu.reserve(gaps.capacity());
    QElapsedTimer clock;
    clock.start();
    timespec mono0{}; // CLOCK_MONOTONIC at the clock's start: lines up slow events with `perf record -k CLOCK_MONOTONIC`
    clock_gettime(CLOCK_MONOTONIC, &mono0);
    const double mono0_s = double(mono0.tv_sec) + double(mono0.tv_nsec) * 1e-9;
    double last = -1, lastCpu = 0, measuredFrom = -1;
    QTimer tick;
    tick.setTimerType(Qt::PreciseTimer);
    tick.setInterval(1);
    QObject::connect(&tick, &QTimer::timeout, &app, [&] {
        const double now = double(clock.nsecsElapsed()) * 1e-6, cpu = threadCpu_ms();
        if (last >= 0) {
            gaps.push_back(now - last);
            gapCpu.push_back(cpu - lastCpu);
            gapAt_s.push_back((now - measuredFrom) * 1e-3);
        }
        last = now;
        lastCpu = cpu;
        if (now - measuredFrom >= measure_s * 1000)
            QApplication::quit();
    });
    ResizeLog resizes(station.window(), &clock, &measuredFrom);
    station.window()->mapView()->viewport()->installEventFilter(&resizes);
    auto* demo = station.live() ? station.live()->demo() : nullptr;
    if (!demo) {
        std::fprintf(stderr, "station_gui_gap_bench: the station started no demo\n");
        return 1;
    }
    QObject::connect(demo, &parkbot::comms::station::DemoController::running, &app, [&] {
        measuredFrom = double(clock.nsecsElapsed()) * 1e-6;
        resizes.snapshot();
        app.startTiming(&clock);
        tick.start();
    });
    QObject::connect(demo, &parkbot::comms::station::DemoController::failed, &app, [&](const QString& why) {
        std::fprintf(stderr, "station_gui_gap_bench: the demo failed: %s\n", qPrintable(why));
        QApplication::exit(1);
    });
    QTimer::singleShot(120000, &app, [&] {
        if (measuredFrom < 0) {
            std::fprintf(stderr, "station_gui_gap_bench: the demo did not start running within 120 s\n");
            QApplication::exit(1);
        }
    });
    const int code = QApplication::exec();
    if (code != 0)
        return code;

    const double maxGap = gaps.empty() ? 0 : *std::max_element(gaps.begin(), gaps.end());
    const auto worst = std::max_element(gaps.begin(), gaps.end()) - gaps.begin();
    const double maxCpu = gapCpu.empty() ? 0 : *std::max_element(gapCpu.begin(), gapCpu.end());
    const long over16 = std::count_if(gaps.begin(), gaps.end(), [](double g) { return g > 16.0; });
    long over16Busy = 0; // gaps over 16 ms in which the GUI thread itself ran over 16 ms of CPU
    for (std::size_t i = 0; i < gaps.size(); ++i)
        over16Busy += gaps[i] > 16.0 && gapCpu[i] > 16.0 ? 1 : 0;
    // The geometry matters: the offscreen platform clamps the window and the map shrinks to its
    // minimum; under xvfb-run at 1920 x 1080 it is as on a desk.
    const QWidget* mapViewport = station.window()->mapView()->viewport();
    std::printf("platform %s, window %d x %d, map viewport %d x %d\n", qPrintable(QGuiApplication::platformName()),
                station.window()->width(), station.window()->height(), mapViewport->width(), mapViewport->height());
    std::printf("%-8s %6s %8s %9s %9s %10s %9s %10s %12s %12s\n", "speed_up", "wall_s", "ticks", "p50_ms", "p99_ms",
                "p99.9_ms", "max_ms", "max_cpu_ms", "gaps>16ms", "busy>16ms");
    std::printf("%-8.0f %6.0f %8zu %9.2f %9.2f %10.2f %9.2f %10.2f %12ld %12ld\n", k, measure_s, gaps.size(),
                quantile(gaps, 0.5), quantile(gaps, 0.99), quantile(gaps, 0.999), maxGap, maxCpu, over16, over16Busy);
    std::printf("largest gap: %.2f ms wall, %.2f ms of it on the GUI thread's CPU\n", maxGap,
                gaps.empty() ? 0.0 : gapCpu[static_cast<std::size_t>(worst)]);
    // Where the station's own long blocks were (to find the work behind them).
    for (std::size_t i = 0; i < gaps.size(); ++i)
        if (gaps[i] > 16.0 && gapCpu[i] > 16.0)
            std::printf("busy gap at %.3f s: %.2f ms wall, %.2f ms CPU\n", gapAt_s[i], gaps[i], gapCpu[i]);
    // What took the time: every delivery over 8 ms of CPU, then its parts over 1 ms (indented by depth).
    for (const SlowEvent& e : app.slow())
        std::printf("%*sslow event at %.3f s (monotonic %.6f s): %.2f ms CPU, depth %d: %s\n", 2 * e.depth, "",
                    (e.at_ms - measuredFrom) * 1e-3, mono0_s + e.at_ms * 1e-3, e.cpu_ms, e.depth, qPrintable(e.what));
    for (const QString& line : resizes.lines())
        std::printf("%s\n", qPrintable(line));
    return 0;
}
