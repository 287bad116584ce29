#include "parkbot/comms/station/robot_copy_planner.hpp"

#include "parkbot/comms/vehicle/field_fence.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"
#include "parkbot/core/error.hpp"

#include <QMetaObject>
#include <QThread>

namespace parkbot::comms::station {

RobotCopy planRobotCopy(const Field& field, const planning::PlannerParams& params)
{
    RobotCopy copy{field, params, vehicle::fieldAsTheRobotSeesIt(field), vehicle::asSentOverMavlink(params), {}, {}};
    copy.requestedParams.progress = nullptr;
    copy.params.progress = nullptr;
    planning::PlannerParams p = copy.params;
    p.progress = params.progress;
    copy.plan = std::make_shared<const planning::CoveragePlan>(planning::planCoverage(*copy.field, p));
    return copy;
}

RobotCopyPlanner::RobotCopyPlanner(QObject* parent)
    : QObject(parent)
{
}

RobotCopyPlanner::~RobotCopyPlanner()
{
    cancel();
    for (const QPointer<QThread>& t : threads_)
        if (t) {
            t->wait(); // a cancelled plan stops at its next checkpoint (~50 ms of work)
            delete t;  // its deleteLater needs an event loop that may be gone
        }
}

void RobotCopyPlanner::cancel()
{
    if (cancel_)
        cancel_->store(true);
    cancel_.reset();
    current_ = 0;
}

quint64 RobotCopyPlanner::plan(const Field& field, const planning::PlannerParams& params)
{
    cancel();
    const quint64 job = nextJob_++;
    current_ = job;
    auto flag = std::make_shared<std::atomic<bool>>(false);
    cancel_ = flag;
    planning::PlannerParams p = params;
    p.progress = [flag](double) { return !flag->load(); };
    QThread* thread = QThread::create([this, job, flag, field, p] {
        std::shared_ptr<RobotCopy> copy;
        try {
            copy = std::make_shared<RobotCopy>(planRobotCopy(field, p));
        } catch (const planning::PlanCancelled&) {
            return;
        } catch (const std::exception& e) { // parkbot::Error, or bad_alloc on a field too large
            copy = std::make_shared<RobotCopy>(RobotCopy{field, p, std::nullopt, {}, {}, QString::fromUtf8(e.what())});
            copy->requestedParams.progress = nullptr;
        }
        if (flag->load())
            return;
        // Queued to this object's thread; the destructor waits for this thread first, and
        // Qt drops events still posted to an object when it is deleted.
        QMetaObject::invokeMethod(
            this,
            [this, job, copy] {
                if (job != current_)
                    return; // superseded or cancelled after it finished
                current_ = 0;
                cancel_.reset();
                emit planned(job, copy);
            },
            Qt::QueuedConnection);
    });
    threads_.removeAll(nullptr);
    threads_.append(thread);
    connect(thread, &QThread::finished, thread, &QObject::deleteLater);
    thread->start(QThread::LowPriority);
    return job;
}

} // namespace parkbot::comms::station
