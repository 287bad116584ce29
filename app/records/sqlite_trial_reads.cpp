// SqliteTrialStore: the read side (review GUI, CLI, exports). Every query runs to the end and
// resets its statement before returning, so no read transaction outlives the call (the WAL
// can always be checkpointed past a reader between calls).
#include "parkbot/records/sqlite_trial_store.hpp"

#include "parkbot/core/error.hpp"
#include "sql_statement.hpp"

namespace parkbot::records {

namespace {

constexpr const char* kTrialColumns =
    "SELECT t.id, t.started_utc, COALESCE(t.ended_utc, ''), COALESCE(t.outcome, ''), t.field_name, t.field_geojson, "
    "COALESCE(r.name, ''), t.operator, COALESCE(t.field_version_id, 0), COALESCE(t.plan_id, 0), t.software_version, "
    "t.model_version, t.thresholds_json, t.error, t.notes, t.summary_json, "
    "t.items, t.driven_over, t.detected, t.picked_of_detected, t.removed_outside_chain, t.false_detections, "
    "t.distractors_picked, t.navigation, t.detection, t.pickup, t.total, t.duration_s "
    "FROM trials t LEFT JOIN robots r ON r.id = t.robot_id ";

std::optional<double> optReal(const sql::Statement& s, int c)
{
    return s.isNull(c) ? std::nullopt : std::optional<double>(s.real(c));
}
std::optional<int> optInt(const sql::Statement& s, int c)
{
    return s.isNull(c) ? std::nullopt : std::optional<int>(s.integer(c));
}

TrialRow trialFrom(const sql::Statement& s)
{
    TrialRow t;
    t.id = s.int64(0);
    t.startedUtc = s.text(1);
    t.endedUtc = s.text(2);
    t.outcome = s.text(3);
    t.fieldName = s.text(4);
    t.fieldGeoJson = s.text(5);
    t.robotName = s.text(6);
    t.operatorName = s.text(7);
    t.fieldVersionId = s.int64(8);
    t.planId = s.int64(9);
    t.softwareVersion = s.text(10);
    t.modelVersion = s.text(11);
    t.thresholdsJson = s.text(12);
    t.error = s.text(13);
    t.notes = s.text(14);
    t.summaryJson = s.text(15);
    t.figures.items = s.integer(16);
    t.figures.drivenOver = s.integer(17);
    t.figures.detected = s.integer(18);
    t.figures.pickedOfDetected = s.integer(19);
    t.figures.removedOutsideChain = s.integer(20);
    t.figures.falseDetections = s.integer(21);
    t.figures.distractorsPicked = s.integer(22);
    t.figures.navigation = optReal(s, 23);
    t.figures.detection = optReal(s, 24);
    t.figures.pickup = optReal(s, 25);
    t.figures.total = optReal(s, 26);
    t.duration_s = optReal(s, 27);
    return t;
}

constexpr const char* kPoseColumns =
    "SELECT t_us, lat_deg, lon_deg, alt_m, heading_deg, speed_mps, fix_type, h_acc_m, crosstrack_m FROM poses ";

PoseRow poseFrom(const sql::Statement& s)
{
    PoseRow p;
    p.t_us = s.int64(0);
    p.lat_deg = s.real(1);
    p.lon_deg = s.real(2);
    p.alt_m = s.real(3);
    p.heading_deg = s.real(4);
    p.speed_mps = s.real(5);
    p.fixType = optInt(s, 6);
    p.hAcc_m = optReal(s, 7);
    p.crossTrack_m = optReal(s, 8);
    return p;
}

constexpr const char* kClassificationColumns =
    "SELECT t_us, frame_index, p_trash, moving_average, decision, lat_deg, lon_deg, model_id FROM classifications ";

ClassificationRow classificationFrom(const sql::Statement& s)
{
    ClassificationRow c;
    c.t_us = s.int64(0);
    c.frameIndex = s.int64(1);
    c.pTrash = s.real(2);
    c.movingAverage = s.real(3);
    c.decision = s.integer(4) != 0;
    c.lat_deg = s.real(5);
    c.lon_deg = s.real(6);
    c.modelId = s.integer(7);
    return c;
}

constexpr const char* kLinkColumns = "SELECT t_us, in_bps, out_bps, frames_in, frames_out, frames_lost, crc_errors, loss, "
                                     "rssi, remote_rssi FROM link_stats ";

LinkStatsRow linkFrom(const sql::Statement& s)
{
    LinkStatsRow l;
    l.t_us = s.int64(0);
    l.in_Bps = s.real(1);
    l.out_Bps = s.real(2);
    l.framesIn = s.int64(3);
    l.framesOut = s.int64(4);
    l.framesLost = s.int64(5);
    l.crcErrors = s.int64(6);
    l.loss = s.real(7);
    l.rssi = optInt(s, 8);
    l.remoteRssi = optInt(s, 9);
    return l;
}

std::int64_t countOf(sqlite3* h, const char* table, TrialId id)
{
    sql::Statement s(h, std::string("SELECT COUNT(*) FROM ") + table + " WHERE trial_id = ?1");
    s.bind(1, id);
    return s.step() ? s.int64(0) : 0;
}

} // namespace

std::vector<TrialRow> SqliteTrialStore::listTrials(const TrialFilter& f) const
{
    std::string where = "WHERE 1 = 1";
    if (!f.fieldName.empty())
        where += " AND t.field_name = ?1";
    if (!f.robotName.empty())
        where += " AND r.name = ?2";
    if (!f.outcome.empty())
        where += f.outcome == "recording" ? " AND t.outcome IS NULL" : " AND t.outcome = ?3";
    if (!f.startedFromUtc.empty())
        where += " AND t.started_utc >= ?4";
    if (!f.startedToUtc.empty())
        where += " AND t.started_utc <= ?5";
    std::string sqlText = std::string(kTrialColumns) + where + " ORDER BY t.started_utc DESC, t.id DESC";
    if (f.limit > 0)
        sqlText += " LIMIT " + std::to_string(f.limit);
    sql::Statement s(db_->handle(), sqlText);
    if (!f.fieldName.empty())
        s.bind(1, f.fieldName);
    if (!f.robotName.empty())
        s.bind(2, f.robotName);
    if (!f.outcome.empty() && f.outcome != "recording")
        s.bind(3, f.outcome);
    if (!f.startedFromUtc.empty())
        s.bind(4, f.startedFromUtc);
    if (!f.startedToUtc.empty())
        s.bind(5, f.startedToUtc);
    std::vector<TrialRow> out;
    while (s.step())
        out.push_back(trialFrom(s));
    return out;
}

std::optional<TrialRow> SqliteTrialStore::trial(TrialId id) const
{
    sql::Statement s(db_->handle(), std::string(kTrialColumns) + "WHERE t.id = ?1");
    s.bind(1, id);
    if (!s.step())
        return std::nullopt;
    return trialFrom(s);
}

TrialCounts SqliteTrialStore::counts(TrialId id) const
{
    sqlite3* h = db_->handle();
    TrialCounts c;
    c.frames = countOf(h, "frames", id);
    c.poses = countOf(h, "poses", id);
    c.classifications = countOf(h, "classifications", id);
    c.detections = countOf(h, "detections", id);
    c.commands = countOf(h, "commands", id);
    c.events = countOf(h, "events", id);
    c.linkStats = countOf(h, "link_stats", id);
    c.groundTruth = countOf(h, "ground_truth", id);
    return c;
}

std::optional<std::pair<std::int64_t, std::int64_t>> SqliteTrialStore::timeSpan(TrialId id) const
{
    sql::Statement s(db_->handle(),
                     "SELECT MIN(a), MAX(b) FROM ("
                     " SELECT MIN(t_us) AS a, MAX(t_us) AS b FROM frames WHERE trial_id = ?1"
                     " UNION ALL SELECT MIN(t_us), MAX(t_us) FROM poses WHERE trial_id = ?1"
                     " UNION ALL SELECT MIN(t_us), MAX(t_us) FROM events WHERE trial_id = ?1"
                     " UNION ALL SELECT MIN(t_us), MAX(t_us) FROM classifications WHERE trial_id = ?1"
                     " UNION ALL SELECT MIN(t_us), MAX(t_us) FROM commands WHERE trial_id = ?1)");
    s.bind(1, id);
    if (!s.step() || s.isNull(0))
        return std::nullopt;
    return std::make_pair(s.int64(0), s.int64(1));
}

std::optional<PoseRow> SqliteTrialStore::poseAt(TrialId id, std::int64_t t_us) const
{
    sql::Statement s(db_->handle(), std::string(kPoseColumns) + "WHERE trial_id = ?1 AND t_us <= ?2 ORDER BY t_us DESC LIMIT 1");
    s.bind(1, id).bind(2, t_us);
    if (!s.step())
        return std::nullopt;
    return poseFrom(s);
}

std::optional<ClassificationRow> SqliteTrialStore::classificationAt(TrialId id, std::int64_t t_us) const
{
    sql::Statement s(db_->handle(),
                     std::string(kClassificationColumns) + "WHERE trial_id = ?1 AND t_us <= ?2 ORDER BY t_us DESC LIMIT 1");
    s.bind(1, id).bind(2, t_us);
    if (!s.step())
        return std::nullopt;
    return classificationFrom(s);
}

std::optional<LinkStatsRow> SqliteTrialStore::linkStatsAt(TrialId id, std::int64_t t_us) const
{
    sql::Statement s(db_->handle(), std::string(kLinkColumns) + "WHERE trial_id = ?1 AND t_us <= ?2 ORDER BY t_us DESC LIMIT 1");
    s.bind(1, id).bind(2, t_us);
    if (!s.step())
        return std::nullopt;
    return linkFrom(s);
}

std::vector<TrialStore::TrackPoint> SqliteTrialStore::track(TrialId id, std::int64_t from_us, std::int64_t to_us) const
{
    sql::Statement s(db_->handle(), "SELECT t_us, lat_deg, lon_deg FROM poses WHERE trial_id = ?1 AND t_us BETWEEN ?2 AND ?3 "
                                    "ORDER BY t_us");
    s.bind(1, id).bind(2, from_us).bind(3, to_us);
    std::vector<TrackPoint> out;
    while (s.step())
        out.push_back({s.int64(0), s.real(1), s.real(2)});
    return out;
}

std::vector<PoseRow> SqliteTrialStore::poses(TrialId id, std::int64_t from_us, std::int64_t to_us, int stride) const
{
    sql::Statement s(db_->handle(), std::string(kPoseColumns) + "WHERE trial_id = ?1 AND t_us BETWEEN ?2 AND ?3 ORDER BY t_us");
    s.bind(1, id).bind(2, from_us).bind(3, to_us);
    std::vector<PoseRow> out;
    long long i = 0;
    while (s.step())
        if (stride <= 1 || i++ % stride == 0)
            out.push_back(poseFrom(s));
    return out;
}

std::vector<ClassificationRow> SqliteTrialStore::classifications(TrialId id, std::int64_t from_us, std::int64_t to_us) const
{
    sql::Statement s(db_->handle(),
                     std::string(kClassificationColumns) + "WHERE trial_id = ?1 AND t_us BETWEEN ?2 AND ?3 ORDER BY t_us");
    s.bind(1, id).bind(2, from_us).bind(3, to_us);
    std::vector<ClassificationRow> out;
    while (s.step())
        out.push_back(classificationFrom(s));
    return out;
}

std::vector<EventRow> SqliteTrialStore::events(TrialId id, std::int64_t from_us, std::int64_t to_us) const
{
    sql::Statement s(db_->handle(), "SELECT t_us, kind, severity, text FROM events WHERE trial_id = ?1 AND t_us BETWEEN ?2 "
                                    "AND ?3 ORDER BY t_us, rowid");
    s.bind(1, id).bind(2, from_us).bind(3, to_us);
    std::vector<EventRow> out;
    while (s.step())
        out.push_back({s.int64(0), s.text(1), s.integer(2), s.text(3)});
    return out;
}

std::vector<LinkStatsRow> SqliteTrialStore::linkStats(TrialId id, std::int64_t from_us, std::int64_t to_us) const
{
    sql::Statement s(db_->handle(), std::string(kLinkColumns) + "WHERE trial_id = ?1 AND t_us BETWEEN ?2 AND ?3 ORDER BY t_us");
    s.bind(1, id).bind(2, from_us).bind(3, to_us);
    std::vector<LinkStatsRow> out;
    while (s.step())
        out.push_back(linkFrom(s));
    return out;
}

std::vector<TrialStore::Detection> SqliteTrialStore::detections(TrialId id, bool withThumbnails) const
{
    sql::Statement s(db_->handle(),
                     std::string("SELECT t_us, detection_id, lat_deg, lon_deg, confidence, COALESCE(outcome, ''), pickup_t_us, "
                                 "thumbnail IS NOT NULL, ")
                         + (withThumbnails ? "thumbnail" : "NULL") + " FROM detections WHERE trial_id = ?1 ORDER BY t_us");
    s.bind(1, id);
    std::vector<Detection> out;
    while (s.step()) {
        Detection d;
        d.row.t_us = s.int64(0);
        d.row.detectionId = s.int64(1);
        d.row.lat_deg = s.real(2);
        d.row.lon_deg = s.real(3);
        d.row.confidence = s.real(4);
        d.outcome = s.text(5);
        if (!s.isNull(6))
            d.pickup_t_us = s.int64(6);
        d.hasThumbnail = s.integer(7) != 0;
        if (withThumbnails)
            d.row.thumbnailJpeg = s.blob(8);
        out.push_back(std::move(d));
    }
    return out;
}

std::vector<std::uint8_t> SqliteTrialStore::thumbnail(TrialId id, std::int64_t detectionId) const
{
    sql::Statement s(db_->handle(), "SELECT thumbnail FROM detections WHERE trial_id = ?1 AND detection_id = ?2 LIMIT 1");
    s.bind(1, id).bind(2, detectionId);
    return s.step() ? s.blob(0) : std::vector<std::uint8_t>();
}

std::vector<TrialStore::Command> SqliteTrialStore::commands(TrialId id) const
{
    sql::Statement s(db_->handle(), "SELECT t_us, command, name, params_json, source, resends, acked, result, result_t_us, "
                                    "latency_s FROM commands WHERE trial_id = ?1 ORDER BY t_us, id");
    s.bind(1, id);
    std::vector<Command> out;
    while (s.step()) {
        Command c;
        c.row = {s.int64(0), s.integer(1), s.text(2), s.text(3), s.text(4)};
        if (!s.isNull(6)) {
            CommandResultRow r;
            r.command = c.row.command;
            r.resends = s.integer(5);
            r.acked = s.integer(6) != 0;
            r.result = s.isNull(7) ? -1 : s.integer(7);
            r.t_us = s.int64(8);
            r.latency_s = s.real(9);
            c.result = r;
        }
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<GroundTruthRow> SqliteTrialStore::groundTruth(TrialId id) const
{
    sql::Statement s(db_->handle(),
                     "SELECT t_us, source, items_total, items_collected, driven_over, detected, picked_of_detected, "
                     "false_detections, distractors_picked, mission_s, position_rms_m, crosstrack_rms_m, true_lat_deg, "
                     "true_lon_deg, notes FROM ground_truth WHERE trial_id = ?1 ORDER BY t_us");
    s.bind(1, id);
    std::vector<GroundTruthRow> out;
    while (s.step()) {
        GroundTruthRow g;
        g.t_us = s.int64(0);
        g.source = s.text(1);
        g.itemsTotal = s.integer(2);
        g.itemsCollected = s.integer(3);
        g.drivenOver = s.integer(4);
        g.detected = s.integer(5);
        g.pickedOfDetected = s.integer(6);
        g.falseDetections = s.integer(7);
        g.distractorsPicked = s.integer(8);
        g.missionDuration_s = s.real(9);
        g.positionRms_m = s.real(10);
        g.crossTrackRms_m = s.real(11);
        g.trueLat_deg = optReal(s, 12);
        g.trueLon_deg = optReal(s, 13);
        g.notes = s.text(14);
        out.push_back(std::move(g));
    }
    return out;
}

std::vector<GroundTruthItemRow> SqliteTrialStore::groundTruthItems(TrialId id) const
{
    sql::Statement s(db_->handle(), "SELECT kind, lat_deg, lon_deg, collected FROM ground_truth_items WHERE trial_id = ?1 "
                                    "ORDER BY rowid");
    s.bind(1, id);
    std::vector<GroundTruthItemRow> out;
    while (s.step())
        out.push_back({s.text(0), optReal(s, 1), optReal(s, 2), s.integer(3) != 0});
    return out;
}

void SqliteTrialStore::forEachFrame(TrialId id, const std::function<void(const FrameRow&)>& visit) const
{
    sql::Statement s(db_->handle(),
                     "SELECT t_us, direction, msgid, sysid, bytes FROM frames WHERE trial_id = ?1 ORDER BY t_us, rowid");
    s.bind(1, id);
    FrameRow f;
    while (s.step()) {
        f.t_us = s.int64(0);
        f.direction = s.integer(1) == 1 ? Direction::ToRobot : Direction::FromRobot;
        f.msgid = static_cast<std::uint32_t>(s.int64(2));
        f.sysid = static_cast<std::uint8_t>(s.integer(3));
        f.bytes = s.blob(4);
        visit(f);
    }
}

} // namespace parkbot::records
