#include "narrow_places.hpp"

#include "parkbot/geo/polygon_ops.hpp"

#include <algorithm>

namespace parkbot::ui::planning {

namespace {

QPainterPath pathOf(const PolygonWithHoles& p, const QTransform& t)
{
    QPainterPath path;
    auto add = [&](const Ring& r) {
        QPolygonF poly;
        for (Point2 q : r)
            poly << t.map(QPointF(q.x, q.y));
        if (!poly.isEmpty())
            poly << poly.front();
        path.addPolygon(poly);
        path.closeSubpath();
    };
    add(p.outer);
    for (const Ring& h : p.holes)
        add(h);
    path.setFillRule(Qt::OddEvenFill);
    return path;
}

Box2 boxOf(const Ring& r) { return boundingBox(r); }

bool boxesMeet(const Box2& a, const Box2& b, double margin)
{
    return a.min.x - margin <= b.max.x && b.min.x - margin <= a.max.x && a.min.y - margin <= b.max.y &&
           b.min.y - margin <= a.max.y;
}

} // namespace

std::vector<PlanWarning> narrowPlaces(const Field& field, double robotWidth_m, const QTransform& toScene)
{
    std::vector<PlanWarning> out;
    if (!(robotWidth_m > 0))
        return out;
    const PolygonSet fieldSet{field.polygon()};
    const double half = robotWidth_m / 2.0;
    const PolygonSet opened = offsetOf(offsetOf(fieldSet, -half), half);
    // field minus opened: minus the outer rings, plus what lies in the opening's holes
    // (the clip rings of differenceOf are filled whole, holes included).
    std::vector<Ring> outers, holes;
    for (const PolygonWithHoles& p : opened) {
        outers.push_back(p.outer);
        for (const Ring& h : p.holes)
            holes.push_back(h);
    }
    PolygonSet lost = differenceOf(fieldSet, outers);
    for (const Ring& h : holes) {
        const PolygonSet inHole = intersectionOf(fieldSet, {h});
        lost.insert(lost.end(), inHole.begin(), inHole.end());
    }
    // A corner's sliver is a small fraction of width^2; keep what is at least a robot's
    // footprint long, or separates parts.
    const double minStrip_m2 = robotWidth_m * robotWidth_m;
    const double touch_m = 0.01;
    std::vector<Box2> openedBoxes;
    for (const PolygonWithHoles& p : opened)
        openedBoxes.push_back(boxOf(p.outer));
    for (const PolygonWithHoles& piece : lost) {
        const double a = area_m2(piece);
        if (a < 1e-4)
            continue;
        int touching = 0;
        const PolygonSet grown = offsetOf(PolygonSet{piece}, touch_m);
        const Box2 box = boxOf(piece.outer);
        for (std::size_t k = 0; k < opened.size() && touching < 2; ++k) {
            if (!boxesMeet(box, openedBoxes[k], touch_m))
                continue;
            if (area_m2(intersectionOf(grown, {opened[k].outer})) > 1e-6) {
                // inside the opening's outer ring, but maybe only in one of its holes
                const PolygonSet reallyTouching = differenceOf(intersectionOf(grown, {opened[k].outer}), opened[k].holes);
                touching += area_m2(reallyTouching) > 1e-6;
            }
        }
        const bool neck = touching >= 2;
        if (!neck && a < minStrip_m2)
            continue;
        PlanWarning w;
        w.kind = neck ? PlanWarning::Kind::Neck : PlanWarning::Kind::NarrowPassage;
        w.area_m2 = a;
        w.width_m = robotWidth_m;
        w.shape = pathOf(piece, toScene);
        w.sceneRect = w.shape.boundingRect();
        out.push_back(std::move(w));
    }
    std::stable_sort(out.begin(), out.end(), [](const PlanWarning& x, const PlanWarning& y) {
        return (x.kind == PlanWarning::Kind::Neck) != (y.kind == PlanWarning::Kind::Neck)
                   ? x.kind == PlanWarning::Kind::Neck
                   : x.area_m2 > y.area_m2;
    });
    return out;
}

} // namespace parkbot::ui::planning
