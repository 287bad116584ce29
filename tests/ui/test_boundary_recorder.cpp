// Recording a boundary by driving: the BoundaryRecorder fed seeded synthetic positions of a
// robot driving round a 6 m x 4 m lawn with GNSS noise (a point every 0.2 m of travel, pausing
// while the fix is RTK float and saying so, undo, closing the ring and its errors), and the
// widget's buttons driven with clicks.
#include "parkbot/comms/station/boundary_recorder.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/ui/rtk/boundary_recorder_widget.hpp"

#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include <random>

using namespace parkbot;
using comms::station::BoundaryRecorder;
using gnss::FixClass;

namespace {

const GeoPoint kOrigin{47.3769, 8.5417, 410.0};

/// Positions every 2 cm along the rectangle's perimeter (east, north, west, south), with
/// seeded Gaussian noise of sigma_m, as (local point, geographic point).
std::vector<std::pair<Point2, GeoPoint>> drive(std::uint32_t seed, double sigma_m)
{
    const LocalFrame frame(kOrigin);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma_m);
    const Point2 corners[] = {{0, 0}, {6, 0}, {6, 4}, {0, 4}, {0, 0}};
    std::vector<std::pair<Point2, GeoPoint>> out;
    for (int side = 0; side < 4; ++side) {
        const Point2 a = corners[side], b = corners[side + 1];
        const int steps = static_cast<int>(distance_m(a, b) / 0.02);
        for (int i = 0; i < steps; ++i) {
            const Point2 p = a + (static_cast<double>(i) / steps) * (b - a);
            const Point2 noisy{p.x + noise(rng), p.y + noise(rng)};
            out.emplace_back(p, frame.toGeo2(noisy));
        }
    }
    return out;
}

} // namespace

class TestBoundaryRecorder : public QObject {
    Q_OBJECT
private slots:
    void samplesEveryTwentyCentimetres();
    void floatFixPausesAndSaysWhy();
    void operatorPauseUndoAndClose();
    void closeNeedsThreePointsAndAnArea();
    void gpsRawFixTypes();
    void widgetButtons();
};

void TestBoundaryRecorder::samplesEveryTwentyCentimetres()
{
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        BoundaryRecorder r;
        r.start();
        const auto path = drive(seed, 0.005); // RTK fixed noise: 5 mm
        for (const auto& [truth, geo] : path)
            r.addPosition(geo, FixClass::RtkFixed);
        // 20 m perimeter at 0.2 m: about 100 points (a little fewer with noise and corners).
        QVERIFY2(r.pointCount() >= 90 && r.pointCount() <= 101, qPrintable(QString::number(r.pointCount())));
        const LocalFrame frame(kOrigin);
        const auto& pts = r.points();
        for (std::size_t i = 1; i < pts.size(); ++i) {
            const double d = distance_m(frame.toLocal2(pts[i - 1]), frame.toLocal2(pts[i]));
            QVERIFY2(d >= 0.199 && d < 0.25, qPrintable(QStringLiteral("seed %1 step %2: %3 m").arg(seed).arg(i).arg(d)));
        }
        QVERIFY(std::abs(r.length_m() - 19.8) < 0.5);
        QSignalSpy closed(&r, &BoundaryRecorder::ringClosed);
        QString why;
        QVERIFY2(r.close(&why), qPrintable(why));
        QCOMPARE(closed.size(), 1);
        const auto ring = closed.at(0).at(0).value<QList<GeoPoint>>();
        QCOMPARE(ring.size(), r.pointCount());
        QVERIFY(std::abs(r.length_m() - 20.0) < 0.5); // closed: the last leg back to the start counts
        // Every ring point lies within 3 cm of the driven edge.
        for (const GeoPoint& g : ring) {
            const Point2 p = frame.toLocal2(g);
            const double edge = std::min({std::abs(p.y), std::abs(p.y - 4), std::abs(p.x), std::abs(p.x - 6)});
            QVERIFY(edge < 0.03);
        }
    }
}

