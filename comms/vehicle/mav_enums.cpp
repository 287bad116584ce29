#include "parkbot/comms/vehicle/mav_enums.hpp"

namespace parkbot::comms::vehicle {

const char* mavResultName(MavResult r)
{
    switch (r) {
    case MavResult::Accepted: return "accepted";
    case MavResult::TemporarilyRejected: return "temporarily rejected";
    case MavResult::Denied: return "denied";
    case MavResult::Unsupported: return "unsupported";
    case MavResult::Failed: return "failed";
    case MavResult::InProgress: return "in progress";
    case MavResult::Cancelled: return "cancelled";
    }
    return "unknown result";
}

const char* missionTypeName(MissionType t)
{
    switch (t) {
    case MissionType::Mission: return "mission";
    case MissionType::Fence: return "fence";
    case MissionType::Rally: return "rally";
    case MissionType::All: return "all";
    }
    return "unknown mission type";
}

const char* missionResultName(MissionResult r)
{
    switch (r) {
    case MissionResult::Accepted: return "accepted";
    case MissionResult::Error: return "error";
    case MissionResult::UnsupportedFrame: return "unsupported frame";
    case MissionResult::Unsupported: return "unsupported";
    case MissionResult::NoSpace: return "no space";
    case MissionResult::Invalid: return "invalid";
    case MissionResult::InvalidSequence: return "invalid sequence";
    case MissionResult::Denied: return "denied";
    case MissionResult::OperationCancelled: return "operation cancelled";
    }
    return "unknown mission result";
}

} // namespace parkbot::comms::vehicle
