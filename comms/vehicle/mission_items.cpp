#include "parkbot/comms/vehicle/mission_items.hpp"

#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/core/error.hpp"

#include <cmath>
#include <string>

namespace parkbot::comms::vehicle {

std::int32_t toDegE7(double deg)
{
    return static_cast<std::int32_t>(std::llround(deg * 1e7));
}

double fromDegE7(std::int32_t degE7)
{
    return static_cast<double>(degE7) * 1e-7;
}

namespace {

void addPolygon(std::vector<MissionItem>& out, const std::vector<GeoPoint>& ring, std::uint16_t command)
{
    for (const GeoPoint& p : ring) {
        MissionItem it;
        it.seq = static_cast<std::uint16_t>(out.size());
        it.command = command;
        it.frame = kFrameGlobalInt;
        it.mission_type = static_cast<std::uint8_t>(MissionType::Fence);
        it.param1 = static_cast<float>(ring.size());
        it.x = toDegE7(p.lat_deg);
        it.y = toDegE7(p.lon_deg);
        it.param3 = static_cast<float>(p.lat_deg * 1e7 - it.x);
        it.param4 = static_cast<float>(p.lon_deg * 1e7 - it.y);
        it.autocontinue = 1;
        out.push_back(it);
    }
}

// The vertex's degE7 position plus its sub-degE7 part (param3/param4); absent (0 or NaN from a
// sender that does not fill them): the degE7 position alone.
double vertexDegrees(std::int32_t degE7, float rest, const std::string& where, const char* param)
{
    if (std::isnan(rest))
        return fromDegE7(degE7);
    if (!(std::abs(rest) <= 0.5f))
        throw Error(where + ": " + param + " " + std::to_string(rest) +
                    " is not the vertex's position beyond degE7 (-0.5 to 0.5, in 1e-7 degrees)");
    return (static_cast<double>(degE7) + static_cast<double>(rest)) * 1e-7;
}

} // namespace

std::vector<MissionItem> fenceToItems(const FencePolygons& fence)
{
    if (fence.inclusion.size() < 3)
        throw Error("fence: inclusion polygon has " + std::to_string(fence.inclusion.size()) + " vertices, needs at least 3");
    std::vector<MissionItem> out;
    addPolygon(out, fence.inclusion, cmd::kFencePolygonVertexInclusion);
    for (std::size_t i = 0; i < fence.exclusions.size(); ++i) {
        if (fence.exclusions[i].size() < 3)
            throw Error("fence: exclusion polygon " + std::to_string(i) + " has " + std::to_string(fence.exclusions[i].size())
                        + " vertices, needs at least 3");
        addPolygon(out, fence.exclusions[i], cmd::kFencePolygonVertexExclusion);
    }
    if (out.size() > 65535)
        throw Error("fence: " + std::to_string(out.size()) + " vertices, MAVLink carries at most 65535 items");
    return out;
}

FencePolygons itemsToFence(const std::vector<MissionItem>& items)
{
    FencePolygons fence;
    bool haveInclusion = false;
    std::size_t i = 0;
    while (i < items.size()) {
        const MissionItem& first = items[i];
        const std::string where = "fence item " + std::to_string(i);
        if (first.command != cmd::kFencePolygonVertexInclusion && first.command != cmd::kFencePolygonVertexExclusion)
            throw Error(where + ": command " + std::to_string(first.command)
                        + " is not a polygon vertex (5001 inclusion, 5002 exclusion)");
        const float countF = first.param1;
        if (!(countF >= 3) || countF != std::floor(countF) || countF > 65535)
            throw Error(where + ": vertex count (param1) " + std::to_string(countF) + " is not a whole number >= 3");
        const auto count = static_cast<std::size_t>(countF);
        if (i + count > items.size())
            throw Error(where + ": polygon of " + std::to_string(count) + " vertices but only "
                        + std::to_string(items.size() - i) + " items left");
        std::vector<GeoPoint> ring;
        for (std::size_t k = i; k < i + count; ++k) {
            if (items[k].command != first.command || items[k].param1 != countF)
                throw Error("fence item " + std::to_string(k) + ": expected vertex " + std::to_string(k - i + 1) + " of "
                            + std::to_string(count) + " of the polygon starting at item " + std::to_string(i));
            const std::string itemWhere = "fence item " + std::to_string(k);
            ring.push_back({vertexDegrees(items[k].x, items[k].param3, itemWhere, "param3 (latitude)"),
                            vertexDegrees(items[k].y, items[k].param4, itemWhere, "param4 (longitude)"), 0.0});
        }
        if (first.command == cmd::kFencePolygonVertexInclusion) {
            if (haveInclusion)
                throw Error(where + ": a second inclusion polygon (Parkbot fields have one boundary)");
            haveInclusion = true;
            fence.inclusion = std::move(ring);
        } else {
            fence.exclusions.push_back(std::move(ring));
        }
        i += count;
    }
    if (!haveInclusion)
        throw Error("fence: no inclusion polygon (the field boundary) among " + std::to_string(items.size()) + " items");
    return fence;
}

std::vector<MissionItem> waypointsToItems(const std::vector<GeoPoint>& waypoints, float acceptRadius_m)
{
    if (waypoints.size() > 65535)
        throw Error("mission: " + std::to_string(waypoints.size()) + " waypoints, MAVLink carries at most 65535 items");
    std::vector<MissionItem> out;
    out.reserve(waypoints.size());
    for (const GeoPoint& p : waypoints) {
        MissionItem it;
        it.seq = static_cast<std::uint16_t>(out.size());
        it.command = cmd::kNavWaypoint;
        it.frame = kFrameGlobalRelativeAltInt;
        it.mission_type = static_cast<std::uint8_t>(MissionType::Mission);
        it.param2 = acceptRadius_m;
        it.x = toDegE7(p.lat_deg);
        it.y = toDegE7(p.lon_deg);
        it.autocontinue = 1;
        it.current = out.empty() ? 1 : 0;
        out.push_back(it);
    }
    return out;
}

} // namespace parkbot::comms::vehicle
