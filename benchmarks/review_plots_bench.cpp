// Review panels benchmark (issue 12): prints, does not judge.
// Writes a 2-hour trial (360 000 poses at 50 Hz on back-and-forth lanes, 72 000 frame
// classifications at 10 Hz, link statistics at 1 Hz, 120 detections with JPEG thumbnails,
// commands) and a second, shorter trial into a temporary records database, then measures on
// fresh read-only connections, as the review window opens a trial:
//  1. ReviewPlotsPanel::showTrial (all reads, thinning, five charts) and the store reads alone;
//  2. the first paint of the plots panel (grab, 1600 x 1000);
//  3. setCursorTime (1000 random times) and a zoom (setVisibleRange);
//  4. DetectionsReviewList / TrialFiguresWidget::showTrial; CompareTrialsWidget::showTrials.
// --show S keeps a window with the four widgets open S seconds (for screenshots).
//   bench_review_plots [--minutes M] [--repeat N] [--show S]
#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/ui/review/compare_trials_widget.hpp"
#include "parkbot/ui/review/detections_review_list.hpp"
#include "parkbot/ui/review/review_plots_panel.hpp"
#include "parkbot/ui/review/trial_figures_widget.hpp"

#include <QApplication>
#include <QBuffer>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QImage>
#include <QPainter>
#include <QSplitter>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QXYSeries>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace parkbot::records;
using namespace parkbot::ui::review;

