#include "parkbot/records/plan_record.hpp"

#include "parkbot/planning/plan_export.hpp"
#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/records/utc_time.hpp"
#include "sql_statement.hpp"

#include <cstdio>

namespace parkbot::records {

PlanRecord planRecordFor(const Field& field, const planning::CoveragePlan& plan, const planning::PlannerParams& p,
                         std::int64_t fieldVersionId)
{
    PlanRecord r;
    r.fieldVersionId = fieldVersionId;
    // The parameters that decide the plan (docs/protocol.md PLAN_* names), shortest round-trip text.
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "{\"cell_m\":%.17g,\"pattern\":\"%s\",\"auto_angle\":%s,\"angle_deg\":%.17g,\"offset_u_m\":%.17g,"
                  "\"offset_v_m\":%.17g,\"clearance_m\":%.17g}",
                  p.cell_m, p.pattern == planning::Pattern::Spiral ? "spiral" : "scan", p.autoAngle ? "true" : "false",
                  p.angle_deg, p.offsetU_m, p.offsetV_m, p.clearance_m);
    r.parametersJson = buf;
    r.pathGeoJson = planning::planGeoJson(field, plan, false);
    r.metricsJson = planning::planReportJson(plan.report);
    r.digest = plan.report.digest;
    return r;
}

std::int64_t SqliteTrialStore::planFor(const PlanRecord& plan)
{
    requireWritable("save a plan");
    // The same plan again (same field version, parameters and digest): its row, not a copy.
    sql::Statement find(database().handle(),
                        "SELECT id FROM plans WHERE digest = ?1 AND parameters_json = ?2 AND "
                        "COALESCE(field_version_id, 0) = ?3 ORDER BY id DESC LIMIT 1");
    find.bind(1, plan.digest).bind(2, plan.parametersJson).bind(3, plan.fieldVersionId);
    if (find.step())
        return find.int64(0);
    sql::Statement s(database().handle(),
                     "INSERT INTO plans (field_version_id, created_utc, parameters_json, path_geojson, metrics_json, digest) "
                     "VALUES (?1, ?6, ?2, ?3, ?4, ?5)");
    plan.fieldVersionId ? s.bind(1, plan.fieldVersionId) : s.bindNull(1);
    s.bind(2, plan.parametersJson).bind(3, plan.pathGeoJson).bind(4, plan.metricsJson).bind(5, plan.digest).bind(6, nowIsoUtc()).run();
    return sqlite3_last_insert_rowid(database().handle());
}

} // namespace parkbot::records
