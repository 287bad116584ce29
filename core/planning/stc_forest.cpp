// Units (blocks, dominoes, singles) and the spanning forest over them (stc_tour.hpp, 1-2).
#include "stc_builder.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>

namespace parkbot::planning::detail {

void TourBuilder::indexCells()
{
    dense_.assign(g_.cells.size(), -1);
    gridOf_.clear();
    gridOf_.reserve(g_.freeCount());
    for (std::size_t k = 0; k < g_.cells.size(); ++k)
        if (g_.cells[k] != CellState::Blocked) {
            dense_[k] = static_cast<std::int32_t>(gridOf_.size());
            gridOf_.push_back(static_cast<std::int32_t>(k));
        }
}

void TourBuilder::addUnit(UnitType type, int i, int j)
{
    const auto id = static_cast<std::int32_t>(units_.size());
    units_.push_back({i, j, type});
    auto set = [&](int ci, int cj) { unitOf_[static_cast<std::size_t>(dense(ci, cj))] = id; };
    auto link = [&](int ai, int aj, std::int32_t n0, std::int32_t n1) { setNb(dense(ai, aj), n0, n1); };
    switch (type) {
    case UnitType::Block: {
        const std::int32_t a = dense(i, j), b = dense(i + 1, j), c = dense(i + 1, j + 1), d = dense(i, j + 1);
        set(i, j), set(i + 1, j), set(i + 1, j + 1), set(i, j + 1);
        link(i, j, b, d), link(i + 1, j, a, c), link(i + 1, j + 1, b, d), link(i, j + 1, c, a);
        break;
    }
    case UnitType::VDomino: {
        const std::int32_t a = dense(i, j), b = dense(i, j + 1);
        set(i, j), set(i, j + 1);
        link(i, j, b, b), link(i, j + 1, a, a);
        break;
    }
    case UnitType::HDomino: {
        const std::int32_t a = dense(i, j), b = dense(i + 1, j);
        set(i, j), set(i + 1, j);
        link(i, j, b, b), link(i + 1, j, a, a);
        break;
    }
    case UnitType::Single:
        set(i, j);
        break;
    }
}

void TourBuilder::chooseParityAndBuildUnits(TourStats& stats)
{
    // The block lattice parity with the most complete blocks keeps most cells in STC proper.
    std::size_t best = 0;
    for (int pj = 0; pj < 2; ++pj)
        for (int pi = 0; pi < 2; ++pi) {
            std::size_t count = 0;
            for (int j = pj; j + 1 < g_.ny; j += 2) {
                if (checkpoint && (j & 0x1fe) == 0) // a cancel point every 256 rows
                    checkpoint(0.13 + 0.1 * (pj * 2 + pi) / 4.0);
                for (int i = pi; i + 1 < g_.nx; i += 2)
                    count += g_.isFree(i, j) && g_.isFree(i + 1, j) && g_.isFree(i, j + 1) && g_.isFree(i + 1, j + 1);
            }
            if (count > best) {
                best = count;
                bi_ = pi;
                bj_ = pj;
            }
        }
    unitOf_.assign(gridOf_.size(), -1);
    nb_.assign(gridOf_.size(), 0);
    units_.clear();
    units_.reserve(gridOf_.size() / 4 + 16);
    for (int j = bj_; j + 1 < g_.ny; j += 2)
        for (int i = bi_; i + 1 < g_.nx; i += 2)
            if (g_.isFree(i, j) && g_.isFree(i + 1, j) && g_.isFree(i, j + 1) && g_.isFree(i + 1, j + 1)) {
                addUnit(UnitType::Block, i, j);
                ++stats.blocks;
            }
    auto leftover = [&](int i, int j) {
        const std::int32_t d = dense(i, j);
        return d >= 0 && unitOf_[static_cast<std::size_t>(d)] < 0;
    };
    // Dominoes, most useful first: across the lanes and in a block row pair (they extend
    // a lane by one column), along the lanes in a block column pair, then any.
    auto pass = [&](bool vertical, bool aligned) {
        for (int j = 0; j < g_.ny; ++j)
            for (int i = 0; i < g_.nx; ++i) {
                if (!leftover(i, j))
                    continue;
                if (vertical && (!aligned || ((j - bj_) & 1) == 0) && leftover(i, j + 1)) {
                    addUnit(UnitType::VDomino, i, j);
                    ++stats.dominoes;
                } else if (!vertical && (!aligned || ((i - bi_) & 1) == 0) && leftover(i + 1, j)) {
                    addUnit(UnitType::HDomino, i, j);
                    ++stats.dominoes;
                }
            }
    };
    pass(true, true);
    pass(false, true);
    pass(true, false);
    pass(false, false);
    for (std::size_t d = 0; d < gridOf_.size(); ++d)
        if (unitOf_[d] < 0) {
            const std::int32_t k = gridOf_[d];
            addUnit(UnitType::Single, k % g_.nx, k / g_.nx);
            ++stats.singles;
        }
}

bool TourBuilder::sideCells(const Unit& u, int dir, int& pi, int& pj, int& qi, int& qj) const
{
    const int i = u.anchorI, j = u.anchorJ;
    switch (u.type) {
    case UnitType::Block:
        switch (dir) {
        case 0: pi = i + 1, pj = j, qi = i + 1, qj = j + 1; return true;
        case 1: pi = i, pj = j + 1, qi = i + 1, qj = j + 1; return true;
        case 2: pi = i, pj = j, qi = i, qj = j + 1; return true;
        default: pi = i, pj = j, qi = i + 1, qj = j; return true;
        }
    case UnitType::VDomino:
        if (dir == 1 || dir == 3)
            return false;
        pi = i, pj = j, qi = i, qj = j + 1;
        return true;
    case UnitType::HDomino:
        if (dir == 0 || dir == 2)
            return false;
        pi = i, pj = j, qi = i + 1, qj = j;
        return true;
    case UnitType::Single:
        return false;
    }
    return false;
}

std::int32_t TourBuilder::facing(std::int32_t id, int dir, std::int32_t& p, std::int32_t& q, std::int32_t& p2,
                                 std::int32_t& q2) const
{
    int pi = 0, pj = 0, qi = 0, qj = 0;
    if (!sideCells(units_[static_cast<std::size_t>(id)], dir, pi, pj, qi, qj))
        return -1;
    p2 = dense(pi + kDi[dir], pj + kDj[dir]);
    q2 = dense(qi + kDi[dir], qj + kDj[dir]);
    if (p2 < 0 || q2 < 0)
        return -1;
    const std::int32_t other = unitOf_[static_cast<std::size_t>(p2)];
    if (other == id || other != unitOf_[static_cast<std::size_t>(q2)])
        return -1;
    int ri = 0, rj = 0, si = 0, sj = 0;
    if (!sideCells(units_[static_cast<std::size_t>(other)], (dir + 2) % 4, ri, rj, si, sj))
        return -1;
    if (dense(ri, rj) != p2 || dense(si, sj) != q2)
        return -1;
    p = dense(pi, pj);
    q = dense(qi, qj);
    return other;
}

void TourBuilder::replaceNb(std::int32_t c, std::int32_t from, std::int32_t to)
{
    const std::int32_t n0 = nbCell(c, 0), n1 = nbCell(c, 1);
    if (n0 == from)
        setNb(c, to, n1);
    else if (n1 == from)
        setNb(c, n0, to);
    else
        throw Error("coverage planner: internal error, cycle edge missing at a unit merge");
}

void TourBuilder::mergeAcross(std::int32_t p, std::int32_t q, std::int32_t p2, std::int32_t q2)
{
    // Swap the parallel edges p-q and p2-q2 for the cross edges p-p2 and q-q2.
    replaceNb(p, q, p2);
    replaceNb(q, p, q2);
    replaceNb(p2, q2, p);
    replaceNb(q2, p2, q);
}

std::int32_t TourBuilder::find(std::int32_t u)
{
    while (uf_[static_cast<std::size_t>(u)] != u) {
        uf_[static_cast<std::size_t>(u)] = uf_[static_cast<std::size_t>(uf_[static_cast<std::size_t>(u)])];
        u = uf_[static_cast<std::size_t>(u)];
    }
    return u;
}

bool TourBuilder::unite(std::int32_t a, std::int32_t b)
{
    a = find(a);
    b = find(b);
    if (a == b)
        return false;
    uf_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b); // deterministic
    return true;
}

