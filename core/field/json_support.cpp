#include "json_support.hpp"

#include "parkbot/core/error.hpp"

#include <cmath>

namespace parkbot::detail {

using nlohmann::json;

namespace {

std::string lineColumn(const std::string& text, std::size_t byte)
{
    std::size_t line = 1;
    std::size_t col = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// nlohmann's messages start with "[json.exception.x.NNN] ": keep what follows.
std::string withoutTag(const std::string& message)
{
    const auto close = message.find("] ");
    return close == std::string::npos ? message : message.substr(close + 2);
}

} // namespace

json parseJson(const std::string& text)
{
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        throw Error("not valid JSON at " + lineColumn(text, e.byte > 0 ? e.byte - 1 : 0) + ": " + withoutTag(e.what()));
    } catch (const json::exception& e) {
        // e.g. out_of_range 406: a number literal too large for a double.
        throw Error("not valid JSON: " + withoutTag(e.what()));
    }
}

const json& objectMember(const json& obj, const char* key)
{
    static const json empty = json::object();
    if (!obj.is_object())
        return empty;
    const auto it = obj.find(key);
    return it != obj.end() && it->is_object() ? *it : empty;
}

const json& anyMember(const json& obj, const char* key)
{
    static const json null;
    if (!obj.is_object())
        return null;
    const auto it = obj.find(key);
    return it != obj.end() ? *it : null;
}

std::string stringProperty(const json& obj, std::initializer_list<const char*> keys)
{
    if (!obj.is_object())
        return {};
    for (const char* k : keys) {
        const auto it = obj.find(k);
        if (it != obj.end() && it->is_string())
            return it->get<std::string>();
    }
    return {};
}

bool numberMember(const json& obj, const char* key, double& out)
{
    const json& v = anyMember(obj, key);
    if (!v.is_number())
        return false;
    out = v.get<double>();
    return std::isfinite(out);
}

} // namespace parkbot::detail
