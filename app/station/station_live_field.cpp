// StationLive's side of the run's field: the editor's field and the desk's parameters given to
// the run (its robot copy planned off the GUI thread, or kept for after a mission), the plan the
// robot will be asked to agree to, and the coverage grid it is drawn on.
#include "station_live.hpp"

#include "mission_under_way.hpp"

#include "parkbot/comms/station/live_station.hpp"
#include "parkbot/comms/station/run_controller.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/ui/livemap/coverage_layer.hpp"

#include <utility>

namespace parkbot::station {

namespace {
constexpr int kWarning = 4;
} // namespace

void StationLive::setField(const std::optional<Field>& field, const planning::PlannerParams& params)
{
    if (!field)
        return;
    if (missionUnderWay(int(live_->readiness().report().state), missionState_)) {
        // The robot runs the field it has; this one is given to the run once it ends (before,
        // it never was: an upload after the run sent the old field, and agreed).
        pending_ = PendingField{*field, params};
        live_->run().cancelFieldPlan(); // one started before the mission must not land in it
        requested_.reset();
        emit robotPlanChanged(std::nullopt);
        return;
    }
    pending_.reset();
    comms::station::RunController& run = live_->run();
    const QString key = comms::station::RunController::planKey(*field, params);
    if (key == refusedKey_) {
        // Said once (every edit reaches here twice: validity and problems). A plan of an edit
        // since is not wanted any more: it landed, and Upload sent a field the desk no longer showed.
        run.cancelFieldPlan();
        requested_.reset();
        emit robotPlanChanged(std::nullopt);
        return;
    }
    // Edits faster than their plans: an upload undone by the first still needs its warning.
    const bool wasUploaded = run.fieldUploaded() || (requested_ && requested_->wasUploaded);
    requested_ = RequestedField{*field, params, key, wasUploaded};
    run.planField(*field, params, key); // robotCopyReady or robotCopyRefused when planned, off the GUI thread
    if (!run.planningField())
        robotCopyReady(); // the run holds it already (the demo set it, or an edit was undone)
}

void StationLive::robotCopyReady()
{
    comms::station::RunController& run = live_->run();
    if (!requested_)
        return;
    if (run.fieldKey() != requested_->key) {
        if (!run.planningField()) // the run took another field (the demo's): this request is over
            requested_.reset();
        return;
    }
    const RequestedField r = *std::exchange(requested_, std::nullopt);
    if (r.key != planKey_) {
        const QString geojson = QString::fromStdString(writeFieldDocument(FieldFormat::GeoJson, {r.field}));
        if (r.wasUploaded)
            report(kWarning, geojson == fieldGeoJson_ ? tr("The planner's parameters changed after the upload: upload the field again.")
                                                     : tr("The field changed after the upload: upload it again."));
        refusedKey_.clear();
        field_ = r.field;
        fieldGeoJson_ = geojson;
        planKey_ = r.key;
        params_ = r.params;
        // The map keeps a finished run's coverage until the next upload (a change after an
        // e-stop or Done emptied it just when the operator looks at what was covered).
        if (coverage_->coveredCells() > 0)
            coverageGridOwed_ = true;
        else
            showPlannedGrid();
    }
    emit robotPlanChanged(robotPlanReport());
}

void StationLive::robotCopyRefused(const QString& error)
{
    if (!requested_)
        return;
    refusedKey_ = requested_->key;
    planKey_.clear();
    requested_.reset();
    report(kWarning, tr("The robot cannot plan this field with these parameters: %1").arg(error));
    emit robotPlanChanged(std::nullopt);
}

void StationLive::showPlannedGrid()
{
    coverageGridOwed_ = false;
    if (const planning::CoveragePlan* plan = live_->run().stationPlan(); plan && field_) {
        try {
            coverage_->setGrid(plan->grid, field_->frame());
        } catch (const Error& e) {
            report(kWarning, QString::fromUtf8(e.what()));
        }
    }
}

std::optional<planning::PlanReport> StationLive::robotPlanReport() const
{
    if (const planning::CoveragePlan* plan = live_->run().stationPlan())
        return plan->report;
    return std::nullopt;
}

} // namespace parkbot::station
