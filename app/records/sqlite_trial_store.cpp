// SqliteTrialStore: opening, the ingest path (prepared statements, one transaction per
// batch), trial rows and recovery of interrupted trials. Reads: sqlite_trial_reads.cpp.
#include "parkbot/records/sqlite_trial_store.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/records/field_library.hpp"
#include "parkbot/records/utc_time.hpp"
#include "sql_statement.hpp"

#include <csignal>
#include <cerrno>
#include <unistd.h>

namespace parkbot::records {

namespace {

std::string hostName()
{
    char buf[256] = {};
    if (gethostname(buf, sizeof buf - 1) != 0)
        return "unknown";
    return buf;
}

bool processAlive(std::int64_t pid)
{
    if (pid <= 0)
        return false;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

template <class T> void bindOptional(sql::Statement& s, int i, const std::optional<T>& v)
{
    if (v)
        s.bind(i, *v);
    else
        s.bindNull(i);
}

void bindBlobOrNull(sql::Statement& s, int i, const std::vector<std::uint8_t>& v)
{
    if (v.empty())
        s.bindNull(i);
    else
        s.bindBlob(i, v.data(), v.size());
}

} // namespace

struct SqliteTrialStore::Inserts {
    explicit Inserts(sqlite3* h)
        : frame(h, "INSERT INTO frames(trial_id, t_us, direction, msgid, sysid, bytes) VALUES (?1, ?2, ?3, ?4, ?5, ?6)")
        , pose(h, "INSERT INTO poses(trial_id, t_us, lat_deg, lon_deg, alt_m, heading_deg, speed_mps, fix_type, h_acc_m, "
                  "crosstrack_m) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)")
        , classification(h, "INSERT INTO classifications(trial_id, t_us, frame_index, p_trash, moving_average, decision, "
                            "lat_deg, lon_deg, model_id) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)")
        , detection(h, "INSERT INTO detections(trial_id, t_us, detection_id, lat_deg, lon_deg, confidence, thumbnail) "
                       "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)")
        , pickup(h, "UPDATE detections SET outcome = ?3, pickup_t_us = ?4, pickup_duration_s = ?5 "
                    "WHERE trial_id = ?1 AND detection_id = ?2")
        , thumbnail(h, "UPDATE detections SET thumbnail = ?3 WHERE trial_id = ?1 AND detection_id = ?2")
        , command(h, "INSERT INTO commands(trial_id, t_us, command, name, params_json, source) VALUES (?1, ?2, ?3, ?4, ?5, ?6)")
        , commandResult(h, "UPDATE commands SET resends = ?3, acked = ?4, result = ?5, result_t_us = ?6, latency_s = ?7 "
                           "WHERE id = (SELECT id FROM commands WHERE trial_id = ?1 AND command = ?2 AND acked IS NULL "
                           "ORDER BY t_us DESC LIMIT 1)")
        , event(h, "INSERT INTO events(trial_id, t_us, kind, severity, text) VALUES (?1, ?2, ?3, ?4, ?5)")
        , link(h, "INSERT INTO link_stats(trial_id, t_us, in_bps, out_bps, frames_in, frames_out, frames_lost, crc_errors, "
                  "loss, rssi, remote_rssi) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)")
        , truth(h, "INSERT INTO ground_truth(trial_id, t_us, source, items_total, items_collected, driven_over, detected, "
                   "picked_of_detected, false_detections, distractors_picked, mission_s, position_rms_m, crosstrack_rms_m, "
                   "true_lat_deg, true_lon_deg, notes) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, "
                   "?15, ?16)")
        , begin(h, "BEGIN IMMEDIATE")
        , commit(h, "COMMIT")
    {
    }
    sql::Statement frame, pose, classification, detection, pickup, thumbnail, command, commandResult, event, link, truth;
    sql::Statement begin, commit;
};

SqliteTrialStore::SqliteTrialStore(const std::string& path, SqliteStoreOptions options)
    : options_(options)
{
    if (options.readOnly) {
        db_ = std::make_unique<Database>(path, Database::ReadOnly{});
        return;
    }
    db_ = std::make_unique<Database>(path);
    db_->exec("PRAGMA synchronous=FULL"); // trial rows, notes, deletes: on disk when they return
    syncFull_ = true;
    db_->exec("PRAGMA cache_size=-32768"); // 32 MiB: a 2-hour trial's indexes stay in memory while ingesting
    // After a checkpoint the WAL file is cut back to this size instead of staying at its peak.
    db_->exec("PRAGMA journal_size_limit=67108864");
    if (options.maxPageCount > 0)
        db_->exec("PRAGMA max_page_count=" + std::to_string(options.maxPageCount));
    inserts_ = std::make_unique<Inserts>(db_->handle());
    if (options.recoverOnOpen)
        recovered_ = recoverInterrupted();
}

SqliteTrialStore::~SqliteTrialStore() = default;

std::vector<std::string> SqliteTrialStore::storageFiles() const
{
    const std::string& p = db_->path();
    return {p, p + "-wal", p + "-shm", p + "-journal"};
}

void SqliteTrialStore::requireWritable(const char* what)
{
    if (!inserts_)
        throw Error("records database " + db_->path() + ": opened for reading, cannot " + what);
    setSynchronousFull(true); // trial-level changes are on disk when they return; append() relaxes it
}

void SqliteTrialStore::setSynchronousFull(bool full)
{
    if (full == syncFull_)
        return;
    db_->exec(full ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
    syncFull_ = full;
}

std::int64_t SqliteTrialStore::robotId(const std::string& name, int sysid)
{
    if (name.empty())
        return 0;
    sql::Statement ins(db_->handle(), "INSERT INTO robots(name, sysid) VALUES (?1, ?2) ON CONFLICT(name) DO NOTHING");
    ins.bind(1, name).bind(2, sysid).run();
    sql::Statement sel(db_->handle(), "SELECT id FROM robots WHERE name = ?1");
    sel.bind(1, name);
    return sel.step() ? sel.int64(0) : 0;
}

TrialId SqliteTrialStore::beginTrial(const TrialHeader& h)
{
    requireWritable("begin a trial");
    const std::int64_t robot = robotId(h.robotName, h.robotSysid);
    sql::Statement s(db_->handle(),
                     "INSERT INTO trials(id, started_utc, field_name, field_geojson, software_version, field_version_id, plan_id, "
                     "robot_id, operator, model_version, thresholds_json, recorder_host, recorder_pid) "
                     "VALUES ((SELECT last_issued + 1 FROM trial_ids), ?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)");
    s.bind(1, h.startedUtc.empty() ? nowIsoUtc() : h.startedUtc).bind(2, h.fieldName).bind(3, h.fieldGeoJson);
    s.bind(4, h.softwareVersion);
    h.fieldVersionId ? s.bind(5, h.fieldVersionId) : s.bindNull(5);
    h.planId ? s.bind(6, h.planId) : s.bindNull(6);
    robot ? s.bind(7, robot) : s.bindNull(7);
    s.bind(8, h.operatorName).bind(9, h.modelVersion).bind(10, h.thresholdsJson.empty() ? "{}" : h.thresholdsJson);
    s.bind(11, hostName()).bind(12, static_cast<std::int64_t>(::getpid()));
    s.run();
    return sqlite3_last_insert_rowid(db_->handle());
}

void SqliteTrialStore::append(const RowBatch& b, bool reachDisk)
{
    requireWritable("record");
    if (b.empty())
        return;
    setSynchronousFull(reachDisk || options_.synchronousFull);
    Inserts& q = *inserts_;
    q.begin.run();
    try {
        const TrialId t = b.trial;
        for (const FrameRow& r : b.frames) {
            q.frame.bind(1, t).bind(2, r.t_us).bind(3, static_cast<int>(r.direction)).bind(4, std::int64_t(r.msgid));
            q.frame.bind(5, int(r.sysid)).bindBlob(6, r.bytes.data(), r.bytes.size()).run();
        }
        for (const PoseRow& r : b.poses) {
            q.pose.bind(1, t).bind(2, r.t_us).bind(3, r.lat_deg).bind(4, r.lon_deg).bind(5, r.alt_m).bind(6, r.heading_deg);
            q.pose.bind(7, r.speed_mps);
            bindOptional(q.pose, 8, r.fixType);
            bindOptional(q.pose, 9, r.hAcc_m);
            bindOptional(q.pose, 10, r.crossTrack_m);
            q.pose.run();
        }
        for (const ClassificationRow& r : b.classifications) {
            q.classification.bind(1, t).bind(2, r.t_us).bind(3, r.frameIndex).bind(4, r.pTrash).bind(5, r.movingAverage);
            q.classification.bind(6, r.decision ? 1 : 0).bind(7, r.lat_deg).bind(8, r.lon_deg).bind(9, r.modelId).run();
        }
        for (const DetectionRow& r : b.detections) {
            q.detection.bind(1, t).bind(2, r.t_us).bind(3, r.detectionId).bind(4, r.lat_deg).bind(5, r.lon_deg);
            q.detection.bind(6, r.confidence);
            bindBlobOrNull(q.detection, 7, r.thumbnailJpeg);
            q.detection.run();
        }
        for (const ThumbnailRow& r : b.thumbnails) {
            q.thumbnail.bind(1, t).bind(2, r.detectionId);
            bindBlobOrNull(q.thumbnail, 3, r.jpeg);
            q.thumbnail.run();
        }
        for (const PickupRow& r : b.pickups)
            q.pickup.bind(1, t).bind(2, r.detectionId).bind(3, r.outcome).bind(4, r.t_us).bind(5, r.duration_s).run();
        for (const CommandRow& r : b.commands) {
            q.command.bind(1, t).bind(2, r.t_us).bind(3, r.command).bind(4, r.name);
            q.command.bind(5, r.paramsJson.empty() ? "[]" : r.paramsJson).bind(6, r.source).run();
        }
        for (const CommandResultRow& r : b.commandResults) {
            q.commandResult.bind(1, t).bind(2, r.command).bind(3, r.resends).bind(4, r.acked ? 1 : 0);
            r.result >= 0 ? q.commandResult.bind(5, r.result) : q.commandResult.bindNull(5);
            q.commandResult.bind(6, r.t_us).bind(7, r.latency_s).run();
        }
        for (const EventRow& r : b.events)
            q.event.bind(1, t).bind(2, r.t_us).bind(3, r.kind).bind(4, r.severity).bind(5, r.text).run();
        for (const LinkStatsRow& r : b.linkStats) {
            q.link.bind(1, t).bind(2, r.t_us).bind(3, r.in_Bps).bind(4, r.out_Bps).bind(5, r.framesIn).bind(6, r.framesOut);
            q.link.bind(7, r.framesLost).bind(8, r.crcErrors).bind(9, r.loss);
            bindOptional(q.link, 10, r.rssi);
            bindOptional(q.link, 11, r.remoteRssi);
            q.link.run();
        }
        for (const GroundTruthRow& r : b.groundTruth) {
            q.truth.bind(1, t).bind(2, r.t_us).bind(3, r.source).bind(4, r.itemsTotal).bind(5, r.itemsCollected);
            q.truth.bind(6, r.drivenOver).bind(7, r.detected).bind(8, r.pickedOfDetected).bind(9, r.falseDetections);
            q.truth.bind(10, r.distractorsPicked).bind(11, r.missionDuration_s).bind(12, r.positionRms_m);
            q.truth.bind(13, r.crossTrackRms_m);
            bindOptional(q.truth, 14, r.trueLat_deg);
            bindOptional(q.truth, 15, r.trueLon_deg);
            q.truth.bind(16, r.notes).run();
            if (isEndOfTrialTruth(r))
                setFiguresFromTruth(t, r);
        }
        q.commit.run();
    } catch (...) {
        // A failed statement leaves the transaction open (or SQLite rolled it back already).
        for (sql::Statement* s : {&q.frame, &q.pose, &q.classification, &q.detection, &q.pickup, &q.thumbnail, &q.command,
                                  &q.commandResult, &q.event, &q.link, &q.truth, &q.commit})
            s->reset();
        if (!sqlite3_get_autocommit(db_->handle()))
            sqlite3_exec(db_->handle(), "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

void SqliteTrialStore::setFiguresFromTruth(TrialId id, const GroundTruthRow& truth, bool replaceRecorded)
{
    // A recorder that does not count Table IV itself (the station) gets the simulation's count;
    // figures already there (`parkbot trial` writes its own) stay, unless the operator's count
    // replaces them (what the review window shows is then what list and show print).
    const TableIv f = tableIvFromTruth(truth);
    sql::Statement s(db_->handle(),
                     "UPDATE trials SET items = ?2, driven_over = ?3, detected = ?4, picked_of_detected = ?5, "
                     "removed_outside_chain = ?6, false_detections = ?7, distractors_picked = ?8, navigation = ?9, "
                     "detection = ?10, pickup = ?11, total = ?12, duration_s = COALESCE(duration_s, NULLIF(?13, 0)) "
                     "WHERE id = ?1 AND (?14 OR navigation IS NULL)");
    s.bind(1, id).bind(2, f.items).bind(3, f.drivenOver).bind(4, f.detected).bind(5, f.pickedOfDetected);
    s.bind(6, f.removedOutsideChain).bind(7, f.falseDetections).bind(8, f.distractorsPicked);
    bindOptional(s, 9, f.navigation);
    bindOptional(s, 10, f.detection);
    bindOptional(s, 11, f.pickup);
    bindOptional(s, 12, f.total);
    s.bind(13, truth.missionDuration_s);
    s.bind(14, replaceRecorded ? 1 : 0);
    s.run();
}

void SqliteTrialStore::endTrial(TrialId id, const TrialEnd& e)
{
    requireWritable("complete a trial");
    if (!e.figures) { // the figures (and duration) the simulation's truth may have set stay
        sql::Statement s(db_->handle(), "UPDATE trials SET ended_utc = ?2, outcome = ?3, error = ?4, summary_json = ?5, "
                                        "duration_s = COALESCE(?6, duration_s), recorder_pid = NULL WHERE id = ?1");
        s.bind(1, id).bind(2, e.endedUtc.empty() ? nowIsoUtc() : e.endedUtc).bind(3, e.outcome).bind(4, e.error);
        s.bind(5, e.summaryJson.empty() ? "{}" : e.summaryJson);
        bindOptional(s, 6, e.duration_s);
        s.run();
        if (sqlite3_changes(db_->handle()) != 1)
            throw Error("records database " + db_->path() + ": no trial " + std::to_string(id) + " to complete");
        return;
    }
    sql::Statement s(db_->handle(),
                     "UPDATE trials SET ended_utc = ?2, outcome = ?3, error = ?4, summary_json = ?5, duration_s = ?6, "
                     "items = ?7, driven_over = ?8, detected = ?9, picked_of_detected = ?10, removed_outside_chain = ?11, "
                     "false_detections = ?12, distractors_picked = ?13, navigation = ?14, detection = ?15, pickup = ?16, "
                     "total = ?17, recorder_pid = NULL WHERE id = ?1");
    s.bind(1, id).bind(2, e.endedUtc.empty() ? nowIsoUtc() : e.endedUtc).bind(3, e.outcome).bind(4, e.error);
    s.bind(5, e.summaryJson.empty() ? "{}" : e.summaryJson);
    bindOptional(s, 6, e.duration_s);
    const TableIv& f = *e.figures;
    s.bind(7, f.items).bind(8, f.drivenOver).bind(9, f.detected).bind(10, f.pickedOfDetected);
    s.bind(11, f.removedOutsideChain).bind(12, f.falseDetections).bind(13, f.distractorsPicked);
    bindOptional(s, 14, f.navigation);
    bindOptional(s, 15, f.detection);
    bindOptional(s, 16, f.pickup);
    bindOptional(s, 17, f.total);
    s.run();
    if (sqlite3_changes(db_->handle()) != 1)
        throw Error("records database " + db_->path() + ": no trial " + std::to_string(id) + " to complete");
}

std::vector<TrialId> SqliteTrialStore::recoverInterrupted()
{
    requireWritable("recover interrupted trials");
    const std::string here = hostName();
    std::vector<std::pair<TrialId, std::string>> orphans; // id, started_utc
    {
        sql::Statement s(db_->handle(), "SELECT id, COALESCE(recorder_host, ''), COALESCE(recorder_pid, 0), started_utc "
                                        "FROM trials WHERE outcome IS NULL");
        while (s.step()) {
            const bool ours = s.text(1) == here && s.int64(2) == static_cast<std::int64_t>(::getpid());
            const bool alive = s.text(1) == here && processAlive(s.int64(2));
            // Another host's recorder cannot be checked: it is interrupted only once it has ended
            // (never on a guess); a v1 row (no recorder) or a dead local process is interrupted.
            if (!ours && !alive && (s.text(1).empty() || s.text(1) == here))
                orphans.emplace_back(s.int64(0), s.text(3));
        }
    }
    std::vector<TrialId> out;
    for (const auto& [id, started] : orphans) {
        sql::Statement last(db_->handle(),
                            "SELECT MAX(t) FROM ("
                            " SELECT MAX(t_us) AS t FROM frames WHERE trial_id = ?1"
                            " UNION ALL SELECT MAX(t_us) FROM poses WHERE trial_id = ?1"
                            " UNION ALL SELECT MAX(t_us) FROM classifications WHERE trial_id = ?1"
                            " UNION ALL SELECT MAX(t_us) FROM detections WHERE trial_id = ?1"
                            " UNION ALL SELECT MAX(t_us) FROM commands WHERE trial_id = ?1"
                            " UNION ALL SELECT MAX(t_us) FROM events WHERE trial_id = ?1"
                            " UNION ALL SELECT MAX(t_us) FROM link_stats WHERE trial_id = ?1"
                            " UNION ALL SELECT MAX(t_us) FROM ground_truth WHERE trial_id = ?1)");
        last.bind(1, id);
        std::string ended = started;
        if (last.step() && !last.isNull(0))
            ended = isoUtcFromMicros(last.int64(0));
        sql::Statement mark(db_->handle(),
                            "UPDATE trials SET outcome = 'interrupted', ended_utc = ?2, recorder_pid = NULL, error = "
                            "'the recording ended abruptly (station killed or power cut); end time from its last row' "
                            "WHERE id = ?1 AND outcome IS NULL");
        mark.bind(1, id).bind(2, ended).run();
        out.push_back(id);
    }
    return out;
}

std::int64_t SqliteTrialStore::fieldVersionFor(const std::string& name, const std::string& geojson, double area_m2)
{
    requireWritable("save a field version");
    FieldLibrary library(*db_);
    const FieldVersionInfo latest = library.latest(name);
    if (latest.fieldId != 0 && library.geojson(latest.fieldId, latest.version) == geojson)
        return latest.versionId;
    return library.saveVersion(name, geojson, area_m2).versionId;
}

void SqliteTrialStore::setNote(TrialId id, const std::string& text)
{
    requireWritable("change a note");
    sql::Statement s(db_->handle(), "UPDATE trials SET notes = ?2 WHERE id = ?1");
    s.bind(1, id).bind(2, text).run();
    if (sqlite3_changes(db_->handle()) != 1)
        throw Error("records database " + db_->path() + ": no trial " + std::to_string(id));
}

void SqliteTrialStore::setThresholds(TrialId id, const std::string& json)
{
    requireWritable("record thresholds");
    sql::Statement s(db_->handle(), "UPDATE trials SET thresholds_json = ?2 WHERE id = ?1");
    s.bind(1, id).bind(2, json).run();
    if (sqlite3_changes(db_->handle()) != 1)
        throw Error("records database " + db_->path() + ": no trial " + std::to_string(id));
}

void SqliteTrialStore::setOperatorTruth(TrialId id, const GroundTruthRow& truth, const std::vector<GroundTruthItemRow>& items)
{
    requireWritable("enter ground truth");
    if (!trial(id))
        throw Error("records database " + db_->path() + ": no trial " + std::to_string(id));
    db_->exec("BEGIN IMMEDIATE");
    try {
        sql::Statement del(db_->handle(), "DELETE FROM ground_truth WHERE trial_id = ?1 AND source = 'operator'");
        del.bind(1, id).run();
        sql::Statement delItems(db_->handle(), "DELETE FROM ground_truth_items WHERE trial_id = ?1");
        delItems.bind(1, id).run();
        RowBatch b;
        b.trial = id;
        GroundTruthRow t = truth;
        t.source = "operator";
        if (t.t_us == 0)
            t.t_us = nowUtcMicros();
        b.groundTruth.push_back(t);
        Inserts& q = *inserts_;
        const GroundTruthRow& r = b.groundTruth.front();
        q.truth.bind(1, id).bind(2, r.t_us).bind(3, r.source).bind(4, r.itemsTotal).bind(5, r.itemsCollected);
        q.truth.bind(6, r.drivenOver).bind(7, r.detected).bind(8, r.pickedOfDetected).bind(9, r.falseDetections);
        q.truth.bind(10, r.distractorsPicked).bind(11, r.missionDuration_s).bind(12, r.positionRms_m);
        q.truth.bind(13, r.crossTrackRms_m);
        bindOptional(q.truth, 14, r.trueLat_deg);
        bindOptional(q.truth, 15, r.trueLon_deg);
        q.truth.bind(16, r.notes).run();
        sql::Statement ins(db_->handle(),
                           "INSERT INTO ground_truth_items(trial_id, kind, lat_deg, lon_deg, collected) VALUES (?1, ?2, ?3, ?4, ?5)");
        for (const GroundTruthItemRow& it : items) {
            ins.bind(1, id).bind(2, it.kind);
            bindOptional(ins, 3, it.lat_deg);
            bindOptional(ins, 4, it.lon_deg);
            ins.bind(5, it.collected ? 1 : 0).run();
        }
        setFiguresFromTruth(id, r, true);
        db_->exec("COMMIT");
    } catch (...) {
        inserts_->truth.reset();
        if (!sqlite3_get_autocommit(db_->handle()))
            sqlite3_exec(db_->handle(), "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

void SqliteTrialStore::deleteTrial(TrialId id)
{
    requireWritable("delete a trial");
    db_->exec("BEGIN IMMEDIATE");
    try {
        for (const char* table : {"frames", "poses", "classifications", "detections", "commands", "events", "link_stats",
                                  "ground_truth", "ground_truth_items"}) {
            sql::Statement s(db_->handle(), std::string("DELETE FROM ") + table + " WHERE trial_id = ?1");
            s.bind(1, id).run();
        }
        sql::Statement s(db_->handle(), "DELETE FROM trials WHERE id = ?1");
        s.bind(1, id).run();
        if (sqlite3_changes(db_->handle()) != 1)
            throw Error("records database " + db_->path() + ": no trial " + std::to_string(id) + " to delete");
        db_->exec("COMMIT");
    } catch (...) {
        if (!sqlite3_get_autocommit(db_->handle()))
            sqlite3_exec(db_->handle(), "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

bool SqliteTrialStore::checkpoint()
{
    int logFrames = 0, checkpointed = 0;
    const int rc = sqlite3_wal_checkpoint_v2(db_->handle(), nullptr, SQLITE_CHECKPOINT_TRUNCATE, &logFrames, &checkpointed);
    return rc == SQLITE_OK;
}

} // namespace parkbot::records
