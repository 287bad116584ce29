#include "parkbot/ui/planning/plan_scene.hpp"

#include "narrow_places.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::ui::planning {

using parkbot::planning::CellState;
using parkbot::planning::CoverageGrid;

namespace {

void addRing(QPainterPath& path, const Ring& ring, const QTransform& t)
{
    if (ring.size() < 3)
        return;
    QPolygonF poly;
    poly.reserve(static_cast<qsizetype>(ring.size()) + 1);
    for (Point2 p : ring)
        poly << t.map(QPointF(p.x, p.y));
    poly << poly.front();
    path.addPolygon(poly);
    path.closeSubpath();
}

// Grid frame (u, v) metres -> field-local ENU metres (inverse of CoverageGrid::toGridFrame).
QTransform gridToLocal(const CoverageGrid& g)
{
    const double c = std::cos(g.spec.angle_rad), s = std::sin(g.spec.angle_rad);
    return QTransform(c, s, -s, c, 0, 0);
}

QRectF cellsRect(const CoverageGrid& g, int i0, int j0, int i1, int j1, const QTransform& gridToScene)
{
    const double d = g.spec.cell_m;
    const QRectF uv(QPointF(g.u0_m + i0 * d, g.v0_m + j0 * d), QPointF(g.u0_m + (i1 + 1) * d, g.v0_m + (j1 + 1) * d));
    return gridToScene.mapRect(uv);
}

// 4-connected groups of unreachable cells (state Free after planning), largest first.
void unreachableGroups(const CoverageGrid& g, const QTransform& gridToScene, std::size_t maxGroups, PlanScene& out)
{
    std::vector<PlanWarning> groups;
    std::vector<std::uint8_t> seen(g.cells.size(), 0);
    std::vector<std::int32_t> queue;
    const double cellArea = g.spec.cell_m * g.spec.cell_m;
    for (std::size_t c0 = 0; c0 < g.cells.size(); ++c0) {
        if (g.cells[c0] != CellState::Free || seen[c0])
            continue;
        queue.assign(1, static_cast<std::int32_t>(c0));
        seen[c0] = 1;
        int i0 = g.nx, j0 = g.ny, i1 = -1, j1 = -1;
        for (std::size_t q = 0; q < queue.size(); ++q) {
            const int i = queue[q] % g.nx, j = queue[q] / g.nx;
            i0 = std::min(i0, i);
            i1 = std::max(i1, i);
            j0 = std::min(j0, j);
            j1 = std::max(j1, j);
            const int ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
            for (int o = 0; o < 4; ++o) {
                if (!g.inside(ni[o], nj[o]))
                    continue;
                const std::size_t n = static_cast<std::size_t>(nj[o]) * g.nx + ni[o];
                if (g.cells[n] == CellState::Free && !seen[n]) {
                    seen[n] = 1;
                    queue.push_back(static_cast<std::int32_t>(n));
                }
            }
        }
        PlanWarning w;
        w.kind = PlanWarning::Kind::Unreachable;
        w.cells = queue.size();
        w.area_m2 = static_cast<double>(queue.size()) * cellArea;
        w.sceneRect = cellsRect(g, i0, j0, i1, j1, gridToScene);
        groups.push_back(w);
    }
    std::stable_sort(groups.begin(), groups.end(), [](const PlanWarning& a, const PlanWarning& b) { return a.cells > b.cells; });
    if (groups.size() > maxGroups) {
        out.unreachableGroupsOmitted = groups.size() - maxGroups;
        groups.resize(maxGroups);
    }
    out.warnings.insert(out.warnings.end(), groups.begin(), groups.end());
}

QImage halve(const QImage& in)
{
    return in.scaled(std::max(1, (in.width() + 1) / 2), std::max(1, (in.height() + 1) / 2), Qt::IgnoreAspectRatio,
                     Qt::SmoothTransformation)
        .convertToFormat(QImage::Format_ARGB32_Premultiplied);
}

} // namespace

QTransform localToScene(const map::MapFrame& frame, const LocalFrame& local)
{
    if (frame.sameOrigin(local))
        return QTransform(1, 0, 0, -1, 0, 0);
    const QPointF p0 = frame.toScene(local, Point2{0, 0});
    const QPointF ex = (frame.toScene(local, Point2{100, 0}) - p0) / 100.0;
    const QPointF ny = (frame.toScene(local, Point2{0, 100}) - p0) / 100.0;
    return QTransform(ex.x(), ex.y(), ny.x(), ny.y(), p0.x(), p0.y());
}