bool TourBuilder::tryLink(std::int32_t id, int dir)
{
    std::int32_t p = 0, q = 0, p2 = 0, q2 = 0;
    const std::int32_t other = facing(id, dir, p, q, p2, q2);
    if (other < 0 || !unite(id, other))
        return false;
    mergeAcross(p, q, p2, q2);
    return true;
}

void TourBuilder::buildScanForest()
{
    // Every east link first (they cannot close a loop): lanes run straight. Then the
    // lanes' cycles are joined where that adds the fewest turns (mergeCyclesByTurns), so
    // the joins gather at the lanes' ends like a comb's spine.
    for (std::size_t id = 0; id < units_.size(); ++id)
        tryLink(static_cast<std::int32_t>(id), 0);
    // Dominoes along the lanes lie in leftover rows at the lanes' ends. Linked into a lane
    // each is a spike (four turns per two cells, no revisit); left as its own tree a whole
    // row of them is reached later as one run there and back (a few turns, one revisit per
    // cell). Runs are left alone, longest first, while their cells stay within
    // kRunBudget of the free cells, so the length stays near the lower bound.
    constexpr double kRunBudget = 0.025;
    std::vector<std::uint8_t> alone(units_.size(), 0);
    {
        auto hdominoAt = [&](int i, int j) -> std::int32_t {
            const std::int32_t d = dense(i, j);
            if (d < 0)
                return -1;
            const std::int32_t u = unitOf_[static_cast<std::size_t>(d)];
            const Unit& x = units_[static_cast<std::size_t>(u)];
            return x.type == UnitType::HDomino && x.anchorI == i && x.anchorJ == j ? u : -1;
        };
        std::vector<std::pair<std::int32_t, std::int32_t>> runs; // (-cells, head unit)
        for (std::size_t id = 0; id < units_.size(); ++id) {
            const Unit& u = units_[id];
            if (u.type != UnitType::HDomino || hdominoAt(u.anchorI - 2, u.anchorJ) >= 0)
                continue;
            std::int32_t cells = 0;
            for (int i = u.anchorI; hdominoAt(i, u.anchorJ) >= 0; i += 2)
                cells += 2;
            runs.emplace_back(-cells, static_cast<std::int32_t>(id));
        }
        std::sort(runs.begin(), runs.end());
        double budget = kRunBudget * static_cast<double>(gridOf_.size());
        for (const auto& [negCells, head] : runs) {
            if (-negCells > budget)
                continue;
            budget += negCells;
            const Unit& h = units_[static_cast<std::size_t>(head)];
            for (int i = h.anchorI; hdominoAt(i, h.anchorJ) >= 0; i += 2)
                alone[static_cast<std::size_t>(hdominoAt(i, h.anchorJ))] = 1;
        }
    }
    // Single cells first: spliced into the lanes' ends by diagonal steps, they let the
    // joins below run diagonally along a slanted boundary (measured on the demo park:
    // 897 -> 773 turns).
    spliceSingles();
    if (checkpoint)
        checkpoint(0.43);
    mergeCyclesByTurns(alone);
}

