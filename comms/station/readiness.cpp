#include "parkbot/comms/station/readiness.hpp"

#include "parkbot/mission/mission_state_machine.hpp"

#include <QCoreApplication>

#include <algorithm>

namespace parkbot::comms::station {

using mission::MissionState;

namespace {
// lupdate files these tr() calls under the enclosing namespace, so that is the context to look
// them up in (a context of its own here left the readiness bar in English in every language).
QString tr(const char* s) { return QCoreApplication::translate("parkbot::comms::station", s); }
} // namespace

namespace {
/// "no heartbeat from robot 1 for 42 s", counting on from the 3 s that make a link lost.
QString silenceReason(const RobotSnapshot& s)
{
    return tr("no heartbeat from robot %1 for %2 s").arg(s.sysid).arg(std::max(3, int(s.lastHeard_s)));
}
} // namespace

QString readinessName(ReadinessState s)
{
    switch (s) {
    case ReadinessState::NotConnected: return tr("Not connected");
    case ReadinessState::NotReady: return tr("Not ready");
    case ReadinessState::Ready: return tr("Ready");
    case ReadinessState::Running: return tr("Running");
    case ReadinessState::Paused: return tr("Paused");
    case ReadinessState::LinkLost: return tr("Link lost");
    case ReadinessState::Done: return tr("Done");
    case ReadinessState::EStopLatched: return tr("E-stop latched");
    case ReadinessState::EStopNotDelivered: return tr("E-stop not delivered");
    }
    return {};
}

ReadinessReport evaluateReadiness(const ReadinessInputs& in)
{
    ReadinessReport r;
    const RobotSnapshot& s = in.robot;
    if (in.estopOwed) {
        // Whatever else is true, the operator's e-stop has not reached the robot.
        r.state = ReadinessState::EStopNotDelivered;
        r.reasons << tr("sent again until the robot answers");
        if (!in.linkOpen)
            r.reasons << tr("no link open");
        else if (!s.linkAlive)
            r.reasons << silenceReason(s);
        return r;
    }
    if (!in.linkOpen) {
        r.state = ReadinessState::NotConnected;
        r.reasons << tr("no link open");
        return r;
    }
    if (!in.robotKnown) {
        r.state = ReadinessState::NotConnected;
        r.reasons << tr("waiting for a robot's heartbeat");
        return r;
    }
    if (!s.linkAlive) {
        // Counting on (the snapshot comes every second): "for 3 s" stayed on through a
        // 100 s outage.
        r.state = ReadinessState::LinkLost;
        r.reasons << silenceReason(s);
        return r;
    }
    const auto mode = static_cast<MissionState>(s.missionState);
    switch (mode) {
    case MissionState::Running:
    case MissionState::Picking:
        r.state = ReadinessState::Running;
        if (mode == MissionState::Picking)
            r.reasons << tr("picking up");
        return r;
    case MissionState::Holding:
        r.state = ReadinessState::Running;
        r.reasons << (s.holdReason.isEmpty() ? tr("holding: a failsafe stopped the robot (see messages)")
                                             : tr("holding: %1").arg(s.holdReason));
        return r;
    case MissionState::Paused: r.state = ReadinessState::Paused; return r;
    case MissionState::Done: r.state = ReadinessState::Done; return r;
    default: break;
    }
    if (mode == MissionState::EStopped)
        r.reasons << tr("hold Clear e-stop to continue");
    if (in.requireRtkFixed && s.fixType != 6)
        r.reasons << (s.fixType == 5   ? tr("no RTK fix (RTK float)")
                      : s.fixType == 4 ? tr("no RTK fix (DGPS)")
                      : s.fixType < 0  ? tr("no RTK fix (no GNSS report yet)")
                                       : tr("no RTK fix"));
    if (!in.fieldLoaded)
        r.reasons << tr("no field");
    else if (!in.fieldUploaded)
        r.reasons << tr("field not uploaded");
    else if (!in.digestsAgree)
        r.reasons << tr("plan digests differ");
    if (s.battery_pct >= 0 && s.battery_pct < in.minBattery_pct)
        r.reasons << tr("battery low (%1 %)").arg(s.battery_pct, 0, 'f', 0);
    // A latched e-stop is the state itself, not one reason among others: the operator must see
    // at a glance that the robot was stopped and stays stopped.
    r.state = mode == MissionState::EStopped ? ReadinessState::EStopLatched
              : r.reasons.isEmpty()          ? ReadinessState::Ready
                                             : ReadinessState::NotReady;
    return r;
}

Readiness::Readiness(QObject* parent)
    : QObject(parent)
{
    report_ = evaluateReadiness(in_);
}

void Readiness::setLinkOpen(bool open)
{
    in_.linkOpen = open;
    if (!open) {
        in_.robotKnown = false;
        in_.fieldUploaded = false;
        in_.digestsAgree = false;
    }
    update();
}
void Readiness::setRobotKnown(bool known) { in_.robotKnown = known; update(); }
void Readiness::setSnapshot(const RobotSnapshot& s) { in_.robot = s; update(); }
void Readiness::setFieldLoaded(bool loaded) { in_.fieldLoaded = loaded; update(); }
void Readiness::setFieldUploaded(bool uploaded) { in_.fieldUploaded = uploaded; update(); }
void Readiness::setDigestsAgree(bool agree) { in_.digestsAgree = agree; update(); }
void Readiness::setEStopOwed(bool owed) { in_.estopOwed = owed; update(); }

void Readiness::update()
{
    const ReadinessReport next = evaluateReadiness(in_);
    if (announced_ && next == report_)
        return;
    report_ = next;
    announced_ = true;
    emit changed(static_cast<int>(report_.state), readinessName(report_.state), report_.reasons);
}

} // namespace parkbot::comms::station
