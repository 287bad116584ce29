#pragma once
// The pickup mechanism as the autonomy sees it: start a cycle aimed at a spot on the ground,
// then poll until it reports. The simulator's rake and the real actuator bridge implement it.

#include "parkbot/core_export.hpp"
#include "parkbot/geo/point.hpp"

#include <optional>
#include <string>

namespace parkbot::autonomy {

struct PickupOutcome {
    bool success = false;
    std::string detail; ///< e.g. "bin sensor: item", "nothing under the rake", "jammed"
};

class PARKBOT_CORE_EXPORT PickupActuator {
public:
    virtual ~PickupActuator();
    /// Begin one cycle at robot time t_s, aimed at target_m (local ENU metres).
    virtual void start(double t_s, Point2 target_m) = 0;
    /// The outcome once the cycle has finished; nothing while it runs.
    virtual std::optional<PickupOutcome> poll(double t_s) = 0;
};

} // namespace parkbot::autonomy
