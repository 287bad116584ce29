#pragma once
// Synthetic positives: litter composited onto real grass crops, with a cast shadow.
// Two sources of items: cut-outs of the photos' labelled objects (a soft mask of the pixels that
// differ from the grass around the box) and simple rendered litter (bottle caps, cans, bottles,
// wrappers, paper, cigarette ends) drawn at real sizes at the photos' nominal 1 px/mm.

#include "seeded_random.hpp"

#include <opencv2/core.hpp>

#include <string>

namespace parkbot::dataset {

/// An item to paste: colour and coverage (alpha 0..1), both the same size.
struct LitterItem {
    cv::Mat bgr;   ///< CV_8UC3
    cv::Mat alpha; ///< CV_32F in 0..1
    std::string kind; ///< "cutout", "cap", "can", "bottle", "wrapper", "paper", "butt"
};

/// The object in box (photo pixels) with a mask of the pixels unlike the grass around it,
/// feathered and limited to the box's ellipse; the ellipse alone when the grass is too alike.
LitterItem cutOutObject(const cv::Mat& photoBgr, const cv::Rect& box_px);

/// Names of the rendered kinds, for renderLitter.
inline constexpr const char* kRenderedKinds[] = {"cap", "can", "bottle", "wrapper", "paper", "butt"};

/// A rendered item of the kind at pxPerMm pixels per millimetre (sizes and colours drawn from random).
LitterItem renderLitter(const std::string& kind, double pxPerMm, SeededRandom& random);

/// Pastes item onto grass (CV_8UC3, modified) centred at centre_px, rotated by angle_deg and scaled,
/// first darkening the grass under a blurred, offset copy of its mask (the cast shadow).
/// Returns the pasted item's bounding box in grass pixels.
cv::Rect compositeWithShadow(cv::Mat& grass, const LitterItem& item, cv::Point2d centre_px, double angle_deg,
                             double scale, SeededRandom& random);

} // namespace parkbot::dataset