void TestBoundaryRecorder::floatFixPausesAndSaysWhy()
{
    BoundaryRecorder r;
    r.start();
    const auto path = drive(7, 0.005);
    const LocalFrame frame(kOrigin);
    int keptWhileFloat = 0;
    QString statusWhileFloat;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const auto& [truth, geo] = path[i];
        // The fix drops to float along the second side (x = 6, y from 1 to 3 m), as under a tree.
        const bool underTree = truth.x > 5.99 && truth.y > 1.0 && truth.y < 3.0;
        const int before = r.pointCount();
        r.addPosition(geo, underTree ? FixClass::RtkFloat : FixClass::RtkFixed);
        if (underTree) {
            keptWhileFloat += r.pointCount() - before;
            statusWhileFloat = r.status();
            QVERIFY(r.waitingForFix());
        }
    }
    QCOMPARE(keptWhileFloat, 0);
    QVERIFY2(statusWhileFloat.contains(QStringLiteral("rtk-float")) && statusWhileFloat.contains(QStringLiteral("rtk-fixed")),
             qPrintable(statusWhileFloat));
    QVERIFY(!r.waitingForFix());
    QVERIFY(r.status().startsWith(QStringLiteral("Recording")));
    // No point was taken on the float stretch; one 2 m gap bridges it.
    int gaps = 0;
    for (std::size_t i = 1; i < r.points().size(); ++i) {
        const double d = distance_m(frame.toLocal2(r.points()[i - 1]), frame.toLocal2(r.points()[i]));
        if (d > 0.3) {
            ++gaps;
            QVERIFY2(d > 1.9 && d < 2.4, qPrintable(QString::number(d)));
        }
        const Point2 p = frame.toLocal2(r.points()[i]);
        QVERIFY(!(p.x > 5.9 && p.y > 1.05 && p.y < 2.95));
    }
    QCOMPARE(gaps, 1);
    // Single / DGPS / none pause too.
    for (FixClass f : {FixClass::None, FixClass::Single, FixClass::Dgps}) {
        const int n = r.pointCount();
        r.addPosition(frame.toGeo2({3, -1}), f);
        QCOMPARE(r.pointCount(), n);
        QVERIFY(r.waitingForFix());
    }
}

void TestBoundaryRecorder::operatorPauseUndoAndClose()
{
    BoundaryRecorder r;
    const LocalFrame frame(kOrigin);
    r.addPosition(frame.toGeo2({0, 0}), FixClass::RtkFixed); // not recording yet: ignored
    QCOMPARE(r.pointCount(), 0);
    r.start();
    for (int i = 0; i <= 20; ++i)
        r.addPosition(frame.toGeo2({0.2 * i, 0}), FixClass::RtkFixed);
    QCOMPARE(r.pointCount(), 21);
    r.pause();
    QVERIFY(r.status().startsWith(QStringLiteral("Paused by the operator")));
    for (int i = 0; i <= 10; ++i)
        r.addPosition(frame.toGeo2({4, 0.2 * i}), FixClass::RtkFixed);
    QCOMPARE(r.pointCount(), 21);
    r.resume();
    r.addPosition(frame.toGeo2({4, 2}), FixClass::RtkFixed);
    QCOMPARE(r.pointCount(), 22);
    QCOMPARE(r.undo(5), 5);
    QCOMPARE(r.pointCount(), 17);
    QCOMPARE(r.undo(100), 17);
    QCOMPARE(r.pointCount(), 0);
    QCOMPARE(r.undo(1), 0);
    // After an undo, sampling goes on from the new last point.
    r.addPosition(frame.toGeo2({0, 0}), FixClass::RtkFixed);
    r.addPosition(frame.toGeo2({0.1, 0}), FixClass::RtkFixed);
    QCOMPARE(r.pointCount(), 1);
    r.addPosition(frame.toGeo2({1, 0}), FixClass::RtkFixed);
    r.addPosition(frame.toGeo2({1, 1}), FixClass::RtkFixed);
    QVERIFY(r.close());
    QCOMPARE(r.state(), BoundaryRecorder::State::Closed);
    QVERIFY(std::abs(r.length_m() - (1 + 1 + std::sqrt(2.0))) < 1e-6);
    QCOMPARE(r.undo(1), 0); // a closed ring is done
}

void TestBoundaryRecorder::closeNeedsThreePointsAndAnArea()
{
    BoundaryRecorder r;
    QString why;
    QVERIFY(!r.close(&why));
    QVERIFY2(why.contains(QStringLiteral("Start")), qPrintable(why));
    r.start();
    const LocalFrame frame(kOrigin);
    r.addPosition(frame.toGeo2({0, 0}), FixClass::RtkFixed);
    r.addPosition(frame.toGeo2({1, 0}), FixClass::RtkFixed);
    QSignalSpy closed(&r, &BoundaryRecorder::ringClosed);
    QVERIFY(!r.close(&why));
    QVERIFY2(why.contains(QStringLiteral("at least 3 points")) && why.contains(QStringLiteral("2 recorded")), qPrintable(why));
    r.addPosition(frame.toGeo2({2, 0}), FixClass::RtkFixed); // still on a line
    QVERIFY(!r.close(&why));
    QVERIFY2(why.contains(QStringLiteral("on a line")), qPrintable(why));
    QCOMPARE(closed.size(), 0);
    QCOMPARE(r.state(), BoundaryRecorder::State::Recording);
    r.addPosition(frame.toGeo2({2, 2}), FixClass::RtkFixed);
    QVERIFY(r.close(&why));
    QCOMPARE(closed.size(), 1);
}

