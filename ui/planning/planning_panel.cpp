#include "parkbot/ui/planning/planning_panel.hpp"
#include "parkbot/ui/local_number.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/geo/polygon_ops.hpp"
#include "parkbot/planning/plan_export.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/planning/cell_raster_layer.hpp"
#include "parkbot/ui/planning/pick_start_tool.hpp"
#include "parkbot/ui/planning/plan_layers.hpp"
#include "parkbot/ui/planning/plan_worker.hpp"
#include "parkbot/ui/planning/planner_params_form.hpp"

#include <QFileDialog>
#include <QFormLayout>
#include <QGraphicsScene>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace parkbot::ui::planning {

using parkbot::planning::CoveragePlan;
using parkbot::planning::Pattern;
using parkbot::planning::PlannerParams;
using parkbot::planning::PlanReport;

namespace {

// Numbers as every panel writes them (ui::decimal: the locale's decimal mark, never grouped).
QString num(double v, int decimals) { return decimal(v, decimals); }

// Beyond a working day of driving a plan is more than one mission.
constexpr double kLongMission_s = 8 * 3600.0;

QString duration(double seconds)
{
    const auto total = static_cast<long long>(std::llround(seconds / 60.0));
    if (total < 60)
        return PlanningPanel::tr("%1 min").arg(total);
    return PlanningPanel::tr("%1 h %2 min").arg(total / 60).arg(total % 60, 2, 10, QLatin1Char('0'));
}

QLabel* valueLabel(QWidget* parent, const char* name)
{
    auto* l = new QLabel(QStringLiteral("–"), parent);
    l->setObjectName(QLatin1String(name));
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    l->setWordWrap(true);
    return l;
}

} // namespace

PlanningPanel::PlanningPanel(QWidget* parent)
    : QWidget(parent)
    , worker_(new PlanWorker(this))
    , pickTool_(new PickStartTool(this))
    , clearance_(new ClearanceLayer)
    , cells_(new CellRasterLayer(QStringLiteral("cells"), tr("Grid cells"), map::z::kCells))
    , unreachable_(new CellRasterLayer(QStringLiteral("unreachable"), tr("Unreachable cells"), map::z::kUnreachable))
    , warnings_(new WarningsLayer)
    , path_(new PlanPathLayer)
{
    setObjectName(QStringLiteral("planningPanel"));
    cells_->setVisible(false); // optional: millions of cells say little at field zoom
    unreachable_->setCellOutlines(false);
    buildUi();
    connect(worker_, &PlanWorker::progress, this, &PlanningPanel::onProgress);
    connect(worker_, &PlanWorker::finished, this, &PlanningPanel::onFinished);
    connect(pickTool_, &PickStartTool::startPicked, this, [this](const GeoPoint& g, QPointF) { onStartPicked(g); });
    connect(pickTool_, &PickStartTool::pickCancelled, this, &PlanningPanel::endPicking);
    updateControls();
}

PlanningPanel::~PlanningPanel()
{
    worker_->cancel();
    worker_->wait(60000);
    if (view_ && view_->tool() == pickTool_)
        view_->setTool(nullptr);
    // Layers not handed to a view are ours.
    if (!view_)
        for (QGraphicsItem* l : std::initializer_list<QGraphicsItem*>{clearance_, cells_, unreachable_, warnings_, path_})
            delete l;
}

