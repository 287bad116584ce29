// The robot's dataset capture service (app/onboard/capture_service) on the real RobotEndpoint,
// set by the station's real ParamClient over real UDP: frames of a camera patch standing still
// are kept one in CAP_STILL_S seconds (a robot standing a minute saved 300 near-copies of one
// picture), frames of a moving patch as CAP_EVERY says, and CAP_STILL_S 0 keeps them all.
#include "capture_service.hpp"
#include "link_harness.hpp"

#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/vehicle/param_protocol.hpp"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace parkbot;
using namespace parkbot::comms;

namespace {

struct Setup {
    QTemporaryDir dir;
    test::LinkPair links;
    vehicle::RobotEndpoint endpoint{*links.robot, [] {
                                        mavlink::msg::Heartbeat hb;
                                        hb.type = 10;
                                        return hb;
                                    }()};
    onboard::CaptureService capture{endpoint, dir.path() + QStringLiteral("/capture")};
    vehicle::ParamClient params{*links.station, vehicle::kRobotSysid, vehicle::kRobotCompid};
    QStringList robotTexts;
    Setup()
    {
        links.collectRobotTexts(robotTexts);
        endpoint.start();
    }
    bool set(const char* name, float value, std::uint8_t type)
    {
        bool done = false, ok = false;
        params.set(name, value, type, [&](const vehicle::ParamResult& r) {
            ok = r.ok;
            done = true;
        });
        QElapsedTimer t;
        t.start();
        while (!done && t.elapsed() < 10000)
            QTest::qWait(10);
        return ok;
    }
    /// Frames at 20 frames/s from t0_s for seconds, the patch at east_m + speed * t: how many are kept.
    int framesKept(double t0_s, double seconds, double east_m, double speed_mps)
    {
        int kept = 0;
        for (int k = 0; k < int(std::lround(seconds * 20.0)); ++k) {
            dataset::CaptureRow where;
            where.robotTime_s = t0_s + k * 0.05;
            where.east_m = east_m + speed_mps * k * 0.05;
            where.north_m = 3.0;
            where.heading_deg = 90.0;
            kept += (capture.takesFrame() && capture.worthSaving(where)) ? 1 : 0;
        }
        return kept;
    }
};

} // namespace

class TestCaptureService : public QObject {
    Q_OBJECT
private slots:
    void regressionAStandingRobotKeepsOneFrameInItsStillInterval();
};

void TestCaptureService::regressionAStandingRobotKeepsOneFrameInItsStillInterval()
{
    Setup s;
    QVERIFY(s.dir.isValid());
    QVERIFY(s.links.introduce());
    QVERIFY(s.set("CAP_EVERY", 1, vehicle::kParamInt32));
    QVERIFY(s.set("CAP_LABEL", 1, vehicle::kParamUint8));
    QTRY_VERIFY(s.capture.takesFrame()); // the label has reached it (this frame is not counted below)
    // 10 s standing: the first frame, then one each 2 s (the default CAP_STILL_S).
    QCOMPARE(s.framesKept(100.0, 10.0, 5.0, 0.0), 5);
    QTRY_VERIFY(s.robotTexts.contains(QStringLiteral("capture: standing still, 1 frame in 2 s")));
    // Driving 0.4 m/s: the patch moves 5 cm in three frames, so one in three is kept (a new picture).
    QCOMPARE(s.framesKept(110.0, 3.0, 5.0, 0.4), 20);
    // Turning on the spot is a new picture too.
    int turned = 0;
    for (int k = 0; k < 20; ++k) {
        dataset::CaptureRow where;
        where.robotTime_s = 120.0 + k * 0.05;
        where.east_m = 9.0;
        where.north_m = 3.0;
        where.heading_deg = 90.0 + 3.0 * k;
        turned += (s.capture.takesFrame() && s.capture.worthSaving(where)) ? 1 : 0;
    }
    QCOMPARE(turned, 10); // 6 degrees apart
    // Said once, for the standstill: not for a slow robot's frames between two kept ones (it
    // was, about 7 times a second at 0.4 m/s).
    QTest::qWait(300);
    QCOMPARE(s.robotTexts.count(QStringLiteral("capture: standing still, 1 frame in 2 s")), 1);
    // CAP_STILL_S 0: every frame, standing or not.
    QVERIFY(s.set("CAP_STILL_S", 0, vehicle::kParamReal32));
    QCOMPARE(s.framesKept(130.0, 2.0, 9.0, 0.0), 40);
    // Out of range is refused and the interval stays.
    QVERIFY(!s.set("CAP_STILL_S", 601, vehicle::kParamReal32));
    QCOMPARE(s.framesKept(140.0, 1.0, 9.0, 0.0), 20);
}

QTEST_MAIN(TestCaptureService)
#include "test_capture_service.moc"
