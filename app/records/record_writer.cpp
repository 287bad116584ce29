#include "parkbot/records/record_writer.hpp"

#include "parkbot/core/error.hpp"

#include <chrono>

namespace parkbot::records {

RecordWriter::RecordWriter(std::unique_ptr<TrialStore> store)
    : RecordWriter(std::move(store), Options{})
{
}

RecordWriter::RecordWriter(std::unique_ptr<TrialStore> store, Options options)
    : store_(std::move(store))
    , options_(options)
{
    thread_ = std::thread([this] { run(); });
}

RecordWriter::~RecordWriter()
{
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void RecordWriter::setFailureHandler(FailureHandler h)
{
    std::lock_guard lock(mutex_);
    onFailure_ = std::move(h);
}

void RecordWriter::setCommitHandler(CommitHandler h)
{
    std::lock_guard lock(mutex_);
    onCommit_ = std::move(h);
}

std::string RecordWriter::failure() const
{
    std::lock_guard lock(mutex_);
    return failure_;
}

template <class R> void RecordWriter::push(std::vector<R> RowBatch::*member, R&& r)
{
    if (failed_.load(std::memory_order_relaxed) || trial_.load(std::memory_order_relaxed) == 0) {
        dropped_.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    bool full = false;
    {
        std::lock_guard lock(mutex_);
        (pending_.*member).push_back(std::move(r));
        ++handedOver_;
        full = pending_.size() >= options_.maxBatchRows;
    }
    if (full)
        wake_.notify_one();
}

void RecordWriter::add(FrameRow r) { push(&RowBatch::frames, std::move(r)); }
void RecordWriter::add(PoseRow r) { push(&RowBatch::poses, std::move(r)); }
void RecordWriter::add(ClassificationRow r) { push(&RowBatch::classifications, std::move(r)); }
void RecordWriter::add(DetectionRow r) { push(&RowBatch::detections, std::move(r)); }
void RecordWriter::add(PickupRow r) { push(&RowBatch::pickups, std::move(r)); }
void RecordWriter::add(ThumbnailRow r) { push(&RowBatch::thumbnails, std::move(r)); }
void RecordWriter::add(CommandRow r) { push(&RowBatch::commands, std::move(r)); }
void RecordWriter::add(CommandResultRow r) { push(&RowBatch::commandResults, std::move(r)); }
void RecordWriter::add(EventRow r) { push(&RowBatch::events, std::move(r)); }
void RecordWriter::add(LinkStatsRow r) { push(&RowBatch::linkStats, std::move(r)); }
void RecordWriter::add(GroundTruthRow r) { push(&RowBatch::groundTruth, std::move(r)); }

bool RecordWriter::commitNow()
{
    std::unique_lock lock(mutex_);
    if (failed_)
        return false;
    const std::uint64_t target = handedOver_;
    if (committedSeq_ >= target)
        return true;
    urgent_ = true;
    wake_.notify_one();
    done_.wait(lock, [&] { return committedSeq_ >= target || failed_; });
    return !failed_;
}

void RecordWriter::commitAsync(std::function<void(bool committed)> done)
{
    {
        std::lock_guard lock(mutex_);
        if (!failed_) {
            waiters_.emplace_back(handedOver_, std::move(done));
            urgent_ = true;
            wake_.notify_one();
            return;
        }
    }
    done(false);
}

bool RecordWriter::withStore(const std::function<void(TrialStore&)>& fn)
{
    std::unique_lock lock(mutex_);
    if (failed_)
        return false;
    bool ok = true, ran = false;
    std::string error;
    // The job runs on the writer thread after the rows handed over before it are committed.
    done_.wait(lock, [&] { return !task_ || failed_; });
    if (failed_)
        return false;
    const std::uint64_t seq = ++taskSeq_;
    task_ = [this, &fn, &ok, &ran, &error] {
        ran = true;
        try {
            fn(*store_);
        } catch (const std::exception& e) {
            ok = false;
            error = e.what();
        }
    };
    urgent_ = true;
    wake_.notify_one();
    done_.wait(lock, [&] { return taskDone_ >= seq || failed_; });
    if (!ran)
        return false;
    lock.unlock();
    if (!ok)
        fail(error);
    return ok;
}

TrialId RecordWriter::beginTrial(const TrialHeader& header)
{
    TrialId id = 0;
    if (!withStore([&](TrialStore& s) { id = s.beginTrial(header); }))
        return 0;
    trial_ = id;
    return id;
}

bool RecordWriter::endTrial(const TrialEnd& end)
{
    const TrialId id = trial_.load();
    if (id == 0)
        return false;
    const bool ok = commitNow() && withStore([&](TrialStore& s) { s.endTrial(id, end); });
    trial_ = 0;
    return ok;
}

void RecordWriter::fail(const std::string& message)
{
    FailureHandler handler;
    {
        std::lock_guard lock(mutex_);
        if (failed_)
            return;
        failed_ = true;
        failure_ = message;
        handler = onFailure_;
        dropped_ += pending_.size();
        pending_ = RowBatch{};
    }
    done_.notify_all();
    if (handler)
        handler(message);
}

void RecordWriter::run()
{
    using Clock = std::chrono::steady_clock;
    auto lastCommit = Clock::now();
    std::unique_lock lock(mutex_);
    for (;;) {
        const auto deadline = lastCommit + std::chrono::milliseconds(options_.commitInterval_ms);
        wake_.wait_until(lock, deadline, [&] {
            return stop_ || urgent_ || task_ || pending_.size() >= options_.maxBatchRows;
        });
        if (failed_ && !waiters_.empty()) { // answer waiters that came after the failure
            auto late = std::move(waiters_);
            waiters_.clear();
            lock.unlock();
            for (auto& w : late)
                w.second(false);
            lock.lock();
        }
        const bool due = Clock::now() >= deadline;
        if (!(stop_ || urgent_ || task_ || due || pending_.size() >= options_.maxBatchRows))
            continue;
        const bool reachDisk = urgent_ || task_ != nullptr || stop_ || !waiters_.empty(); // someone waits for it
        urgent_ = false;
        RowBatch batch;
        std::swap(batch, pending_);
        batch.trial = trial_.load();
        const std::uint64_t seq = handedOver_;
        auto task = std::move(task_);
        task_ = nullptr;
        const bool failedBefore = failed_.load();
        lock.unlock();
        lastCommit = Clock::now();
        bool ok = true;
        if (!batch.empty() && !failedBefore) {
            try {
                store_->append(batch, reachDisk);
            } catch (const std::exception& e) {
                ok = false;
                dropped_ += batch.size();
                fail(std::string("recording stopped: ") + e.what());
            }
            if (ok) {
                committedRows_ += batch.size();
                ++commits_;
                CommitHandler handler;
                {
                    std::lock_guard g(mutex_);
                    handler = onCommit_;
                }
                if (handler)
                    handler(batch);
            }
        }
        if (task && ok && !failed_)
            task();
        lock.lock();
        if (ok)
            committedSeq_ = std::max(committedSeq_, seq);
        std::vector<std::function<void(bool)>> answered;
        for (auto it = waiters_.begin(); it != waiters_.end();)
            if (failed_ || it->first <= committedSeq_) {
                answered.push_back(std::move(it->second));
                it = waiters_.erase(it);
            } else {
                ++it;
            }
        if (!answered.empty()) {
            const bool committed = !failed_;
            lock.unlock();
            for (auto& f : answered)
                f(committed);
            lock.lock();
        }
        if (task)
            taskDone_ = taskSeq_;
        done_.notify_all();
        if (stop_ && pending_.empty() && !task_)
            return;
    }
}

} // namespace parkbot::records