void PlanningPanel::buildUi()
{
    // In a scroll area: on a short screen the panel scrolls instead of squeezing its rows,
    // which cut the second line off wrapped results (the area honours height-for-width).
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("planningScroll"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    auto* content = new QWidget(scroll);
    scroll->setWidget(content);
    outer->addWidget(scroll);
    auto* top = new QVBoxLayout(content);

    paramsForm_ = new PlannerParamsForm(this);
    top->addWidget(paramsForm_);

    auto* runRow = new QHBoxLayout;
    planButton_ = new QPushButton(tr("&Plan"), this);
    planButton_->setObjectName(QStringLiteral("planButton"));
    planButton_->setToolTip(tr("Plan the coverage path of the field (runs in the background)"));
    planButton_->setDefault(true);
    cancelButton_ = new QPushButton(tr("Ca&ncel"), this);
    cancelButton_->setObjectName(QStringLiteral("cancelButton"));
    cancelButton_->setToolTip(tr("Stop the planning that is running"));
    runRow->addWidget(planButton_);
    runRow->addWidget(cancelButton_);
    top->addLayout(runRow);
    progress_ = new QProgressBar(this);
    progress_->setObjectName(QStringLiteral("progressBar"));
    progress_->setRange(0, 1000);
    progress_->setFormat(tr("%p %"));
    top->addWidget(progress_);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("statusLabel"));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    top->addWidget(status_);

    auto* resultsBox = new QGroupBox(tr("Result"), this);
    auto* results = new QFormLayout(resultsBox);
    results->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    coverage_ = valueLabel(resultsBox, "coverageValue");
    areaCoverage_ = valueLabel(resultsBox, "areaCoverageValue");
    length_ = valueLabel(resultsBox, "lengthValue");
    lowerBound_ = valueLabel(resultsBox, "lowerBoundValue");
    turns_ = valueLabel(resultsBox, "turnsValue");
    eta_ = valueLabel(resultsBox, "etaValue");
    planTime_ = valueLabel(resultsBox, "planTimeValue");
    digest_ = new QLineEdit(resultsBox);
    digest_->setObjectName(QStringLiteral("digestEdit"));
    digest_->setReadOnly(true);
    digest_->setToolTip(tr("Plan digest: `parkbot plan` on the same field with the same parameters gives the same digest"));
    results->addRow(tr("Coverage:"), coverage_);
    results->addRow(tr("Area coverage:"), areaCoverage_);
    results->addRow(tr("Length:"), length_);
    results->addRow(tr("Lower bound:"), lowerBound_);
    results->addRow(tr("Turns:"), turns_);
    results->addRow(tr("Estimated time:"), eta_);
    results->addRow(tr("Digest:"), digest_);
    results->addRow(tr("Plan time:"), planTime_);
    robotPlanLabel_ = valueLabel(resultsBox, "robotPlanValue");
    robotPlanLabel_->setToolTip(tr("The plan the robot makes of the field and parameters Upload sends it (not the start "
                                   "point); Upload checks that the robot's digest is this one"));
    robotPlanCaption_ = new QLabel(tr("Robot's plan:"), resultsBox);
    results->addRow(robotPlanCaption_, robotPlanLabel_);
    robotPlanCaption_->setVisible(false);
    robotPlanLabel_->setVisible(false);
    top->addWidget(resultsBox);

    auto* warnBox = new QGroupBox(tr("Warnings (click to show on the map)"), this);
    auto* warnLayout = new QVBoxLayout(warnBox);
    warningsList_ = new QListWidget(warnBox);
    warningsList_->setObjectName(QStringLiteral("warningsList"));
    warningsList_->setWordWrap(true);
    warningsList_->setToolTip(tr("Click or press Enter on a warning to show it on the map"));
    warnLayout->addWidget(warningsList_);
    top->addWidget(warnBox, 1);

    auto* exportRow = new QHBoxLayout;
    exportGeoJson_ = new QPushButton(tr("Export &GeoJSON…"), this);
    exportGeoJson_->setObjectName(QStringLiteral("exportGeoJsonButton"));
    exportGeoJson_->setToolTip(tr("Save the path and its start as GeoJSON (as parkbot plan --out)"));
    exportQgc_ = new QPushButton(tr("Export &QGC mission…"), this);
    exportQgc_->setObjectName(QStringLiteral("exportQgcButton"));
    exportQgc_->setToolTip(tr("Save the path as a QGroundControl .plan waypoint mission, the field as its geofence"));
    exportRow->addWidget(exportGeoJson_);
    exportRow->addWidget(exportQgc_);
    top->addLayout(exportRow);

    connect(paramsForm_, &PlannerParamsForm::changed, this, [this] {
        markStale();
        emit paramsChanged();
    });
    connect(planButton_, &QPushButton::clicked, this, &PlanningPanel::startPlanning);
    connect(cancelButton_, &QPushButton::clicked, this, &PlanningPanel::cancelPlanning);
    connect(paramsForm_->pickStartButton(), &QPushButton::clicked, this, &PlanningPanel::pickStart);
    connect(paramsForm_->clearStartButton(), &QPushButton::clicked, this, [this] { setStartPoint(std::nullopt); });
    connect(warningsList_, &QListWidget::itemClicked, this, &PlanningPanel::onWarningClicked);
    connect(warningsList_, &QListWidget::itemActivated, this, &PlanningPanel::onWarningClicked);
    connect(exportGeoJson_, &QPushButton::clicked, this, [this] { exportWithDialog(false); });
    connect(exportQgc_, &QPushButton::clicked, this, [this] { exportWithDialog(true); });
}

