// The robot's planning from what the station sends (app/onboard/OnboardPlanning on the real
// RobotEndpoint), driven by the station's real MissionClient and ParamClient over real UDP
// sockets: a fence becomes the plan whose digest the station predicts; a planner parameter
// replans; a fence during a mission, or one that is not a field, is refused with the reason
// and the plan in force stays.
#include "link_harness.hpp"
#include "onboard_planning.hpp"

#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/vehicle/field_fence.hpp"
#include "parkbot/comms/vehicle/mission_client.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"
#include "parkbot/field/field_io.hpp"
#include "test_data.hpp"

#include <QSignalSpy>
#include <QTest>

using namespace parkbot;
using namespace parkbot::comms;

namespace {

Field paperField()
{
    return loadFieldFile(test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")).toStdString()).fields.front();
}

struct Setup {
    test::LinkPair links;
    vehicle::RobotEndpoint endpoint{*links.robot, [] {
                                        mavlink::msg::Heartbeat hb;
                                        hb.type = 10;
                                        return hb;
                                    }()};
    onboard::OnboardPlanning planning{endpoint, std::nullopt};
    vehicle::MissionClient missions{*links.station, vehicle::kRobotSysid, vehicle::kRobotCompid};
    vehicle::ParamClient params{*links.station, vehicle::kRobotSysid, vehicle::kRobotCompid};
    QStringList robotTexts;
    Setup()
    {
        links.collectRobotTexts(robotTexts);
        endpoint.start();
    }
    vehicle::MissionTransferResult upload(std::vector<vehicle::MissionItem> items)
    {
        vehicle::MissionTransferResult result;
        bool done = false;
        missions.upload(vehicle::MissionType::Fence, std::move(items), [&](const vehicle::MissionTransferResult& r) {
            result = r;
            done = true;
        });
        [&] { QTRY_VERIFY_WITH_TIMEOUT(done, 10000); }();
        return result;
    }
};

} // namespace

class TestOnboardPlanning : public QObject {
    Q_OBJECT
private slots:
    void fenceBecomesThePlanTheStationPredicts();
    void plannerParameterReplans();
    void fenceDuringAMissionIsRefused();
    void fenceThatIsNotAFieldIsRefused();
};

void TestOnboardPlanning::fenceBecomesThePlanTheStationPredicts()
{
    Setup s;
    QVERIFY(s.links.introduce());
    QVERIFY(!s.planning.hasPlan()); // no --field: it waits for the station
    QSignalSpy changed(&s.planning, &onboard::OnboardPlanning::planChanged);
    const Field field = paperField();
    const auto r = s.upload(vehicle::fenceToItems(vehicle::fieldToFence(field)));
    QVERIFY2(r.ok, qPrintable(r.error));
    QCOMPARE(changed.size(), 1);
    const auto predicted = planning::planCoverage(vehicle::fieldAsTheRobotSeesIt(field),
                                                  vehicle::asSentOverMavlink(autonomy::defaultMissionPlanner()));
    QCOMPARE(s.planning.plan().report.digest, predicted.report.digest);
    QCOMPARE(s.planning.plan().waypoints_local.size(), predicted.waypoints_local.size());
    QVERIFY(std::abs(s.planning.field().area_m2() - field.area_m2()) < 0.05); // degE7 rounding only
}

void TestOnboardPlanning::plannerParameterReplans()
{
    Setup s;
    QVERIFY(s.links.introduce());
    const Field field = paperField();
    QVERIFY(s.upload(vehicle::fenceToItems(vehicle::fieldToFence(field))).ok);
    const std::string scanDigest = s.planning.plan().report.digest;
    QSignalSpy changed(&s.planning, &onboard::OnboardPlanning::planChanged);
    bool done = false;
    vehicle::ParamResult result;
    s.params.set(vehicle::kParamPlanPattern, 1.0f, vehicle::kParamUint8, [&](const vehicle::ParamResult& r) {
        result = r;
        done = true;
    });
    QTRY_VERIFY_WITH_TIMEOUT(done, 5000);
    QVERIFY2(result.ok, qPrintable(result.error));
    QTRY_COMPARE_WITH_TIMEOUT(changed.size(), 1, 5000);
    planning::PlannerParams spiral = autonomy::defaultMissionPlanner();
    spiral.pattern = planning::Pattern::Spiral;
    const auto predicted = planning::planCoverage(vehicle::fieldAsTheRobotSeesIt(field), vehicle::asSentOverMavlink(spiral));
    QCOMPARE(s.planning.plan().report.digest, predicted.report.digest);
    QVERIFY(s.planning.plan().report.digest != scanDigest);
}

void TestOnboardPlanning::fenceDuringAMissionIsRefused()
{
    Setup s;
    QVERIFY(s.links.introduce());
    const Field field = paperField();
    QVERIFY(s.upload(vehicle::fenceToItems(vehicle::fieldToFence(field))).ok);
    const std::string before = s.planning.plan().report.digest;
    s.planning.setChangeAllowed([] { return false; });
    QSignalSpy failed(&s.planning, &onboard::OnboardPlanning::planFailed);
    // Another field: the same lawn moved 20 m east.
    auto fence = vehicle::fieldToFence(field);
    for (auto& g : fence.inclusion)
        g.lon_deg += 2e-4;
    for (auto& ring : fence.exclusions)
        for (auto& g : ring)
            g.lon_deg += 2e-4;
    const auto r = s.upload(vehicle::fenceToItems(fence));
    QVERIFY(!r.ok);
    QCOMPARE(r.result, vehicle::MissionResult::Invalid);
    QCOMPARE(failed.size(), 1);
    QCOMPARE(s.planning.plan().report.digest, before);
    QTRY_VERIFY_WITH_TIMEOUT(s.robotTexts.join('\n').contains(QStringLiteral("fence refused: a mission is under way")), 3000);
}

void TestOnboardPlanning::fenceThatIsNotAFieldIsRefused()
{
    Setup s;
    QVERIFY(s.links.introduce());
    // A bow tie: the boundary crosses itself.
    vehicle::FencePolygons bowTie;
    bowTie.inclusion = {{37.0, -122.0, 0}, {37.0001, -121.9999, 0}, {37.0, -121.9999, 0}, {37.0001, -122.0, 0}};
    const auto r = s.upload(vehicle::fenceToItems(bowTie));
    QVERIFY(!r.ok);
    QVERIFY(!s.planning.hasPlan());
    QTRY_VERIFY_WITH_TIMEOUT(s.robotTexts.join('\n').contains(QStringLiteral("fence refused: fence:")), 3000);
}

QTEST_GUILESS_MAIN(TestOnboardPlanning)
#include "test_onboard_planning.moc"
