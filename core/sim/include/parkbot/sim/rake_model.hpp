#pragma once
// The bow-rake pickup: a cycle that takes time and succeeds with a probability per kind of
// item. The probabilities are this project's assumptions, anchored on the paper's figures:
// 82.5 % bench success of the bow-rake, 89 % of detected items picked in the field trial, a
// paper bag too large for the rake, a bottle cap small but flat (docs/simulation.md).

#include "parkbot/sim/random_source.hpp"
#include "parkbot/sim/sim_world.hpp"

#include <optional>

namespace parkbot::sim {

struct RakeParameters {
    double cycle_s = 6.0;       ///< lower, slide under, brush into the bin, raise
    double reach_m = 0.2;       ///< items whose centre is this close to the patch centre can be raked
};

/// Success probability of one rake cycle for an item of this kind.
double rakeSuccessProbability(ItemKind kind);

struct RakeResult {
    bool success = false;
    std::optional<int> itemId;  ///< the item the rake went for (none in reach: nothing to pick)
    double duration_s = 0.0;
};

class RakeModel {
public:
    RakeModel(const RakeParameters& parameters, RandomSource random);
    /// One cycle aimed at `target_m` (the patch where the detection was); picks the nearest item
    /// in reach, trash or not (a rake does not know), and removes it from the world on success.
    RakeResult cycle(SimWorld& world, Point2 target_m, double t_s);
    const RakeParameters& parameters() const { return p_; }

private:
    RakeParameters p_;
    RandomSource random_;
};

} // namespace parkbot::sim
