#pragma once
// Grass from real photographs: square tiles cut from the object-free parts of the photos in
// ../shared/data/images/grass-objects (lush, dry and shadowed grass), stored as one JPEG
// atlas with a JSON index in resources/sim/ (made by `parkbot sim textures`, atlas_builder.hpp).
// The simulator reads only the atlas, never the photos. One atlas pixel (a texel) covers
// texel_m of ground, so the camera renders it at its own ground resolution.

#include <opencv2/core/mat.hpp>

#include <string>
#include <vector>

namespace parkbot::sim {

/// One tile of the atlas and what the tool measured on it.
struct GrassTile {
    cv::Rect area_px;          ///< where it lies in the atlas image
    std::string source;        ///< photo it was cut from (file name only)
    cv::Point photoOrigin_px{-1, -1}; ///< its upper-left corner in that photo (-1: not recorded)
    double dryness = 0.0;      ///< 0 lush green .. 1 straw yellow/brown (from the tile's hue)
    double luma = 0.0;         ///< mean luma of the tile as stored, 0..255
    bool shadowEdge = false;   ///< a hard shadow edge crosses the tile (kept: the paper's false-positive case)
    cv::Vec3d meanBgr;         ///< the tile's mean colour (measured at load)
};

class GrassAtlas {
public:
    /// Reads DIR/grass-atlas.json and the JPEG it names. Throws parkbot::Error naming the file
    /// and what is wrong (missing, unreadable, index and image disagree).
    static GrassAtlas load(const std::string& directory);
    /// The atlas of defaultSimAssetsDirectory(), loaded once (thread-safe); throws as load().
    static const GrassAtlas& standard();

    int tileCount() const { return static_cast<int>(tiles_.size()); }
    int tileSize_px() const { return tileSize_px_; }
    double texel_m() const { return texel_m_; }
    const GrassTile& tile(int index) const { return tiles_.at(static_cast<std::size_t>(index)); }
    /// The tile's pixels (CV_8UC3, BGR, a view into the atlas image).
    cv::Mat tileImage(int index) const { return image_(tile(index).area_px); }
    /// Tile indices sorted from lushest to driest.
    const std::vector<int>& byDryness() const { return byDryness_; }
    const cv::Mat& image() const { return image_; }

private:
    cv::Mat image_;
    std::vector<GrassTile> tiles_;
    std::vector<int> byDryness_;
    int tileSize_px_ = 0;
    double texel_m_ = 0.003;
};

/// Where the simulator's assets are: $PARKBOT_SIM_ASSETS if set, else <executable>/../share/parkbot/sim
/// when it holds the atlas (an installed build), else the source tree's resources/sim.
std::string defaultSimAssetsDirectory();

} // namespace parkbot::sim
