#include "parkbot/ui/planning/plan_worker.hpp"

#include <QDeadlineTimer>
#include <QMetaObject>
#include <QThread>

#include <chrono>

namespace parkbot::ui::planning {

using parkbot::planning::CoveragePlan;
using parkbot::planning::PlannerParams;

namespace {
double msSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

PlanWorker::PlanWorker(QObject* parent)
    : QObject(parent)
{
}

PlanWorker::~PlanWorker()
{
    cancel();
    wait(60000);
}

void PlanWorker::cancel()
{
    if (cancel_)
        cancel_->store(true);
}

bool PlanWorker::wait(int timeout_ms)
{
    QDeadlineTimer deadline(timeout_ms);
    for (const QPointer<QThread>& t : threads_)
        if (t && !t->wait(deadline))
            return false;
    return true;
}

quint64 PlanWorker::launch(std::function<void(PlanOutcome&, const std::function<bool(double)>&)> work, Field field,
                           PlannerParams params)
{
    cancel(); // one job at a time: the one before gives up at its next checkpoint
    const quint64 job = nextJob_++;
    auto flag = std::make_shared<std::atomic<bool>>(false);
    cancel_ = flag;
    ++running_;
    params.progress = nullptr;
    QThread* thread = QThread::create([this, job, flag, work = std::move(work), field = std::move(field), params]() mutable {
        auto outcome = std::make_shared<PlanOutcome>(PlanOutcome{job, std::move(field), params, {}, {}, {}, false, 0, 0});
        // Progress goes to the GUI thread at most once per percent.
        int lastPercent = -1;
        const std::function<bool(double)> progress = [&](double fraction) {
            const int percent = static_cast<int>(fraction * 100.0);
            if (percent != lastPercent) {
                lastPercent = percent;
                QMetaObject::invokeMethod(this, [this, job, fraction] { emit this->progress(job, fraction); },
                                          Qt::QueuedConnection);
            }
            return !flag->load();
        };
        try {
            work(*outcome, progress);
        } catch (const parkbot::planning::PlanCancelled&) {
            outcome->cancelled = true;
        } catch (const Error& e) {
            outcome->error = QString::fromUtf8(e.what());
        } catch (const std::exception& e) {
            outcome->error = QString::fromUtf8(e.what());
        }
        if (flag->load() && !outcome->plan)
            outcome->cancelled = true;
        QMetaObject::invokeMethod(
            this,
            [this, outcome] {
                --running_;
                emit finished(outcome);
            },
            Qt::QueuedConnection);
    });
    threads_.removeAll(nullptr);
    threads_.append(thread);
    connect(thread, &QThread::finished, thread, &QObject::deleteLater);
    thread->start(QThread::LowPriority);
    return job;
}

quint64 PlanWorker::plan(const Field& field, PlannerParams params, const map::MapFrame& frame)
{
    return launch(
        [frame](PlanOutcome& out, const std::function<bool(double)>& progress) {
            PlannerParams p = out.params;
            p.progress = progress;
            const auto t0 = std::chrono::steady_clock::now();
            auto plan = std::make_shared<CoveragePlan>(parkbot::planning::planCoverage(out.field, p));
            out.planWall_ms = msSince(t0);
            if (!progress(1.0))
                throw parkbot::planning::PlanCancelled();
            const auto t1 = std::chrono::steady_clock::now();
            out.scene = std::make_shared<PlanScene>(buildPlanScene(out.field, *plan, frame));
            out.sceneWall_ms = msSince(t1);
            out.plan = std::move(plan);
        },
        field, std::move(params));
}

quint64 PlanWorker::rebuildScene(const Field& field, std::shared_ptr<const CoveragePlan> plan, const PlannerParams& params,
                                 const map::MapFrame& frame)
{
    return launch(
        [frame, plan](PlanOutcome& out, const std::function<bool(double)>&) {
            const auto t1 = std::chrono::steady_clock::now();
            out.scene = std::make_shared<PlanScene>(buildPlanScene(out.field, *plan, frame));
            out.sceneWall_ms = msSince(t1);
            out.plan = plan;
        },
        field, params);
}

} // namespace parkbot::ui::planning
