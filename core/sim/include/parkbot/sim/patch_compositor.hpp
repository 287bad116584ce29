#pragma once
// Litter and distractors laid onto grass images: a seeded sprite of the item (item_sprites.hpp,
// or a cut-out from the photos, litter_cutouts.hpp) warped into the image, a soft contact shadow
// under it, then alpha-blended. The simulated camera (camera_renderer.hpp) and the dataset
// builder (`parkbot dataset build`: synthetic positives on real grass crops) use the same code,
// so a model trained on the one sees the same appearance in the other.

#include "parkbot/sim/item_sprites.hpp"

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <optional>

namespace parkbot::sim {

/// Where and how one item lies in an image of the ground.
struct ItemPlacement {
    cv::Point2d centre_px;          ///< item centre in the image, pixels (x right, y down)
    double yaw_rad = 0.0;           ///< long axis, counter-clockwise from the image's +x axis
    double pixel_m = 0.001;         ///< ground size of one image pixel, metres
    cv::Point2d shadowDirection{0.6, 0.8}; ///< where the contact shadow falls, image axes (unit-less)
    double shadowStrength = 0.45;   ///< darkening under the item's edge, 0..1
};

/// Blends the sprite (CV_8UC4, its own pixel size spritePixel_m, long axis along +x) into
/// imageBgr (CV_8UC3) in place, with its contact shadow. Returns the item's coverage mask in
/// the image (CV_8UC1, 0..255, the sprite's alpha warped): what a label of the item would mark.
cv::Mat compositeSprite(cv::Mat& imageBgr, const cv::Mat& spriteBgra, double spritePixel_m, const ItemPlacement& where);

struct SyntheticItemOptions {
    double patchSize_m = 0.3;       ///< ground side the whole image covers (the camera's 0.3 m patch)
    double maxCentreOffset = 0.3;   ///< centre drawn within +-this share of the side from the middle
    /// Instead, the centre drawn near one edge (offset maxCentreOffset..0.5 of the side from the
    /// middle on one axis, anywhere on the other), so up to half the item lies outside the image:
    /// an item the robot passes at the side of its lane, seen in the patch's edge in every frame.
    bool acrossEdge = false;
    double minVisibleShare = 0.4;   ///< with acrossEdge: a pose leaving less of the item's area inside is drawn again (16 at most)
    double sizeScaleMin = 0.85, sizeScaleMax = 1.15; ///< as the simulated world draws sizes
};

/// What compositeItem made.
struct SyntheticItem {
    cv::Mat bgr;                    ///< the grass image with the item on it
    cv::Mat mask;                   ///< the item's coverage (CV_8UC1)
    ItemAppearance appearance;      ///< what was drawn (kind, size, colours)
    ItemPlacement placement;
    double visibleShare = 1.0;      ///< of the item's area, the share inside the image (measured with acrossEdge)
};

/// For `parkbot dataset build`: one item of `kind` (trash or distractor) with a look, size,
/// place and orientation drawn from `seed`, composited onto a copy of grassBgr (any square
/// size; it is taken to cover options.patchSize_m). Same seed, same result.
/// Throws parkbot::Error for an empty or non-BGR image.
SyntheticItem compositeItem(const cv::Mat& grassBgr, ItemKind kind, std::uint64_t seed,
                            const SyntheticItemOptions& options = {});

} // namespace parkbot::sim
