#pragma once
// Planar polygons in a local ENU frame (metres). A Ring is an open ring: the closing
// vertex is not repeated. Orientation convention: outer rings counter-clockwise
// (positive signed area), holes clockwise, as RFC 7946 asks for GeoJSON.

#include "parkbot/core_export.hpp"
#include "parkbot/geo/point.hpp"

#include <optional>
#include <vector>

namespace parkbot {

using Ring = std::vector<Point2>;

/// An outer ring (counter-clockwise) with holes (clockwise).
struct PolygonWithHoles {
    Ring outer;
    std::vector<Ring> holes;
};

/// Signed area by the shoelace formula, m^2: > 0 counter-clockwise.
PARKBOT_CORE_EXPORT double signedArea_m2(const Ring& ring);
/// Area of the outer ring minus the holes, m^2.
PARKBOT_CORE_EXPORT double area_m2(const PolygonWithHoles& polygon);
/// Perimeter of the closed ring, metres.
PARKBOT_CORE_EXPORT double perimeter_m(const Ring& ring);

/// Reverses the ring in place when its orientation differs from the one asked for.
PARKBOT_CORE_EXPORT void orient(Ring& ring, bool counterClockwise);

/// True when p lies strictly inside the ring (even-odd rule; points on an edge may
/// go either way).
PARKBOT_CORE_EXPORT bool containsPoint(const Ring& ring, Point2 p);

/// Two edges of one ring that cross or touch although they are not neighbours.
struct SelfIntersection {
    std::size_t edgeA = 0; ///< edge from vertex edgeA to edgeA + 1
    std::size_t edgeB = 0; ///< edge from vertex edgeB to edgeB + 1 (mod size)
    Point2 where;          ///< a point both edges share
};

/// The first pair of non-adjacent edges that intersect, if any. O(n log n) average
/// (sweep over edges sorted by x), fine for the ~100k-vertex rings fields have.
PARKBOT_CORE_EXPORT std::optional<SelfIntersection> findSelfIntersection(const Ring& ring);

/// True when an edge of a crosses or touches an edge of b. O((n + m) log(n + m)) average.
PARKBOT_CORE_EXPORT bool ringsCross(const Ring& a, const Ring& b);

/// Axis-aligned bounding box, metres.
struct PARKBOT_CORE_EXPORT Box2 {
    Point2 min{1e300, 1e300};
    Point2 max{-1e300, -1e300};
    void extend(Point2 p);
    bool empty() const { return min.x > max.x; }
    double width() const { return max.x - min.x; }
    double height() const { return max.y - min.y; }
};
PARKBOT_CORE_EXPORT Box2 boundingBox(const Ring& ring);

} // namespace parkbot
