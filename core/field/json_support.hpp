#pragma once
// Tolerant access to JSON read from files (GeoJSON, OpenMower): a member of the wrong
// type reads as absent, so readers report "missing X" instead of letting a library
// exception escape. Internal to the core.

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>

namespace parkbot::detail {

/// Parses text or throws parkbot::Error "not valid JSON at line L, column C: ..." (also
/// for numbers too large for a double).
nlohmann::json parseJson(const std::string& text);
/// The member as an object, or an empty object when absent or of another type.
const nlohmann::json& objectMember(const nlohmann::json& obj, const char* key);
/// The member, or null when absent (or obj is not an object).
const nlohmann::json& anyMember(const nlohmann::json& obj, const char* key);
/// The first of keys that is a string member, or "".
std::string stringProperty(const nlohmann::json& obj, std::initializer_list<const char*> keys);
/// The member as a finite number; false when absent or not a number.
bool numberMember(const nlohmann::json& obj, const char* key, double& out);

} // namespace parkbot::detail