namespace {

constexpr std::int64_t kT0 = 1'765'000'000'000'000;

std::vector<std::uint8_t> thumbnail(int k)
{
    QImage img(160, 120, QImage::Format_RGB32);
    img.fill(QColor(0x4c, 0x8a, 0x3a));
    QPainter p(&img);
    p.setBrush(k % 2 ? QColor(0xd0, 0xd0, 0xe8) : QColor(0xc0, 0x30, 0x30));
    p.setPen(QPen(Qt::black, 2));
    p.drawRoundedRect(QRectF(50 + k % 20, 35, 50, 28), 6, 6);
    p.end();
    QByteArray bytes;
    QBuffer b(&bytes);
    b.open(QIODevice::WriteOnly);
    img.save(&b, "JPEG", 85);
    return {bytes.begin(), bytes.end()};
}

/// A trial of `minutes` at the station's rates. lon0 shifts the lanes (a second trial beside).
TrialId writeTrial(SqliteTrialStore& store, double minutes, double lon0, const std::string& robot, bool withTruth)
{
    TrialHeader h;
    h.startedUtc = robot == "sim 1" ? "2026-12-17T09:00:00Z" : "2026-12-17T13:30:00Z";
    h.fieldName = "paper-trial-field";
    h.robotName = robot;
    h.operatorName = "bench";
    h.softwareVersion = "0.1.0";
    h.modelVersion = "colour";
    h.thresholdsJson = R"({"frame_p":0.5,"moving_average":0.9,"window":10})";
    const TrialId id = store.beginTrial(h);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    const long poses = std::lround(minutes * 60.0 * 50.0);
    const double lane_m = 40.0, spacing_m = 0.5, speed = 0.3;
    RowBatch batch;
    batch.trial = id;
    double along = 0;
    double window[10] = {};
    int detections = 0;
    long burstUntil = -1;
    const auto flush = [&] {
        store.append(batch, false);
        batch = RowBatch{};
        batch.trial = id;
    };
    for (long i = 0; i < poses; ++i) {
        const std::int64_t t = kT0 + i * 20'000;
        const double s = along;
        const long lane = static_cast<long>(s / lane_m);
        const double in = std::fmod(s, lane_m);
        const double x = lane * spacing_m;
        const double y = lane % 2 ? lane_m - in : in;
        const bool turning = in < 1.0 || in > lane_m - 1.0;
        const double v = turning ? 0.12 : speed + 0.01 * noise(rng);
        along += v * 0.02;
        PoseRow p;
        p.t_us = t;
        p.lat_deg = 52.52 + y / 111320.0;
        p.lon_deg = lon0 + x / (111320.0 * std::cos(52.52 * std::numbers::pi / 180.0));
        p.speed_mps = v;
        p.heading_deg = lane % 2 ? 180 : 0;
        const double minute = double(i) / 3000.0;
        const int fix = minute < 1 ? 3 : (std::fmod(minute, 30.0) > 20 && std::fmod(minute, 30.0) < 21.5) ? 5 : 6;
        p.fixType = fix;
        p.hAcc_m = fix == 6 ? 0.014 + 0.002 * std::abs(noise(rng)) : fix == 5 ? 0.25 + 0.05 * std::abs(noise(rng)) : 1.8;
        p.crossTrack_m = (fix == 6 ? 0.02 : 0.12) * noise(rng) + (turning ? 0.15 : 0.0);
        batch.poses.push_back(p);
        if (i % 5 == 0) { // 10 Hz frames
            const long f = i / 5;
            if (f % 600 == 300 && detections < 120)
                burstUntil = f + 15;
            const bool burst = f <= burstUntil;
            ClassificationRow c;
            c.t_us = t;
            c.frameIndex = f;
            c.pTrash = std::clamp(burst ? 0.9 + 0.05 * noise(rng) : 0.08 + 0.06 * std::abs(noise(rng)), 0.0, 1.0);
            window[f % 10] = c.pTrash >= 0.5 ? 1 : 0;
            double sum = 0;
            for (double w : window)
                sum += w;
            c.movingAverage = sum / 10.0;
            c.decision = c.pTrash >= 0.5;
            c.lat_deg = p.lat_deg;
            c.lon_deg = p.lon_deg;
            batch.classifications.push_back(c);
            if (burst && f == burstUntil - 5) {
                DetectionRow d;
                d.t_us = t;
                d.detectionId = ++detections;
                d.lat_deg = p.lat_deg;
                d.lon_deg = p.lon_deg;
                d.confidence = c.pTrash;
                d.thumbnailJpeg = thumbnail(detections);
                batch.detections.push_back(d);
                PickupRow pk;
                pk.t_us = t + 4'000'000;
                pk.detectionId = detections;
                pk.outcome = detections % 7 == 0 ? "missed" : "picked";
                pk.duration_s = 4;
                batch.pickups.push_back(pk);
            }
        }
        if (i % 50 == 0) {
            LinkStatsRow l;
            l.t_us = t;
            l.in_Bps = 4000;
            l.out_Bps = 300;
            const long sec = i / 50;
            l.loss = sec % 900 > 600 && sec % 900 < 640 ? 0.15 + 0.05 * std::abs(noise(rng)) : 0.002 * std::abs(noise(rng));
            batch.linkStats.push_back(l);
        }
        if (i % 3000 == 100) {
            CommandRow cmd;
            cmd.t_us = t;
            cmd.command = 183;
            cmd.name = "MAV_CMD 183";
            cmd.source = "operator";
            batch.commands.push_back(cmd);
            CommandResultRow r;
            r.t_us = t + 40'000;
            r.command = 183;
            r.acked = true;
            r.result = 0;
            r.latency_s = 0.03 + 0.02 * std::abs(noise(rng));
            batch.commandResults.push_back(r);
        }
        if (batch.size() >= 20000)
            flush();
    }
    flush();
    TrialEnd end;
    end.endedUtc = "2026-12-17T11:00:00Z";
    end.outcome = "completed";
    end.duration_s = minutes * 60.0;
    if (withTruth) {
        TableIv f;
        f.items = detections + 4;
        f.drivenOver = detections + 2;
        f.detected = detections;
        f.pickedOfDetected = detections - detections / 7;
        f.removedOutsideChain = 1;
        f.navigation = double(f.drivenOver) / f.items;
        f.detection = double(f.detected) / f.drivenOver;
        f.pickup = double(f.pickedOfDetected) / f.detected;
        f.total = double(f.pickedOfDetected) / f.items;
        end.figures = f;
    }
    store.endTrial(id, end);
    return id;
}

double threadCpu_ms()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) / 1e6;
}