void TourBuilder::spliceSingles()
{
    // A single cell beside a cycle edge p-q, orthogonally next to q and diagonally next to p,
    // joins that cycle as p-s-q when the square may move diagonally between s and p: no
    // revisit, and at a lane's end where the two rows end one column apart (or at a corner)
    // no extra turn. Otherwise the single would be an excursion, out and back (a revisit
    // and one to three turns). Of the candidate edges adding at most kMaxAddedTurns the one
    // adding the fewest wins (ties: the first found); splices only in the order of units,
    // so the result is deterministic. (Accepting three added turns too was measured worse
    // on the paper field, 93 against 86 turns, as an excursion along a lane is cheaper.)
    constexpr int kMaxAddedTurns = 2;
    if (!diagonalOk_)
        return;
    auto other = [&](std::int32_t c, std::int32_t n) {
        const std::int32_t n0 = nbCell(c, 0);
        return n0 == n ? nbCell(c, 1) : n0;
    };
    auto turn = [&](std::int32_t a, std::int32_t b, std::int32_t c) { return dirTo(a, b) != dirTo(b, c) ? 1 : 0; };
    for (const Unit& u : units_) {
        if (u.type != UnitType::Single)
            continue;
        const std::int32_t s = dense(u.anchorI, u.anchorJ);
        if (nbCell(s, 0) >= 0)
            continue; // already on a cycle
        std::int32_t bestP = -1, bestQ = -1;
        int bestDelta = kMaxAddedTurns + 1;
        for (int o = 0; o < 4; ++o) {
            const std::int32_t q = dense(u.anchorI + kDi[o], u.anchorJ + kDj[o]);
            if (q < 0 || nbCell(q, 0) < 0)
                continue;
            for (int slot = 0; slot < 2; ++slot) {
                const std::int32_t p = nbCell(q, slot);
                const std::int32_t gp = gridOf_[static_cast<std::size_t>(p)];
                const int di = gp % g_.nx - u.anchorI, dj = gp / g_.nx - u.anchorJ;
                if (di * di != 1 || dj * dj != 1)
                    continue;
                const std::int32_t a = other(p, q), b = other(q, p);
                const int delta = turn(a, p, s) + turn(p, s, q) + turn(s, q, b) - turn(a, p, q) - turn(p, q, b);
                if (delta >= bestDelta ||
                    !diagonalOk_(gp, gridOf_[static_cast<std::size_t>(s)]))
                    continue;
                bestDelta = delta;
                bestP = p;
                bestQ = q;
            }
        }
        if (bestP < 0)
            continue;
        replaceNb(bestP, bestQ, s);
        replaceNb(bestQ, bestP, s);
        setNb(s, bestP, bestQ);
        unite(unitOf_[static_cast<std::size_t>(s)], unitOf_[static_cast<std::size_t>(bestQ)]); // one cycle now
    }
}