void PlanningPanel::attachMap(map::MapView* view)
{
    if (view_ || !view)
        return;
    view_ = view;
    for (map::MapLayer* l : std::initializer_list<map::MapLayer*>{clearance_, cells_, unreachable_, warnings_, path_})
        view->addLayer(l);
    // A view that goes first (its scene would delete the layers): take the layers back, so
    // the panel's pointers stay valid and it deletes them itself.
    connect(view, &QObject::destroyed, this, [this] {
        for (QGraphicsItem* l : std::initializer_list<QGraphicsItem*>{clearance_, cells_, unreachable_, warnings_, path_})
            if (l->scene())
                l->scene()->removeItem(l);
        view_ = nullptr;
        toolBeforePick_ = nullptr;
        // Only the pick button depends on the view. No updateControls(): it reports status,
        // and the view usually goes with the main window that would show it (a crash when
        // the station closed before it started).
        paramsForm_->pickStartButton()->setEnabled(false);
    });
    // A far-away origin: the same plan, drawn in the new frame (built off the GUI thread).
    connect(view, &map::MapView::originChanged, this, [this] {
        if (plan_ && plannedField_ && !worker_->isBusy()) {
            sceneJob_ = true;
            job_ = worker_->rebuildScene(*plannedField_, plan_, plannedParams_, view_->frame());
        }
    });
}

PlannerParams PlanningPanel::params() const
{
    PlannerParams p = paramsForm_->params();
    if (startGeo_ && field_)
        p.start = field_->frame().toLocal2(*startGeo_);
    return p;
}

void PlanningPanel::setParams(const PlannerParams& p) { paramsForm_->setParams(p); }

void PlanningPanel::setRobotDefaults(const PlannerParams& p) { paramsForm_->setRobotDefaults(p); }

bool PlanningPanel::isPlanning() const { return worker_->isBusy() && !sceneJob_; }

QString PlanningPanel::blockedReason() const
{
    if (!field_)
        return unavailableReason_.isEmpty() ? tr("No field: open or draw a field to plan it.") : unavailableReason_;
    if (isPlanning())
        return tr("Planning…");
    const PlannerParams p = params();
    parkbot::planning::GridSpec spec{p.cell_m, p.angle_deg * 3.14159265358979323846 / 180.0, 0, 0};
    const double cells = parkbot::planning::estimateGridCells(PolygonSet{field_->polygon()}, spec);
    if (cells > p.maxCells)
        return tr("A %1 m grid over this field would have about %2 million cells, more than the limit of %3 "
                  "million: choose a larger cell.")
            .arg(num(p.cell_m, 2), num(cells / 1e6, 1), num(p.maxCells / 1e6, 0));
    return {};
}

QString PlanningPanel::digest() const { return digest_->text(); }

void PlanningPanel::setField(std::optional<Field> field)
{
    field_ = std::move(field);
    if (field_)
        unavailableReason_.clear();
    markStale();
}

void PlanningPanel::discardPlan()
{
    if (isPlanning())
        worker_->cancel(); // its outcome no longer matters: a new plan supersedes it
    const bool hadPlan = plan_ != nullptr;
    plan_.reset();
    plannedField_.reset();
    stale_ = false;
    startGeo_.reset();
    applyScene(PlanScene{});
    warningsList_->clear();
    for (QLabel* value : {coverage_, areaCoverage_, length_, lowerBound_, turns_, eta_, planTime_})
        value->setText(QStringLiteral("–"));
    digest_->clear();
    progress_->setValue(0);
    status_->clear();
    if (hadPlan)
        emit planStale();
    showRobotPlan();
    updateControls();
}

void PlanningPanel::setFieldUnavailable(const QString& reason)
{
    field_.reset();
    unavailableReason_ = reason;
    markStale();
}

void PlanningPanel::markStale()
{
    if (plan_ && !stale_) {
        stale_ = true;
        path_->setStale(true);
        progress_->setValue(0); // a full bar beside a stale plan read as "planned"
        emit planStale();
    }
    showRobotPlan();
    updateControls();
}

void PlanningPanel::setStatus(const QString& text, bool problem)
{
    blockedShown_ = false;
    status_->setText(text);
    // Not by colour alone: problems also start with a word that says so.
    status_->setStyleSheet(problem ? QStringLiteral("QLabel { color: #9a0000; font-weight: bold; }") : QString());
    if (!text.isEmpty())
        emit statusMessage(text);
}

