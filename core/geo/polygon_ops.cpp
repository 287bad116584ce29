#include "parkbot/geo/polygon_ops.hpp"

#include "parkbot/core/error.hpp"

#include <polyclipping/clipper.hpp>

#include <cmath>
#include <string>

namespace parkbot {
namespace {

constexpr double kScale = 1.0 / kPolygonOpsResolution_m;

/// Clipper's integer coordinates hold about 4.6e18 units (hiRange); beyond that it throws its
/// own exception type, so a coordinate out of range is refused here with the core's.
constexpr double kMaxCoordinate_m = 1e14;

ClipperLib::cInt toUnits(double v_m)
{
    if (!(std::abs(v_m) <= kMaxCoordinate_m))
        throw Error("polygon operations: coordinate " + std::to_string(v_m) + " m is outside +-1e14 m");
    return static_cast<ClipperLib::cInt>(std::llround(v_m * kScale));
}

ClipperLib::Path toPath(const Ring& ring)
{
    ClipperLib::Path path;
    path.reserve(ring.size());
    for (Point2 p : ring)
        path.emplace_back(toUnits(p.x), toUnits(p.y));
    return path;
}

ClipperLib::Paths toPaths(const std::vector<Ring>& rings)
{
    ClipperLib::Paths paths;
    paths.reserve(rings.size());
    for (const Ring& r : rings)
        paths.push_back(toPath(r));
    return paths;
}

Ring toRing(const ClipperLib::Path& path)
{
    Ring ring;
    ring.reserve(path.size());
    for (const auto& p : path)
        ring.push_back({static_cast<double>(p.X) / kScale, static_cast<double>(p.Y) / kScale});
    return ring;
}

void collect(const ClipperLib::PolyNode& node, PolygonSet& out)
{
    for (const ClipperLib::PolyNode* child : node.Childs) {
        // Children of the root (and of holes) are outers; their children are holes.
        PolygonWithHoles poly;
        poly.outer = toRing(child->Contour);
        orient(poly.outer, true);
        for (const ClipperLib::PolyNode* hole : child->Childs) {
            Ring h = toRing(hole->Contour);
            orient(h, false);
            poly.holes.push_back(std::move(h));
            collect(*hole, out); // islands inside holes
        }
        out.push_back(std::move(poly));
    }
}

ClipperLib::Paths setToPaths(const PolygonSet& set) { return toPaths(ringsOf(set)); }

PolygonSet run(ClipperLib::ClipType type, const ClipperLib::Paths& subject, const ClipperLib::Paths& clip,
               ClipperLib::PolyFillType subjectFill)
{
    ClipperLib::Clipper c;
    c.AddPaths(subject, ClipperLib::ptSubject, true);
    if (!clip.empty())
        c.AddPaths(clip, ClipperLib::ptClip, true);
    ClipperLib::PolyTree tree;
    c.Execute(type, tree, subjectFill, ClipperLib::pftNonZero);
    PolygonSet out;
    collect(tree, out);
    return out;
}

} // namespace

std::vector<Ring> ringsOf(const PolygonSet& set)
{
    std::vector<Ring> rings;
    for (const PolygonWithHoles& p : set) {
        rings.push_back(p.outer);
        for (const Ring& h : p.holes)
            rings.push_back(h);
    }
    return rings;
}

PolygonSet unionOf(const std::vector<Ring>& rings)
{
    // Orient every ring counter-clockwise so each is filled on its own (non-zero rule).
    std::vector<Ring> ccw = rings;
    for (Ring& r : ccw)
        orient(r, true);
    return run(ClipperLib::ctUnion, toPaths(ccw), {}, ClipperLib::pftNonZero);
}

PolygonSet intersectionOf(const PolygonSet& subject, const std::vector<Ring>& clip)
{
    std::vector<Ring> ccw = clip;
    for (Ring& r : ccw)
        orient(r, true);
    return run(ClipperLib::ctIntersection, setToPaths(subject), toPaths(ccw), ClipperLib::pftNonZero);
}

PolygonSet differenceOf(const PolygonSet& subject, const std::vector<Ring>& clip)
{
    std::vector<Ring> ccw = clip;
    for (Ring& r : ccw)
        orient(r, true);
    return run(ClipperLib::ctDifference, setToPaths(subject), toPaths(ccw), ClipperLib::pftNonZero);
}

PolygonSet offsetOf(const PolygonSet& subject, double delta_m, double arcTolerance_m)
{
    ClipperLib::ClipperOffset off(2.0, arcTolerance_m * kScale);
    off.AddPaths(setToPaths(subject), ClipperLib::jtRound, ClipperLib::etClosedPolygon);
    ClipperLib::PolyTree tree;
    off.Execute(tree, delta_m * kScale);
    PolygonSet out;
    collect(tree, out);
    return out;
}

double area_m2(const PolygonSet& set)
{
    double a = 0.0;
    for (const PolygonWithHoles& p : set)
        a += area_m2(p);
    return a;
}

} // namespace parkbot