void TestBoundaryRecorder::gpsRawFixTypes()
{
    using comms::station::fixClassFromGpsFixType;
    QCOMPARE(fixClassFromGpsFixType(6), FixClass::RtkFixed);
    QCOMPARE(fixClassFromGpsFixType(5), FixClass::RtkFloat);
    QCOMPARE(fixClassFromGpsFixType(4), FixClass::Dgps);
    QCOMPARE(fixClassFromGpsFixType(3), FixClass::Single);
    QCOMPARE(fixClassFromGpsFixType(0), FixClass::None);
    BoundaryRecorder r;
    r.start();
    comms::mavlink::msg::GpsRawInt raw;
    raw.lat = 473769000;
    raw.lon = 85417000;
    raw.fix_type = 6;
    r.addGpsRaw(raw);
    QCOMPARE(r.pointCount(), 1);
    QCOMPARE(r.points().front().lat_deg, 47.3769);
    raw.lat += 30; // 0.33 m north
    raw.fix_type = 5;
    r.addGpsRaw(raw);
    QCOMPARE(r.pointCount(), 1);
    raw.fix_type = 6;
    r.addGpsRaw(raw);
    QCOMPARE(r.pointCount(), 2);
}

void TestBoundaryRecorder::widgetButtons()
{
    BoundaryRecorder r;
    ui::rtk::BoundaryRecorderWidget w(r);
    w.show();
    auto* start = w.findChild<QPushButton*>(QStringLiteral("recordStart"));
    auto* pause = w.findChild<QPushButton*>(QStringLiteral("recordPause"));
    auto* undo = w.findChild<QPushButton*>(QStringLiteral("recordUndo"));
    auto* close = w.findChild<QPushButton*>(QStringLiteral("recordClose"));
    QVERIFY(start && pause && undo && close);
    QVERIFY(!pause->isEnabled() && !close->isEnabled());
    QTest::mouseClick(start, Qt::LeftButton);
    QCOMPARE(r.state(), BoundaryRecorder::State::Recording);
    const LocalFrame frame(kOrigin);
    r.addPosition(frame.toGeo2({0, 0}), FixClass::RtkFloat);
    QVERIFY2(w.statusText().contains(QStringLiteral("rtk-float")), qPrintable(w.statusText()));
    for (int i = 0; i < 10; ++i)
        r.addPosition(frame.toGeo2({0.2 * i, 0}), FixClass::RtkFixed);
    QCOMPARE(w.tallyText(), QStringLiteral("Points: 10   Length: 1.8 m"));
    QTest::mouseClick(close, Qt::LeftButton); // on a line: refused, said
    QVERIFY2(w.errorText().contains(QStringLiteral("on a line")), qPrintable(w.errorText()));
    if (const QString dir = qEnvironmentVariable("PARKBOT_UI_SNAPSHOT_DIR"); !dir.isEmpty())
        w.grab().save(dir + QStringLiteral("/boundary-recorder-error.png"));
    QTest::mouseClick(pause, Qt::LeftButton);
    QVERIFY(w.errorText().isEmpty()); // stale once anything changed
    QCOMPARE(r.state(), BoundaryRecorder::State::Paused);
    QCOMPARE(pause->text(), QStringLiteral("&Resume"));
    QTest::mouseClick(undo, Qt::LeftButton);
    QCOMPARE(r.pointCount(), 5);
    QTest::mouseClick(pause, Qt::LeftButton);
    QCOMPARE(r.state(), BoundaryRecorder::State::Recording);
    r.addPosition(frame.toGeo2({0.8, 1}), FixClass::RtkFixed);
    if (const QString dir = qEnvironmentVariable("PARKBOT_UI_SNAPSHOT_DIR"); !dir.isEmpty())
        w.grab().save(dir + QStringLiteral("/boundary-recorder.png"));
    QSignalSpy closed(&r, &BoundaryRecorder::ringClosed);
    QTest::mouseClick(close, Qt::LeftButton);
    QCOMPARE(closed.size(), 1);
    QVERIFY(w.errorText().isEmpty());
    QVERIFY(w.statusText().startsWith(QStringLiteral("Ring closed")));
    // Keyboard: the buttons have mnemonics and take focus.
    QVERIFY(start->focusPolicy() & Qt::TabFocus);
}

QTEST_MAIN(TestBoundaryRecorder)
#include "test_boundary_recorder.moc"