void PlanningPanel::updateControls()
{
    const bool busy = isPlanning();
    const QString reason = blockedReason();
    planButton_->setEnabled(!busy && reason.isEmpty());
    planButton_->setToolTip(reason.isEmpty() ? tr("Plan the coverage path of the field (runs in the background)") : reason);
    cancelButton_->setEnabled(busy);
    const bool havePlan = plan_ && plannedField_;
    exportGeoJson_->setEnabled(havePlan && !busy);
    exportQgc_->setEnabled(havePlan && !busy);
    paramsForm_->setStartText(startGeo_ ? tr("%1, %2 (picked on the map)").arg(num(startGeo_->lat_deg, 7), num(startGeo_->lon_deg, 7))
                                        : tr("Default (nearest the first boundary vertex)"));
    paramsForm_->pickStartButton()->setEnabled(view_ != nullptr && field_.has_value());
    paramsForm_->clearStartButton()->setEnabled(startGeo_.has_value());
    if (busy)
        return;
    if (!reason.isEmpty()) {
        setStatus(tr("Cannot plan: %1").arg(reason), true);
        blockedShown_ = true;
    } else if (stale_) {
        setStatus(tr("Stale: the field or a parameter changed since this plan. Press Plan to plan again."), true);
    } else if (blockedShown_) {
        setStatus(QString(), false); // "Cannot plan: ... No boundary yet" stayed under a valid field
    }
}

void PlanningPanel::startPlanning()
{
    if (!canPlan())
        return;
    const map::MapFrame frame = view_ ? view_->frame() : map::MapFrame(field_->frame().origin());
    sceneJob_ = false;
    job_ = worker_->plan(*field_, params(), frame);
    progress_->setValue(0);
    setStatus(tr("Planning…"), false);
    updateControls();
}

void PlanningPanel::cancelPlanning()
{
    if (!isPlanning())
        return;
    worker_->cancel();
    setStatus(tr("Cancelling…"), false);
}

void PlanningPanel::onProgress(quint64 job, double fraction)
{
    if (job == job_ && !sceneJob_)
        progress_->setValue(static_cast<int>(std::lround(fraction * 1000.0)));
}

void PlanningPanel::onFinished(std::shared_ptr<const PlanOutcome> outcome)
{
    if (outcome->job != job_)
        return; // superseded
    const bool wasSceneJob = sceneJob_;
    sceneJob_ = false;
    if (outcome->cancelled) {
        progress_->setValue(0);
        updateControls();
        // The figures below are the previous plan's: say so when it no longer fits.
        setStatus(stale_ && plan_ ? tr("Planning cancelled. The plan shown is the previous one and stale: press Plan to plan again.")
                                  : tr("Planning cancelled."),
                  stale_ && plan_);
        emit planCancelled();
        return;
    }
    if (!outcome->error.isEmpty()) {
        progress_->setValue(0);
        updateControls();
        setStatus(tr("Error: %1").arg(outcome->error), true);
        emit planFailed(outcome->error);
        return;
    }
    if (outcome->scene)
        applyScene(*outcome->scene);
    if (wasSceneJob) {
        updateControls();
        return;
    }
    plan_ = outcome->plan;
    plannedField_ = outcome->field;
    plannedParams_ = outcome->params;
    stale_ = false;
    path_->setStale(false);
    progress_->setValue(1000);
    showResults(*outcome);
    updateControls();
    setStatus(tr("Planned: %1 waypoints.").arg(plan_->report.waypoints), false);
    showRobotPlan();
    emit planReady(*plan_);
}