CellRaster buildCellRaster(const CoverageGrid& g, const QTransform& gridToScene,
                           const std::function<QRgb(CellState)>& colourOf)
{
    CellRaster r;
    int i0 = g.nx, j0 = g.ny, i1 = -1, j1 = -1;
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
            if (qAlpha(colourOf(g.at(i, j))) != 0) {
                i0 = std::min(i0, i);
                i1 = std::max(i1, i);
                j0 = std::min(j0, j);
                j1 = std::max(j1, j);
            }
    if (i1 < 0)
        return r;
    QImage img(i1 - i0 + 1, j1 - j0 + 1, QImage::Format_ARGB32_Premultiplied);
    const QRgb lut[3] = {colourOf(CellState::Blocked), colourOf(CellState::Free), colourOf(CellState::Covered)};
    // Rows top-down in the scene (v grows up, scene y down): with an unrotated grid the
    // image then maps to the screen with positive scales, QPainter's fast scaling path.
    for (int y = 0; y < img.height(); ++y) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(y));
        const CellState* cells = g.cells.data() + static_cast<std::size_t>(j1 - y) * g.nx + i0;
        for (int x = 0; x < img.width(); ++x)
            line[x] = lut[static_cast<int>(cells[x])];
    }
    const double d = g.spec.cell_m;
    r.imageToScene = QTransform(d, 0, 0, -d, g.u0_m + i0 * d, g.v0_m + (j1 + 1) * d) * gridToScene;
    r.levels.push_back(std::move(img));
    while (r.levels.back().width() > 256 || r.levels.back().height() > 256)
        r.levels.push_back(halve(r.levels.back()));
    return r;
}

PlanScene buildPlanScene(const Field& field, const parkbot::planning::CoveragePlan& plan, const map::MapFrame& frame,
                         std::size_t maxUnreachableGroups)
{
    PlanScene s;
    const QTransform toScene = localToScene(frame, field.frame());
    const CoverageGrid& g = plan.grid;
    const QTransform gridToScene = gridToLocal(g) * toScene;

    QVector<QPointF> pts;
    pts.reserve(static_cast<qsizetype>(plan.waypoints_local.size()));
    for (Point2 p : plan.waypoints_local)
        pts.push_back(toScene.map(QPointF(p.x, p.y)));
    s.path = map::PolylineLod::build(pts);
    s.start = toScene.map(QPointF(plan.start.x, plan.start.y));

    addRing(s.fieldOutline, field.boundary(), toScene);
    for (const Obstacle& o : field.obstacles())
        addRing(s.fieldOutline, o.ring, toScene);
    s.fieldRect = s.fieldOutline.boundingRect();
    s.clearanceBand = s.fieldOutline;
    for (const PolygonWithHoles& p : plan.freeRegion) {
        addRing(s.clearanceBand, p.outer, toScene);
        for (const Ring& h : p.holes)
            addRing(s.clearanceBand, h, toScene);
    }
    s.clearanceBand.setFillRule(Qt::OddEvenFill);

    // Opaque enough to read over imagery; unreachable cells in a colour of their own
    // (and named in the warnings list, with outlines on the warnings layer).
    s.cells = buildCellRaster(g, gridToScene, [](CellState c) -> QRgb {
        switch (c) {
        case CellState::Covered: return qPremultiply(qRgba(0x3c, 0xa0, 0x46, 150));
        case CellState::Free: return qPremultiply(qRgba(0xd0, 0x20, 0x20, 220));
        case CellState::Blocked: break;
        }
        return 0;
    });
    s.covered = buildCellRaster(g, gridToScene, [](CellState c) -> QRgb {
        return c == CellState::Covered ? qPremultiply(qRgba(0x0b, 0x3d, 0xc8, 190)) : 0;
    });
    s.clearance_m = plan.report.clearance_m;
    s.unreachable = buildCellRaster(g, gridToScene, [](CellState c) -> QRgb {
        return c == CellState::Free ? qPremultiply(qRgba(0xd0, 0x10, 0x10, 235)) : 0;
    });

    // Warnings: unreachable groups, necks and narrow strips, the edge band, invalid segments.
    unreachableGroups(g, gridToScene, maxUnreachableGroups, s);
    const double width = robotWidth_m(plan.report.cell_m, plan.report.clearance_m);
    for (PlanWarning& w : narrowPlaces(field, width, toScene))
        s.warnings.push_back(std::move(w));
    PlanWarning band;
    band.kind = PlanWarning::Kind::EdgeBand;
    band.area_m2 = std::max(0.0, field.area_m2() - area_m2(plan.freeRegion));
    band.width_m = plan.report.clearance_m;
    band.sceneRect = s.fieldRect;
    if (band.area_m2 > 0)
        s.warnings.push_back(band);
    if (plan.report.invalid_segments > 0) {
        PlanWarning bad;
        bad.kind = PlanWarning::Kind::InvalidSegments;
        bad.cells = plan.report.invalid_segments;
        bad.sceneRect = s.fieldRect;
        s.warnings.push_back(bad);
    }
    return s;
}

} // namespace parkbot::ui::planning
