#pragma once
// The standard messages Parkbot uses (DESIGN.md §5), from MAVLink's minimal.xml and
// common.xml, one header per group. Fields are in wire order; names, types, units and
// CRC_EXTRA as in the XML (tests/mavlink checks every layout and CRC_EXTRA against
// node-mavlink's definitions). Pure C++.

#include "parkbot/comms/mavlink/messages_data.hpp"
#include "parkbot/comms/mavlink/messages_mission.hpp"
#include "parkbot/comms/mavlink/messages_system.hpp"
#include "parkbot/comms/mavlink/messages_telemetry.hpp"
