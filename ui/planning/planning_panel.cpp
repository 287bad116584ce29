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

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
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

QString duration(double seconds)
{
    const auto total = static_cast<long long>(std::llround(seconds / 60.0));
    if (total < 60)
        return PlanningPanel::tr("%1 min").arg(total);
    return PlanningPanel::tr("%1 h %2 min").arg(total / 60).arg(total % 60, 2, 10, QLatin1Char('0'));
}

QDoubleSpinBox* spin(QWidget* parent, const char* name, double lo, double hi, double step, int decimals, double value,
                     const QString& suffix, const QString& tip)
{
    auto* s = new QDoubleSpinBox(parent);
    s->setObjectName(QLatin1String(name));
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    s->setValue(value);
    s->setSuffix(suffix);
    s->setToolTip(tip);
    s->setAccelerated(true);
    return s;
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

    auto* paramsBox = new QGroupBox(tr("Parameters"), this);
    auto* form = new QFormLayout(paramsBox);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    cellSpin_ = spin(paramsBox, "cellSpin", 0.06, 5.0, 0.05, 2, 0.3, tr(" m"),
                     tr("Cell size = side of the camera's detection zone, metres (0.06 to 5)"));
    form->addRow(tr("&Cell size:"), cellSpin_);
    patternCombo_ = new QComboBox(paramsBox);
    patternCombo_->setObjectName(QStringLiteral("patternCombo"));
    patternCombo_->addItem(tr("Scan (straight lanes)"), QStringLiteral("scan"));
    patternCombo_->addItem(tr("Spiral"), QStringLiteral("spiral"));
    patternCombo_->setToolTip(tr("Scan: lanes along the lane direction, few turns. Spiral: Spiral-STC."));
    form->addRow(tr("&Pattern:"), patternCombo_);
    angleSpin_ = spin(paramsBox, "angleSpin", -180.0, 180.0, 5.0, 1, 0.0, tr(" °"),
                      tr("Lane direction, degrees counter-clockwise from east (-180 to 180)"));
    autoAngle_ = new QCheckBox(tr("&Auto"), paramsBox);
    autoAngle_->setObjectName(QStringLiteral("autoAngleCheck"));
    autoAngle_->setToolTip(tr("Try the boundary's edge directions and a sweep; keep the grid with most cells and fewest runs"));
    auto* angleRow = new QHBoxLayout;
    angleRow->addWidget(angleSpin_, 1);
    angleRow->addWidget(autoAngle_);
    // A label of our own for the row: addRow(QString, QLayout) has no buddy to give Alt+G to.
    auto* angleLabel = new QLabel(tr("Lane an&gle:"), paramsBox);
    angleLabel->setBuddy(angleSpin_);
    form->addRow(angleLabel, angleRow);
    clearanceSpin_ = spin(paramsBox, "clearanceSpin", 0.0, 2.0, 0.05, 2, parkbot::planning::kDefaultClearance_m, tr(" m"),
                          tr("Extra distance kept from boundary and obstacles: half the robot's width minus half "
                             "the detection zone, metres (0 to 2)"));
    form->addRow(tr("C&learance:"), clearanceSpin_);
    robotWidthLabel_ = new QLabel(paramsBox);
    robotWidthLabel_->setObjectName(QStringLiteral("robotWidthLabel"));
    form->addRow(tr("Robot width:"), robotWidthLabel_);
    startLabel_ = new QLabel(paramsBox);
    startLabel_->setObjectName(QStringLiteral("startLabel"));
    startLabel_->setWordWrap(true);
    pickStartButton_ = new QPushButton(tr("Pick on &map"), paramsBox);
    pickStartButton_->setObjectName(QStringLiteral("pickStartButton"));
    pickStartButton_->setToolTip(tr("Click the robot's position on the map; the tour starts and ends at the free cell nearest to it"));
    clearStartButton_ = new QPushButton(tr("&Default"), paramsBox);
    clearStartButton_->setObjectName(QStringLiteral("clearStartButton"));
    clearStartButton_->setToolTip(tr("Start at the free cell nearest the first boundary vertex (largest connected part)"));
    auto* startRow = new QHBoxLayout;
    startRow->addWidget(pickStartButton_);
    startRow->addWidget(clearStartButton_);
    form->addRow(tr("Start:"), startLabel_);
    form->addRow(QString(), startRow);
    speedSpin_ = spin(paramsBox, "speedSpin", 0.05, 5.0, 0.05, 2, 0.5, tr(" m/s"),
                      tr("Driving speed for the time estimate, m/s (0.05 to 5)"));
    form->addRow(tr("&Speed:"), speedSpin_);
    turnTimeSpin_ = spin(paramsBox, "turnTimeSpin", 0.0, 60.0, 0.5, 1, 3.0, tr(" s"),
                         tr("Time per turn for the time estimate, seconds (0 to 60)"));
    form->addRow(tr("&Turn time:"), turnTimeSpin_);
    top->addWidget(paramsBox);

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
    digest_->setToolTip(tr("Plan digest: the same field and parameters give the same digest on station and robot"));
    results->addRow(tr("Coverage:"), coverage_);
    results->addRow(tr("Area coverage:"), areaCoverage_);
    results->addRow(tr("Length:"), length_);
    results->addRow(tr("Lower bound:"), lowerBound_);
    results->addRow(tr("Turns:"), turns_);
    results->addRow(tr("Estimated time:"), eta_);
    results->addRow(tr("Digest:"), digest_);
    results->addRow(tr("Plan time:"), planTime_);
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

    for (QDoubleSpinBox* s : {cellSpin_, angleSpin_, clearanceSpin_, speedSpin_, turnTimeSpin_})
        connect(s, &QDoubleSpinBox::valueChanged, this, &PlanningPanel::markStale);
    connect(patternCombo_, &QComboBox::currentIndexChanged, this, &PlanningPanel::markStale);
    connect(autoAngle_, &QCheckBox::toggled, this, &PlanningPanel::markStale);
    connect(planButton_, &QPushButton::clicked, this, &PlanningPanel::startPlanning);
    connect(cancelButton_, &QPushButton::clicked, this, &PlanningPanel::cancelPlanning);
    connect(pickStartButton_, &QPushButton::clicked, this, &PlanningPanel::pickStart);
    connect(clearStartButton_, &QPushButton::clicked, this, [this] { setStartPoint(std::nullopt); });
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
        pickStartButton_->setEnabled(false);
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
    PlannerParams p;
    p.cell_m = cellSpin_->value();
    p.pattern = parkbot::planning::patternFromName(patternCombo_->currentData().toString().toStdString());
    p.autoAngle = autoAngle_->isChecked();
    p.angle_deg = angleSpin_->value();
    p.clearance_m = clearanceSpin_->value();
    p.speed_mps = speedSpin_->value();
    p.turnTime_s = turnTimeSpin_->value();
    if (startGeo_ && field_)
        p.start = field_->frame().toLocal2(*startGeo_);
    return p;
}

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
    angleSpin_->setEnabled(!autoAngle_->isChecked());
    const bool havePlan = plan_ && plannedField_;
    exportGeoJson_->setEnabled(havePlan && !busy);
    exportQgc_->setEnabled(havePlan && !busy);
    robotWidthLabel_->setText(tr("%1 m (cell + 2 × clearance)").arg(num(robotWidth_m(cellSpin_->value(), clearanceSpin_->value()), 2)));
    startLabel_->setText(startGeo_ ? tr("%1, %2 (picked on the map)").arg(num(startGeo_->lat_deg, 7), num(startGeo_->lon_deg, 7))
                                   : tr("Default (nearest the first boundary vertex)"));
    pickStartButton_->setEnabled(view_ != nullptr && field_.has_value());
    clearStartButton_->setEnabled(startGeo_.has_value());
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
    emit planReady(*plan_);
}

void PlanningPanel::applyScene(const PlanScene& scene)
{
    clearance_->setBand(scene.clearanceBand, scene.clearance_m);
    const double cell = plan_ ? plan_->report.cell_m : cellSpin_->value();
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
    eta_->setText(tr("%1 at %2 m/s, %3 s per turn").arg(duration(r.estimated_time_s), num(o.params.speed_mps, 2), num(o.params.turnTime_s, 1)));
    digest_->setText(QString::fromStdString(r.digest));
    planTime_->setText(tr("%1 ms planning, %2 ms in all (check and map)").arg(num(r.plan_ms, 0), num(o.planWall_ms + o.sceneWall_ms, 0)));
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
