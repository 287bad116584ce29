#pragma once
// Mission and fence contents as MAVLink mission items, pure C++. A fence is what the
// station sends a Parkbot robot as the field: one inclusion polygon (the lawn boundary)
// and any number of exclusion polygons (obstacles), as MAV_CMD_NAV_FENCE_POLYGON_VERTEX_
// INCLUSION / _EXCLUSION items; each vertex item carries its polygon's vertex count in
// param1, consecutive items with the same command form one polygon (MAVLink's rule).
// Positions are WGS84 degE7 in x/y (MAV_FRAME_GLOBAL_INT). A fence vertex also carries what
// degE7 rounds away, in param3 (latitude) and param4 (longitude; both reserved in MAVLink's
// fence commands), in 1e-7 degrees (-0.5 to 0.5): rounded to ~1 cm the field moved cells
// along its edges, so the robot's plan was not the one the station showed. Items from a
// sender that leaves them 0 or NaN read as their degE7 positions.

#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/geo/point.hpp"

#include <vector>

namespace parkbot::comms::vehicle {

using MissionItem = mavlink::msg::MissionItemInt;

struct FencePolygons {
    std::vector<GeoPoint> inclusion;                ///< open ring, >= 3 vertices
    std::vector<std::vector<GeoPoint>> exclusions;  ///< open rings, >= 3 vertices each
};

/// Fence items (mission_type fence), sequence numbers 0..n-1. Throws parkbot::Error naming
/// the polygon with fewer than 3 vertices.
std::vector<MissionItem> fenceToItems(const FencePolygons& fence);
/// The polygons of fence items; throws parkbot::Error naming the first bad item (wrong
/// command, vertex count not matching, not exactly one inclusion polygon).
FencePolygons itemsToFence(const std::vector<MissionItem>& items);

/// A plain waypoint mission (MAV_CMD_NAV_WAYPOINT, relative altitude 0), seq 0..n-1, for
/// generic MAVLink rovers. acceptRadius_m goes in param2.
std::vector<MissionItem> waypointsToItems(const std::vector<GeoPoint>& waypoints, float acceptRadius_m);

std::int32_t toDegE7(double deg);
double fromDegE7(std::int32_t degE7);

} // namespace parkbot::comms::vehicle
