#include "parkbot/sim/grass_ground.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace parkbot::sim {

namespace {

std::uint64_t mixCell(std::int64_t i, std::int64_t j, std::uint64_t salt)
{
    std::uint64_t x = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4FULL ^ salt;
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33;
    x *= 0xc4ceb9fe1a85ec53ULL;
    return x ^ (x >> 33);
}

double unit(std::uint64_t h) { return double(h >> 11) * (1.0 / 9007199254740992.0); }

} // namespace

GrassGround::GrassGround(std::shared_ptr<const GrassAtlas> atlas, std::uint64_t seed,
                         std::function<double(Point2)> drynessAt, double cell_m)
    : atlas_(std::move(atlas))
    , seed_(seed)
    , drynessAt_(std::move(drynessAt))
    , cell_m_(cell_m)
{
    static std::atomic<std::uint64_t> nextSerial{1};
    serial_ = nextSerial++;
    if (!atlas_ || atlas_->tileCount() == 0)
        throw Error("grass: the atlas has no tiles");
    const double tileSide_m = atlas_->tileSize_px() * atlas_->texel_m();
    if (!(cell_m_ > 0.0) || cell_m_ >= 0.5 * tileSide_m)
        throw Error("grass: cell " + std::to_string(cell_m_) + " m must be positive and below half a tile (" +
                    std::to_string(0.5 * tileSide_m) + " m)");
}

int GrassGround::tileOfCell(std::int64_t i, std::int64_t j, double dryness) const
{
    // A window of the tiles sorted by dryness, centred on the lawn's dryness here, so cells
    // side by side differ in detail but not in kind.
    const std::vector<int>& order = atlas_->byDryness();
    const int n = static_cast<int>(order.size());
    const int window = std::max(1, n / 5);
    const double centre = std::clamp(dryness, 0.0, 1.0) * (n - window);
    const int pick = static_cast<int>(centre + unit(mixCell(i, j, seed_ + 71)) * window);
    return order[static_cast<std::size_t>(std::clamp(pick, 0, n - 1))];
}

int GrassGround::cachedTileOfCell(std::int64_t i, std::int64_t j) const
{
    // A frame reads the same few cells thousands of times: a small direct-mapped cache per
    // thread saves the dryness noise (the result is the same with or without it).
    struct Entry {
        std::uint64_t owner = 0; ///< serial_ of the ground (an address could be reused by the next one)
        std::int64_t i = 0, j = 0;
        int tile = 0;
    };
    thread_local Entry cache[64];
    Entry& e = cache[(static_cast<std::uint64_t>(i) * 7 + static_cast<std::uint64_t>(j) * 13) & 63u];
    if (e.owner != serial_ || e.i != i || e.j != j) {
        const double dry = drynessAt_ ? drynessAt_({(i + 0.5) * cell_m_, (j + 0.5) * cell_m_}) : 0.5;
        e = {serial_, i, j, tileOfCell(i, j, dry)};
    }
    return e.tile;
}

void GrassGround::colour(Point2 p, std::uint8_t bgr[3]) const
{
    // The four cell centres around p. The blades come from the tiles with sharpened weights (w^4),
    // so a pixel is mostly one tile and tiles blend over a narrow band between cells; the tiles'
    // mean colours blend with plain bilinear weights, so no seam of colour shows between cells.
    const double u = p.x / cell_m_ - 0.5, v = p.y / cell_m_ - 0.5;
    const double fu = std::floor(u), fv = std::floor(v);
    const auto i0 = static_cast<std::int64_t>(fu), j0 = static_cast<std::int64_t>(fv);
    const double tx = u - fu, ty = v - fv;
    const int size = atlas_->tileSize_px();
    const double half = 0.5 * size, texel = atlas_->texel_m();
    double detail[3] = {0, 0, 0}, mean[3] = {0, 0, 0}, wsum = 0;
    for (int k = 0; k < 4; ++k) {
        const int di = k & 1, dj = k >> 1;
        const double wx = di ? tx : 1 - tx, wy = dj ? ty : 1 - ty;
        const double wl = wx * wy;
        double w = wl * wl;
        w *= w;
        const std::int64_t ci = i0 + di, cj = j0 + dj;
        const GrassTile& tile = atlas_->tile(cachedTileOfCell(ci, cj));
        for (int c = 0; c < 3; ++c)
            mean[c] += wl * tile.meanBgr[c];
        if (w < 1e-4)
            continue;
        const std::uint64_t h = mixCell(ci, cj, seed_ + 73);
        // Offset from the cell centre in texels, turned by a quarter turn and mirrored by the hash.
        double ox = (p.x - (ci + 0.5) * cell_m_) / texel, oy = (p.y - (cj + 0.5) * cell_m_) / texel;
        for (unsigned q = 0; q < (h & 3u); ++q)
            std::swap(ox, oy), ox = -ox;
        if (h & 4u)
            ox = -ox;
        const int col = std::clamp(static_cast<int>(std::floor(half + ox)), 0, size - 1);
        const int row = std::clamp(static_cast<int>(std::floor(half - oy)), 0, size - 1);
        const cv::Vec3b px = atlas_->image().at<cv::Vec3b>(tile.area_px.y + row, tile.area_px.x + col);
        for (int c = 0; c < 3; ++c)
            detail[c] += w * (px[c] - tile.meanBgr[c]);
        wsum += w;
    }
    for (int c = 0; c < 3; ++c)
        bgr[c] = static_cast<std::uint8_t>(std::clamp(mean[c] + detail[c] / wsum + 0.5, 0.0, 255.0));
}

} // namespace parkbot::sim
