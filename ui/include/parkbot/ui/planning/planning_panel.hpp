#pragma once
// The planning desk (a dock beside the map): the planner's parameters with units and
// ranges, Plan / Cancel with a progress bar (planning runs on PlanWorker's thread), the
// results (coverage, area coverage, length and lower bound, turns, estimated time, digest,
// plan time), the warnings (unreachable groups with their area, necks narrower than the
// robot, the edge band the camera cannot inspect) and the exports (GeoJSON as
// `parkbot plan --out`, QGroundControl .plan). attachMap() adds the plan's layers and the
// start-picking tool to a MapView.
//
// Main window wiring: the field editor's "field changed" -> setField (std::nullopt plus
// setFieldUnavailable(reason) while the field is invalid or missing); showOnMap(rect) ->
// MapView::fitSceneRect; planReady(plan) -> whatever uploads or records the plan;
// statusMessage(text) -> the status bar.

#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <QRectF>
#include <QWidget>

#include <memory>
#include <optional>

class QLabel;
class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QProgressBar;
class QPushButton;

namespace parkbot::ui::map {
class MapView;
class MapTool;
} // namespace parkbot::ui::map

namespace parkbot::ui::planning {

class CellRasterLayer;
class ClearanceLayer;
class PickStartTool;
class PlanPathLayer;
class PlanWorker;
class PlannerParamsForm;
class WarningsLayer;
struct PlanOutcome;
struct PlanScene;

class PlanningPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlanningPanel(QWidget* parent = nullptr);
    ~PlanningPanel() override;

    /// Adds the layers (clearance, cells (hidden), unreachable, warnings, path) to the view
    /// and uses its frame for the scene; the start tool works on it. Call once.
    void attachMap(map::MapView* view);

    /// The parameters as set in the panel (start in the field's frame when set).
    parkbot::planning::PlannerParams params() const;
    /// Sets the values the parameters box shows (not the start point).
    void setParams(const parkbot::planning::PlannerParams& p);
    /// The robot's mission values (PlannerParamsForm::setRobotDefaults): set, and said to be
    /// what Upload sends.
    void setRobotDefaults(const parkbot::planning::PlannerParams& p);
    const std::optional<Field>& field() const { return field_; }
    /// The last finished plan (may be stale), or null.
    std::shared_ptr<const parkbot::planning::CoveragePlan> plan() const { return plan_; }
    /// The field that plan() was made for.
    const std::optional<Field>& plannedField() const { return plannedField_; }
    bool isPlanning() const;
    /// True when the field or a parameter changed after the last plan.
    bool isStale() const { return stale_; }
    /// Whether Plan can run now, and why not.
    bool canPlan() const { return blockedReason().isEmpty(); }
    QString blockedReason() const;
    QString digest() const;
    std::optional<GeoPoint> startPoint() const { return startGeo_; }

    ClearanceLayer* clearanceLayer() const { return clearance_; }
    CellRasterLayer* cellsLayer() const { return cells_; }
    CellRasterLayer* unreachableLayer() const { return unreachable_; }
    WarningsLayer* warningsLayer() const { return warnings_; }
    PlanPathLayer* pathLayer() const { return path_; }
    PickStartTool* pickStartTool() const { return pickTool_; }
    PlanWorker* worker() const { return worker_; }

    /// The plan the robot will be asked to agree to (the station's plan of the field as the fence
    /// carries it, with the parameters Upload sends), or none: shown beside this plan's results
    /// ("Robot's plan"), saying whether its cells and turns are this plan's.
    void setRobotPlanReport(std::optional<parkbot::planning::PlanReport> report);
    QString robotPlanText() const;

    /// Writes the last plan; false with *error set (also shown in the panel) on failure.
    bool exportGeoJson(const QString& path, QString* error = nullptr);
    bool exportQgcPlan(const QString& path, QString* error = nullptr);

public slots:
    void setField(std::optional<parkbot::Field> field);
    /// No plannable field: Plan is disabled and reason shown (e.g. the editor's first problem).
    void setFieldUnavailable(const QString& reason);
    /// Forgets the plan, its results, layers and start point: another field was opened, so the
    /// last plan is not a stale plan of this field but no plan of it at all.
    void discardPlan();
    void startPlanning();
    void cancelPlanning();
    /// Arms the start tool on the attached map (the next click sets the start).
    void pickStart();
    void setStartPoint(std::optional<parkbot::GeoPoint> start);

signals:
    void planReady(const parkbot::planning::CoveragePlan& plan);
    void planStale();
    /// A parameter changed (the start point is not one: the robot is not sent it).
    void paramsChanged();
    void planFailed(const QString& message);
    void planCancelled();
    void showOnMap(const QRectF& sceneRect);
    void statusMessage(const QString& text);

private:
    void buildUi();
    void markStale();
    void updateControls();
    void onProgress(quint64 job, double fraction);
    void onFinished(std::shared_ptr<const PlanOutcome> outcome);
    void showResults(const PlanOutcome& outcome);
    void applyScene(const PlanScene& scene);
    void onWarningClicked(QListWidgetItem* item);
    void onStartPicked(const parkbot::GeoPoint& geo);
    void endPicking();
    void setStatus(const QString& text, bool problem);
    void showRobotPlan();
    void exportWithDialog(bool qgc);

    std::optional<Field> field_;
    QString unavailableReason_;
    std::optional<GeoPoint> startGeo_;
    std::shared_ptr<const parkbot::planning::CoveragePlan> plan_;
    std::optional<Field> plannedField_;
    parkbot::planning::PlannerParams plannedParams_;
    bool stale_ = false;
    bool blockedShown_ = false; ///< the status line is a "Cannot plan" reason
    quint64 job_ = 0;
    bool sceneJob_ = false;

    map::MapView* view_ = nullptr;
    map::MapTool* toolBeforePick_ = nullptr;
    PlanWorker* worker_ = nullptr;
    PickStartTool* pickTool_ = nullptr;
    ClearanceLayer* clearance_ = nullptr;
    CellRasterLayer* cells_ = nullptr;
    CellRasterLayer* unreachable_ = nullptr;
    WarningsLayer* warnings_ = nullptr;
    PlanPathLayer* path_ = nullptr;

    PlannerParamsForm* paramsForm_ = nullptr;
    std::optional<parkbot::planning::PlanReport> robotReport_;
    QLabel* robotPlanLabel_ = nullptr; ///< the "Robot's plan" row's value
    QLabel* robotPlanCaption_ = nullptr;
    QPushButton* planButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* coverage_ = nullptr;
    QLabel* areaCoverage_ = nullptr;
    QLabel* length_ = nullptr;
    QLabel* lowerBound_ = nullptr;
    QLabel* turns_ = nullptr;
    QLabel* eta_ = nullptr;
    QLineEdit* digest_ = nullptr;
    QLabel* planTime_ = nullptr;
    QListWidget* warningsList_ = nullptr;
    QPushButton* exportGeoJson_ = nullptr;
    QPushButton* exportQgc_ = nullptr;
};

} // namespace parkbot::ui::planning
