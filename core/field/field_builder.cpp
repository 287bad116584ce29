#include "parkbot/field/field_builder.hpp"

#include "parkbot/geo/polygon_ops.hpp"
#include "ring_checks.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace parkbot {
namespace {

struct CheckedObstacle {
    std::string name;
    std::string where;
    Ring ring; // clockwise
};

std::string fmt(double v, int decimals)
{
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(decimals);
    s << v;
    return s.str();
}

std::string quoted(const std::string& name) { return "'" + name + "'"; }

// A location at the centre of a ring's bounding box (local metres), for problems about a
// whole ring or an area, so an editor can show the spot.
ProblemLocation atCentreOf(const Ring& ring)
{
    const Box2 box = boundingBox(ring);
    ProblemLocation l;
    if (!box.empty())
        l.at_m = Point2{0.5 * (box.min.x + box.max.x), 0.5 * (box.min.y + box.max.y)};
    return l;
}

// Area tolerance for comparing a ring with its snapped (0.1 mm grid) boolean results.
double snapTolerance_m2(const Ring& ring) { return std::max(1e-4, perimeter_m(ring) * kPolygonOpsResolution_m); }

GeoPoint chooseOrigin(const RawFieldDocument& doc, const FieldBuildOptions& options)
{
    if (options.localOrigin)
        return *options.localOrigin;
    if (doc.kind == CoordinateKind::LocalMetres && doc.datum)
        return *doc.datum;
    // Centre of the boundaries' bounding box: keeps the tangent-plane error smallest.
    double minLon = 1e9, maxLon = -1e9, minLat = 1e9, maxLat = -1e9;
    for (const RawPolygon& b : doc.boundaries)
        for (const auto& c : b.outer.coords)
            if (isValidLatLon(c[1], c[0])) {
                minLon = std::min(minLon, c[0]);
                maxLon = std::max(maxLon, c[0]);
                minLat = std::min(minLat, c[1]);
                maxLat = std::max(maxLat, c[1]);
            }
    if (minLon > maxLon)
        return GeoPoint{};
    return GeoPoint{0.5 * (minLat + maxLat), 0.5 * (minLon + maxLon), 0.0};
}

// Obstacles of one boundary: drop the ones outside, cut crossing ones out of the
// boundary, merge overlapping ones. Returns false (with an error) when nothing usable is left.
bool resolveObstacles(const std::string& fieldWhere, Ring& boundary, std::vector<CheckedObstacle> candidates,
                      std::vector<Obstacle>& out, std::vector<Problem>& problems)
{
    std::vector<CheckedObstacle> inside;
    std::vector<CheckedObstacle> crossing;
    const PolygonSet boundarySet{PolygonWithHoles{boundary, {}}};
    for (CheckedObstacle& o : candidates) {
        // Exact test first: no edge contact and a vertex inside means wholly inside.
        if (!ringsCross(boundary, o.ring) && containsPoint(boundary, o.ring[0])) {
            inside.push_back(std::move(o));
            continue;
        }
        const double own = std::abs(signedArea_m2(o.ring));
        const double shared = area_m2(intersectionOf(boundarySet, {o.ring}));
        const double tol = snapTolerance_m2(o.ring);
        if (shared <= tol) {
            problems.push_back({Severity::Warning, "obstacle-outside", o.where,
                                "obstacle " + quoted(o.name) + " lies wholly outside the boundary of " + fieldWhere
                                    + ": dropped",
                                atCentreOf(o.ring)});
        } else if (shared < own - tol) {
            problems.push_back({Severity::Warning, "obstacle-crosses-boundary", o.where,
                                "obstacle " + quoted(o.name) + " crosses the boundary of " + fieldWhere
                                    + ": its part inside (" + fmt(shared, 2) + " of " + fmt(own, 2)
                                    + " m^2) is cut out of the boundary",
                                atCentreOf(o.ring)});
            crossing.push_back(std::move(o));
        } else {
            inside.push_back(std::move(o));
        }
    }

    if (!crossing.empty()) {
        std::vector<Ring> cut;
        for (const auto& o : crossing)
            cut.push_back(o.ring);
        PolygonSet rest = differenceOf(boundarySet, cut);
        if (rest.empty()) {
            problems.push_back({Severity::Error, "no-free-area", fieldWhere, "obstacles cover the whole field"});
            return false;
        }
        if (rest.size() > 1) {
            std::sort(rest.begin(), rest.end(),
                      [](const auto& a, const auto& b) { return area_m2(a) > area_m2(b); });
            problems.push_back({Severity::Error, "field-split", fieldWhere,
                                "obstacles crossing the boundary split the field into " + std::to_string(rest.size())
                                    + " parts (largest " + fmt(area_m2(rest[0]), 2)
                                    + " m^2); draw each part as its own field"});
            return false;
        }
        boundary = rest[0].outer;
        for (std::size_t i = 0; i < rest[0].holes.size(); ++i)
            inside.push_back({"enclosed " + std::to_string(i), fieldWhere, rest[0].holes[i]});
    }

    std::vector<Ring> rings;
    for (const auto& o : inside)
        rings.push_back(o.ring);
    const PolygonSet merged = unionOf(rings);
    if (merged.size() == inside.size()) {
        // Disjoint already: keep the input vertices exactly (no snapping).
        for (auto& o : inside)
            out.push_back({o.name, std::move(o.ring)});
        return true;
    }
    for (const PolygonWithHoles& m : merged) {
        std::vector<std::string> members;
        for (const auto& o : inside)
            if (area_m2(intersectionOf(PolygonSet{PolygonWithHoles{m.outer, {}}}, {o.ring})) > snapTolerance_m2(o.ring))
                members.push_back(o.name);
        std::string name;
        for (const auto& n : members)
            name += (name.empty() ? "" : "+") + n;
        if (members.size() > 1)
            problems.push_back({Severity::Warning, "obstacles-merged", fieldWhere,
                                "overlapping obstacles " + name + " merged into one obstacle of "
                                    + fmt(std::abs(signedArea_m2(m.outer)), 2) + " m^2",
                                atCentreOf(m.outer)});
        if (!m.holes.empty())
            problems.push_back({Severity::Warning, "enclosed-area", fieldWhere,
                                "obstacles " + name + " enclose " + std::to_string(m.holes.size())
                                    + " area(s) the robot cannot reach: treated as obstacle",
                                atCentreOf(m.holes.front())});
        Ring r = m.outer;
        orient(r, false);
        out.push_back({name, std::move(r)});
    }
    return true;
}

struct FarVertex {
    std::string where;
    std::size_t index;
    double x, y;
};
/// A coordinate in at most 7 significant digits (a typo can be 300 digits long in fixed notation).
std::string shortNumber(double v)
{
    std::ostringstream o;
    o.precision(7);
    o << v;
    return o.str();
}

/// The first vertex of any ring further than limit from the origin on either axis.
std::optional<FarVertex> farVertex(const RawFieldDocument& doc, double limit)
{
    const auto inRing = [&](const RawRing& ring) -> std::optional<FarVertex> {
        for (std::size_t i = 0; i < ring.coords.size(); ++i)
            if (!(std::abs(ring.coords[i][0]) <= limit && std::abs(ring.coords[i][1]) <= limit))
                return FarVertex{ring.where, i, ring.coords[i][0], ring.coords[i][1]};
        return std::nullopt;
    };
    for (const std::vector<RawPolygon>* set : {&doc.boundaries, &doc.obstacles})
        for (const RawPolygon& p : *set) {
            if (auto f = inRing(p.outer))
                return f;
            for (const RawRing& h : p.holes)
                if (auto f = inRing(h))
                    return f;
        }
    return std::nullopt;
}
} // namespace

