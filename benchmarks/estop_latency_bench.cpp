// E-stop latency, click to zero wheel command, against the real `parkbot-onboard --sim` process:
// the station's e-stop (RunController::estop, the command panel's button and F1 call it) leaves
// the station at t_click; the robot's simulation truth reports the moment its drive command went
// to zero (PARKBOT_SIM_TRUTH live samples with --truth-rate, monotonic_usec). Both processes run
// on this machine and read the same CLOCK_MONOTONIC (std::chrono::steady_clock on Linux), so the
// robot's timestamp is already in the station's time: latency = monotonic_usec - t_click, with no
// offset to estimate (on two machines this would need a TIMESYNC exchange).
//
// Each cycle: wait until the robot drives (running, wheel command non-zero), e-stop, wait for the
// truth's zero, clear the e-stop, arm, start. --loss P puts the seeded lossy UDP relay
// (tests/tools/udp_relay) between robot and station, P each way.
//
// --gui-gap S instead streams a run at the default rates for S seconds with the status panel,
// readiness bar and command panel updating, and a 5 ms timer on the GUI thread: prints the largest
// gap between its ticks (the longest the GUI thread was blocked, plus the 5 ms).
//
//   estop_latency_bench [--estops N] [--loss P] [--seed S] [--speed-up K] [--gui-gap S]
#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/station/live_station.hpp"
#include "parkbot/comms/station/onboard_process.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/mission/mission_state_machine.hpp"
#include "parkbot/ui/live/command_panel.hpp"
#include "parkbot/ui/live/readiness_bar.hpp"
#include "parkbot/ui/live/status_panel.hpp"
#include "udp_relay.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

using namespace parkbot;
using namespace parkbot::comms::station;
using MS = parkbot::mission::MissionState;

namespace {

qint64 nowMonotonic_us()
{
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Runs the event loop (sleeping between events, as the GUI does) until pred() or timeout_ms;
/// pred() is checked every 2 ms. Returns pred().
bool waitFor(const std::function<bool()>& pred, int timeout_ms)
{
    if (pred())
        return true;
    QEventLoop loop;
    QTimer poll, limit;
    poll.setTimerType(Qt::PreciseTimer);
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (pred())
            loop.quit();
    });
    QObject::connect(&limit, &QTimer::timeout, &loop, &QEventLoop::quit);
    poll.start(2);
    limit.setSingleShot(true);
    limit.start(timeout_ms);
    loop.exec();
    return pred();
}

/// CPU time this thread has used, ms (CLOCK_THREAD_CPUTIME_ID).
double threadCpu_ms()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * double(v.size())) - 1));
    return v[i];
}

QString loadAverage()
{
    QFile f(QStringLiteral("/proc/loadavg"));
    return f.open(QIODevice::ReadOnly) ? QString::fromLatin1(f.readAll()).section(QLatin1Char(' '), 0, 2) : QStringLiteral("?");
}