void PlanningPanel::applyScene(const PlanScene& scene)
{
    clearance_->setBand(scene.clearanceBand, scene.clearance_m);
    const double cell = plan_ ? plan_->report.cell_m : paramsForm_->params().cell_m;
    cells_->setRaster(scene.cells, cell);
    unreachable_->setRaster(scene.unreachable, cell);
    warnings_->setWarnings(scene.warnings);
    path_->setPath(scene.path, scene.start);
    path_->setLaneSpacing(cell);
    path_->setCoverage(scene.covered, cell);
    warningsList_->clear();
    for (std::size_t k = 0; k < scene.warnings.size(); ++k) {
        const PlanWarning& w = scene.warnings[k];
        QString text;
        switch (w.kind) {
        case PlanWarning::Kind::Unreachable:
            text = tr("Unreachable: %n cell(s), %1 m² the tour cannot reach", "", static_cast<int>(w.cells)).arg(num(w.area_m2, 2));
            break;
        case PlanWarning::Kind::Neck:
            text = tr("Neck narrower than the robot (%1 m): %2 m² the robot cannot pass").arg(num(w.width_m, 2), num(w.area_m2, 2));
            break;
        case PlanWarning::Kind::NarrowPassage:
            text = tr("Narrower than the robot (%1 m): %2 m² it cannot enter").arg(num(w.width_m, 2), num(w.area_m2, 2));
            break;
        case PlanWarning::Kind::EdgeBand:
            text = tr("Edge band the camera cannot inspect: %1 m², %2 m wide along every edge and obstacle (hatched)")
                       .arg(num(w.area_m2, 1), num(w.width_m, 2));
            break;
        case PlanWarning::Kind::InvalidSegments:
            text = tr("%n segment(s) leave free space (independent check)", "", static_cast<int>(w.cells));
            break;
        }
        auto* item = new QListWidgetItem(tr("⚠ %1").arg(text), warningsList_);
        item->setData(Qt::UserRole, static_cast<int>(k));
        item->setToolTip(text);
    }
    if (scene.unreachableGroupsOmitted > 0) {
        auto* item = new QListWidgetItem(tr("… and %n smaller unreachable group(s)", "", static_cast<int>(scene.unreachableGroupsOmitted)),
                                         warningsList_);
        item->setData(Qt::UserRole, -1);
    }
    if (scene.warnings.empty())
        new QListWidgetItem(tr("No warnings."), warningsList_);
}

void PlanningPanel::showResults(const PlanOutcome& o)
{
    const PlanReport& r = o.plan->report;
    coverage_->setText(tr("%1 % of free cells (%2 of %3)")
                           .arg(num(100.0 * r.coverage, 2), QLocale().toString(static_cast<qulonglong>(r.covered_cells)),
                                QLocale().toString(static_cast<qulonglong>(r.free_cells))));
    areaCoverage_->setText(tr("%1 % of the field's area").arg(num(100.0 * r.area_coverage, 2)));
    length_->setText(tr("%1 m").arg(num(r.length_m, 1)));
    lowerBound_->setText(tr("%1 m (length / bound %2)").arg(num(r.lower_bound_m, 1), num(r.lower_bound_m > 0 ? r.length_m / r.lower_bound_m : 0.0, 3)));
    turns_->setText(QLocale().toString(static_cast<qulonglong>(r.turns)));
    QString eta = tr("%1 at %2 m/s, %3 s per turn").arg(duration(r.estimated_time_s), num(o.params.speed_mps, 2), num(o.params.turnTime_s, 1));
    // A park planned whole can take weeks of driving ("2221 h 05 min" said nothing more).
    if (r.estimated_time_s > kLongMission_s)
        eta += QLatin1Char('\n') + tr("⚠ Longer than %1 hours of driving: split the field into parts the robot can cover in a day.")
                                      .arg(static_cast<int>(kLongMission_s / 3600));
    eta_->setText(eta);
    digest_->setText(QString::fromStdString(r.digest));
    planTime_->setText(tr("%1 ms planning, %2 ms in all (check and map)").arg(num(r.plan_ms, 0), num(o.planWall_ms + o.sceneWall_ms, 0)));
}

void PlanningPanel::setRobotPlanReport(std::optional<PlanReport> report)
{
    robotReport_ = std::move(report);
    showRobotPlan();
}

// isHidden, not isVisible: behind another dock tab the row is not visible but still says it.
QString PlanningPanel::robotPlanText() const { return robotPlanLabel_->isHidden() ? QString() : robotPlanLabel_->text(); }

