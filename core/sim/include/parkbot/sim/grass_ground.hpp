#pragma once
// The lawn as the camera sees it: the ground is cut into cells (cell_m); each cell shows one
// tile of the grass atlas, turned and mirrored by a hash of the cell and the seed, drawn from
// the tiles whose dryness matches the lawn's slow dry/lush patches there. Neighbouring cells'
// tiles overlap and blend over a narrow band, so there is no hard seam, and the same ground
// point always gives the same colour (seen twice, it looks the same).

#include "parkbot/geo/point.hpp"
#include "parkbot/sim/grass_atlas.hpp"

#include <cstdint>
#include <functional>
#include <memory>

namespace parkbot::sim {

class GrassGround {
public:
    /// cell_m must leave each tile's overlap: cell_m < tile side (tileSize_px x texel_m) / 2.
    /// drynessAt: the lawn's state at a ground point, 0 lush .. 1 dry (SimWorld::dryness); it is
    /// read at cell centres, so a cell shows one tile.
    GrassGround(std::shared_ptr<const GrassAtlas> atlas, std::uint64_t seed, std::function<double(Point2)> drynessAt,
                double cell_m = 0.17);
    /// BGR at ground point p_m.
    void colour(Point2 p_m, std::uint8_t bgr[3]) const;
    /// The tile a ground cell shows (for tests: the same cell, the same tile).
    int tileOfCell(std::int64_t i, std::int64_t j, double dryness) const;
    const GrassAtlas& atlas() const { return *atlas_; }
    double cell_m() const { return cell_m_; }

private:
    int cachedTileOfCell(std::int64_t i, std::int64_t j) const;

    std::shared_ptr<const GrassAtlas> atlas_;
    std::uint64_t seed_;
    std::function<double(Point2)> drynessAt_;
    double cell_m_;
    std::uint64_t serial_ = 0; ///< tells this ground's cached cells from another's
};

} // namespace parkbot::sim
