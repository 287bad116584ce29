#include "migrations.hpp"

#include "parkbot/records/database.hpp"

namespace parkbot::records {

const std::vector<std::string>& migrationSteps()
{
    static const std::vector<std::string> steps = {
        // 0 -> 1: the trials themselves; their streams come with the records issue.
        "CREATE TABLE trials ("
        "  id INTEGER PRIMARY KEY,"
        "  started_utc TEXT NOT NULL,"
        "  ended_utc TEXT,"
        "  field_name TEXT NOT NULL,"
        "  field_geojson TEXT NOT NULL,"
        "  software_version TEXT NOT NULL,"
        "  notes TEXT NOT NULL DEFAULT ''"
        ");",
        // 1 -> 2: fields and their saved versions (the field editor's library). A trial points
        // at the exact version it ran on, so a field is never edited in place.
        "CREATE TABLE fields ("
        "  id INTEGER PRIMARY KEY,"
        "  name TEXT NOT NULL UNIQUE,"
        "  created_utc TEXT NOT NULL"
        ");"
        "CREATE TABLE field_versions ("
        "  id INTEGER PRIMARY KEY,"
        "  field_id INTEGER NOT NULL REFERENCES fields(id) ON DELETE CASCADE,"
        "  version INTEGER NOT NULL,"
        "  saved_utc TEXT NOT NULL,"
        "  geojson TEXT NOT NULL,"
        "  area_m2 REAL NOT NULL,"
        "  UNIQUE(field_id, version)"
        ");",
        // 2 -> 3: the trial itself (issue 12): robots, plans, the trial's columns (Table IV,
        // outcome, versions, thresholds) and its streams. Stream rows: t_us = microseconds since
        // the UNIX epoch (UTC), station clock; each stream indexed by (trial_id, t_us) for the
        // replay's "latest at or before t". v1 trials keep their summary: it moves from notes
        // to summary_json and its figures into the columns.
        "CREATE TABLE robots ("
        "  id INTEGER PRIMARY KEY,"
        "  name TEXT NOT NULL UNIQUE,"
        "  sysid INTEGER NOT NULL DEFAULT 0,"
        "  kind TEXT NOT NULL DEFAULT ''"
        ");"
        "CREATE TABLE plans ("
        "  id INTEGER PRIMARY KEY,"
        "  field_version_id INTEGER REFERENCES field_versions(id),"
        "  created_utc TEXT NOT NULL,"
        "  parameters_json TEXT NOT NULL,"
        "  path_geojson TEXT NOT NULL,"
        "  metrics_json TEXT NOT NULL,"
        "  digest TEXT NOT NULL"
        ");"
        "ALTER TABLE trials ADD COLUMN field_version_id INTEGER REFERENCES field_versions(id);"
        "ALTER TABLE trials ADD COLUMN plan_id INTEGER REFERENCES plans(id);"
        "ALTER TABLE trials ADD COLUMN robot_id INTEGER REFERENCES robots(id);"
        "ALTER TABLE trials ADD COLUMN operator TEXT NOT NULL DEFAULT '';"
        "ALTER TABLE trials ADD COLUMN model_version TEXT NOT NULL DEFAULT '';"
        "ALTER TABLE trials ADD COLUMN thresholds_json TEXT NOT NULL DEFAULT '{}';"
        "ALTER TABLE trials ADD COLUMN outcome TEXT;" // NULL while recording
        "ALTER TABLE trials ADD COLUMN error TEXT NOT NULL DEFAULT '';"
        "ALTER TABLE trials ADD COLUMN summary_json TEXT NOT NULL DEFAULT '{}';"
        "ALTER TABLE trials ADD COLUMN recorder_host TEXT;"
        "ALTER TABLE trials ADD COLUMN recorder_pid INTEGER;"
        "ALTER TABLE trials ADD COLUMN items INTEGER;"
        "ALTER TABLE trials ADD COLUMN driven_over INTEGER;"
        "ALTER TABLE trials ADD COLUMN detected INTEGER;"
        "ALTER TABLE trials ADD COLUMN picked_of_detected INTEGER;"
        "ALTER TABLE trials ADD COLUMN removed_outside_chain INTEGER;"
        "ALTER TABLE trials ADD COLUMN false_detections INTEGER;"
        "ALTER TABLE trials ADD COLUMN distractors_picked INTEGER;"
        "ALTER TABLE trials ADD COLUMN navigation REAL;"
        "ALTER TABLE trials ADD COLUMN detection REAL;"
        "ALTER TABLE trials ADD COLUMN pickup REAL;"
        "ALTER TABLE trials ADD COLUMN total REAL;"
        "ALTER TABLE trials ADD COLUMN duration_s REAL;"
        "UPDATE trials SET summary_json = notes, notes = '' WHERE json_valid(notes) AND substr(notes, 1, 1) = '{';"
        "UPDATE trials SET"
        "  outcome = CASE WHEN ended_utc IS NULL THEN NULL"
        "                 WHEN json_extract(summary_json, '$.ok') THEN 'completed' ELSE 'failed' END,"
        "  error = COALESCE(json_extract(summary_json, '$.error'), ''),"
        "  items = json_extract(summary_json, '$.items'),"
        "  driven_over = json_extract(summary_json, '$.driven_over'),"
        "  detected = json_extract(summary_json, '$.detected'),"
        "  picked_of_detected = json_extract(summary_json, '$.picked_of_detected'),"
        "  false_detections = json_extract(summary_json, '$.false_detections'),"
        "  distractors_picked = json_extract(summary_json, '$.distractors_picked'),"
        "  navigation = json_extract(summary_json, '$.navigation'),"
        "  detection = json_extract(summary_json, '$.detection'),"
        "  pickup = json_extract(summary_json, '$.pickup'),"
        "  total = json_extract(summary_json, '$.total'),"
        "  duration_s = json_extract(summary_json, '$.duration_s');"
        "CREATE INDEX trials_started ON trials(started_utc);"
        "CREATE TABLE frames ("
        "  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,"
        "  t_us INTEGER NOT NULL,"
        "  direction INTEGER NOT NULL," // 0 from the robot, 1 to the robot
        "  msgid INTEGER NOT NULL,"
        "  sysid INTEGER NOT NULL,"
        "  bytes BLOB NOT NULL"
        ");"
        "CREATE INDEX frames_trial_t ON frames(trial_id, t_us);"
        "CREATE TABLE poses ("
        "  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,"
        "  t_us INTEGER NOT NULL,"
        "  lat_deg REAL NOT NULL, lon_deg REAL NOT NULL, alt_m REAL NOT NULL,"
        "  heading_deg REAL NOT NULL," // clockwise from north
        "  speed_mps REAL NOT NULL,"
        "  fix_type INTEGER, h_acc_m REAL, crosstrack_m REAL"
        ");"
        // Covering the track (t, lat, lon): the replay loads a 2-hour track from the index alone.
        "CREATE INDEX poses_trial_t ON poses(trial_id, t_us, lat_deg, lon_deg);"
        "CREATE TABLE classifications ("
        "  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,"
        "  t_us INTEGER NOT NULL,"
        "  frame_index INTEGER NOT NULL,"
        "  p_trash REAL NOT NULL, moving_average REAL NOT NULL, decision INTEGER NOT NULL,"
        "  lat_deg REAL NOT NULL, lon_deg REAL NOT NULL, model_id INTEGER NOT NULL"
        ");"
        "CREATE INDEX classifications_trial_t ON classifications(trial_id, t_us);"
        "CREATE TABLE detections ("
        "  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,"
        "  t_us INTEGER NOT NULL,"
        "  detection_id INTEGER NOT NULL,"
        "  lat_deg REAL NOT NULL, lon_deg REAL NOT NULL, confidence REAL NOT NULL,"
        "  thumbnail BLOB," // JPEG
        "  outcome TEXT," // picked | missed | aborted | too large; NULL none reported
        "  pickup_t_us INTEGER, pickup_duration_s REAL"
        ");"
        "CREATE INDEX detections_trial_t ON detections(trial_id, t_us);"
        "CREATE TABLE commands ("
        "  id INTEGER PRIMARY KEY,"
        "  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,"
        "  t_us INTEGER NOT NULL," // first transmission
        "  command INTEGER NOT NULL, name TEXT NOT NULL, params_json TEXT NOT NULL, source TEXT NOT NULL,"
        "  resends INTEGER NOT NULL DEFAULT 0,"
        "  acked INTEGER," // NULL: no outcome yet
        "  result INTEGER, result_t_us INTEGER, latency_s REAL"
        ");"
        "CREATE INDEX commands_trial_t ON commands(trial_id, t_us);"
        "CREATE TABLE events ("
        "  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,"
        "  t_us INTEGER NOT NULL,"
        "  kind TEXT NOT NULL, severity INTEGER NOT NULL, text TEXT NOT NULL"
        ");"
        "CREATE INDEX events_trial_t ON events(trial_id, t_us);"
        "CREATE TABLE link_stats ("
        "  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,"
        "  t_us INTEGER NOT NULL,"
        "  in_bps REAL NOT NULL, out_bps REAL NOT NULL," // bytes per second
        "  frames_in INTEGER NOT NULL, frames_out INTEGER NOT NULL, frames_lost INTEGER NOT NULL,"
        "  crc_errors INTEGER NOT NULL, loss REAL NOT NULL, rssi INTEGER, remote_rssi INTEGER"
        ");"
        "CREATE INDEX link_stats_trial_t ON link_stats(trial_id, t_us);"
        "CREATE TABLE ground_truth ("
        "  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,"
        "  t_us INTEGER NOT NULL,"
        "  source TEXT NOT NULL," // sim | operator
        "  items_total INTEGER NOT NULL, items_collected INTEGER NOT NULL, driven_over INTEGER NOT NULL,"
        "  detected INTEGER NOT NULL, picked_of_detected INTEGER NOT NULL,"
        "  false_detections INTEGER NOT NULL, distractors_picked INTEGER NOT NULL,"
        "  mission_s REAL NOT NULL, position_rms_m REAL NOT NULL, crosstrack_rms_m REAL NOT NULL,"
        "  true_lat_deg REAL, true_lon_deg REAL, notes TEXT NOT NULL DEFAULT ''"
        ");"
        "CREATE INDEX ground_truth_trial_t ON ground_truth(trial_id, t_us);"
        "CREATE TABLE ground_truth_items ("
        "  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,"
        "  kind TEXT NOT NULL, lat_deg REAL, lon_deg REAL, collected INTEGER NOT NULL"
        ");"
        "CREATE INDEX ground_truth_items_trial ON ground_truth_items(trial_id);",
        // 3 -> 4: a trial id is never issued twice. SQLite gives the next trial the largest id
        // plus one, so deleting the newest trial gave its id to the next one, and notes, exports
        // and reports that named it then named another trial. The trials table cannot become
        // AUTOINCREMENT in place (every stream refers to its id), so the highest id issued is
        // kept here and new trials take the next (ids deleted before this step are not known).
        "CREATE TABLE trial_ids (last_issued INTEGER NOT NULL);"
        "INSERT INTO trial_ids(last_issued) SELECT COALESCE(MAX(id), 0) FROM trials;"
        "CREATE TRIGGER trial_ids_issued AFTER INSERT ON trials BEGIN"
        "  UPDATE trial_ids SET last_issued = MAX(last_issued, NEW.id);"
        "END;",
    };
    return steps;
}

void migrate(Database& db, int fromVersion)
{
    const auto& steps = migrationSteps();
    const int last = static_cast<int>(steps.size());
    for (int v = fromVersion; v < last;) {
        db.exec("BEGIN IMMEDIATE");
        try {
            // Read again under the write lock: two processes opening an old file at once both
            // saw its version, and the second ran the step again ("table ... already exists").
            v = db.userVersion();
            if (v < last) {
                db.exec(steps[static_cast<std::size_t>(v)]);
                db.exec("PRAGMA user_version=" + std::to_string(v + 1));
            }
            db.exec("COMMIT");
            ++v;
        } catch (...) {
            db.exec("ROLLBACK");
            throw;
        }
    }
}

} // namespace parkbot::records
