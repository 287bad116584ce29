#include "ring_checks.hpp"

#include "parkbot/geo/local_frame.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace parkbot::detail {

std::string formatPair(double a, double b, int decimals)
{
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(decimals);
    s << '(' << a << ", " << b << ')';
    return s.str();
}

namespace {

void add(std::vector<Problem>& problems, Severity severity, const char* code, const std::string& where,
         const std::string& message, ProblemLocation location = {})
{
    problems.push_back(Problem{severity, code, where, message, location});
}

ProblemLocation atVertex(std::size_t vertex, std::optional<Point2> at_m = std::nullopt)
{
    ProblemLocation l;
    l.vertex = vertex;
    l.at_m = at_m;
    return l;
}

} // namespace

std::optional<Ring> checkRing(const RawRing& raw, CoordinateKind kind, const ToLocal& toLocal, bool ccw,
                              std::vector<Problem>& problems)
{
    const int decimals = kind == CoordinateKind::LonLat ? 8 : 3;
    const auto& c = raw.coords;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const double x = c[i][0];
        const double y = c[i][1];
        if (!std::isfinite(x) || !std::isfinite(y)) {
            add(problems, Severity::Error, "bad-coordinate", raw.where,
                "vertex " + std::to_string(i) + " has a coordinate that is not a finite number", atVertex(i));
            return std::nullopt;
        }
        if (kind == CoordinateKind::LonLat && !isValidLatLon(y, x)) {
            add(problems, Severity::Error, "not-lon-lat", raw.where,
                "vertex " + std::to_string(i) + " " + formatPair(x, y, 6)
                    + " is not a valid longitude/latitude; if the file is in local metres, pass --local-origin LAT,LON",
                atVertex(i));
            return std::nullopt;
        }
    }
    if (c.empty()) {
        add(problems, Severity::Error, "too-few-vertices", raw.where, "ring has no vertices");
        return std::nullopt;
    }
    std::vector<std::array<double, 2>> pts = c;
    const bool closed = pts.size() >= 2 && pts.front() == pts.back();
    if (raw.mustBeClosed && !closed) {
        add(problems, Severity::Error, "ring-not-closed", raw.where,
            "ring is not closed: its last vertex " + formatPair(pts.back()[0], pts.back()[1], decimals)
                + " differs from its first " + formatPair(pts.front()[0], pts.front()[1], decimals)
                + " (the format requires the first vertex to be repeated at the end)",
            atVertex(pts.size() - 1, toLocal(pts.back())));
        return std::nullopt;
    }
    if (closed)
        pts.pop_back();

    // Consecutive duplicates (including last == first after unclosing) are dropped.
    // rawIndex keeps each kept vertex's index in the ring as given, for locations.
    std::vector<std::array<double, 2>> unique;
    std::vector<std::size_t> rawIndex;
    unique.reserve(pts.size());
    rawIndex.reserve(pts.size());
    std::size_t dropped = 0;
    std::optional<std::size_t> firstDropped;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (!unique.empty() && unique.back() == pts[i]) {
            ++dropped;
            if (!firstDropped)
                firstDropped = i;
            continue;
        }
        unique.push_back(pts[i]);
        rawIndex.push_back(i);
    }
    while (unique.size() > 1 && unique.front() == unique.back()) {
        if (!firstDropped)
            firstDropped = rawIndex.back();
        unique.pop_back();
        rawIndex.pop_back();
        ++dropped;
    }
    if (dropped > 0)
        add(problems, Severity::Info, "duplicate-vertices", raw.where,
            std::to_string(dropped) + " repeated consecutive vertices dropped",
            atVertex(*firstDropped, toLocal(pts[*firstDropped])));
    if (unique.size() < 3) {
        add(problems, Severity::Error, "too-few-vertices", raw.where,
            "ring has " + std::to_string(unique.size()) + " distinct vertices; a polygon needs at least 3");
        return std::nullopt;
    }

    Ring ring;
    ring.reserve(unique.size());
    for (const auto& p : unique)
        ring.push_back(toLocal(p));

    if (const auto hit = findSelfIntersection(ring)) {
        const std::size_t n = unique.size();
        const auto& a = unique[hit->edgeA];
        const auto& b = unique[hit->edgeB];
        add(problems, Severity::Error, "self-intersection", raw.where,
            "ring intersects itself: edge " + std::to_string(hit->edgeA) + "-" + std::to_string((hit->edgeA + 1) % n)
                + " from " + formatPair(a[0], a[1], decimals) + " crosses edge " + std::to_string(hit->edgeB) + "-"
                + std::to_string((hit->edgeB + 1) % n) + " from " + formatPair(b[0], b[1], decimals)
                + " near local " + formatPair(hit->where.x, hit->where.y, 3) + " m",
            [&] {
                ProblemLocation l;
                l.edge = rawIndex[hit->edgeA];
                l.vertex = rawIndex[hit->edgeA];
                l.otherEdge = rawIndex[hit->edgeB];
                l.at_m = hit->where;
                return l;
            }());
        return std::nullopt;
    }
    const double area = signedArea_m2(ring);
    if (std::abs(area) < 1e-6) {
        add(problems, Severity::Error, "zero-area", raw.where,
            "ring encloses no area (its vertices are collinear or coincide)");
        return std::nullopt;
    }
    // Orientation is normalised silently: files disagree on it (KML and OpenMower have
    // no rule) and nothing about the field changes.
    if ((area > 0) != ccw)
        std::reverse(ring.begin(), ring.end());
    return ring;
}

} // namespace parkbot::detail