FieldBuildResult buildFields(const RawFieldDocument& doc, const FieldBuildOptions& options)
{
    FieldBuildResult result;
    std::vector<Problem>& problems = result.problems;
    problems = doc.problems;

    CoordinateKind kind = options.localOrigin ? CoordinateKind::LocalMetres : doc.kind;
    if (kind == CoordinateKind::LocalMetres && !options.localOrigin && !doc.datum) {
        problems.push_back({Severity::Error, "needs-origin", "",
                            "the file gives local metres without a datum; pass --local-origin LAT,LON"});
        return result;
    }
    if (doc.boundaries.empty()) {
        problems.push_back({Severity::Error, "no-boundary", "", "the file holds no boundary polygon"});
        return result;
    }
    if (kind == CoordinateKind::LocalMetres) {
        // The same plausibility as for degrees, in metres: a vertex far out (1e300 m, a typo of
        // a few digits) is not a lawn, and the polygon operations cannot represent it.
        const double maxOffset_m = options.maxSpan_deg * 111'000.0;
        if (auto far = farVertex(doc, maxOffset_m)) {
            problems.push_back({Severity::Error, "implausible-local-metres", far->where,
                                "vertex " + std::to_string(far->index) + " (" + shortNumber(far->x) + ", " + shortNumber(far->y)
                                    + ") m lies more than " + fmt(maxOffset_m / 1000.0, 1)
                                    + " km from the origin: too far for a field in local metres"});
            return result;
        }
    }
    if (kind == CoordinateKind::LonLat) {
        double minLon = 1e9, maxLon = -1e9, minLat = 1e9, maxLat = -1e9;
        for (const RawPolygon& b : doc.boundaries)
            for (const auto& c : b.outer.coords) {
                minLon = std::min(minLon, c[0]);
                maxLon = std::max(maxLon, c[0]);
                minLat = std::min(minLat, c[1]);
                maxLat = std::max(maxLat, c[1]);
            }
        const double span = std::max(maxLon - minLon, maxLat - minLat);
        if (span > options.maxSpan_deg) {
            problems.push_back({Severity::Error, "implausible-lon-lat", "",
                                "coordinates span " + fmt(span, 3) + " degrees (over "
                                    + fmt(span * 111.0, 0)
                                    + " km), too large for a field: they look like local metres, not longitude/latitude; "
                                      "if so, pass --local-origin LAT,LON"});
            return result;
        }
    }

    const LocalFrame frame(chooseOrigin(doc, options));
    const detail::ToLocal toLocal = [&](const std::array<double, 2>& c) {
        return kind == CoordinateKind::LonLat ? frame.toLocal2(GeoPoint{c[1], c[0], frame.origin().height_m})
                                              : Point2{c[0], c[1]};
    };

    std::vector<CheckedObstacle> standalone;
    for (const RawPolygon& o : doc.obstacles) {
        // A standalone obstacle is a polygon of its own (counter-clockwise in the file);
        // it is stored as a hole (clockwise) without a note.
        if (auto ring = detail::checkRing(o.outer, kind, toLocal, true, problems)) {
            std::reverse(ring->begin(), ring->end());
            standalone.push_back({o.name, o.outer.where, std::move(*ring)});
        }
        if (!o.holes.empty())
            problems.push_back({Severity::Warning, "obstacle-holes", o.outer.where,
                                "holes in obstacle " + quoted(o.name) + " ignored (the robot cannot reach them)"});
    }
    std::vector<bool> standaloneUsed(standalone.size(), false);

    for (std::size_t k = 0; k < doc.boundaries.size(); ++k) {
        const RawPolygon& b = doc.boundaries[k];
        std::optional<Ring> boundary = detail::checkRing(b.outer, kind, toLocal, true, problems);
        std::vector<CheckedObstacle> candidates;
        for (std::size_t h = 0; h < b.holes.size(); ++h) {
            if (auto ring = detail::checkRing(b.holes[h], kind, toLocal, false, problems))
                candidates.push_back({(b.name.empty() ? "hole " : b.name + " hole ") + std::to_string(h + 1),
                                      b.holes[h].where, std::move(*ring)});
        }
        if (!boundary)
            continue;
        const std::string fieldName = !b.name.empty() ? b.name
            : (doc.boundaries.size() == 1 && !doc.name.empty()) ? doc.name
                                                                 : "field " + std::to_string(k + 1);
        const PolygonSet boundarySet{PolygonWithHoles{*boundary, {}}};
        for (std::size_t i = 0; i < standalone.size(); ++i) {
            // A standalone obstacle belongs to every boundary it touches.
            if (doc.boundaries.size() == 1
                || area_m2(intersectionOf(boundarySet, {standalone[i].ring})) > snapTolerance_m2(standalone[i].ring)) {
                candidates.push_back(standalone[i]);
                standaloneUsed[i] = true;
            }
        }
        std::vector<Obstacle> obstacles;
        Ring outline = *boundary;
        if (!resolveObstacles(quoted(fieldName), outline, std::move(candidates), obstacles, problems))
            continue;
        Field field(fieldName, frame, std::move(outline), std::move(obstacles));
        if (field.area_m2() > options.largeFieldWarning_m2)
            problems.push_back({Severity::Warning, "large-field", b.outer.where,
                                "field " + quoted(fieldName) + " covers " + fmt(field.area_m2() / 1e6, 2)
                                    + " km^2: a 0.3 m grid over it has " + fmt(field.area_m2() / 0.09 / 1e6, 1)
                                    + " M cells"});
        result.fields.push_back(std::move(field));
    }
    for (std::size_t i = 0; i < standalone.size(); ++i)
        if (!standaloneUsed[i])
            problems.push_back({Severity::Warning, "obstacle-outside", standalone[i].where,
                                "obstacle " + quoted(standalone[i].name) + " lies outside every boundary: dropped",
                                atCentreOf(standalone[i].ring)});
    return result;
}

} // namespace parkbot
