#pragma once
// A message struct's fields as JSON (nlohmann::json, no Qt), field names as in the XML:
// integers as numbers except 64-bit ones as decimal strings (JSON numbers lose precision
// past 2^53), floats as numbers, char[N] as a string up to the first NUL, other arrays as
// arrays. Used by the interop tests and `parkbot mavlink decode --frames`.

#include "parkbot/comms/mavlink/message_info.hpp"
#include "parkbot/comms/mavlink/registry.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <type_traits>

namespace parkbot::comms::mavlink {
namespace detail {

template <class T> nlohmann::json scalarJson(T v)
{
    if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, std::uint64_t>)
        return std::to_string(v);
    else if constexpr (std::is_same_v<T, char>)
        return std::string(1, v);
    else if constexpr (std::is_floating_point_v<T>)
        return static_cast<double>(v);
    else
        return static_cast<std::int64_t>(v);
}

struct ToJsonVisitor {
    nlohmann::json* out;
    void extensions() {}
    template <class T> void operator()(const char* name, T& v, FieldFlag = FieldFlag::None) { (*out)[name] = scalarJson(v); }
    template <class T, std::size_t N> void operator()(const char* name, std::array<T, N>& v, FieldFlag = FieldFlag::None)
    {
        if constexpr (std::is_same_v<T, char>) {
            (*out)[name] = toString(v);
        } else {
            nlohmann::json a = nlohmann::json::array();
            for (const T& e : v)
                a.push_back(scalarJson(e));
            (*out)[name] = a;
        }
    }
};

} // namespace detail

template <class M> nlohmann::json toJson(const M& m)
{
    nlohmann::json out = nlohmann::json::object();
    detail::ToJsonVisitor v{&out};
    const_cast<M&>(m).visit(v); // ToJsonVisitor only reads
    return out;
}

/// Decodes a known frame's payload to JSON; null for an unknown id.
inline nlohmann::json payloadJson(std::uint32_t msgid, const std::vector<std::uint8_t>& payload)
{
    nlohmann::json out;
    withMessageType(msgid, [&](auto m) {
        using M = decltype(m);
        out = toJson(unpackPayload<M>(payload.data(), payload.size()));
    });
    return out;
}

} // namespace parkbot::comms::mavlink
