#pragma once
// Simulated time. The simulator advances in fixed steps; with a speed-up factor K
// the wall clock runs K times slower than simulated time (K = 0: as fast as possible).

#include <cstdint>

namespace parkbot::sim {

class SimClock {
public:
    /// step_s: simulation step, seconds (> 0); speedUp: simulated seconds per wall
    /// second (>= 0, 0 = unthrottled). Throws parkbot::Error on invalid values.
    SimClock(double step_s, double speedUp);

    double step_s() const { return step_s_; }
    double speedUp() const { return speedUp_; }
    /// Simulated time since start, seconds (exact multiple of the step).
    double now_s() const { return static_cast<double>(ticks_) * step_s_; }
    std::uint64_t ticks() const { return ticks_; }
    void advance() { ++ticks_; }
    /// Wall-clock seconds that should have passed at the current simulated time
    /// (for pacing); 0 when unthrottled.
    double wallTarget_s() const { return speedUp_ > 0.0 ? now_s() / speedUp_ : 0.0; }

private:
    double step_s_;
    double speedUp_;
    std::uint64_t ticks_ = 0;
};

} // namespace parkbot::sim
