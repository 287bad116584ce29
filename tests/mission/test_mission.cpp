// The mission state machine: the transitions the operator and the robot rely on, and
// invariants checked over long seeded random sequences of commands and events.
#include "parkbot/mission/mission_state_machine.hpp"

#include <QTest>

#include <random>

using namespace parkbot::mission;

class TestMission : public QObject {
    Q_OBJECT
private slots:
    void aWholeTrial();
    void refusalsSayWhy();
    void eStopIsLatchedUntilReset();
    void rtkGateHoldsAndResumes();
    void holdingNeedsEveryFailsafeClear();
    void pickupFinishesBeforeHolding();
    void pauseWhileHoldingStaysPaused();
    void randomSequencesKeepTheInvariants();
};

void TestMission::aWholeTrial()
{
    MissionStateMachine m;
    QVERIFY(m.command(Command::Arm).accepted);
    QVERIFY(m.command(Command::Start).accepted);
    QCOMPARE(m.state(), MissionState::Running);
    QVERIFY(m.mayDrive());
    QVERIFY(m.pickupTriggered().accepted);
    QCOMPARE(m.state(), MissionState::Picking);
    QVERIFY(!m.mayDrive());
    QVERIFY(m.pickupFinished().accepted);
    QVERIFY(m.command(Command::Pause).accepted);
    QVERIFY(m.command(Command::Resume).accepted);
    QVERIFY(m.pathComplete().accepted);
    QCOMPARE(m.state(), MissionState::Done);
    QVERIFY(m.command(Command::Disarm).accepted);
    QCOMPARE(m.state(), MissionState::Idle);
    QCOMPARE(m.history().size(), std::size_t(8));
}

void TestMission::refusalsSayWhy()
{
    MissionStateMachine m;
    const Transition t = m.command(Command::Start);
    QVERIFY(!t.accepted);
    QCOMPARE(t.reason, std::string("start refused: idle (arm first)"));
    QCOMPARE(m.state(), MissionState::Idle);
    QVERIFY(!m.pickupTriggered().accepted);
    QVERIFY(m.history().empty());
}

void TestMission::eStopIsLatchedUntilReset()
{
    MissionStateMachine m;
    m.command(Command::Arm);
    m.command(Command::Start);
    QVERIFY(m.command(Command::EStop).accepted);
    QCOMPARE(m.state(), MissionState::EStopped);
    for (Command c : {Command::Arm, Command::Start, Command::Resume, Command::Disarm, Command::Abort}) {
        const Transition t = m.command(c);
        QVERIFY(!t.accepted);
        QVERIFY(t.reason.find("reset the e-stop") != std::string::npos);
    }
    m.setFailsafe(Failsafe::RtkNotFixed, true);
    m.setFailsafe(Failsafe::RtkNotFixed, false);
    QCOMPARE(m.state(), MissionState::EStopped); // clearing a failsafe never releases an e-stop
    QVERIFY(m.command(Command::ResetEStop).accepted);
    QCOMPARE(m.state(), MissionState::Idle);
}

void TestMission::rtkGateHoldsAndResumes()
{
    MissionStateMachine m;
    m.command(Command::Arm);
    m.command(Command::Start);
    const Transition hold = m.setFailsafe(Failsafe::RtkNotFixed, true);
    QCOMPARE(hold.to, MissionState::Holding);
    QCOMPARE(hold.reason, std::string("holding: RTK not fixed"));
    QVERIFY(!m.mayDrive());
    const Transition back = m.setFailsafe(Failsafe::RtkNotFixed, false);
    QCOMPARE(back.to, MissionState::Running);
    QVERIFY(m.mayDrive());
}

void TestMission::holdingNeedsEveryFailsafeClear()
{
    MissionStateMachine m;
    m.command(Command::Arm);
    m.setFailsafe(Failsafe::LinkLost, true); // armed: nothing moves yet, nothing to hold
    QCOMPARE(m.state(), MissionState::Armed);
    const Transition start = m.command(Command::Start);
    QVERIFY(start.accepted);
    QCOMPARE(m.state(), MissionState::Holding);
    m.setFailsafe(Failsafe::RtkNotFixed, true);
    m.setFailsafe(Failsafe::LinkLost, false);
    QCOMPARE(m.state(), MissionState::Holding);
    QCOMPARE(failsafeNames(m.failsafes()), std::string("RTK not fixed"));
    m.setFailsafe(Failsafe::RtkNotFixed, false);
    QCOMPARE(m.state(), MissionState::Running);
}

void TestMission::pickupFinishesBeforeHolding()
{
    MissionStateMachine m;
    m.command(Command::Arm);
    m.command(Command::Start);
    m.pickupTriggered();
    m.setFailsafe(Failsafe::LinkLost, true);
    QCOMPARE(m.state(), MissionState::Picking);
    QCOMPARE(m.pickupFinished().to, MissionState::Holding);
    QCOMPARE(m.setFailsafe(Failsafe::LinkLost, false).to, MissionState::Running);
}

void TestMission::pauseWhileHoldingStaysPaused()
{
    MissionStateMachine m;
    m.command(Command::Arm);
    m.command(Command::Start);
    m.setFailsafe(Failsafe::Geofence, true);
    QVERIFY(m.command(Command::Pause).accepted);
    QCOMPARE(m.state(), MissionState::Holding);
    m.setFailsafe(Failsafe::Geofence, false);
    QCOMPARE(m.state(), MissionState::Paused); // the operator's pause is not forgotten
}

void TestMission::randomSequencesKeepTheInvariants()
{
    for (unsigned seed = 1; seed <= 20; ++seed) {
        std::mt19937 rng(seed);
        MissionStateMachine m;
        std::size_t historySeen = 0;
        for (int step = 0; step < 5000; ++step) {
            const MissionState before = m.state();
            const int op = int(rng() % 13);
            Transition t;
            if (op < 8)
                t = m.command(static_cast<Command>(op));
            else if (op == 8)
                t = m.pickupTriggered();
            else if (op == 9)
                t = m.pickupFinished();
            else if (op == 10)
                t = m.pathComplete();
            else
                t = m.setFailsafe(static_cast<Failsafe>(1u << (rng() % 5)), op == 11);
            // Refusals change nothing.
            if (!t.accepted)
                QCOMPARE(m.state(), before);
            // The drive only moves in running, and never with a failsafe up.
            if (m.mayDrive())
                QCOMPARE(m.failsafes(), 0u);
            if (m.state() == MissionState::Holding)
                QVERIFY(m.failsafes() != 0u);
            // An e-stop is left only by its reset, and only to idle.
            if (before == MissionState::EStopped && m.state() != MissionState::EStopped) {
                QCOMPARE(op, int(Command::ResetEStop));
                QCOMPARE(m.state(), MissionState::Idle);
            }
            // The history is a chain.
            for (; historySeen < m.history().size(); ++historySeen)
                if (historySeen > 0)
                    QCOMPARE(m.history()[historySeen].from, m.history()[historySeen - 1].to);
        }
    }
}

QTEST_GUILESS_MAIN(TestMission)
#include "test_mission.moc"
