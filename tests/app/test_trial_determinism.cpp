// Same seed, same trial (docs/simulation.md "Time"): the simulated robot's timeline depends only
// on the seed and on what the station sends, never on the speed-up, the machine's load or how
// long the robot waited before the start. Both checks run the real programs: `parkbot trial`
// (station and parkbot-onboard --sim child over loopback UDP) at two speed-ups, and the real
// parkbot-onboard against a station of the comms classes that waits differently before it
// arms and starts. The figures must agree to the last bit.
#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/vehicle/vehicle_directory.hpp"
#include "parkbot/comms/vehicle/vehicle_session.hpp"
#include "process_run.hpp"
#include "test_data.hpp"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <optional>

using namespace parkbot;
using namespace parkbot::comms;
namespace msg = parkbot::comms::mavlink::msg;

namespace {

/// A 3 m x 2.5 m lawn (7.5 m^2) at the paper field's place: a whole trial in a few hundred robot
/// seconds, so four of them fit the test's time.
QString writeSmallLawn(const QTemporaryDir& dir)
{
    const QString path = dir.filePath(QStringLiteral("determinism-lawn.geojson"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(R"({"type":"FeatureCollection","properties":{"name":"determinism-lawn"},
 "features":[{"type":"Feature","properties":{"role":"boundary","name":"lawn"},
  "geometry":{"type":"Polygon","coordinates":[[[-122.0363,37.3688],[-122.036266,37.3688],
   [-122.036266,37.3688225],[-122.0363,37.3688225],[-122.0363,37.3688]]]}}]})");
    return path;
}

QJsonObject lastJsonLine(const QByteArray& out)
{
    const QList<QByteArray> lines = out.trimmed().split('\n');
    return QJsonDocument::fromJson(lines.isEmpty() ? QByteArray() : lines.last()).object();
}

/// One simulated mission run by a station that waits waitBeforeArm_ms after the robot appears and
/// waitBeforeStart_ms between arm and start (the robot lives in real time meanwhile); returns
/// the robot's end-of-trial truth, or nothing with *why set.
std::optional<msg::ParkbotSimTruth> missionAfterWaiting(const QString& field, int waitBeforeArm_ms, int waitBeforeStart_ms,
                                                        const QString& speedUp, QString* why)
{
    const quint16 port = link::UdpTransport::freeLoopbackPort();
    link::MavlinkLink station(QStringLiteral("udp://:%1").arg(port), vehicle::kStationSysid, vehicle::kStationCompid);
    vehicle::VehicleDirectory directory(station);
    std::optional<msg::ParkbotSimTruth> truth;
    QObject::connect(&directory, &vehicle::VehicleDirectory::vehicleAppeared, [&truth](vehicle::VehicleSession* v) {
        QObject::connect(v, &vehicle::VehicleSession::frameFromVehicle, [&truth](const mavlink::Frame& f) {
            if (auto t = mavlink::decode<msg::ParkbotSimTruth>(f); t && t->live == 0)
                truth = t;
        });
    });
    station.start();
    directory.start();
    QProcess robot;
    robot.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    robot.start(test::binary(QStringLiteral("parkbot-onboard")),
                {QStringLiteral("--sim"), QStringLiteral("--field"), field, QStringLiteral("--trash"), QStringLiteral("3"),
                 QStringLiteral("--distractors"), QStringLiteral("1"), QStringLiteral("--seed"), QStringLiteral("11"),
                 QStringLiteral("--speed-up"), speedUp, QStringLiteral("--exit-when-done"), QStringLiteral("--link"),
                 QStringLiteral("udp://127.0.0.1:%1").arg(port)});
    if (!robot.waitForStarted(5000)) {
        *why = QStringLiteral("parkbot-onboard did not start");
        return std::nullopt;
    }
    QSignalSpy finished(&robot, &QProcess::finished);
    const auto stop = [&robot](QString* reason, const QString& text) {
        *reason = text;
        robot.kill();
        robot.waitForFinished(3000);
        return std::nullopt;
    };
    if (!QTest::qWaitFor([&] { return directory.vehicle(vehicle::kRobotSysid) != nullptr; }, 10000))
        return stop(why, QStringLiteral("no heartbeat from parkbot-onboard"));
    vehicle::VehicleSession* v = directory.vehicle(vehicle::kRobotSysid);
    QTest::qWait(waitBeforeArm_ms);
    std::optional<vehicle::CommandOutcome> armed, started;
    v->arm(true, [&](const vehicle::CommandOutcome& o) { armed = o; });
    if (!QTest::qWaitFor([&] { return armed.has_value(); }, 5000) || !armed->success())
        return stop(why, QStringLiteral("arm: ") + (armed ? armed->describe() : QStringLiteral("no answer")));
    QTest::qWait(waitBeforeStart_ms);
    v->startMission([&](const vehicle::CommandOutcome& o) { started = o; });
    if (!QTest::qWaitFor([&] { return started.has_value(); }, 5000) || !started->success())
        return stop(why, QStringLiteral("start: ") + (started ? started->describe() : QStringLiteral("no answer")));
    if (!finished.wait(90000))
        return stop(why, QStringLiteral("the mission did not finish in 90 s"));
    QTest::qWait(100);
    if (!truth)
        *why = QStringLiteral("no end-of-trial truth from the robot");
    return truth;
}

} // namespace

class TestTrialDeterminism : public QObject {
    Q_OBJECT
private slots:
    void sameSeedSameTrialAtTwoSpeedUps();
    void theWaitBeforeTheStartDoesNotReachTheMission();
};

void TestTrialDeterminism::sameSeedSameTrialAtTwoSpeedUps()
{
    QTemporaryDir dir;
    const QString field = writeSmallLawn(dir);
    QVERIFY(!field.isEmpty());
    QJsonObject runs[2];
    const char* speedUps[2] = {"20", "40"};
    for (int i = 0; i < 2; ++i) {
        const auto r = test::runParkbot({QStringLiteral("trial"), field, QStringLiteral("--trash"), QStringLiteral("3"),
                                         QStringLiteral("--distractors"), QStringLiteral("1"), QStringLiteral("--seed"),
                                         QStringLiteral("5"), QStringLiteral("--speed-up"), QLatin1String(speedUps[i]),
                                         QStringLiteral("--db"), dir.filePath(QStringLiteral("records.db")),
                                         QStringLiteral("--json")},
                                        120000);
        QVERIFY2(r.finished && r.exitCode == 0, r.err.right(3000).constData());
        runs[i] = lastJsonLine(r.out);
        QVERIFY(runs[i].value(QLatin1String("ok")).toBool());
        QVERIFY(runs[i].value(QLatin1String("has_truth")).toBool());
        qInfo("--speed-up %s: %s", speedUps[i],
              QJsonDocument(runs[i]).toJson(QJsonDocument::Compact).left(700).constData());
    }
    QVERIFY(runs[0].value(QLatin1String("duration_s")).toDouble() > 100); // a real mission ran
    QCOMPARE(runs[0].value(QLatin1String("items")).toInt(), 3);
    // The robot's figures (its truth report), compared exactly: what the station counted of the
    // telemetry stream (frame verdicts, reported cross-track) depends on the link, not the robot.
    for (const char* key : {"navigation", "detection", "pickup", "total", "duration_s", "position_rms_m", "crosstrack_rms_m",
                            "crosstrack_max_m", "items", "driven_over", "detected", "picked_of_detected", "picked",
                            "removed_outside_chain", "false_detections", "distractors_picked"})
        QVERIFY2(runs[0].value(QLatin1String(key)) == runs[1].value(QLatin1String(key)),
                 qPrintable(QStringLiteral("%1: %2 at --speed-up 20, %3 at --speed-up 40")
                                .arg(QLatin1String(key))
                                .arg(runs[0].value(QLatin1String(key)).toDouble(), 0, 'g', 17)
                                .arg(runs[1].value(QLatin1String(key)).toDouble(), 0, 'g', 17)));
}

void TestTrialDeterminism::theWaitBeforeTheStartDoesNotReachTheMission()
{
    // Before the start the simulated robot lives in real time (the station sees its fix settle);
    // 0.2 s or 2.5 s of that, 0 s or 1 s armed: the mission afterwards is the same. At speed-up 0
    // and 40: the speed-up only paces the steps. The quick start usually overtakes the station's
    // first heartbeat (PARKBOT_ONBOARD_DEBUG=1 says so), the clock waiting for it is checked too.
    QTemporaryDir dir;
    const QString field = writeSmallLawn(dir);
    QString why;
    const auto a = missionAfterWaiting(field, 200, 0, QStringLiteral("40"), &why);
    QVERIFY2(a.has_value(), qPrintable(why));
    const auto b = missionAfterWaiting(field, 2500, 1000, QStringLiteral("0"), &why);
    QVERIFY2(b.has_value(), qPrintable(why));
    qInfo("truth: %d items, %d driven over, %d detected, %d picked of detected, %.3f s robot time, mission %.3f s, "
          "position RMS %.6f m, cross-track RMS %.6f m, end (%.6f, %.6f) m",
          a->items_total, a->items_driven_over, a->items_detected, a->items_picked_of_detected, a->time_usec * 1e-6,
          double(a->mission_s), double(a->position_rms_m), double(a->crosstrack_rms_m), double(a->x_m), double(a->y_m));
    QCOMPARE(int(a->mission_done), 1);
    QVERIFY(a->mission_s > 100);
    // Exactly, not QCOMPARE's fuzzy float comparison: the same bits or a different timeline.
#define SAME_AFTER_BOTH_WAITS(field)                                                                                  \
    QVERIFY2(b->field == a->field, qPrintable(QStringLiteral(#field ": %1 after the short wait, %2 after the long one") \
                                                  .arg(double(a->field), 0, 'g', 17)                                    \
                                                  .arg(double(b->field), 0, 'g', 17)))
    SAME_AFTER_BOTH_WAITS(mission_done);
    SAME_AFTER_BOTH_WAITS(time_usec); // robot time at the end: the mission starts at the same robot time
    SAME_AFTER_BOTH_WAITS(mission_s);
    SAME_AFTER_BOTH_WAITS(items_total);
    SAME_AFTER_BOTH_WAITS(items_driven_over);
    SAME_AFTER_BOTH_WAITS(items_detected);
    SAME_AFTER_BOTH_WAITS(items_picked_of_detected);
    SAME_AFTER_BOTH_WAITS(items_collected);
    SAME_AFTER_BOTH_WAITS(false_detections);
    SAME_AFTER_BOTH_WAITS(distractors_picked);
    SAME_AFTER_BOTH_WAITS(position_rms_m);
    SAME_AFTER_BOTH_WAITS(crosstrack_rms_m);
    SAME_AFTER_BOTH_WAITS(crosstrack_max_m);
    SAME_AFTER_BOTH_WAITS(x_m); // where the robot ended
    SAME_AFTER_BOTH_WAITS(y_m);
    SAME_AFTER_BOTH_WAITS(yaw_rad);
#undef SAME_AFTER_BOTH_WAITS
}

QTEST_GUILESS_MAIN(TestTrialDeterminism)
#include "test_trial_determinism.moc"