void TourBuilder::buildSpiralForest(std::int32_t startUnit)
{
    // Depth-first over units, trying right, straight, left of the way in (the order of
    // Gabriely & Rimon's spiral STC), from the start's unit and then any unit left.
    struct Frame {
        std::int32_t id;
        int inDir;
        int tried;
    };
    std::vector<std::uint8_t> seen(units_.size(), 0);
    std::vector<Frame> stack;
    auto grow = [&](std::int32_t root) {
        seen[static_cast<std::size_t>(root)] = 1;
        stack.push_back({root, 0, 0});
        while (!stack.empty()) {
            Frame& f = stack.back();
            if (f.tried == 4) {
                stack.pop_back();
                continue;
            }
            const int dir = (f.inDir + 3 + f.tried) % 4; // right, straight, left, back
            ++f.tried;
            std::int32_t p = 0, q = 0, p2 = 0, q2 = 0;
            const std::int32_t other = facing(f.id, dir, p, q, p2, q2);
            if (other < 0 || seen[static_cast<std::size_t>(other)])
                continue;
            seen[static_cast<std::size_t>(other)] = 1;
            unite(f.id, other);
            mergeAcross(p, q, p2, q2);
            stack.push_back({other, dir, 0});
        }
    };
    grow(startUnit);
    for (std::size_t id = 0; id < units_.size(); ++id)
        if (!seen[id])
            grow(static_cast<std::int32_t>(id));
}

} // namespace parkbot::planning::detail