struct Truth {
    double speed = 0, yawRate = 0;
    int state = -1;
    qint64 mono = 0;
};

} // namespace

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addHelpOption();
    const QCommandLineOption estopsOpt(QStringLiteral("estops"), QStringLiteral("E-stops to measure (100)."), QStringLiteral("N"), QStringLiteral("100"));
    const QCommandLineOption lossOpt(QStringLiteral("loss"), QStringLiteral("Datagram loss each way through the relay, 0..1 (0: no relay)."), QStringLiteral("P"), QStringLiteral("0"));
    const QCommandLineOption seedOpt(QStringLiteral("seed"), QStringLiteral("Relay seed."), QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption speedOpt(QStringLiteral("speed-up"), QStringLiteral("Simulation speed-up (1: real time)."), QStringLiteral("K"), QStringLiteral("1"));
    const QCommandLineOption guiOpt(QStringLiteral("gui-gap"), QStringLiteral("Measure the GUI thread's largest gap for S seconds instead."), QStringLiteral("S"));
    parser.addOptions({estopsOpt, lossOpt, seedOpt, speedOpt, guiOpt});
    parser.process(app);
    const int estops = parser.value(estopsOpt).toInt();
    const double loss = parser.value(lossOpt).toDouble();
    const bool guiMode = parser.isSet(guiOpt);

    const QString fieldPath = QDir(QStringLiteral(PARKBOT_SHARED_DATA_DIR)).filePath(QStringLiteral("fields/paper-trial-field.geojson"));
    const auto loaded = loadFieldFile(fieldPath.toStdString());
    if (!loaded.ok()) {
        std::fprintf(stderr, "estop_latency_bench: cannot load %s\n", qPrintable(fieldPath));
        return 1;
    }
    LiveStation station;
    station.setField(loaded.fields.front(), autonomy::defaultMissionPlanner());
    const quint16 stationPort = comms::link::UdpTransport::freeLoopbackPort();
    station.connection().connectTo(QStringLiteral("udp://:%1").arg(stationPort));
    std::unique_ptr<test::RelayThread> relay;
    quint16 robotTarget = stationPort;
    if (loss > 0) {
        test::Impairments imp;
        imp.loss = loss;
        relay = std::make_unique<test::RelayThread>(0, QHostAddress::LocalHost, stationPort, imp, imp,
                                                    parser.value(seedOpt).toULongLong());
        if (!relay->started()) {
            std::fprintf(stderr, "estop_latency_bench: the relay could not bind\n");
            return 1;
        }
        robotTarget = relay->relay().port();
    }

    // Widgets as the main window has them (for the GUI-gap measurement; cheap otherwise).
    QWidget window;
    auto* column = new QVBoxLayout(&window);
    auto* bar = new ui::live::ReadinessBar;
    auto* status = new ui::live::StatusPanel;
    auto* commands = new ui::live::CommandPanel;
    column->addWidget(bar);
    column->addWidget(status);
    column->addWidget(commands);
    commands->attach(&station.run());
    QObject::connect(&station.readiness(), &Readiness::changed, bar, &ui::live::ReadinessBar::setReadiness);
    status->setStationDigest(station.run().stationDigest());
    Truth truth;
    if (station.monitor()) {
        QObject::connect(station.monitor(), &RobotMonitor::snapshotChanged, status, &ui::live::StatusPanel::setSnapshot);
        QObject::connect(station.monitor(), &RobotMonitor::simTruth, [&truth](double, double, double v, double w, int state, qint64 mono, bool live) {
            if (live && mono >= truth.mono)
                truth = {v, w, state, mono};
        });
    }
    window.resize(600, 1000);
    window.show();

    OnboardSimOptions sim;
    sim.fieldPath = fieldPath;
    sim.speedUp = parser.value(speedOpt).toDouble();
    sim.exitWhenDone = false;
    sim.trash = guiMode ? 10 : 0; // the e-stop cycles need no pickups in the way
    sim.executable = QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("parkbot-onboard"));
    sim.extraArguments << QStringLiteral("--truth-rate") << QStringLiteral("10") << QStringLiteral("--max-sim-time")
                       << QStringLiteral("100000");
    OnboardProcess robot(sim);
    robot.start(robotTarget);

    QString lastFail;
    QObject::connect(&station.run(), &RunController::commandChanged,
                     [&lastFail](const QString& key, int state, int, double, const QString& detail) {
                         if (state == int(RunController::CommandState::Failed))
                             lastFail = key + QStringLiteral(": ") + detail;
                     });
    const auto stateIs = [&](MS s) { return [&truth, s] { return truth.state == int(s); }; };
    if (!waitFor([&] { return station.connection().activeVehicle() != nullptr; }, 15000)) {
        std::fprintf(stderr, "estop_latency_bench: no robot heartbeat\n");
        return 1;
    }
    station.run().upload();
    if (!waitFor([&] { return station.run().fieldUploaded(); }, 60000)) {
        std::fprintf(stderr, "estop_latency_bench: upload failed: %s\n", qPrintable(lastFail));
        return 1;
    }
    const auto armAndStart = [&]() -> bool {
        for (int tries = 0; tries < 5; ++tries) {
            if (truth.state == int(MS::Idle))
                station.run().arm();
            if (!waitFor(stateIs(MS::Armed), 3000))
                continue;
            station.run().start();
            if (waitFor([&] { return truth.state == int(MS::Running) && (truth.speed != 0.0 || truth.yawRate != 0.0); }, 30000))
                return true;
            if (truth.state == int(MS::Running))
                return false; // running, but its wheels stay still
        }
        return false;
    };
    if (!waitFor([&] { return truth.state == int(MS::Idle); }, 10000) || !armAndStart()) {
        std::fprintf(stderr, "estop_latency_bench: the robot did not start: %s (state %d)\n", qPrintable(lastFail), truth.state);
        return 1;
    }

    if (guiMode) {
        const double seconds = parser.value(guiOpt).toDouble();
        QTimer tick;
        tick.setTimerType(Qt::PreciseTimer);
        tick.setInterval(5);
        QElapsedTimer since;
        double maxGap_ms = 0, maxCpu_ms = 0;
        std::vector<double> gaps, cpus;
        qint64 last = -1;
        double lastCpu = 0;
        QObject::connect(&tick, &QTimer::timeout, [&] {
            const qint64 now = since.nsecsElapsed();
            const double cpu = threadCpu_ms();
            if (last >= 0) {
                const double gap = double(now - last) * 1e-6;
                gaps.push_back(gap);
                cpus.push_back(cpu - lastCpu);
                maxGap_ms = std::max(maxGap_ms, gap);
                maxCpu_ms = std::max(maxCpu_ms, cpu - lastCpu);
            }
            last = now;
            lastCpu = cpu;
        });
        int snapshots = 0;
        QObject::connect(station.monitor(), &RobotMonitor::snapshotChanged, [&snapshots] { ++snapshots; });
        std::uint64_t framesBefore = station.connection().link()->statistics().framesIn;
        since.start();
        tick.start();
        waitFor([] { return false; }, int(seconds * 1000));
        tick.stop();
        const auto stats = station.connection().link()->statistics();
        std::printf("GUI thread, %.0f s of a run at the default stream rates (speed-up %.0f), status panel + readiness bar + "
                    "command panel updating:\n",
                    seconds, sim.speedUp);
        std::printf("  frames in %llu (%.0f/s), %.0f B/s in, %d snapshots shown\n",
                    static_cast<unsigned long long>(stats.framesIn - framesBefore), double(stats.framesIn - framesBefore) / seconds,
                    stats.in_Bps, snapshots);
        std::printf("  5 ms timer: %zu ticks, wall gap p50 %.2f ms, p99 %.2f ms, max %.2f ms\n", gaps.size(), percentile(gaps, 0.5),
                    percentile(gaps, 0.99), maxGap_ms);
        std::printf("  GUI thread's own CPU time between ticks (the work that blocks it): p50 %.2f ms, p99 %.2f ms, max %.2f ms "
                    "(goal <= 16 ms)\n",
                    percentile(cpus, 0.5), percentile(cpus, 0.99), maxCpu_ms);
        std::printf("  (a wall gap far above the CPU time is the thread waiting for a core: load average %s)\n",
                    qPrintable(loadAverage()));
        robot.stop(1000);
        return maxCpu_ms <= 16.0 ? 0 : 3;
    }

    std::vector<double> latencies_ms;
    int misses = 0;
    for (int i = 0; i < estops; ++i) {
        const qint64 click = nowMonotonic_us();
        station.run().estop();
        const bool zero = waitFor([&] { return truth.state == int(MS::EStopped) && truth.speed == 0.0 && truth.yawRate == 0.0 && truth.mono >= click; }, 5000);
        if (!zero) {
            ++misses;
            std::fprintf(stderr, "e-stop %d: no zero wheel command within 5 s (%s)\n", i, qPrintable(lastFail));
        } else {
            latencies_ms.push_back(double(truth.mono - click) / 1000.0);
        }
        station.run().resetEStop();
        if (!waitFor(stateIs(MS::Idle), 5000) || !armAndStart()) {
            std::fprintf(stderr, "e-stop %d: the robot did not run again: %s (state %d); stopping after %zu e-stops\n", i,
                         qPrintable(lastFail), truth.state, latencies_ms.size());
            break;
        }
        waitFor([] { return false; }, 200); // driving again for a moment
    }
    std::printf("e-stop latency, click to zero wheel command (simulation truth, CLOCK_MONOTONIC), %zu of %d e-stops, %s, speed-up %.0f:\n",
                latencies_ms.size(), estops, loss > 0 ? qPrintable(QStringLiteral("relay with %1 % loss each way (seed %2)").arg(loss * 100).arg(parser.value(seedOpt)))
                                 : "clean loopback link",
                sim.speedUp);
    std::printf("  p50 %.1f ms, p90 %.1f ms, p99 %.1f ms, max %.1f ms, missed %d\n", percentile(latencies_ms, 0.5),
                percentile(latencies_ms, 0.9), percentile(latencies_ms, 0.99), percentile(latencies_ms, 1.0), misses);
    if (relay)
        std::printf("  relay: to station %llu in, %llu dropped; to robot %llu in, %llu dropped\n",
                    static_cast<unsigned long long>(relay->relay().toServerCounts().in.load()),
                    static_cast<unsigned long long>(relay->relay().toServerCounts().dropped.load()),
                    static_cast<unsigned long long>(relay->relay().toClientCounts().in.load()),
                    static_cast<unsigned long long>(relay->relay().toClientCounts().dropped.load()));
    robot.stop(1000);
    return misses == 0 && int(latencies_ms.size()) == estops ? 0 : 3;
}
