#pragma once
// Field files: GeoJSON (RFC 7946), KML, GML (read) and OpenMower map.json.
// Readers throw parkbot::Error for unreadable files and syntax errors (with line and
// column where the parser gives them); geometry problems are reported by buildFields().

#include "parkbot/core_export.hpp"
#include "parkbot/field/field.hpp"
#include "parkbot/field/field_builder.hpp"
#include "parkbot/field/raw_field.hpp"

#include <string>
#include <vector>

namespace parkbot {

enum class FieldFormat { GeoJson, Kml, Gml, OpenMower };

/// Format from the file name and, for .json, from the content (OpenMower has "areas").
PARKBOT_CORE_EXPORT FieldFormat detectFieldFormat(const std::string& path, const std::string& content);

PARKBOT_CORE_EXPORT RawFieldDocument readGeoJson(const std::string& content);
PARKBOT_CORE_EXPORT RawFieldDocument readKml(const std::string& content);
PARKBOT_CORE_EXPORT RawFieldDocument readGml(const std::string& content);
PARKBOT_CORE_EXPORT RawFieldDocument readOpenMower(const std::string& content);
PARKBOT_CORE_EXPORT RawFieldDocument readFieldDocument(FieldFormat format, const std::string& content);

/// GeoJSON FeatureCollection: one feature per boundary and per obstacle, with
/// "role" and "name" properties; 9 decimals (~0.1 mm).
PARKBOT_CORE_EXPORT std::string writeGeoJson(const std::vector<Field>& fields);
/// KML document: a Placemark per boundary and per obstacle (ExtendedData role).
PARKBOT_CORE_EXPORT std::string writeKml(const std::vector<Field>& fields);
/// OpenMower map.json: local metres of the first field's frame, plus a "datum" object.
PARKBOT_CORE_EXPORT std::string writeOpenMower(const std::vector<Field>& fields);
PARKBOT_CORE_EXPORT std::string writeFieldDocument(FieldFormat format, const std::vector<Field>& fields);

/// Reads the file, detects the format, builds the fields. Throws parkbot::Error when the
/// file cannot be read or parsed (the message names the file); geometry problems are in
/// the result. Problems' "where" is prefixed with nothing: the caller knows the file.
PARKBOT_CORE_EXPORT FieldBuildResult loadFieldFile(const std::string& path, const FieldBuildOptions& options = {});
/// Writes the fields to path in the given format (atomically: temp file + rename).
PARKBOT_CORE_EXPORT void saveFieldFile(const std::string& path, FieldFormat format, const std::vector<Field>& fields);

PARKBOT_CORE_EXPORT FieldFormat fieldFormatFromName(const std::string& name);
PARKBOT_CORE_EXPORT const char* fieldFormatName(FieldFormat format);

} // namespace parkbot
