#pragma once
// The station's field library: named fields, each saved as numbered versions (1, 2, ...)
// that are never changed once written, so a trial can point at exactly the boundary it ran on.

#include "parkbot/records/database.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace parkbot::records {

struct FieldVersionInfo {
    std::int64_t fieldId = 0;
    std::string name;
    int version = 0;
    std::string savedUtc; ///< ISO 8601 UTC, when this version was saved
    double area_m2 = 0;   ///< the field's area as the editor computed it (square metres)
    std::int64_t versionId = 0; ///< field_versions.id (what a trial row references)
};

class FieldLibrary {
public:
    explicit FieldLibrary(Database& db);

    /// Saves geojson as the next version of the field called name (creating the field at
    /// version 1). Throws parkbot::Error for an empty name or when the database refuses.
    FieldVersionInfo saveVersion(const std::string& name, const std::string& geojson, double area_m2);
    /// The latest version of each field, ordered by name.
    std::vector<FieldVersionInfo> list() const;
    /// Every version of one field, oldest first; empty when there is no such field.
    std::vector<FieldVersionInfo> versions(std::int64_t fieldId) const;
    /// The GeoJSON of one version; throws parkbot::Error naming field and version if missing.
    std::string geojson(std::int64_t fieldId, int version) const;
    /// The field called name, if any (its latest version); fieldId 0 when there is none.
    FieldVersionInfo latest(const std::string& name) const;
    /// Removes a field and all its versions. Throws if trials still reference a version.
    void remove(std::int64_t fieldId);

private:
    Database& db_;
};

} // namespace parkbot::records
