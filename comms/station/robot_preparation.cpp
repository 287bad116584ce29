#include "parkbot/comms/station/robot_preparation.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/vehicle/field_fence.hpp"
#include "parkbot/comms/vehicle/param_protocol.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"

#include <cmath>

namespace parkbot::comms::station {

namespace msg = mavlink::msg;

namespace {

std::string digestText(const msg::ParkbotPlanDigest& d)
{
    std::string s;
    for (std::uint8_t c : d.digest)
        if (c != 0)
            s.push_back(static_cast<char>(c));
    return s;
}

std::uint8_t parameterType(const std::string& name)
{
    for (const auto& p : vehicle::plannerParameterTable())
        if (p.name == name)
            return p.type;
    return vehicle::kParamReal32;
}

} // namespace

QString RobotPreparation::stepName(Step s)
{
    switch (s) {
    case Step::SettingParameters: return QStringLiteral("setting planner parameters");
    case Step::UploadingFence: return QStringLiteral("uploading the fence");
    case Step::CheckingDigest: return QStringLiteral("checking the plan digest");
    case Step::Done: return QStringLiteral("plan digests agree");
    case Step::Failed: return QStringLiteral("preparation failed");
    }
    return {};
}

RobotPreparation::RobotPreparation(link::MavlinkLink& link, vehicle::VehicleSession& vehicle, Field field,
                                   planning::PlannerParams params, std::string stationDigest, std::size_t stationWaypoints,
                                   double digestWait_s, QObject* parent)
    : QObject(parent)
    , link_(link)
    , vehicle_(vehicle)
    , field_(std::move(field))
    , params_(params)
    , stationDigest_(std::move(stationDigest))
    , stationWaypoints_(stationWaypoints)
    , digestWait_s_(digestWait_s)
{
    digestTimeout_.setSingleShot(true);
    connect(&digestTimeout_, &QTimer::timeout, this, [this] {
        fail(mismatch_.isEmpty() ? QStringLiteral("no plan digest from the robot within %1 s").arg(digestWait_s_) : mismatch_);
    });
    connect(&vehicle_, &vehicle::VehicleSession::frameFromVehicle, this, &RobotPreparation::onFrame);
}

void RobotPreparation::start()
{
    if (started_)
        return;
    started_ = true;
    paramClient_ = new vehicle::ParamClient(link_, vehicle_.sysid(), vehicle_.compid(), this);
    enter(Step::SettingParameters);
    setNextParameter();
}

void RobotPreparation::enter(Step s)
{
    step_ = s;
    emit stepEntered(static_cast<int>(s), stepName(s));
}

void RobotPreparation::setNextParameter()
{
    const auto values = vehicle::plannerParameterValues(params_);
    if (nextParameter_ >= values.size())
        return uploadFence();
    const auto& [name, value] = values[nextParameter_];
    paramClient_->set(name, value, parameterType(name), [this, name = name, value = value](const vehicle::ParamResult& r) {
        if (step_ != Step::SettingParameters)
            return;
        if (!r.ok)
            return fail(QStringLiteral("parameter %1: %2").arg(QString::fromStdString(name), r.error));
        if (r.values.empty() || r.values.front().value != value)
            return fail(QStringLiteral("parameter %1: the robot kept %2 instead of %3")
                            .arg(QString::fromStdString(name))
                            .arg(r.values.empty() ? std::nanf("") : r.values.front().value)
                            .arg(value));
        ++nextParameter_;
        setNextParameter();
    });
}

void RobotPreparation::uploadFence()
{
    enter(Step::UploadingFence);
    auto items = vehicle::fenceToItems(vehicle::fieldToFence(field_));
    const std::size_t n = items.size();
    vehicle_.missions().upload(vehicle::MissionType::Fence, std::move(items), [this, n](const vehicle::MissionTransferResult& r) {
        if (step_ != Step::UploadingFence)
            return;
        if (!r.ok)
            return fail(QStringLiteral("fence upload (%1 items): %2").arg(n).arg(r.error));
        emit progress(QStringLiteral("fence accepted: %1 items in %2 s").arg(n).arg(r.elapsed_s, 0, 'f', 2));
        enter(Step::CheckingDigest);
        digestTimeout_.start(static_cast<int>(digestWait_s_ * 1000));
    });
}

void RobotPreparation::onFrame(const mavlink::Frame& f)
{
    const auto d = mavlink::decode<msg::ParkbotPlanDigest>(f);
    if (!d)
        return;
    robotDigest_ = digestText(*d);
    const bool agrees = robotDigest_ == stationDigest_ && d->waypoint_count == stationWaypoints_;
    if (step_ != Step::CheckingDigest)
        return;
    emit digestReport(QString::fromStdString(robotDigest_), static_cast<int>(d->waypoint_count), agrees);
    if (!agrees) { // the robot may still be planning the new fence: keep waiting, remember why
        // The last sentence: a robot older than the fence's sub-degE7 params plans the field
        // rounded to ~1 cm, and nothing else would point at the version.
        mismatch_ = QStringLiteral("the robot's plan digest %1 (%2 waypoints) differs from the station's %3 (%4 waypoints); "
                                   "a robot with older software than the station plans the field rounded to about 1 cm")
                        .arg(QString::fromStdString(robotDigest_))
                        .arg(d->waypoint_count)
                        .arg(QString::fromStdString(stationDigest_))
                        .arg(stationWaypoints_);
        return;
    }
    digestTimeout_.stop();
    emit progress(QStringLiteral("plan digests agree: %1").arg(QString::fromStdString(robotDigest_)));
    enter(Step::Done);
    emit finished(true, {});
}

void RobotPreparation::fail(const QString& why)
{
    if (step_ == Step::Done || step_ == Step::Failed)
        return;
    digestTimeout_.stop();
    step_ = Step::Failed; // the failing step stays the last one announced
    emit finished(false, why);
}

} // namespace parkbot::comms::station
