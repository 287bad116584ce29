#pragma once
// A field as the MAVLink fence that carries it to the robot (DESIGN.md §4: one inclusion
// polygon, the boundary, and one exclusion polygon per obstacle), and back. The fence holds
// WGS84 degE7 plus the rest in float params (mission_items.hpp), so the robot's field is the
// station's to far below a millimetre, not to ~1 cm; the station still plans on
// fieldAsTheRobotSeesIt() so both sides plan the very same field and their digests agree.

#include "parkbot/comms/vehicle/mission_items.hpp"
#include "parkbot/field/field.hpp"

#include <string>

namespace parkbot::comms::vehicle {

/// The field's boundary and obstacles as fence polygons (open rings, WGS84).
FencePolygons fieldToFence(const Field& field);

/// The field a fence describes, checked like any field file (buildFields): throws parkbot::Error
/// naming the first problem (e.g. an obstacle crossing the boundary). name: the field's name.
Field fieldFromFence(const FencePolygons& fence, const std::string& name);

/// fieldFromFence(itemsToFence(fenceToItems(fieldToFence(field)))): what the robot builds
/// from the fence the station sends for this field.
Field fieldAsTheRobotSeesIt(const Field& field);

} // namespace parkbot::comms::vehicle
