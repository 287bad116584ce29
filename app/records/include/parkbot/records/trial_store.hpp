#pragma once
// The records store behind one interface (issue 12): the station, `parkbot trial`, the review
// GUI and the CLI talk only to TrialStore, so a shared server backend (PostgreSQL: the SQL in
// sqlite_trial_store*.cpp is plain SQL-92 with positional parameters and no SQLite-only
// functions in the stream queries) can be added without touching them. SqliteTrialStore is
// the embedded default. One store object is one connection: use it from one thread at a time
// (the RecordWriter owns its own; readers open their own and never block the writer).
//
// Times: t_us microseconds since the UNIX epoch (UTC). Every method throws parkbot::Error
// with the database and what failed.

#include "parkbot/records/rows.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace parkbot::records {

struct PlanRecord; // plan_record.hpp

class TrialStore {
public:
    virtual ~TrialStore() = default;

    // --- writing ---------------------------------------------------------------------------
    /// Creates the trial's row (outcome empty: recording) owned by this process; returns its id.
    virtual TrialId beginTrial(const TrialHeader& header) = 0;
    /// Writes the batch in one transaction (all rows or none). reachDisk: the commit returns
    /// only once the rows are on the disk (power-cut safe: commands, events); otherwise they
    /// survive a killed process at once and a power cut from the next synced commit on.
    virtual void append(const RowBatch& batch, bool reachDisk) = 0;
    void append(const RowBatch& batch) { append(batch, true); }
    /// Completes the trial's row. Throws when there is no such trial.
    virtual void endTrial(TrialId id, const TrialEnd& end) = 0;
    /// Marks every trial still "recording" whose recording process is gone as interrupted, its
    /// end time its last row's; returns their ids. Runs when a writing store opens.
    virtual std::vector<TrialId> recoverInterrupted() = 0;
    virtual void setNote(TrialId id, const std::string& text) = 0;
    /// The decision thresholds the robot ran the trial with (JSON), when it reports them after
    /// the trial's row was written (the station opens a trial at the upload, the robot names its
    /// rule at arming).
    virtual void setThresholds(TrialId id, const std::string& json) = 0;
    /// The field library's version of this field (field_versions.id): its latest version when
    /// that has the same GeoJSON, else a new version saved now.
    virtual std::int64_t fieldVersionFor(const std::string& name, const std::string& geojson, double area_m2) = 0;
    /// The plans row of this plan (the same plan again: its existing row), for TrialHeader::planId.
    /// A store without plans returns 0.
    virtual std::int64_t planFor(const PlanRecord& plan)
    {
        (void)plan;
        return 0;
    }
    /// Operator-entered truth (replaces earlier operator truth of the trial).
    virtual void setOperatorTruth(TrialId id, const GroundTruthRow& truth, const std::vector<GroundTruthItemRow>& items) = 0;
    /// Deletes the trial and all its rows; throws when there is no such trial.
    virtual void deleteTrial(TrialId id) = 0;

    // --- reading (the review GUI and the CLI) ---------------------------------------------
    /// Trials newest first, filtered (all filters combine with AND).
    virtual std::vector<TrialRow> listTrials(const TrialFilter& filter = {}) const = 0;
    virtual std::optional<TrialRow> trial(TrialId id) const = 0;
    virtual TrialCounts counts(TrialId id) const = 0;
    /// First and last t_us of the trial's streams (nullopt: no rows yet).
    virtual std::optional<std::pair<std::int64_t, std::int64_t>> timeSpan(TrialId id) const = 0;

    /// "Latest value at or before t": the replay's seek (index trial_id, t_us).
    virtual std::optional<PoseRow> poseAt(TrialId id, std::int64_t t_us) const = 0;
    virtual std::optional<ClassificationRow> classificationAt(TrialId id, std::int64_t t_us) const = 0;
    virtual std::optional<LinkStatsRow> linkStatsAt(TrialId id, std::int64_t t_us) const = 0;

    /// Rows with from_us <= t_us <= to_us, time order; stride > 1 keeps every stride-th pose
    /// (plots over a long trial).
    /// The track for the map: positions only, cheap to load for a whole trial.
    struct TrackPoint {
        std::int64_t t_us;
        double lat_deg, lon_deg;
    };
    virtual std::vector<TrackPoint> track(TrialId id, std::int64_t from_us, std::int64_t to_us) const = 0;
    virtual std::vector<PoseRow> poses(TrialId id, std::int64_t from_us, std::int64_t to_us, int stride = 1) const = 0;
    virtual std::vector<ClassificationRow> classifications(TrialId id, std::int64_t from_us, std::int64_t to_us) const = 0;
    virtual std::vector<EventRow> events(TrialId id, std::int64_t from_us, std::int64_t to_us) const = 0;
    virtual std::vector<LinkStatsRow> linkStats(TrialId id, std::int64_t from_us, std::int64_t to_us) const = 0;
    /// Detections with their pickup outcome (outcome empty: none reported); thumbnails only
    /// when withThumbnails (the list loads them lazily through thumbnail()).
    struct Detection {
        DetectionRow row;
        std::string outcome;
        std::optional<std::int64_t> pickup_t_us;
        bool hasThumbnail = false;
    };
    virtual std::vector<Detection> detections(TrialId id, bool withThumbnails = false) const = 0;
    virtual std::vector<std::uint8_t> thumbnail(TrialId id, std::int64_t detectionId) const = 0;
    struct Command {
        CommandRow row;
        std::optional<CommandResultRow> result;
    };
    virtual std::vector<Command> commands(TrialId id) const = 0;
    virtual std::vector<GroundTruthRow> groundTruth(TrialId id) const = 0;
    virtual std::vector<GroundTruthItemRow> groundTruthItems(TrialId id) const = 0;

    /// Every raw frame in time order, streamed (a 2-hour trial does not fit a vector well).
    virtual void forEachFrame(TrialId id, const std::function<void(const FrameRow&)>& visit) const = 0;

    /// The files this store keeps its data in (an embedded database and its journals), empty for
    /// a server: an export refuses to write over one of them.
    virtual std::vector<std::string> storageFiles() const { return {}; }
};

} // namespace parkbot::records