void PlanningPanel::showRobotPlan()
{
    robotPlanCaption_->setVisible(robotReport_.has_value());
    robotPlanLabel_->setVisible(robotReport_.has_value());
    if (!robotReport_)
        return;
    const PlanReport& r = *robotReport_;
    const QString figures = tr("free cells %1, turns %2, %3 m, digest %4")
                                .arg(QLocale().toString(static_cast<qulonglong>(r.free_cells)),
                                     QLocale().toString(static_cast<qulonglong>(r.turns)), num(r.length_m, 1),
                                     QString::fromStdString(r.digest));
    if (!plan_ || stale_) {
        robotPlanLabel_->setText(figures);
        return;
    }
    const PlanReport& d = plan_->report;
    if (d.digest == r.digest) {
        robotPlanLabel_->setText(tr("This plan: Upload asks the robot to agree to its digest"));
        return;
    }
    const bool sameCells = d.free_cells == r.free_cells && d.covered_cells == r.covered_cells && d.turns == r.turns &&
                           std::abs(d.length_m - r.length_m) < 0.01;
    // The start is not sent (the robot starts at the default start); otherwise the parameters'
    // float32 trip is the only other difference.
    const QString why = startGeo_ ? tr("The robot is not sent the start point picked here.") : QString();
    robotPlanLabel_->setText((sameCells ? tr("The same cells and turns as this plan, another tour (%1).").arg(figures)
                                        : tr("DIFFERS from this plan: %1.").arg(figures)) +
                             (why.isEmpty() ? QString() : QLatin1Char(' ') + why));
}

void PlanningPanel::onWarningClicked(QListWidgetItem* item)
{
    const int k = item ? item->data(Qt::UserRole).toInt() : -1;
    if (k < 0 || k >= static_cast<int>(warnings_->warnings().size()))
        return;
    warnings_->setHighlighted(k);
    emit showOnMap(warnings_->warnings()[static_cast<std::size_t>(k)].sceneRect);
}

void PlanningPanel::pickStart()
{
    if (!view_ || !field_)
        return;
    if (view_->tool() != pickTool_)
        toolBeforePick_ = view_->tool();
    view_->setTool(pickTool_);
    setStatus(pickTool_->hint(), false);
}

void PlanningPanel::endPicking()
{
    if (view_ && view_->tool() == pickTool_)
        view_->setTool(toolBeforePick_);
    toolBeforePick_ = nullptr;
    updateControls();
}

void PlanningPanel::onStartPicked(const GeoPoint& geo)
{
    endPicking();
    setStartPoint(geo);
}

void PlanningPanel::setStartPoint(std::optional<GeoPoint> start)
{
    startGeo_ = start;
    markStale();
    if (start && field_) {
        const Point2 p = field_->frame().toLocal2(*start);
        bool inside = containsPoint(field_->boundary(), p);
        for (const Obstacle& o : field_->obstacles())
            inside = inside && !containsPoint(o.ring, p);
        if (!inside)
            setStatus(tr("Problem: the start you picked is outside the field or inside an obstacle."), true);
    }
}

bool PlanningPanel::exportGeoJson(const QString& path, QString* error)
{
    try {
        if (!plan_ || !plannedField_)
            throw Error(tr("no plan to export: press Plan first").toStdString());
        parkbot::planning::writePlanGeoJson(path.toStdString(), *plannedField_, *plan_, false);
        setStatus(tr("Saved the plan as GeoJSON: %1").arg(path), false);
        return true;
    } catch (const Error& e) {
        const QString msg = tr("Error: cannot export: %1").arg(QString::fromUtf8(e.what()));
        setStatus(msg, true);
        if (error)
            *error = msg;
        return false;
    }
}

bool PlanningPanel::exportQgcPlan(const QString& path, QString* error)
{
    try {
        if (!plan_ || !plannedField_)
            throw Error(tr("no plan to export: press Plan first").toStdString());
        parkbot::planning::QgcPlanOptions o;
        o.cruiseSpeed_mps = plannedParams_.speed_mps;
        parkbot::planning::writeQgcPlan(path.toStdString(), *plannedField_, *plan_, o);
        setStatus(tr("Saved the plan as a QGroundControl mission: %1").arg(path), false);
        return true;
    } catch (const Error& e) {
        const QString msg = tr("Error: cannot export: %1").arg(QString::fromUtf8(e.what()));
        setStatus(msg, true);
        if (error)
            *error = msg;
        return false;
    }
}

void PlanningPanel::exportWithDialog(bool qgc)
{
    const QString path = qgc ? QFileDialog::getSaveFileName(this, tr("Export QGroundControl mission"), QString(),
                                                            tr("QGroundControl plan (*.plan)"))
                             : QFileDialog::getSaveFileName(this, tr("Export plan as GeoJSON"), QString(),
                                                            tr("GeoJSON (*.geojson *.json)"));
    if (path.isEmpty())
        return;
    if (qgc)
        exportQgcPlan(path);
    else
        exportGeoJson(path);
}

} // namespace parkbot::ui::planning
