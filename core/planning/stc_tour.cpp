// Joining the trees and emitting the tour (stc_tour.hpp, 3).
#include "stc_builder.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::planning::detail {

Tour TourBuilder::run(std::int32_t startCell, TourStats& stats)
{
    if (startCell < 0 || static_cast<std::size_t>(startCell) >= g_.cells.size() ||
        g_.cells[static_cast<std::size_t>(startCell)] == CellState::Blocked)
        throw Error("coverage planner: internal error, start cell is not free");
    auto at = [&](double fraction) {
        if (checkpoint)
            checkpoint(fraction);
    };
    indexCells();
    at(0.13);
    chooseParityAndBuildUnits(stats);
    at(0.36);
    uf_.resize(units_.size());
    for (std::size_t u = 0; u < uf_.size(); ++u)
        uf_[u] = static_cast<std::int32_t>(u);
    const std::int32_t s = dense_[static_cast<std::size_t>(startCell)];
    if (pattern_ == TreePattern::Scan)
        buildScanForest();
    else
        buildSpiralForest(unitOf_[static_cast<std::size_t>(s)]);
    at(0.83);
    spliceSingles();
    at(0.86);
    // The cycles now hold the forest; units, union-find and unit labels are done with.
    for (auto* v : {&unitOf_, &uf_}) {
        v->clear();
        v->shrink_to_fit();
    }
    units_.clear();
    units_.shrink_to_fit();

    // Link trees and singles breadth-first from the start's tree. Each tree is reached
    // once, through one cell (its entry); links lists (cell, entry) in the order made.
    const std::size_t n = gridOf_.size();
    // A cell's tree: the label of its cycle, found by walking every cycle once.
    std::vector<std::int32_t> rootOf(n, -1);
    std::int32_t labels = 0;
    for (std::size_t d = 0; d < n; ++d) {
        if (rootOf[d] >= 0)
            continue;
        forEachOnCycle(static_cast<std::int32_t>(d), [&](std::int32_t c) { rootOf[static_cast<std::size_t>(c)] = labels; });
        ++labels;
    }
    std::vector<std::uint8_t> attached(static_cast<std::size_t>(labels), 0);
    auto isAttached = [&](std::int32_t c) { return attached[static_cast<std::size_t>(rootOf[static_cast<std::size_t>(c)])] != 0; };
    std::vector<std::int32_t> entries; // trees in the order they were reached, by entry cell
    struct Link {
        std::int32_t first;  // the cell the excursion leaves from (dense)
        std::int32_t second; // the entry cell of the tree it reaches (dense)
        std::int32_t via;    // index into transits, -1: a direct move
    };
    std::vector<Link> links;
    std::vector<TransitPath> transits;
    auto link = [&](std::int32_t x, std::int32_t y, std::int32_t via = -1) {
        attached[static_cast<std::size_t>(rootOf[static_cast<std::size_t>(y)])] = 1;
        entries.push_back(y);
        links.push_back({x, y, via});
        nb_[static_cast<std::size_t>(x)] |= kNbHasChild;
        ++stats.components;
        ++stats.excursions;
    };
    attached[static_cast<std::size_t>(rootOf[static_cast<std::size_t>(s)])] = 1;
    entries.push_back(s);
    ++stats.components;
    // Along the lanes first: an excursion along a lane costs one reversal, across it three turns.
    static constexpr int kOrder[4] = {0, 2, 1, 3};
    // Diagonal joins (cells sharing only a corner) are tried once the 4-neighbour search
    // runs dry, in the order they were met, so they are used only where nothing else reaches.
    static constexpr int kDiagI[4] = {1, -1, -1, 1};
    static constexpr int kDiagJ[4] = {1, 1, -1, -1};
    // Links across the lanes wait until no link along a lane is left, so leftover cells
    // in a row are reached as one run from its end (a reversal) rather than each by its
    // own spike (about two turns per cell) at the same length.
    std::vector<std::pair<std::int32_t, std::int32_t>> across; // (from, to) dense
    std::size_t nextAcross = 0;
    std::vector<std::pair<std::int32_t, std::int32_t>> diagonal; // (from, to) dense
    std::size_t nextDiagonal = 0;
    constexpr std::size_t kMaxTransitTries = 5000; // bounds the work on fields with many pockets
    std::size_t transitTries = 0;
    std::uint32_t transitRound = 1;
    std::vector<std::uint32_t> triedTransit(static_cast<std::size_t>(labels), 0);
    std::size_t k = 0;
    for (;;) {
        at(0.86 + 0.09 * static_cast<double>(k) / static_cast<double>(std::max<std::int32_t>(1, labels)));
        for (; k < entries.size(); ++k)
            forEachOnCycle(entries[k], [&](std::int32_t x) {
                const std::int32_t gx = gridOf_[static_cast<std::size_t>(x)];
                const int xi = gx % g_.nx, xj = gx / g_.nx;
                for (int o : kOrder) {
                    const std::int32_t y = dense(xi + kDi[o], xj + kDj[o]);
                    if (y < 0 || isAttached(y))
                        continue;
                    if (o == 0 || o == 2)
                        link(x, y);
                    else
                        across.emplace_back(x, y);
                }
                for (int o = 0; o < 4; ++o) {
                    const std::int32_t y = dense(xi + kDiagI[o], xj + kDiagJ[o]);
                    if (y >= 0 && !isAttached(y) && dense(xi + kDiagI[o], xj) < 0 && dense(xi, xj + kDiagJ[o]) < 0)
                        diagonal.emplace_back(x, y);
                }
            });
        bool joined = false;
        for (; nextAcross < across.size() && !joined; ++nextAcross) {
            const auto [x, y] = across[nextAcross];
            if (!isAttached(y)) {
                link(x, y);
                joined = true;
            }
        }
        for (; nextDiagonal < diagonal.size() && !joined; ++nextDiagonal) {
            const auto [x, y] = diagonal[nextDiagonal];
            if (isAttached(y) || !diagonalOk_ ||
                !diagonalOk_(gridOf_[static_cast<std::size_t>(x)], gridOf_[static_cast<std::size_t>(y)]))
                continue;
            link(x, y);
            ++stats.diagonal_links;
            joined = true;
        }
        // Last resort: a transit path off the grid to a tree not reached yet. A tree that
        // found none is tried again only after something new was joined.
        for (std::size_t d = 0; d < n && !joined && transit_ && transitTries < kMaxTransitTries; ++d) {
            const auto label = static_cast<std::size_t>(rootOf[d]);
            if (attached[label] || triedTransit[label] == transitRound)
                continue;
            triedTransit[label] = transitRound;
            ++transitTries;
            std::vector<std::int32_t> pocket;
            forEachOnCycle(static_cast<std::int32_t>(d),
                           [&](std::int32_t c) { pocket.push_back(gridOf_[static_cast<std::size_t>(c)]); });
            std::optional<TransitPath> t = transit_(pocket, [&](std::int32_t gridCell) {
                const std::int32_t c = dense_[static_cast<std::size_t>(gridCell)];
                return c >= 0 && isAttached(c);
            });
            if (!t)
                continue;
            const std::int32_t x = dense_[static_cast<std::size_t>(t->fromCell)];
            const std::int32_t y = dense_[static_cast<std::size_t>(t->toCell)];
            transits.push_back(std::move(*t));
            link(x, y, static_cast<std::int32_t>(transits.size() - 1));
            ++stats.transit_links;
            ++transitRound;
            joined = true;
        }
        if (!joined)
            break;
    }
    rootOf.clear();
    rootOf.shrink_to_fit();
    at(0.95);
    // Excursions grouped by the cell they leave from, in the order they were made there.
    std::stable_sort(links.begin(), links.end(), [](const Link& a, const Link& b) { return a.first < b.first; });
    auto firstLink = [&](std::int32_t x) -> std::int32_t {
        if (!(nb_[static_cast<std::size_t>(x)] & kNbHasChild))
            return -1;
        const auto it = std::lower_bound(links.begin(), links.end(), x,
                                         [](const Link& l, std::int32_t v) { return l.first < v; });
        return static_cast<std::int32_t>(it - links.begin());
    };

    // Emit: walk the start's cycle; at each cell first make its excursions (each walks
    // the entry's cycle the same way and comes back), then move on.
    struct Frame {
        std::int32_t start;
        std::int32_t cur;
        std::int32_t prev;
        std::int32_t link; // next excursion from cur (index into links), -1: none
        std::int32_t via;  // the transit this excursion came by, -1: a direct move
    };
    Tour tour;
    tour.steps.reserve(n + 2 * links.size() + 1);
    std::vector<Frame> stack;
    auto emit = [&](std::int32_t d) {
        const std::int32_t gi = gridOf_[static_cast<std::size_t>(d)];
        tour.steps.push_back(gi);
        g_.cells[static_cast<std::size_t>(gi)] = CellState::Covered;
    };
    // A transit point; one that is a free cell's position covers that cell too.
    const double cell = g_.spec.cell_m;
    auto emitTransit = [&](Point2 uv) {
        tour.steps.push_back(-1 - static_cast<std::int32_t>(tour.transitUv.size()));
        tour.transitUv.push_back(uv);
        const double fi = (uv.x - g_.u0_m) / cell - 0.5, fj = (uv.y - g_.v0_m) / cell - 0.5;
        const double ri = std::round(fi), rj = std::round(fj);
        if (std::fabs(fi - ri) < 1e-6 && std::fabs(fj - rj) < 1e-6 && g_.isFree(static_cast<int>(ri), static_cast<int>(rj)))
            g_.cells[static_cast<std::size_t>(rj) * g_.nx + static_cast<std::size_t>(ri)] = CellState::Covered;
    };
    emit(s);
    stack.push_back({s, s, -1, firstLink(s), -1});
    for (std::size_t iteration = 1; !stack.empty(); ++iteration) {
        if ((iteration & 0xfffff) == 0)
            at(0.95 + 0.05 * std::min(1.0, static_cast<double>(tour.steps.size()) / static_cast<double>(n)));
        Frame& f = stack.back();
        if (f.link >= 0) {
            const Link l = links[static_cast<std::size_t>(f.link)];
            ++f.link;
            if (static_cast<std::size_t>(f.link) == links.size() || links[static_cast<std::size_t>(f.link)].first != f.cur)
                f.link = -1;
            if (l.via >= 0)
                for (Point2 p : transits[static_cast<std::size_t>(l.via)].uv)
                    emitTransit(p);
            emit(l.second);
            stack.push_back({l.second, l.second, -1, firstLink(l.second), l.via});
            continue;
        }
        const std::int32_t next = nextOnCycle(f.cur, f.prev);
        if (next < 0 || next == f.start) {
            if (next == f.start)
                emit(f.start);
            const std::int32_t via = f.via;
            stack.pop_back();
            if (via >= 0) {
                const auto& uv = transits[static_cast<std::size_t>(via)].uv;
                for (auto it = uv.rbegin(); it != uv.rend(); ++it)
                    emitTransit(*it);
            }
            if (!stack.empty())
                emit(stack.back().cur); // back from the excursion
            continue;
        }
        f.prev = f.cur;
        f.cur = next;
        emit(next);
        f.link = firstLink(next);
    }
    return tour;
}

Tour buildTour(CoverageGrid& grid, TreePattern pattern, std::int32_t startCell, const DiagonalTest& diagonalOk,
               const TransitSearch& transit, TourStats& stats, const std::function<void(double)>& checkpoint)
{
    stats = {};
    TourBuilder b(grid, pattern, diagonalOk, transit);
    b.checkpoint = checkpoint;
    return b.run(startCell, stats);
}

} // namespace parkbot::planning::detail
