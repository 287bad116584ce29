#pragma once
// What the autonomy reports: every mission transition or refusal, every frame's verdict,
// detections with a thumbnail, pickup results and status lines. The onboard process turns
// them into MAVLink messages; tests read them directly.

#include "parkbot/geo/point.hpp"
#include "parkbot/mission/mission_state_machine.hpp"

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace parkbot::autonomy {

struct FrameVerdict {
    double t_s = 0.0;
    std::uint32_t frame = 0;     ///< frame counter since start
    double pTrash = 0.0;
    bool isTrash = false;
    double movingAverage = 0.0;
    Point2 patch_m;              ///< the camera patch's centre by the pose estimate, local ENU
};

struct Detection {
    double t_s = 0.0;
    std::uint32_t id = 0;        ///< detection counter since start: 1 for the first
    Point2 position_m;           ///< estimated centre of the patch that triggered, local ENU
    Point2 target_m;             ///< where the rake is sent: the located item, local ENU
    bool located = false;        ///< target_m came from the classifier's location in the frame
    double pTrash = 0.0;         ///< of the triggering frame
    std::vector<std::uint8_t> thumbnailJpeg; ///< small JPEG of the triggering frame
};

struct PickupReport {
    double t_s = 0.0;
    std::uint32_t detectionId = 0;
    bool success = false;
    double duration_s = 0.0;
    std::string detail;
};

struct StatusLine {
    double t_s = 0.0;
    enum class Severity { Info, Warning, Critical } severity = Severity::Info;
    std::string text;
};

struct MissionChange {
    double t_s = 0.0;
    mission::Transition transition;
};

using AutonomyEvent = std::variant<MissionChange, FrameVerdict, Detection, PickupReport, StatusLine>;

} // namespace parkbot::autonomy
