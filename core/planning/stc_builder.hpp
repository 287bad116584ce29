#pragma once
// Internal: the builder behind buildTour (stc_tour.hpp), shared by its two source files:
// stc_forest.cpp makes the units and the spanning forest (the cycles), stc_tour.cpp joins
// the trees and emits the tour.

#include "stc_tour.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace parkbot::planning::detail {

enum class UnitType : std::uint8_t { Block, VDomino, HDomino, Single };

struct Unit {
    std::int32_t anchorI = 0; ///< lower-left cell
    std::int32_t anchorJ = 0;
    UnitType type = UnitType::Single;
};

// Directions: 0 east (+u), 1 north (+v), 2 west, 3 south; on cycles also the diagonals
// 4 north-east, 5 north-west, 6 south-west, 7 south-east (a single cell spliced in).
inline constexpr int kDi[8] = {1, 0, -1, 0, 1, -1, -1, 1};
inline constexpr int kDj[8] = {0, 1, 0, -1, 1, 1, -1, -1};

class TourBuilder {
public:
    TourBuilder(CoverageGrid& g, TreePattern pattern, const DiagonalTest& diagonalOk, const TransitSearch& transit)
        : g_(g), pattern_(pattern), diagonalOk_(diagonalOk), transit_(transit)
    {
    }

    Tour run(std::int32_t startCell, TourStats& stats);
    /// Optional: called between the stages of run() and inside its long loops with the
    /// fraction of the tour done (0..1); it may throw to abandon the tour (cancel).
    std::function<void(double)> checkpoint;

private:
    std::int32_t dense(int i, int j) const
    {
        return g_.inside(i, j) ? dense_[static_cast<std::size_t>(j) * g_.nx + i] : -1;
    }
    void indexCells();
    void chooseParityAndBuildUnits(TourStats& stats);
    void addUnit(UnitType type, int i, int j);
    bool sideCells(const Unit& u, int dir, int& pi, int& pj, int& qi, int& qj) const;
    /// The unit facing side dir of unit id across parallel edges, or -1; p,q on this
    /// side and p2,q2 (dense) on the other, with p adjacent to p2 and q to q2.
    std::int32_t facing(std::int32_t id, int dir, std::int32_t& p, std::int32_t& q, std::int32_t& p2, std::int32_t& q2) const;
    void replaceNb(std::int32_t c, std::int32_t from, std::int32_t to);
    void mergeAcross(std::int32_t p, std::int32_t q, std::int32_t p2, std::int32_t q2);
    std::int32_t find(std::int32_t u);
    bool unite(std::int32_t a, std::int32_t b);
    bool tryLink(std::int32_t id, int dir);
    void buildScanForest();
    /// Turns added (negative: removed) by swapping the cycle edges a-b, c-d for a-c, b-d.
    int mergeDelta(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) const;
    /// Scan-STC after the east links: joins cycles across any facing parallel edges, the
    /// merges adding the fewest turns first (stc_merge.cpp); units marked alone stay apart.
    void mergeCyclesByTurns(const std::vector<std::uint8_t>& alone);
    void buildSpiralForest(std::int32_t startUnit);
    void spliceSingles();
    /// Cycle neighbour in slot 0 or 1 of dense cell c (-1 when c is on no cycle yet).
    std::int32_t nbCell(std::int32_t c, int slot) const
    {
        const std::uint8_t v = nb_[static_cast<std::size_t>(c)];
        if (!(v & kNbValid))
            return -1;
        const std::int32_t gc = gridOf_[static_cast<std::size_t>(c)];
        const int dir = (v >> (3 * slot)) & 7;
        return dense(gc % g_.nx + kDi[dir], gc / g_.nx + kDj[dir]);
    }
    /// Direction (kDi, kDj) from dense cell a to its 8-neighbour b.
    int dirTo(std::int32_t a, std::int32_t b) const
    {
        const std::int32_t ga = gridOf_[static_cast<std::size_t>(a)], gb = gridOf_[static_cast<std::size_t>(b)];
        const int di = gb % g_.nx - ga % g_.nx, dj = gb / g_.nx - ga / g_.nx;
        if (di != 0 && dj != 0)
            return di == 1 ? (dj == 1 ? 4 : 7) : (dj == 1 ? 5 : 6);
        return di == 1 ? 0 : dj == 1 ? 1 : di == -1 ? 2 : 3;
    }
    void setNb(std::int32_t c, std::int32_t n0, std::int32_t n1)
    {
        auto& v = nb_[static_cast<std::size_t>(c)];
        v = static_cast<std::uint8_t>((v & kNbHasChild) | kNbValid | dirTo(c, n0) | (dirTo(c, n1) << 3));
    }
    std::int32_t nextOnCycle(std::int32_t cur, std::int32_t prev) const
    {
        const std::int32_t n0 = nbCell(cur, 0);
        if (n0 < 0)
            return -1;
        return n0 == prev ? nbCell(cur, 1) : n0;
    }
    template <typename F> void forEachOnCycle(std::int32_t start, F&& f) const;

    CoverageGrid& g_;
    TreePattern pattern_;
    const DiagonalTest& diagonalOk_;
    const TransitSearch& transit_;
    int bi_ = 0; // block lattice parity in u
    int bj_ = 0; // and in v
    std::vector<std::int32_t> dense_;  // grid index -> dense index, -1 blocked
    std::vector<std::int32_t> gridOf_; // dense index -> grid index
    std::vector<std::int32_t> unitOf_; // dense index -> unit id
    std::vector<Unit> units_;
    // Per dense cell: the directions of its two cycle neighbours (3 bits each), packed in
    // one byte so that millions of cells fit in little memory.
    static constexpr std::uint8_t kNbValid = 0x80;    // on a cycle
    static constexpr std::uint8_t kNbHasChild = 0x40; // excursions leave from this cell
    std::vector<std::uint8_t> nb_;
    std::vector<std::int32_t> uf_;
};

template <typename F> void TourBuilder::forEachOnCycle(std::int32_t start, F&& f) const
{
    f(start);
    std::int32_t prev = -1;
    std::int32_t cur = start;
    for (;;) {
        const std::int32_t next = nextOnCycle(cur, prev);
        if (next < 0 || next == start)
            return;
        f(next);
        prev = cur;
        cur = next;
    }
}


} // namespace parkbot::planning::detail
