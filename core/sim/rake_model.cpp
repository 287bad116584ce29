#include "parkbot/sim/rake_model.hpp"

#include "parkbot/core/error.hpp"

namespace parkbot::sim {

double rakeSuccessProbability(ItemKind kind)
{
    // Assumptions (docs/simulation.md): the bow-rake's 82.5 % bench figure spread over kinds by
    // how well tines slide under them; the paper's field trial lost a paper bag (too large).
    switch (kind) {
    case ItemKind::Bottle: return 0.90;
    case ItemKind::Can: return 0.92;
    case ItemKind::Wrapper: return 0.85;
    case ItemKind::Cup: return 0.85;
    case ItemKind::PaperBag: return 0.10;
    case ItemKind::BottleCap: return 0.80;
    case ItemKind::Napkin: return 0.80;
    case ItemKind::Leaf: return 0.70;
    case ItemKind::Twig: return 0.60;
    case ItemKind::Flower: return 0.0; // rooted
    }
    return 0.0;
}

RakeModel::RakeModel(const RakeParameters& parameters, RandomSource random)
    : p_(parameters)
    , random_(random)
{
    if (!(p_.cycle_s > 0.0) || !(p_.reach_m > 0.0))
        throw Error("rake: cycle time and reach must be positive");
}

RakeResult RakeModel::cycle(SimWorld& world, Point2 target_m, double t_s)
{
    RakeResult r;
    r.duration_s = p_.cycle_s;
    const std::vector<int> inReach = world.itemsNear(target_m, p_.reach_m);
    if (inReach.empty())
        return r;
    r.itemId = inReach.front();
    const WorldItem& item = world.items()[static_cast<std::size_t>(*r.itemId)];
    r.success = random_.chance(rakeSuccessProbability(item.kind));
    if (r.success)
        world.pickUp(*r.itemId, t_s + p_.cycle_s);
    return r;
}

} // namespace parkbot::sim
