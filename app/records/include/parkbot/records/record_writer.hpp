#pragma once
// The one writer of a records store, on its own thread (std::thread, no Qt): callers hand it
// rows (a mutex-guarded append, microseconds), it commits them in batched transactions at
// least every commitInterval_ms; commitNow() makes everything handed over so far durable
// before it returns (commands and events: committed before they are sent or shown).
//
// A failed commit (disk full, read-only file, I/O error) stops recording: the message goes
// to onFailure once, later rows are dropped and counted, and nothing throws at the caller,
// so whoever supervises the robot keeps going (docs/records.md).

#include "parkbot/records/rows.hpp"
#include "parkbot/records/trial_store.hpp"

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace parkbot::records {

class RecordWriter {
public:
    struct Options {
        int commitInterval_ms = 100;  ///< the longest a handed-over row waits for its commit
        std::size_t maxBatchRows = 50000; ///< commit early when this many rows wait
    };
    /// Called on the writer thread.
    using FailureHandler = std::function<void(const std::string& message)>;
    using CommitHandler = std::function<void(const RowBatch& committed)>;

    /// Takes a writing store (one connection, used only by the writer thread from now on).
    explicit RecordWriter(std::unique_ptr<TrialStore> store);
    RecordWriter(std::unique_ptr<TrialStore> store, Options options);
    /// Commits what is queued, then stops the thread.
    ~RecordWriter();
    RecordWriter(const RecordWriter&) = delete;
    RecordWriter& operator=(const RecordWriter&) = delete;

    void setFailureHandler(FailureHandler h);
    void setCommitHandler(CommitHandler h);

    /// Starts a trial (synchronously, on the writer thread); rows handed over from now on belong
    /// to it. Returns 0 and reports a failure when the store refuses.
    TrialId beginTrial(const TrialHeader& header);
    /// Commits the trial's rows, then completes its row. Returns false after a failure.
    bool endTrial(const TrialEnd& end);
    TrialId trial() const { return trial_.load(); }

    /// Hands a row over (any thread). Dropped (and counted) when no trial is open or after a failure.
    void add(FrameRow r);
    void add(PoseRow r);
    void add(ClassificationRow r);
    void add(DetectionRow r);
    void add(PickupRow r);
    void add(ThumbnailRow r);
    void add(CommandRow r);
    void add(CommandResultRow r);
    void add(EventRow r);
    void add(LinkStatsRow r);
    void add(GroundTruthRow r);

    /// Blocks until every row handed over before the call is committed. Returns false when
    /// recording has failed (the rows are not in the database).
    bool commitNow();
    /// Like commitNow() without waiting: done(true) runs on the writer thread once every row
    /// handed over before the call is committed on the disk, done(false) when recording failed.
    void commitAsync(std::function<void(bool committed)> done);

    bool failed() const { return failed_.load(); }
    std::string failure() const;
    std::uint64_t droppedRows() const { return dropped_.load(); }
    std::uint64_t committedRows() const { return committedRows_.load(); }
    std::uint64_t commits() const { return commits_.load(); }

    /// Runs fn on the writer thread with the store, synchronously (trial-level operations
    /// such as notes; never for rows). Returns false and reports when fn throws.
    bool withStore(const std::function<void(TrialStore&)>& fn);

private:
    template <class R> void push(std::vector<R> RowBatch::*member, R&& r);
    void run();
    void fail(const std::string& message);

    std::unique_ptr<TrialStore> store_;
    Options options_;
    mutable std::mutex mutex_;
    std::condition_variable wake_, done_;
    RowBatch pending_;
    std::uint64_t handedOver_ = 0; ///< sequence of rows handed over
    std::uint64_t committedSeq_ = 0;
    bool urgent_ = false, stop_ = false;
    std::function<void()> task_; ///< a withStore() job waiting for the thread
    std::vector<std::pair<std::uint64_t, std::function<void(bool)>>> waiters_; ///< commitAsync: sequence, callback
    std::uint64_t taskSeq_ = 0, taskDone_ = 0;
    std::atomic<TrialId> trial_{0};
    std::atomic<bool> failed_{false};
    std::string failure_;
    std::atomic<std::uint64_t> dropped_{0}, committedRows_{0}, commits_{0};
    FailureHandler onFailure_;
    CommitHandler onCommit_;
    std::thread thread_;
};

} // namespace parkbot::records
