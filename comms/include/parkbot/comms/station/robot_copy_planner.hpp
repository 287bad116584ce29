#pragma once
// Plans the robot's copy of a field (the field after its trip through the fence items, the
// parameters after float32: what the robot itself plans) on a thread of its own. The station
// re-planned it on the GUI thread at every field edit and parameter step, which froze the window
// for seconds on a 50 ha field. One job at a time: a new one cancels the one before at its next
// progress checkpoint, and only the newest job's outcome is reported.

#include "parkbot/field/field.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <QList>
#include <QObject>
#include <QPointer>
#include <QString>

#include <atomic>
#include <memory>
#include <optional>

class QThread;

namespace parkbot::comms::station {

/// What a job made: the robot's copy and its plan, or why the robot cannot plan it.
struct RobotCopy {
    Field requestedField;                     ///< as given (Upload sends this one)
    planning::PlannerParams requestedParams;  ///< as given
    std::optional<Field> field;               ///< fieldAsTheRobotSeesIt(requestedField)
    planning::PlannerParams params;           ///< asSentOverMavlink(requestedParams)
    std::shared_ptr<const planning::CoveragePlan> plan; ///< null when error is set
    QString error;                            ///< the planner's refusal, in its words
};

/// Plans the robot's copy synchronously (throws parkbot::Error as planCoverage does).
RobotCopy planRobotCopy(const Field& field, const planning::PlannerParams& params);

class RobotCopyPlanner : public QObject {
    Q_OBJECT
public:
    explicit RobotCopyPlanner(QObject* parent = nullptr);
    /// Cancels the job under way and waits for its thread (a thread must not outlive this).
    ~RobotCopyPlanner() override;

    /// Starts a job (cancelling the one before); returns its number (> 0).
    quint64 plan(const Field& field, const planning::PlannerParams& params);
    /// Drops the job under way: its outcome is never reported.
    void cancel();
    bool busy() const { return current_ != 0; }

signals:
    /// The newest job's outcome (a cancelled job reports nothing).
    void planned(quint64 job, std::shared_ptr<const parkbot::comms::station::RobotCopy> copy);

private:
    quint64 current_ = 0; ///< the job whose outcome is wanted, 0 none
    quint64 nextJob_ = 1;
    std::shared_ptr<std::atomic<bool>> cancel_;
    QList<QPointer<QThread>> threads_;
};

} // namespace parkbot::comms::station
