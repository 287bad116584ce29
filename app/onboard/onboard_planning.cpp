#include "onboard_planning.hpp"

#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/vehicle/field_fence.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"
#include "parkbot/core/error.hpp"

namespace parkbot::onboard {

using comms::vehicle::MissionType;

OnboardPlanning::OnboardPlanning(comms::vehicle::RobotEndpoint& endpoint, std::optional<Field> initialField,
                                 const planning::PlannerParams& defaults, QObject* parent)
    : QObject(parent)
    , endpoint_(endpoint)
{
    for (auto& p : comms::vehicle::plannerParameterTable(defaults))
        endpoint_.params().add(std::move(p));
    if (initialField) {
        plan_ = planning::planCoverage(*initialField, currentParams());
        field_ = std::move(initialField);
    }
    endpoint_.missions().setValidator(
        [this](MissionType type, const std::vector<comms::vehicle::MissionItem>& items) -> std::optional<std::string> {
            if (type != MissionType::Fence)
                return std::nullopt;
            return validateFence(items);
        });
    connect(&endpoint_.missions(), &comms::vehicle::MissionServer::missionReplaced, this,
            [this](MissionType type, int) {
                if (type == MissionType::Fence && pending_) {
                    auto [field, plan] = std::move(*pending_);
                    pending_.reset();
                    adopt(std::move(field), std::move(plan));
                }
            });
    connect(&endpoint_.params(), &comms::vehicle::ParamServer::changed, this,
            [this](const QString& name, float) { onParameterChanged(name); });
}

planning::PlannerParams OnboardPlanning::currentParams() const
{
    return comms::vehicle::plannerParamsFrom(
        [this](const std::string& name) { return endpoint_.params().value(name); });
}

std::optional<std::string> OnboardPlanning::validateFence(const std::vector<comms::vehicle::MissionItem>& items)
{
    pending_.reset();
    std::string refusal;
    if (!changeAllowed_()) {
        refusal = "fence refused: a mission is under way";
    } else {
        try {
            Field field = comms::vehicle::fieldFromFence(comms::vehicle::itemsToFence(items), "uploaded fence");
            planning::CoveragePlan plan = planning::planCoverage(field, currentParams());
            pending_.emplace(std::move(field), std::move(plan));
            return std::nullopt;
        } catch (const Error& e) {
            refusal = std::string("fence refused: ") + e.what();
        }
    }
    endpoint_.statusText(4, QString::fromStdString(refusal));
    emit planFailed(QString::fromStdString(refusal));
    return refusal;
}

void OnboardPlanning::onParameterChanged(const QString& name)
{
    if (!name.startsWith(QLatin1String("PLAN_")) || !field_)
        return;
    if (!changeAllowed_()) {
        const QString text = QStringLiteral("%1 takes effect with the next plan (mission under way)").arg(name);
        endpoint_.statusText(4, text);
        emit planFailed(text);
        return;
    }
    try {
        planning::CoveragePlan plan = planning::planCoverage(*field_, currentParams());
        adopt(*field_, std::move(plan));
    } catch (const Error& e) {
        const QString text = QStringLiteral("%1: cannot plan: %2").arg(name, QString::fromUtf8(e.what()));
        endpoint_.statusText(4, text);
        emit planFailed(text);
    }
}

void OnboardPlanning::adopt(Field field, planning::CoveragePlan plan)
{
    field_ = std::move(field);
    plan_ = std::move(plan);
    endpoint_.statusText(6, QStringLiteral("plan %1: %2 waypoints, %3 cells")
                                .arg(QString::fromStdString(plan_.report.digest))
                                .arg(plan_.waypoints_local.size())
                                .arg(plan_.report.free_cells));
    reportDigest();
    emit planChanged();
}

void OnboardPlanning::reportDigest()
{
    if (!field_)
        return;
    comms::mavlink::msg::ParkbotPlanDigest m;
    m.waypoint_count = static_cast<std::uint32_t>(plan_.waypoints_local.size());
    m.free_cells = static_cast<std::uint32_t>(plan_.report.free_cells);
    const std::string& d = plan_.report.digest;
    for (std::size_t i = 0; i < d.size() && i < m.digest.size(); ++i)
        m.digest[i] = static_cast<std::uint8_t>(d[i]);
    endpoint_.send(m);
}

} // namespace parkbot::onboard
