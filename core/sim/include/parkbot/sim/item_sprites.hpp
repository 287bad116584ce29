#pragma once
// Items as the downward camera sees them: a seeded top view of each kind of litter (bottle, can,
// wrapper, cup, paper bag, bottle cap, napkin) and distractor (leaf, twig, flower), drawn with
// shading, highlights, print and folds rather than as flat colour, with an alpha mask for its
// outline (and for the see-through parts of a clear bottle). Sizes are the item's real ones on
// the ground, so a 3 cm cap is a tenth of the 0.3 m patch.

#include "parkbot/sim/sim_world.hpp"

#include <opencv2/core/mat.hpp>

#include <cstdint>

namespace parkbot::sim {

/// What an item looks like: enough to draw it again identically.
struct ItemAppearance {
    ItemKind kind = ItemKind::Bottle;
    double length_m = 0.1;          ///< along its long axis (the sprite's +x)
    double width_m = 0.05;
    std::uint8_t bgr[3] = {255, 255, 255}; ///< main colour
    std::uint64_t lookSeed = 1;     ///< print, folds, crumples, curvature
};

/// The appearance the world gave an item.
ItemAppearance appearanceOf(const WorldItem& item);

/// Draws the item's top view: CV_8UC4 (BGRA), long axis along +x, pixel_m ground metres per
/// pixel (0.0005 .. 0.01), with a transparent margin of a few pixels. Deterministic.
cv::Mat renderItemSprite(const ItemAppearance& look, double pixel_m);

} // namespace parkbot::sim
