// Scan-STC: joining the lanes' cycles where it costs the fewest turns (stc_tour.hpp, 2).
#include "stc_builder.hpp"

#include <algorithm>
#include <array>

namespace parkbot::planning::detail {

int TourBuilder::mergeDelta(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) const
{
    // Swapping a-b, c-d for a-c, b-d changes the turns at these four cells only. On a
    // two-cell cycle the "other" neighbour of a beside b is b again: one copy of the
    // doubled edge stays, which is what the swap does there too.
    auto other = [&](std::int32_t x, std::int32_t n) {
        const std::int32_t n0 = nbCell(x, 0);
        return n0 == n ? nbCell(x, 1) : n0;
    };
    auto turn = [&](std::int32_t p, std::int32_t x, std::int32_t n) { return dirTo(p, x) != dirTo(x, n) ? 1 : 0; };
    const std::int32_t oa = other(a, b), ob = other(b, a), oc = other(c, d), od = other(d, c);
    const int before = turn(oa, a, b) + turn(a, b, ob) + turn(oc, c, d) + turn(c, d, od);
    const int after = turn(oa, a, c) + turn(oc, c, a) + turn(ob, b, d) + turn(od, d, b);
    return after - before;
}

void TourBuilder::mergeCyclesByTurns(const std::vector<std::uint8_t>& alone)
{
    // Any two cycles with parallel facing edges a-b and c-d (a next to c, b next to d) can
    // become one by the swap, not only at the sides of whole units: a lane's end column
    // (a domino) can join the next lane's end wherever the boundary runs, so the comb's
    // spine follows a slanted boundary instead of a straight column with a spike into
    // every lane end beyond it. Greedy, cheapest first: each candidate's turn delta
    // (mergeDelta, -4..+4) in buckets; a candidate whose delta grew since it was queued is
    // queued again, and the candidates around every merge are queued afresh (their deltas
    // change). FIFO in cell order within a bucket, so the result is deterministic and, on
    // ties, the join lies at the lanes' west ends.
    // Candidate = dense cell a * 8 + v. v 0-2: edges a-b (b east of a) and c-d (d east of
    // c) with c north of a, north-west or north-east of it (v 0, 1, 2); v 3-5 likewise
    // with edges a-b (b north of a) and c-d east of them, c east, south-east or north-east
    // of a. The offset kinds make a-c and b-d diagonal moves: where consecutive lanes end
    // one column apart the spine can run diagonally along the boundary (demo park: 897 ->
    // 773 turns with the single cells spliced in first).
    const int nx = g_.nx;
    static constexpr int kCi[6] = {0, -1, 1, 1, 1, 1};
    static constexpr int kCj[6] = {1, 1, 1, 0, -1, 1};
    auto quad = [&](std::int32_t a, int v, std::int32_t& b, std::int32_t& c, std::int32_t& d) {
        const std::int32_t ga = gridOf_[static_cast<std::size_t>(a)];
        const int i = ga % nx, j = ga / nx;
        const int bi = v < 3 ? 1 : 0, bj = v < 3 ? 0 : 1;
        b = dense(i + bi, j + bj);
        c = dense(i + kCi[v], j + kCj[v]);
        d = dense(i + kCi[v] + bi, j + kCj[v] + bj);
        return b >= 0 && c >= 0 && d >= 0;
    };
    auto hasEdge = [&](std::int32_t x, std::int32_t y) { return nbCell(x, 0) == y || nbCell(x, 1) == y; };
    auto unitAt = [&](std::int32_t x) { return unitOf_[static_cast<std::size_t>(x)]; };
    // Diagonal kinds are queued only when cheap: elsewhere the straight kind at the same
    // place does as well, and the queue stays small.
    constexpr int kMaxDiagonalDelta = 2;
    // Delta + 4 of a candidate that may be merged now, or -1 (also when its delta + 4 is
    // over maxK: the local delta is checked before the union-find, which costs more).
    int maxK = 7;
    // A cell whose two cycle neighbours lie on opposite sides (directions differ by 2 in
    // both numberings, 0-3 and 4-7).
    auto straight = [&](std::int32_t x) {
        const std::uint8_t m = nb_[static_cast<std::size_t>(x)];
        return ((m & 7) ^ ((m >> 3) & 7)) == 2;
    };
    auto evaluate = [&](std::int32_t a, int v, std::int32_t& b, std::int32_t& c, std::int32_t& d) {
        // Cheap tests first (this runs for every cell and kind): a has a cycle edge east
        // (v < 3) or north, and not all four cells run straight (a join there adds four).
        const std::uint8_t m = nb_[static_cast<std::size_t>(a)];
        const int want = v < 3 ? 0 : 1;
        if (!(m & kNbValid) || ((m & 7) != want && ((m >> 3) & 7) != want))
            return -1;
        if (!quad(a, v, b, c, d) || !hasEdge(c, d))
            return -1;
        if (maxK < 8 && straight(a) && straight(b) && straight(c) && straight(d))
            return -1;
        const int k = mergeDelta(a, b, c, d) + 4;
        if (k > maxK || (v % 3 != 0 && k > kMaxDiagonalDelta + 4))
            return -1;
        if (alone[static_cast<std::size_t>(unitAt(a))] || alone[static_cast<std::size_t>(unitAt(c))] ||
            find(unitAt(a)) == find(unitAt(c)))
            return -1;
        return k;
    };
    // A diagonal move x-y may be made when both cells beside the shared corner are free
    // (the square stays in those four cells), else when the geometric test allows it.
    auto diagonalFine = [&](std::int32_t x, std::int32_t y) {
        const std::int32_t gx = gridOf_[static_cast<std::size_t>(x)], gy = gridOf_[static_cast<std::size_t>(y)];
        const int xi = gx % nx, xj = gx / nx, yi = gy % nx, yj = gy / nx;
        if (xi == yi || xj == yj)
            return true;
        return (dense(yi, xj) >= 0 && dense(xi, yj) >= 0) || (diagonalOk_ && diagonalOk_(gx, gy));
    };
    constexpr int kBuckets = 9;
    std::array<std::vector<std::int32_t>, kBuckets> bucket;
    std::array<std::size_t, kBuckets> pos{};
    int cur = kBuckets;
    // Joins adding four turns (beside each other along a lane's whole length) are queued
    // only in a second sweep, for the cycles still apart then: few, so the queue stays
    // small on large fields (peak memory). Diagonal kinds never add four.
    auto push = [&](std::int32_t a, int v) {
        std::int32_t b = 0, c = 0, d = 0;
        const int k = evaluate(a, v, b, c, d);
        if (k < 0)
            return;
        bucket[static_cast<std::size_t>(k)].push_back(a * 8 + v);
        cur = std::min(cur, k);
    };
    const auto n = static_cast<std::int32_t>(gridOf_.size());
    // Cancel points (checkpoint may throw) every 2^18 cells or queue entries; the tour's
    // fraction done (stc_tour.cpp) runs from 0.43 to 0.83 over the sweeps.
    std::uint32_t polls = 0;
    auto poll = [&] {
        if (checkpoint && (++polls & 0x3ffff) == 0)
            checkpoint(0.43 + 0.4 * static_cast<double>(maxK) / kBuckets);
    };
    for (; maxK < kBuckets; ++maxK) {
        for (std::int32_t a = 0; a < n; ++a) {
            poll();
            for (int v = 0; v < 6; v += maxK < 8 ? 1 : 3)
                push(a, v);
        }
        while (cur < kBuckets) {
            poll();
            auto& q = bucket[static_cast<std::size_t>(cur)];
            auto& at = pos[static_cast<std::size_t>(cur)];
            if (at == q.size()) {
                q.clear();
                at = 0;
                ++cur;
                continue;
            }
            const std::int32_t e = q[at++];
            const std::int32_t a = e / 8;
            const int v = e % 8;
            std::int32_t b = 0, c = 0, d = 0;
            const int k = evaluate(a, v, b, c, d);
            if (k < 0)
                continue;
            if (k > cur) {
                bucket[static_cast<std::size_t>(k)].push_back(e);
                continue;
            }
            if (v % 3 != 0 && (!diagonalFine(a, c) || !diagonalFine(b, d)))
                continue; // the geometry forbids it (for good: free space does not change)
            unite(unitAt(a), unitAt(c));
            mergeAcross(a, b, c, d);
            const std::int32_t ga = gridOf_[static_cast<std::size_t>(a)];
            const int ai = ga % nx, aj = ga / nx;
            for (int dj = -2; dj <= 2; ++dj)
                for (int di = -2; di <= 2; ++di) {
                    const std::int32_t x = dense(ai + di, aj + dj);
                    if (x >= 0)
                        for (int vx = 0; vx < 6; ++vx)
                            push(x, vx);
                }
        }
    }
}

} // namespace parkbot::planning::detail
