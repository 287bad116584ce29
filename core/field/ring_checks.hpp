#pragma once
// Per-ring checks of buildFields(): coordinates, closure, duplicates, vertex count,
// area, self-intersection. Internal to the core.

#include "parkbot/field/problem.hpp"
#include "parkbot/field/raw_field.hpp"
#include "parkbot/geo/polygon.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace parkbot::detail {

/// Maps a file coordinate pair to the local frame.
using ToLocal = std::function<Point2(const std::array<double, 2>&)>;

/// Checks one ring. Errors and notes go to problems; returns the local ring (open,
/// oriented counter-clockwise when ccw, else clockwise) or nullopt on any error.
std::optional<Ring> checkRing(const RawRing& raw, CoordinateKind kind, const ToLocal& toLocal, bool ccw,
                              std::vector<Problem>& problems);

/// "(x, y)" with the given number of decimals.
std::string formatPair(double a, double b, int decimals);

} // namespace parkbot::detail
