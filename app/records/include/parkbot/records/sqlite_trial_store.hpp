#pragma once
// The embedded TrialStore: one SQLite file (WAL). A writing store migrates the schema and
// recovers interrupted trials when it opens; a reading store (readOnly) opens its own
// connection, never writes, and never holds a read transaction between calls (every query
// materialises its rows), so a long-lived review window cannot pin the WAL (docs/records.md).

#include "parkbot/records/database.hpp"
#include "parkbot/records/trial_store.hpp"

#include <memory>

namespace parkbot::records {

struct SqliteStoreOptions {
    bool readOnly = false;
    /// synchronous=FULL for every commit; false (the default): FULL only for append(.., reachDisk)
    /// (commands, events, trial rows), NORMAL (WAL: safe against a killed process, no fsync per
    /// commit) for telemetry batches.
    bool synchronousFull = false;
    /// >0: PRAGMA max_page_count, a quota; reaching it fails like a full disk (SQLITE_FULL).
    long long maxPageCount = 0;
    /// Run recoverInterrupted() when a writing store opens.
    bool recoverOnOpen = true;
};

class SqliteTrialStore final : public TrialStore {
public:
    /// Throws parkbot::Error naming the file (cannot open, read-only, not a database, newer schema).
    explicit SqliteTrialStore(const std::string& path, SqliteStoreOptions options = {});
    ~SqliteTrialStore() override;

    Database& database() { return *db_; }
    const std::string& path() const { return db_->path(); }
    /// The database file and its -wal, -shm and -journal companions.
    std::vector<std::string> storageFiles() const override;
    /// The trials recoverInterrupted() found when this store opened.
    const std::vector<TrialId>& recoveredOnOpen() const { return recovered_; }

    TrialId beginTrial(const TrialHeader& header) override;
    void append(const RowBatch& batch, bool reachDisk) override;
    using TrialStore::append;
    void endTrial(TrialId id, const TrialEnd& end) override;
    std::vector<TrialId> recoverInterrupted() override;
    void setNote(TrialId id, const std::string& text) override;
    void setThresholds(TrialId id, const std::string& json) override;
    std::int64_t fieldVersionFor(const std::string& name, const std::string& geojson, double area_m2) override;
    std::int64_t planFor(const PlanRecord& plan) override; // plan_records.cpp
    void setOperatorTruth(TrialId id, const GroundTruthRow& truth, const std::vector<GroundTruthItemRow>& items) override;
    void deleteTrial(TrialId id) override;

    std::vector<TrialRow> listTrials(const TrialFilter& filter = {}) const override;
    std::optional<TrialRow> trial(TrialId id) const override;
    TrialCounts counts(TrialId id) const override;
    std::optional<std::pair<std::int64_t, std::int64_t>> timeSpan(TrialId id) const override;
    std::optional<PoseRow> poseAt(TrialId id, std::int64_t t_us) const override;
    std::optional<ClassificationRow> classificationAt(TrialId id, std::int64_t t_us) const override;
    std::optional<LinkStatsRow> linkStatsAt(TrialId id, std::int64_t t_us) const override;
    std::vector<TrackPoint> track(TrialId id, std::int64_t from_us, std::int64_t to_us) const override;
    std::vector<PoseRow> poses(TrialId id, std::int64_t from_us, std::int64_t to_us, int stride = 1) const override;
    std::vector<ClassificationRow> classifications(TrialId id, std::int64_t from_us, std::int64_t to_us) const override;
    std::vector<EventRow> events(TrialId id, std::int64_t from_us, std::int64_t to_us) const override;
    std::vector<LinkStatsRow> linkStats(TrialId id, std::int64_t from_us, std::int64_t to_us) const override;
    std::vector<Detection> detections(TrialId id, bool withThumbnails = false) const override;
    std::vector<std::uint8_t> thumbnail(TrialId id, std::int64_t detectionId) const override;
    std::vector<Command> commands(TrialId id) const override;
    std::vector<GroundTruthRow> groundTruth(TrialId id) const override;
    std::vector<GroundTruthItemRow> groundTruthItems(TrialId id) const override;
    void forEachFrame(TrialId id, const std::function<void(const FrameRow&)>& visit) const override;

    /// PRAGMA wal_checkpoint(TRUNCATE) when no reader is in the way; returns whether it completed.
    bool checkpoint();

private:
    struct Inserts; ///< the prepared statements of the ingest path
    void requireWritable(const char* what);
    /// Table IV (and duration, when the trial has none) from a truth row: a simulation's
    /// end-of-trial truth only where the trial has no figures; the operator's count
    /// (replaceRecorded) over whatever was recorded.
    void setFiguresFromTruth(TrialId id, const GroundTruthRow& truth, bool replaceRecorded = false);
    void setSynchronousFull(bool full);
    std::int64_t robotId(const std::string& name, int sysid);

    std::unique_ptr<Database> db_;
    SqliteStoreOptions options_;
    std::unique_ptr<Inserts> inserts_;
    std::vector<TrialId> recovered_;
    bool syncFull_ = false; ///< the connection's current PRAGMA synchronous
};

} // namespace parkbot::records
