#pragma once
// What may happen to a camera frame before a learned classifier sees it: the two improvements
// over the paper's plain rule, each optional and kept only where it measured better
// (docs/perception-inference.md).
//  - shadow normalisation: a tree's or the robot's shadow darkens a whole region of grass
//    smoothly; dividing the lightness by its own heavy blur (the local illumination) and
//    scaling back to the frame's mean lightness flattens it, while an item (far smaller than
//    the blur) keeps its contrast. Colour (LAB a, b) is left as it is.
//  - tiling: a bottle cap is < 1 % of a 300 x 300 frame; in a crop of 60 % of the side it is
//    nearly 3 times that share. The frame's p is the largest over the whole frame and the crops.

#include "parkbot/core_export.hpp"
#include "parkbot/perception/model_card.hpp"

#include <opencv2/core/mat.hpp>

#include <vector>

namespace parkbot::perception {

/// The frame with its lightness divided by the local illumination (BGR 8-bit in and out).
PARKBOT_CORE_EXPORT cv::Mat normaliseShadows(const cv::Mat& frameBgr);
/// The same into out (reused between frames: no allocation once its size is set).
PARKBOT_CORE_EXPORT void normaliseShadows(const cv::Mat& frameBgr, cv::Mat& out);

/// The regions a classifier looks at: the whole frame first, then (with tiling) grid x grid
/// crops of side crop x the frame's side, evenly spread so that neighbours overlap.
PARKBOT_CORE_EXPORT std::vector<cv::Rect> classificationRegions(cv::Size frame, const TilingOptions& tiling);

} // namespace parkbot::perception
