// The station's trial stages against a robot made of the real robot-side protocol classes
// (RobotEndpoint over real UDP sockets) that misbehaves in one way each: a plan digest that
// differs, a fence it refuses, parameters it does not know. Each trial must stop in the stage
// that failed, with a message that says what the robot did.
#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/station/trial_supervisor.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"
#include "parkbot/comms/vehicle/robot_endpoint.hpp"
#include "parkbot/field/field_io.hpp"
#include "test_data.hpp"

#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <cstring>
#include <memory>

using namespace parkbot;
using namespace parkbot::comms;
using station::TrialSummary;

namespace {

quint16 freePort() { return link::UdpTransport::freeLoopbackPort(); }

mavlink::msg::Heartbeat roverHeartbeat()
{
    mavlink::msg::Heartbeat hb;
    hb.type = 10; // MAV_TYPE_GROUND_ROVER
    hb.mavlink_version = 3;
    return hb;
}

/// A robot side with the real protocol classes; tests bend one behaviour each.
struct FakeRobot {
    explicit FakeRobot(quint16 stationPort, bool knowsPlannerParameters = true)
        : link(QStringLiteral("udp://127.0.0.1:%1").arg(stationPort), vehicle::kRobotSysid, vehicle::kRobotCompid)
        , endpoint(link, roverHeartbeat())
    {
        if (knowsPlannerParameters)
            for (auto& p : vehicle::plannerParameterTable())
                endpoint.params().add(p);
        link.start();
        endpoint.start();
    }
    link::MavlinkLink link;
    vehicle::RobotEndpoint endpoint;
};

struct Station {
    explicit Station(quint16 port, double digestWait_s = 2.0)
        : link(QStringLiteral("udp://:%1").arg(port), vehicle::kStationSysid, vehicle::kStationCompid)
    {
        const auto loaded = loadFieldFile(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")).toStdString());
        station::TrialRequest request{loaded.fields.front(), {}};
        request.digestWait_s = digestWait_s;
        request.robotWait_s = 5;
        supervisor = std::make_unique<station::TrialSupervisor>(link, request);
        link.start();
    }
    /// Runs the trial to its end and returns the summary.
    TrialSummary run()
    {
        QSignalSpy done(supervisor.get(), &station::TrialSupervisor::finished);
        supervisor->start();
        if (!done.wait(30000))
            return {};
        return done.takeFirst().at(0).value<TrialSummary>();
    }
    link::MavlinkLink link;
    std::unique_ptr<station::TrialSupervisor> supervisor;
};

} // namespace

Q_DECLARE_METATYPE(parkbot::comms::station::TrialSummary)

class TestTrialSupervisor : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { qRegisterMetaType<TrialSummary>(); }
    void differingDigestRefusesToStart();
    void refusedFenceStopsTheTrial();
    void unknownParametersStopTheTrial();
};

void TestTrialSupervisor::differingDigestRefusesToStart()
{
    const quint16 port = freePort();
    Station station(port);
    FakeRobot robot(port);
    QTimer digest;
    QObject::connect(&digest, &QTimer::timeout, [&robot] {
        mavlink::msg::ParkbotPlanDigest m;
        m.waypoint_count = 70;
        std::memcpy(m.digest.data(), "deadbeefdeadbeef", 16);
        robot.endpoint.send(m);
    });
    digest.start(200);
    bool armed = false;
    robot.endpoint.commands().setHandler(vehicle::cmd::kComponentArmDisarm,
                                         [&armed](const mavlink::msg::CommandLong&, vehicle::CommandSource) {
                                             armed = true;
                                             return vehicle::CommandReply{};
                                         });
    const TrialSummary s = station.run();
    QVERIFY(!s.ok);
    QCOMPARE(s.stage, QStringLiteral("checking the plan digest"));
    QVERIFY2(s.error.contains(QStringLiteral("the robot's plan digest deadbeefdeadbeef (70 waypoints) differs from the station's %1")
                                  .arg(QString::fromStdString(station.supervisor->stationPlan().report.digest))),
             qPrintable(s.error));
    QVERIFY(!armed); // never armed with a plan the station does not know
}

void TestTrialSupervisor::refusedFenceStopsTheTrial()
{
    const quint16 port = freePort();
    Station station(port);
    FakeRobot robot(port);
    robot.endpoint.missions().setValidator(
        [](vehicle::MissionType, const std::vector<vehicle::MissionItem>&) -> std::optional<std::string> {
            return std::string("fence refused: too small");
        });
    const TrialSummary s = station.run();
    QVERIFY(!s.ok);
    QCOMPARE(s.stage, QStringLiteral("uploading the fence"));
    QVERIFY2(s.error.startsWith(QStringLiteral("uploading the fence: fence upload (")), qPrintable(s.error));
}

void TestTrialSupervisor::unknownParametersStopTheTrial()
{
    const quint16 port = freePort();
    Station station(port);
    FakeRobot robot(port, false);
    const TrialSummary s = station.run();
    QVERIFY(!s.ok);
    QCOMPARE(s.stage, QStringLiteral("setting planner parameters"));
    QVERIFY2(s.error.contains(QStringLiteral("parameter PLAN_CELL_M")), qPrintable(s.error));
}

QTEST_GUILESS_MAIN(TestTrialSupervisor)
#include "test_trial_supervisor.moc"