/// Wall-clock median and worst, and the calling thread's CPU time (median): on a shared,
/// loaded machine the CPU time is what the work itself costs.
struct Stats {
    double median = 0, worst = 0, cpu = 0;
};
Stats time_ms(int repeat, const std::function<void()>& fn)
{
    std::vector<double> v, c;
    for (int r = 0; r < repeat; ++r) {
        QElapsedTimer t;
        const double c0 = threadCpu_ms();
        t.start();
        fn();
        v.push_back(double(t.nsecsElapsed()) / 1e6);
        c.push_back(threadCpu_ms() - c0);
    }
    std::sort(v.begin(), v.end());
    std::sort(c.begin(), c.end());
    return {v[v.size() / 2], v.back(), c[c.size() / 2]};
}

} // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    double minutes = 120;
    int repeat = 5;
    int showSeconds = 0;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--minutes") && i + 1 < argc)
            minutes = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
            repeat = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--show") && i + 1 < argc)
            showSeconds = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr, "usage: bench_review_plots [--minutes M] [--repeat N] [--show SECONDS]\n");
            return 2;
        }
    }
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("records.db")).toStdString();
    TrialId a = 0, b = 0;
    {
        QElapsedTimer t;
        t.start();
        SqliteTrialStore writer(path);
        a = writeTrial(writer, minutes, 13.40, "sim 1", true);
        b = writeTrial(writer, minutes / 2, 13.4004, "rover 3", false);
        const TrialCounts c = writer.counts(a);
        std::printf("trial A: %lld poses, %lld classifications, %lld detections, %lld link stats (written in %.1f s, with trial B of %.0f min)\n",
                    static_cast<long long>(c.poses), static_cast<long long>(c.classifications), static_cast<long long>(c.detections),
                    static_cast<long long>(c.linkStats), double(t.elapsed()) / 1000.0, minutes / 2);
    }

    ReviewPlotsPanel plots;
    plots.resize(1600, 1000);
    const Stats reads = time_ms(repeat, [&] {
        SqliteTrialStore s(path, SqliteStoreOptions{.readOnly = true});
        const auto span = s.timeSpan(a);
        const auto p = s.poses(a, span->first, span->second);
        const auto c = s.classifications(a, span->first, span->second);
        const auto l = s.linkStats(a, span->first, span->second);
        const auto d = s.detections(a, false);
        const auto cm = s.commands(a);
    });
    std::printf("store reads of the plots (open, poses, classifications, link, detections, commands): median %.0f ms, worst %.0f ms, "
                "CPU %.0f ms\n",
                reads.median, reads.worst, reads.cpu);
    {
        SqliteTrialStore s(path, SqliteStoreOptions{.readOnly = true});
        const auto span = *s.timeSpan(a);
        const Stats p = time_ms(repeat, [&] { (void)s.poses(a, span.first, span.second); });
        const Stats c = time_ms(repeat, [&] { (void)s.classifications(a, span.first, span.second); });
        const Stats t = time_ms(repeat, [&] { (void)s.track(a, span.first, span.second); });
        std::printf("  of which poses() %.0f ms (CPU %.0f), classifications() %.0f ms (CPU %.0f); track() alone %.0f ms (CPU %.0f)\n",
                    p.median, p.cpu, c.median, c.cpu, t.median, t.cpu);
    }
    const Stats open = time_ms(repeat, [&] {
        SqliteTrialStore s(path, SqliteStoreOptions{.readOnly = true});
        plots.showTrial(s, a);
    });
    std::printf("ReviewPlotsPanel::showTrial (2-hour trial, incl. opening the connection): median %.0f ms, worst %.0f ms, CPU %.0f ms; "
                "points drawn: speed %lld of %d, p(trash) %lld of %d\n",
                open.median, open.worst, open.cpu, static_cast<long long>(plots.series(QStringLiteral("speed"))->count()),
                plots.loadedSamples(QStringLiteral("speed")), static_cast<long long>(plots.series(QStringLiteral("pFrame"))->count()),
                plots.loadedSamples(QStringLiteral("pFrame")));
    const Stats paint = time_ms(repeat, [&] {
        plots.setVisibleRange(0, plots.duration_s() - 0.001 * (std::rand() % 100)); // invalidate the charts' caches
        (void)plots.grab();
    });
    std::printf("plots panel re-thin + paint (grab 1600x1000, offscreen): median %.0f ms, worst %.0f ms, CPU %.0f ms\n", paint.median,
                paint.worst, paint.cpu);
    std::mt19937 rng(3);
    std::uniform_int_distribution<qint64> anyT(plots.originUs(), plots.originUs() + static_cast<qint64>(plots.duration_s() * 1e6));
    const Stats cursor = time_ms(1, [&] {
        for (int k = 0; k < 1000; ++k)
            plots.setCursorTime(anyT(rng));
    });
    std::printf("setCursorTime: %.3f ms per call, CPU %.3f ms (1000 random times, readout included, no paint)\n", cursor.median / 1000.0,
                cursor.cpu / 1000.0);
    const Stats zoom = time_ms(repeat, [&] { plots.setVisibleRange(1800, 2400); });
    std::printf("zoom to 10 minutes (setVisibleRange, re-thin all series): median %.1f ms, CPU %.1f ms\n", zoom.median, zoom.cpu);
    plots.showWholeTrial();

    DetectionsReviewList detections;
    const Stats det = time_ms(repeat, [&] {
        SqliteTrialStore s(path, SqliteStoreOptions{.readOnly = true});
        detections.showTrial(s, a);
    });
    std::printf("DetectionsReviewList::showTrial (%d detections with JPEG thumbnails): median %.0f ms, CPU %.0f ms\n", detections.count(),
                det.median, det.cpu);
    TrialFiguresWidget figures;
    const Stats fig = time_ms(repeat, [&] {
        SqliteTrialStore s(path, SqliteStoreOptions{.readOnly = true});
        figures.showTrial(s, a);
    });
    std::printf("TrialFiguresWidget::showTrial: median %.0f ms, CPU %.0f ms\n", fig.median, fig.cpu);
    CompareTrialsWidget compare;
    compare.resize(1400, 700);
    const Stats cmp = time_ms(repeat, [&] {
        SqliteTrialStore s(path, SqliteStoreOptions{.readOnly = true});
        compare.showTrials(s, a, b);
    });
    std::printf("CompareTrialsWidget::showTrials (tracks of %.0f + %.0f min): median %.0f ms, worst %.0f ms, CPU %.0f ms\n", minutes,
                minutes / 2, cmp.median, cmp.worst, cmp.cpu);

    if (showSeconds <= 0)
        return 0;
    SqliteTrialStore writable(path); // the figures' editors write through it, as in the station
    figures.setWritableStore(&writable);
    {
        SqliteTrialStore s(path, SqliteStoreOptions{.readOnly = true});
        figures.showTrial(s, a);
    }
    // A window with all four for screenshots.
    QWidget window;
    window.setWindowTitle(QStringLiteral("Parkbot review panels"));
    auto* split = new QSplitter(Qt::Horizontal, &window);
    auto* tabs = new QTabWidget(split);
    plots.setParent(nullptr);
    split->addWidget(&plots);
    tabs->addTab(&detections, QApplication::translate("bench", "Detections"));
    tabs->addTab(&figures, QApplication::translate("bench", "Figures"));
    tabs->addTab(&compare, QApplication::translate("bench", "Compare"));
    split->addWidget(tabs);
    split->setSizes({900, 700});
    window.resize(1600, 1000);
    auto* l = new QHBoxLayout(&window);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(split);
    const qint64 cursorAt = plots.originUs() + static_cast<qint64>(plots.duration_s() * 0.37e6);
    for (auto* w : std::initializer_list<QObject*>{&plots, &detections, &figures, &compare})
        QMetaObject::invokeMethod(w, "setCursorTime", Q_ARG(qint64, cursorAt));
    const char* tab = std::getenv("REVIEW_TAB");
    if (tab)
        tabs->setCurrentIndex(std::atoi(tab));
    window.show();
    QTimer::singleShot(showSeconds * 1000, &app, &QApplication::quit);
    const int rc = app.exec();
    // The widgets are members of this scope, not children: take them out before the window goes.
    plots.setParent(nullptr);
    detections.setParent(nullptr);
    figures.setParent(nullptr);
    compare.setParent(nullptr);
    return rc;
}
