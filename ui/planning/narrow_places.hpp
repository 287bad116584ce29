#pragma once
// Places of a field narrower than the robot: the field minus its opening by a disc of the
// robot's width (shrink by half the width, grow back). A piece of that difference that
// touches two or more parts of the opening is a neck the robot cannot pass (the parts on
// either side are planned apart or not at all); a larger piece touching at most one is a
// strip or corner the robot cannot enter. Slivers in ordinary corners are left out.

#include "parkbot/field/field.hpp"
#include "parkbot/ui/planning/plan_scene.hpp"

#include <vector>

namespace parkbot::ui::planning {

/// robotWidth_m: the robot's body width, metres; toScene: field-local -> scene.
std::vector<PlanWarning> narrowPlaces(const Field& field, double robotWidth_m, const QTransform& toScene);

} // namespace parkbot::ui::planning
