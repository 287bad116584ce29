#include "parkbot/records/field_library.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/records/utc_time.hpp"
#include "sql_statement.hpp"

namespace parkbot::records {
namespace {

constexpr const char* kSelect = "SELECT f.id, f.name, v.version, v.saved_utc, v.area_m2, v.id "
                                "FROM field_versions v JOIN fields f ON f.id = v.field_id ";

FieldVersionInfo rowToInfo(const sql::Statement& s)
{
    FieldVersionInfo info;
    info.fieldId = s.int64(0);
    info.name = s.text(1);
    info.version = s.integer(2);
    info.savedUtc = s.text(3);
    info.area_m2 = s.real(4);
    info.versionId = s.int64(5);
    return info;
}

} // namespace

FieldLibrary::FieldLibrary(Database& db)
    : db_(db)
{
}

FieldVersionInfo FieldLibrary::saveVersion(const std::string& name, const std::string& geojson, double area_m2)
{
    if (name.empty())
        throw Error("records database " + db_.path() + ": a field needs a name to be saved");
    sqlite3* h = db_.handle();
    const std::string now = nowIsoUtc();
    db_.exec("BEGIN IMMEDIATE");
    try {
        sql::Statement ins(h, "INSERT INTO fields(name, created_utc) VALUES (?1, ?2) ON CONFLICT(name) DO NOTHING");
        ins.bind(1, name).bind(2, now).run();
        sql::Statement id(h, "SELECT id, (SELECT COALESCE(MAX(version), 0) FROM field_versions WHERE field_id = fields.id) "
                             "FROM fields WHERE name = ?1");
        id.bind(1, name);
        if (!id.step())
            throw Error("records database " + db_.path() + ": field '" + name + "' vanished while saving");
        const std::int64_t fieldId = id.int64(0);
        const int version = id.integer(1) + 1;
        sql::Statement ver(h, "INSERT INTO field_versions(field_id, version, saved_utc, geojson, area_m2) "
                              "VALUES (?1, ?2, ?3, ?4, ?5)");
        ver.bind(1, fieldId).bind(2, version).bind(3, now).bind(4, geojson).bind(5, area_m2).run();
        const std::int64_t versionId = sqlite3_last_insert_rowid(h);
        db_.exec("COMMIT");
        return {fieldId, name, version, now, area_m2, versionId};
    } catch (...) {
        try {
            db_.exec("ROLLBACK");
        } catch (...) {
        }
        throw;
    }
}

std::vector<FieldVersionInfo> FieldLibrary::list() const
{
    sql::Statement s(db_.handle(), std::string(kSelect)
                                      + "WHERE v.version = (SELECT MAX(version) FROM field_versions WHERE field_id = f.id) "
                                        "ORDER BY f.name");
    std::vector<FieldVersionInfo> out;
    while (s.step())
        out.push_back(rowToInfo(s));
    return out;
}

std::vector<FieldVersionInfo> FieldLibrary::versions(std::int64_t fieldId) const
{
    sql::Statement s(db_.handle(), std::string(kSelect) + "WHERE f.id = ?1 ORDER BY v.version");
    s.bind(1, fieldId);
    std::vector<FieldVersionInfo> out;
    while (s.step())
        out.push_back(rowToInfo(s));
    return out;
}

std::string FieldLibrary::geojson(std::int64_t fieldId, int version) const
{
    sql::Statement s(db_.handle(), "SELECT geojson FROM field_versions WHERE field_id = ?1 AND version = ?2");
    s.bind(1, fieldId).bind(2, version);
    if (!s.step())
        throw Error("records database " + db_.path() + ": no version " + std::to_string(version) + " of field "
                    + std::to_string(fieldId));
    return s.text(0);
}

FieldVersionInfo FieldLibrary::latest(const std::string& name) const
{
    sql::Statement s(db_.handle(), std::string(kSelect) + "WHERE f.name = ?1 ORDER BY v.version DESC LIMIT 1");
    s.bind(1, name);
    return s.step() ? rowToInfo(s) : FieldVersionInfo{};
}

void FieldLibrary::remove(std::int64_t fieldId)
{
    sql::Statement s(db_.handle(), "DELETE FROM fields WHERE id = ?1");
    s.bind(1, fieldId).run();
}

} // namespace parkbot::records
