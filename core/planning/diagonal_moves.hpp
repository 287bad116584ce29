#pragma once
// Internal: may the detection zone square move diagonally between two free cells that
// share only a corner? The square sweeps the two cells and two right triangles in the
// cells beside the corner; the move is allowed when neither triangle meets the free
// region's edges and each lies inside it (one point test: a triangle no edge meets is
// wholly inside or wholly outside, e.g. where the boundary runs along both its legs).

#include "parkbot/planning/coverage_grid.hpp"

#include <cstdint>
#include <vector>

namespace parkbot::planning::detail {

class DiagonalMoves {
public:
    /// region: free space (local ENU metres) the grid was rasterised from.
    DiagonalMoves(const PolygonSet& region, const CoverageGrid& grid);
    /// fromCell, toCell: grid indices (j * nx + i) of two cells sharing one corner.
    bool allowed(std::int32_t fromCell, std::int32_t toCell) const;
    /// Whether no edge of the region meets the triangle (grid frame metres, shrunk by 10 um).
    bool triangleClear(Point2 p0, Point2 p1, Point2 p2) const;

private:
    /// Even-odd test of a point (grid frame metres) against the region's rings.
    bool inside(Point2 p) const;
    struct Edge {
        Point2 a, b; // grid frame (u, v), metres
    };
    const CoverageGrid& grid_;
    std::vector<Edge> edges_;
};

} // namespace parkbot::planning::detail
