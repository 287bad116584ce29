#pragma once
// Boolean operations and offsets on polygons in a local frame (metres), on Clipper
// (integer arithmetic, so results are robust). Coordinates are snapped to a 0.1 mm
// grid on the way in; keep field-sized inputs (|x|, |y| < 1e8 m).

#include "parkbot/core_export.hpp"
#include "parkbot/geo/polygon.hpp"

#include <vector>

namespace parkbot {

/// A set of disjoint polygons with holes (the result of every operation here).
using PolygonSet = std::vector<PolygonWithHoles>;

/// Resolution of the integer grid the operations snap to, metres.
inline constexpr double kPolygonOpsResolution_m = 1e-4;

/// Union of rings (each ring filled, whatever its orientation).
PARKBOT_CORE_EXPORT PolygonSet unionOf(const std::vector<Ring>& rings);
/// Intersection of a polygon set with rings.
PARKBOT_CORE_EXPORT PolygonSet intersectionOf(const PolygonSet& subject, const std::vector<Ring>& clip);
/// subject minus the union of clip.
PARKBOT_CORE_EXPORT PolygonSet differenceOf(const PolygonSet& subject, const std::vector<Ring>& clip);
/// Grows (delta_m > 0) or shrinks (delta_m < 0) a polygon set; holes move the other way.
/// Corners of a grown set are rounded (arcs with at most arcTolerance_m error).
PARKBOT_CORE_EXPORT PolygonSet offsetOf(const PolygonSet& subject, double delta_m, double arcTolerance_m = 0.005);

/// Total area of a set, m^2.
PARKBOT_CORE_EXPORT double area_m2(const PolygonSet& set);
/// The rings of a set (outers and holes), as a flat list.
PARKBOT_CORE_EXPORT std::vector<Ring> ringsOf(const PolygonSet& set);

} // namespace parkbot
