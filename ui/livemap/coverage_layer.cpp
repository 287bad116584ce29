#include "parkbot/ui/livemap/coverage_layer.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <string>

namespace parkbot::ui::livemap {

namespace {
constexpr double kPi = 3.14159265358979323846;
// Covered cells: opaque enough to read outdoors, light enough that the path shows through.
const QRgb kCoveredPixel = qPremultiply(qRgba(0x2e, 0x9d, 0x3a, 165));

double crossZ(Point2 o, Point2 a, Point2 b)
{
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Andrew's monotone chain; counter-clockwise, no repeated end point.
std::vector<Point2> convexHull(std::vector<Point2> pts)
{
    std::sort(pts.begin(), pts.end(), [](Point2 a, Point2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    if (pts.size() < 3)
        return pts;
    std::vector<Point2> h(2 * pts.size());
    std::size_t k = 0;
    for (const Point2& p : pts) {
        while (k >= 2 && crossZ(h[k - 2], h[k - 1], p) <= 0)
            --k;
        h[k++] = p;
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && crossZ(h[k - 2], h[k - 1], pts[i - 1]) <= 0)
            --k;
        h[k++] = pts[i - 1];
    }
    h.resize(k - 1);
    return h;
}

/// Even-odd crossing test.
bool insideRing(const std::vector<Point2>& ring, Point2 p)
{
    bool in = false;
    const std::size_t n = ring.size();
    for (std::size_t a = 0, b = n - 1; a < n; b = a++) {
        const Point2 pa = ring[a];
        const Point2 pb = ring[b];
        if ((pa.y > p.y) != (pb.y > p.y) && p.x < (pb.x - pa.x) * (p.y - pa.y) / (pb.y - pa.y) + pa.x)
            in = !in;
    }
    return in;
}
} // namespace

QString coverageProgressText(double fraction, double remaining_m2, double eta_s)
{
    QString eta;
    if (eta_s == kMissionDoneEta) {
        eta = CoverageLayer::tr("mission done");
    } else if (!(eta_s >= 0)) {
        eta = CoverageLayer::tr("ETA unknown");
    } else {
        const long long s = std::llround(eta_s);
        eta = s >= 3600 ? CoverageLayer::tr("ETA %1 h %2 min").arg(s / 3600).arg((s % 3600) / 60)
            : s >= 60   ? CoverageLayer::tr("ETA %1 min %2 s").arg(s / 60).arg(s % 60)
                        : CoverageLayer::tr("ETA %1 s").arg(s);
    }
    return CoverageLayer::tr("Covered %1 % \u2013 %2 m\u00b2 left \u2013 %3")
        .arg(decimal(fraction * 100.0, 1))
        .arg(decimal(remaining_m2, remaining_m2 < 100 ? 1 : 0))
        .arg(eta);
}

CoverageLayer::CoverageLayer(const map::MapFrame& frame, QGraphicsItem* parent)
    : MapLayer(QStringLiteral("coverage"), tr("Covered cells"), map::z::kCoverage, parent)
    , frame_(frame)
{
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true);
}

void CoverageLayer::setGrid(const planning::CoverageGrid& grid, const LocalFrame& fieldFrame)
{
    if (!(grid.spec.cell_m > 0) || grid.nx < 0 || grid.ny < 0 ||
        grid.cells.size() != static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny))
        throw Error("coverage layer: grid of " + std::to_string(grid.nx) + " x " + std::to_string(grid.ny) + " cells of " +
                    std::to_string(grid.spec.cell_m) + " m holds " + std::to_string(grid.cells.size()) + " cell states");
    prepareGeometryChange();
    grid_ = std::make_unique<planning::CoverageGrid>(grid);
    fieldFrame_.emplace(fieldFrame);
    freeCells_ = grid_->freeCount();
    covered_.assign(grid_->cells.size(), 0);
    coveredCells_ = 0;
    dirtyCells_ = QRect();
    allocateTiles();
    computeTransform();
    lastPatchUv_.reset();
    rateSamples_.clear();
    coveringTime_s_ = 0.0;
    lastRate_t_s_.reset();
    rateGap_ = false;
    eta_s_ = -1.0;
    update();
    emit coverageChanged(fraction(), remaining_m2(), eta_s_);
}

void CoverageLayer::setFieldGrid(const PolygonSet& region, const LocalFrame& fieldFrame, double cell_m)
{
    // Align the grid to the longest outer edge, with grid lines through its first vertex.
    double best = -1;
    Point2 a, b;
    for (const PolygonWithHoles& poly : region) {
        const std::size_t n = poly.outer.size();
        for (std::size_t k = 0; k < n; ++k) {
            const Point2 p = poly.outer[k];
            const Point2 q = poly.outer[(k + 1) % n];
            const double len = distance_m(p, q);
            if (len > best) {
                best = len;
                a = p;
                b = q;
            }
        }
    }
    if (best <= 0)
        throw Error("coverage layer: the field region has no edge to align the default grid to");
    planning::GridSpec spec;
    spec.cell_m = cell_m;
    spec.angle_rad = std::atan2(b.y - a.y, b.x - a.x);
    const double c = std::cos(spec.angle_rad);
    const double s = std::sin(spec.angle_rad);
    spec.offsetU_m = c * a.x + s * a.y;
    spec.offsetV_m = -s * a.x + c * a.y;
    setGrid(planning::rasterise(region, spec, kMaxDefaultCells), fieldFrame);
}

void CoverageLayer::allocateTiles()
{
    tiles_.clear();
    tilesX_ = (grid_->nx + kTileCells - 1) / kTileCells;
    tilesY_ = (grid_->ny + kTileCells - 1) / kTileCells;
    tiles_.reserve(static_cast<std::size_t>(tilesX_) * static_cast<std::size_t>(tilesY_));
    // Images are made on the first covered cell of their tile (most of a big park's tiles
    // start empty and a null image costs nothing).
    tiles_.resize(static_cast<std::size_t>(tilesX_) * static_cast<std::size_t>(tilesY_));
}

void CoverageLayer::computeTransform()
{
    if (!grid_ || !fieldFrame_)
        return;
    const double c = grid_->spec.cell_m;
    const Point2 uvC{grid_->u0_m + grid_->nx * c / 2, grid_->v0_m + grid_->ny * c / 2};
    const auto toScene = [&](Point2 uv) { return frame_.toScene(*fieldFrame_, grid_->toLocal(uv)); };
    // Affine through the grid's centre: within a park the exact conversion differs from it
    // by far less than a pixel.
    const QPointF s0 = toScene(uvC);
    const QPointF su = toScene({uvC.x + 1, uvC.y}) - s0;
    const QPointF sv = toScene({uvC.x, uvC.y + 1}) - s0;
    gridToScene_ = QTransform(su.x(), su.y(), sv.x(), sv.y(), s0.x() - su.x() * uvC.x - sv.x() * uvC.y,
                              s0.y() - su.y() * uvC.x - sv.y() * uvC.y);
}

void CoverageLayer::reproject(const map::MapFrame& frame)
{
    prepareGeometryChange();
    frame_ = frame;
    computeTransform();
    update();
}

bool CoverageLayer::isCovered(int i, int j) const
{
    return grid_ && grid_->inside(i, j) && covered_[static_cast<std::size_t>(j) * grid_->nx + i] != 0;
}

double CoverageLayer::fraction() const
{
    return freeCells_ == 0 ? 0.0 : static_cast<double>(coveredCells_) / static_cast<double>(freeCells_);
}

double CoverageLayer::remaining_m2() const
{
    if (!grid_)
        return 0.0;
    const double c = grid_->spec.cell_m;
    return static_cast<double>(freeCells_ - coveredCells_) * c * c;
}

void CoverageLayer::setCovered(int i, int j)
{
    const std::size_t idx = static_cast<std::size_t>(j) * grid_->nx + i;
    if (covered_[idx] || grid_->cells[idx] == planning::CellState::Blocked)
        return;
    covered_[idx] = 1;
    ++coveredCells_;
    dirtyCells_ |= QRect(i, j, 1, 1);
    const int tx = i / kTileCells;
    const int ty = j / kTileCells;
    QImage& tile = tiles_[static_cast<std::size_t>(ty) * tilesX_ + tx];
    if (tile.isNull()) {
        const int w = std::min(kTileCells, grid_->nx - tx * kTileCells);
        const int h = std::min(kTileCells, grid_->ny - ty * kTileCells);
        tile = QImage(w, h, QImage::Format_ARGB32_Premultiplied);
        tile.fill(Qt::transparent);
    }
    reinterpret_cast<QRgb*>(tile.scanLine(j - ty * kTileCells))[i - tx * kTileCells] = kCoveredPixel;
}

void CoverageLayer::markInside(const std::vector<Point2>& ringUv)
{
    if (ringUv.size() < 3)
        return;
    double umin = ringUv[0].x, umax = umin, vmin = ringUv[0].y, vmax = vmin;
    for (const Point2& p : ringUv) {
        umin = std::min(umin, p.x);
        umax = std::max(umax, p.x);
        vmin = std::min(vmin, p.y);
        vmax = std::max(vmax, p.y);
    }
    const double c = grid_->spec.cell_m;
    // Cells whose centre u0 + (i + 0.5) c lies in [umin, umax].
    const int i0 = std::max(0, static_cast<int>(std::ceil((umin - grid_->u0_m) / c - 0.5)));
    const int i1 = std::min(grid_->nx - 1, static_cast<int>(std::floor((umax - grid_->u0_m) / c - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((vmin - grid_->v0_m) / c - 0.5)));
    const int j1 = std::min(grid_->ny - 1, static_cast<int>(std::floor((vmax - grid_->v0_m) / c - 0.5)));
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
            if (insideRing(ringUv, {grid_->u0_m + (i + 0.5) * c, grid_->v0_m + (j + 0.5) * c}))
                setCovered(i, j);
}

void CoverageLayer::sweepPatch(const GeoPoint& centre, double heading_deg, double t_s, double side_m)
{
    if (!grid_ || !std::isfinite(centre.lat_deg) || !std::isfinite(centre.lon_deg) || !std::isfinite(heading_deg) || !(side_m > 0))
        return;
    const Point2 c = fieldFrame_->toLocal2(centre);
    const double h = heading_deg * kPi / 180.0;
    const Point2 fwd{std::sin(h) * side_m / 2, std::cos(h) * side_m / 2};
    const Point2 right{std::cos(h) * side_m / 2, -std::sin(h) * side_m / 2};
    std::vector<Point2> patch = {grid_->toGridFrame(c + fwd + right), grid_->toGridFrame(c + fwd - right),
                                 grid_->toGridFrame(c - fwd - right), grid_->toGridFrame(c - fwd + right)};
    const std::size_t before = coveredCells_;
    if (lastPatchUv_) {
        Point2 a{0, 0}, b{0, 0};
        for (int k = 0; k < 4; ++k) {
            a = a + 0.25 * (*lastPatchUv_)[static_cast<std::size_t>(k)];
            b = b + 0.25 * patch[static_cast<std::size_t>(k)];
        }
        if (distance_m(a, b) <= kMaxJoin_m) {
            std::vector<Point2> both = *lastPatchUv_;
            both.insert(both.end(), patch.begin(), patch.end());
            markInside(convexHull(std::move(both)));
        } else {
            markInside(patch);
        }
    } else {
        markInside(patch);
    }
    lastPatchUv_ = std::move(patch);
    if (coveredCells_ != before)
        updateDirtyCells();
    updateRate(t_s);
}

void CoverageLayer::sweepPolygon(const std::vector<Point2>& ringInFieldFrame, double t_s)
{
    if (!grid_ || ringInFieldFrame.size() < 3)
        return;
    std::vector<Point2> uv;
    uv.reserve(ringInFieldFrame.size());
    for (const Point2& p : ringInFieldFrame)
        uv.push_back(grid_->toGridFrame(p));
    const std::size_t before = coveredCells_;
    markInside(uv);
    if (coveredCells_ != before)
        updateDirtyCells();
    updateRate(t_s);
}

void CoverageLayer::updateDirtyCells()
{
    if (dirtyCells_.isNull())
        return;
    // One cell more on each side: a filtered (sub-pixel) tile bleeds into its neighbours.
    const QRect cells = dirtyCells_.adjusted(-1, -1, 1, 1);
    dirtyCells_ = QRect();
    const double c = grid_->spec.cell_m;
    update(gridToScene_.mapRect(QRectF(grid_->u0_m + cells.x() * c, grid_->v0_m + cells.y() * c, cells.width() * c, cells.height() * c)));
}

void CoverageLayer::breakSweep()
{
    lastPatchUv_.reset();
    rateGap_ = true;
}

void CoverageLayer::resetCoverage()
{
    if (!grid_)
        return;
    std::fill(covered_.begin(), covered_.end(), 0);
    for (QImage& t : tiles_)
        t = QImage();
    coveredCells_ = 0;
    dirtyCells_ = QRect();
    lastPatchUv_.reset();
    rateSamples_.clear();
    coveringTime_s_ = 0.0;
    lastRate_t_s_.reset();
    rateGap_ = false;
    eta_s_ = -1.0;
    update();
    emit coverageChanged(fraction(), remaining_m2(), eta_s_);
}

void CoverageLayer::updateRate(double t_s)
{
    if (!std::isfinite(t_s))
        return;
    if (lastRate_t_s_ && t_s < *lastRate_t_s_) {
        rateSamples_.clear(); // time went back (a replay seek, a robot reboot)
        coveringTime_s_ = 0.0;
        lastRate_t_s_.reset();
    }
    // Time spent covering: a pause or a dead link (breakSweep, or no pose for a while) does not
    // count, a pickup (poses keep coming while the rake works) does, as it will again.
    if (lastRate_t_s_ && !rateGap_)
        coveringTime_s_ += std::min(t_s - *lastRate_t_s_, kMaxSampleGap_s);
    lastRate_t_s_ = t_s;
    rateGap_ = false;
    const double now = coveringTime_s_;
    const bool changed = rateSamples_.empty() || rateSamples_.back().second != coveredCells_;
    const bool tick = rateSamples_.empty() || now - rateSamples_.back().first >= 1.0;
    if (!changed && !tick)
        return;
    rateSamples_.emplace_back(now, coveredCells_);
    // Keep one sample at or before the window's start, so the span covers the window.
    while (rateSamples_.size() > 2 && rateSamples_[1].first <= now - kRateWindow_s)
        rateSamples_.pop_front();
    const auto& [t0, n0] = rateSamples_.front();
    const double span = now - t0;
    const std::size_t remaining = freeCells_ - coveredCells_;
    if (remaining == 0)
        eta_s_ = 0.0;
    else if (span >= 5.0 && coveredCells_ > n0)
        eta_s_ = static_cast<double>(remaining) * span / static_cast<double>(coveredCells_ - n0);
    else
        eta_s_ = -1.0;
    emit coverageChanged(fraction(), remaining_m2(), eta_s_);
}

QRectF CoverageLayer::boundingRect() const
{
    if (!grid_)
        return {};
    const double c = grid_->spec.cell_m;
    return gridToScene_.mapRect(QRectF(grid_->u0_m, grid_->v0_m, grid_->nx * c, grid_->ny * c));
}

void CoverageLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    if (!grid_ || coveredCells_ == 0)
        return;
    bool invertible = false;
    const QTransform sceneToGrid = gridToScene_.inverted(&invertible);
    if (!invertible)
        return;
    const double c = grid_->spec.cell_m;
    const QRectF uv = sceneToGrid.mapRect(option->exposedRect);
    const double tileSide = kTileCells * c;
    const int tx0 = std::max(0, static_cast<int>(std::floor((uv.left() - grid_->u0_m) / tileSide)));
    const int tx1 = std::min(tilesX_ - 1, static_cast<int>(std::floor((uv.right() - grid_->u0_m) / tileSide)));
    const int ty0 = std::max(0, static_cast<int>(std::floor((uv.top() - grid_->v0_m) / tileSide)));
    const int ty1 = std::min(tilesY_ - 1, static_cast<int>(std::floor((uv.bottom() - grid_->v0_m) / tileSide)));
    const double ppm = QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    painter->save();
    painter->setTransform(gridToScene_, true);
    // Crisp squares when a cell is a few pixels or more; filtered when cells are sub-pixel.
    painter->setRenderHint(QPainter::SmoothPixmapTransform, ppm * c < 3.0);
    painter->setRenderHint(QPainter::Antialiasing, false);
    for (int ty = ty0; ty <= ty1; ++ty) {
        for (int tx = tx0; tx <= tx1; ++tx) {
            const QImage& tile = tiles_[static_cast<std::size_t>(ty) * tilesX_ + tx];
            if (tile.isNull())
                continue;
            const QRectF target(grid_->u0_m + tx * tileSide, grid_->v0_m + ty * tileSide, tile.width() * c, tile.height() * c);
            painter->drawImage(target, tile);
        }
    }
    painter->restore();
}

} // namespace parkbot::ui::livemap
