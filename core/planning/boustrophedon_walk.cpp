// A real boustrophedon walk over the covered cells, for its turns (boustrophedon_walk.hpp).
#include "boustrophedon_walk.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <vector>

namespace parkbot::planning::detail {
namespace {

struct Run {
    int j, i0, i1; // row, first and last cell along the lanes
};

constexpr int kDi[4] = {1, 0, -1, 0}; // east, north, west, south
constexpr int kDj[4] = {0, 1, 0, -1};
constexpr std::uint16_t kMaxTurns = 0x0fff; // per search; 4 bits above hold the headings

} // namespace

std::size_t boustrophedonTurns(const CoverageGrid& g, const std::function<void()>& poll)
{
    const int nx = g.nx, ny = g.ny;
    auto covered = [&](int i, int j) { return g.inside(i, j) && g.at(i, j) == CellState::Covered; };
    std::vector<Run> runs;
    std::vector<std::size_t> rowFirst(static_cast<std::size_t>(ny) + 1, 0);
    for (int j = 0; j < ny; ++j) {
        rowFirst[static_cast<std::size_t>(j)] = runs.size();
        for (int i = 0; i < nx; ++i)
            if (covered(i, j) && !covered(i - 1, j)) {
                int e = i;
                while (covered(e + 1, j))
                    ++e;
                runs.push_back({j, i, e});
                i = e;
            }
    }
    rowFirst[static_cast<std::size_t>(ny)] = runs.size();
    if (runs.empty())
        return 0;
    auto runAt = [&](int i, int j) {
        const auto first = runs.begin() + static_cast<std::ptrdiff_t>(rowFirst[static_cast<std::size_t>(j)]);
        const auto last = runs.begin() + static_cast<std::ptrdiff_t>(rowFirst[static_cast<std::size_t>(j) + 1]);
        const auto it = std::upper_bound(first, last, i, [](int v, const Run& r) { return v < r.i0; });
        return static_cast<std::size_t>(it - runs.begin()) - 1;
    };
    std::vector<std::uint8_t> done(runs.size(), 0);
    // Breadth-first search state per grid cell: the layer it was reached in (a counter over
    // all searches, so nothing is cleared between them), and the fewest turns to reach it
    // by a shortest path with the set of headings that achieve them (keeping only those is
    // exact: any other heading costs at least one more turn, which turning later also costs).
    std::vector<std::uint32_t> layerOf(g.cells.size(), 0);
    std::vector<std::uint16_t> best(g.cells.size(), 0);
    std::vector<std::int32_t> queue;
    std::uint32_t layer = 0;

    std::size_t turns = 0;
    int ci = runs[0].i0, cj = runs[0].j; // where the walk is
    unsigned headings = 0xf;             // headings it may have there (any: not moving yet)
    std::size_t nextFresh = 0;           // first run that may not be driven yet
    auto drive = [&](std::size_t r, int fromI, unsigned arrival) {
        done[r] = 1;
        const Run& run = runs[r];
        cj = run.j;
        if (run.i0 == run.i1) {
            ci = fromI;
            headings = arrival;
            return;
        }
        const int dir = fromI == run.i0 ? 0 : 2;
        turns += (arrival >> dir & 1U) ? 0 : 1;
        ci = dir == 0 ? run.i1 : run.i0;
        headings = 1U << dir;
    };
    drive(0, ci, headings);
    for (std::uint32_t searches = 1;; ++searches) {
        if (poll && (searches & 0xf) == 0)
            poll();
        // Layered search from (ci, cj) to the nearest end of a run not driven yet.
        queue.clear();
        const std::uint32_t base = ++layer;
        const auto start = static_cast<std::int32_t>(cj * nx + ci);
        layerOf[static_cast<std::size_t>(start)] = base;
        best[static_cast<std::size_t>(start)] = static_cast<std::uint16_t>(headings << 12);
        queue.push_back(start);
        std::size_t head = 0;
        std::size_t found = runs.size();
        int foundI = 0, foundTotal = INT_MAX;
        unsigned foundArrival = 0;
        while (head < queue.size() && found == runs.size()) {
            const std::size_t layerEnd = queue.size();
            const std::uint32_t next = ++layer;
            for (; head < layerEnd; ++head) {
                const std::int32_t c = queue[head];
                const int i = c % nx, j = c / nx;
                const int t = best[static_cast<std::size_t>(c)] & kMaxTurns;
                const unsigned m = best[static_cast<std::size_t>(c)] >> 12;
                if (c != start && (!covered(i - 1, j) || !covered(i + 1, j))) {
                    const std::size_t r = runAt(i, j);
                    if (!done[r]) {
                        const Run& run = runs[r];
                        const int dir = i == run.i0 ? 0 : 2;
                        const int total = run.i0 == run.i1 ? t : t + ((m >> dir & 1U) ? 0 : 1);
                        if (total < foundTotal) {
                            found = r;
                            foundI = i;
                            foundTotal = total;
                            foundArrival = m;
                        }
                    }
                }
                for (int dir = 0; dir < 4; ++dir) {
                    const int ni = i + kDi[dir], nj = j + kDj[dir];
                    if (!covered(ni, nj))
                        continue;
                    const auto n = static_cast<std::size_t>(nj) * nx + ni;
                    const int tn = std::min<int>(kMaxTurns, t + ((m >> dir & 1U) ? 0 : 1));
                    if (layerOf[n] < base) {
                        layerOf[n] = next;
                        best[n] = static_cast<std::uint16_t>(tn | (1U << (12 + dir)));
                        queue.push_back(static_cast<std::int32_t>(n));
                    } else if (layerOf[n] == next) {
                        const int tb = best[n] & kMaxTurns;
                        if (tn < tb)
                            best[n] = static_cast<std::uint16_t>(tn | (1U << (12 + dir)));
                        else if (tn == tb)
                            best[n] = static_cast<std::uint16_t>(best[n] | (1U << (12 + dir)));
                    }
                }
            }
        }
        if (found < runs.size()) {
            turns += static_cast<std::size_t>(foundTotal); // the way there and the turn into the run
            const Run& run = runs[found];
            drive(found, foundI, run.i0 == run.i1 ? foundArrival : (1U << (foundI == run.i0 ? 0 : 2)));
            continue;
        }
        // Nothing reachable by 4-connected moves: start afresh at the next run not driven.
        while (nextFresh < runs.size() && done[nextFresh])
            ++nextFresh;
        if (nextFresh == runs.size())
            break;
        ci = runs[nextFresh].i0;
        drive(nextFresh, ci, 0xf);
    }
    return turns;
}

} // namespace parkbot::planning::detail
