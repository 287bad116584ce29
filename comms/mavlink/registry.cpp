#include "parkbot/comms/mavlink/registry.hpp"

#include <unordered_map>

namespace parkbot::comms::mavlink {
namespace {

const std::unordered_map<std::uint32_t, const MessageInfo*>& table()
{
    static const auto map = [] {
        std::unordered_map<std::uint32_t, const MessageInfo*> m;
        forEachMessageType([&](auto msg) { m.emplace(decltype(msg)::kId, &messageInfo<decltype(msg)>()); });
        return m;
    }();
    return map;
}

} // namespace

const MessageInfo* findMessageInfo(std::uint32_t id)
{
    const auto& t = table();
    const auto it = t.find(id);
    return it == t.end() ? nullptr : it->second;
}

std::vector<const MessageInfo*> knownMessageInfos()
{
    std::vector<const MessageInfo*> out;
    forEachMessageType([&](auto msg) { out.push_back(&messageInfo<decltype(msg)>()); });
    return out;
}

} // namespace parkbot::comms::mavlink
