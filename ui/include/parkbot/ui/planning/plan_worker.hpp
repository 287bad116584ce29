#pragma once
// Plans off the GUI thread: planCoverage and buildPlanScene run on a QThread of their
// own; progress and the outcome come back to the GUI thread as signals (queued), so the
// GUI only hands finished data to the layers. One job at a time: a new one cancels the
// one before (cooperatively, through PlannerParams::progress); the destructor cancels
// and waits.

#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_planner.hpp"
#include "parkbot/ui/map/map_frame.hpp"
#include "parkbot/ui/planning/plan_scene.hpp"

#include <QObject>
#include <QPointer>
#include <QString>

#include <atomic>
#include <memory>

class QThread;

namespace parkbot::ui::planning {

struct PlanOutcome {
    quint64 job = 0;
    Field field;                                    ///< the field as planned
    parkbot::planning::PlannerParams params;        ///< without the progress callback
    std::shared_ptr<const parkbot::planning::CoveragePlan> plan; ///< null on error or cancel
    std::shared_ptr<const PlanScene> scene;
    QString error;                                  ///< the planner's message, when it failed
    bool cancelled = false;
    double planWall_ms = 0;                         ///< planCoverage, wall time
    double sceneWall_ms = 0;                        ///< buildPlanScene, wall time
};

class PlanWorker : public QObject {
    Q_OBJECT
public:
    explicit PlanWorker(QObject* parent = nullptr);
    ~PlanWorker() override;

    /// Starts planning (cancelling a running job); returns the job's number.
    quint64 plan(const Field& field, parkbot::planning::PlannerParams params, const map::MapFrame& frame);
    /// Rebuilds only the scene of a finished plan for another map frame.
    quint64 rebuildScene(const Field& field, std::shared_ptr<const parkbot::planning::CoveragePlan> plan,
                         const parkbot::planning::PlannerParams& params, const map::MapFrame& frame);
    /// Asks the running job to stop; finished() follows with cancelled = true.
    void cancel();
    bool isBusy() const { return running_ > 0; }
    /// Waits for the running jobs to end (tests, shutdown), at most timeout_ms.
    bool wait(int timeout_ms = 30000);

signals:
    void progress(quint64 job, double fraction);
    void finished(std::shared_ptr<const parkbot::ui::planning::PlanOutcome> outcome);

private:
    quint64 launch(std::function<void(PlanOutcome&, const std::function<bool(double)>&)> work, Field field,
                   parkbot::planning::PlannerParams params);

    quint64 nextJob_ = 1;
    int running_ = 0;
    std::shared_ptr<std::atomic<bool>> cancel_;
    QList<QPointer<QThread>> threads_;
};

} // namespace parkbot::ui::planning
