#pragma once
// `parkbot sim textures SRC OUT`: cuts the simulator's grass atlas (grass_atlas.hpp) from photos
// of lawns with objects on them labelled with YOLO boxes (SRC/images/NAME.jpg and
// SRC/labels/NAME.txt: "class cx cy w h" normalised to 0..1 per line), keeping only squares
// clear of every box and of the black borders of rotated photos that look like grass
// (lush, dry, in sun or shade). Deterministic: the same photos give the same atlas, byte for byte.

#include <opencv2/core/types.hpp>

#include <string>
#include <vector>

namespace parkbot::sim {

struct AtlasBuildOptions {
    int tileSize_px = 128;     ///< side of a tile, photo pixels
    int maxTiles = 64;         ///< tiles kept (spread over dryness, at most maxPerPhoto per photo)
    int maxPerPhoto = 2;
    int columns = 8;           ///< tiles per atlas row
    double texel_m = 0.003;    ///< ground size of a photo pixel (a 448 px photo taken from ~1.2 m covers ~1.3 m)
    int boxMargin_px = 12;     ///< kept this far from every labelled object
    int jpegQuality = 90;
    int maxShadowTiles = 8;    ///< tiles crossed by a hard shadow edge (the paper's false-positive case)
};

struct AtlasBuildReport {
    int photos = 0;            ///< photos read
    int photosUsed = 0;        ///< photos that gave a tile
    int candidates = 0;        ///< object-free grass squares found
    int tiles = 0, dryTiles = 0, shadowTiles = 0;
    std::string imagePath, indexPath;
    long long imageBytes = 0;
};

/// One YOLO box in pixels of its photo.
std::vector<cv::Rect> readYoloBoxes(const std::string& labelPath, cv::Size imageSize);

/// Builds OUT/grass-atlas.jpg and OUT/grass-atlas.json from SRC. Throws parkbot::Error naming
/// the file for an unreadable photo or label line, or when too few grass squares are found.
AtlasBuildReport buildGrassAtlas(const std::string& sourceDirectory, const std::string& outDirectory,
                                 const AtlasBuildOptions& options = {});

} // namespace parkbot::sim
