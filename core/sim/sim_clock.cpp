#include "parkbot/sim/sim_clock.hpp"

#include "parkbot/core/error.hpp"

#include <cmath>
#include <string>

namespace parkbot::sim {

SimClock::SimClock(double step_s, double speedUp)
    : step_s_(step_s)
    , speedUp_(speedUp)
{
    if (!(step_s > 0.0) || !std::isfinite(step_s))
        throw Error("simulation step " + std::to_string(step_s) + " s must be a positive number of seconds");
    if (!(speedUp >= 0.0) || !std::isfinite(speedUp))
        throw Error("speed-up " + std::to_string(speedUp) + " must be >= 0 (0 = as fast as possible)");
}

} // namespace parkbot::sim
