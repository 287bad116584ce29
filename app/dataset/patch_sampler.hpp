#pragma once
// Square patch windows in a photo, in the photo's pixels: positives that contain a whole object,
// negatives that touch no object, and the luminance test that tags shadowed crops.
//
// Scale assumption (docs/perception.md): the photos are 448 px across and, from the objects in
// them (dog waste 6-15 cm, a phone ~15 cm), show roughly 0.35-0.6 m of lawn, i.e. about 1 px/mm,
// the robot camera's own scale (300 px per 0.3 m). A "300x300-equivalent" crop is therefore a
// square of minSide..maxSide photo pixels (0.16-0.29 m at the nominal scale; the range absorbs
// the photos' varying distance) resized to the output size. Positives and negatives draw their
// sides from the same range, so crop scale tells the classifier nothing about the label.

#include "seeded_random.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace parkbot::dataset {

struct SamplerOptions {
    int minSide_px = 112, maxSide_px = 288; ///< crop side in photo pixels
    int positivesPerObject = 3;
    int negativesPerPhoto = 6;
    int extraShadowNegativesPerPhoto = 4; ///< more negatives when they are shadowed grass
    int negativeMargin_px = 16;           ///< a negative keeps this far from every box
    double maxNegativeFill = 0.01;        ///< share of rotation-fill (black) pixels allowed
    double maxNegativeNonLawn = 0.02;     ///< share of pixels unlike any lawn allowed (see nonLawn)
};

/// The photo's luminance (BT.601 luma), where its rotation fill is (exported photos were rotated
/// with black corners) and its reference brightness (median luma of the real pixels).
struct PhotoLuminance {
    cv::Mat luma;  ///< CV_8U
    cv::Mat fill;  ///< CV_8U, 255 where the pixel is rotation fill
    /// CV_8U, 255 where the colour is unlike grass or soil: saturated red, blue, purple or
    /// magenta, or bright neutral white. The photos' labels mark only some objects (a bottle or a
    /// shoe beside the labelled waste is not boxed), so negatives avoid these pixels too.
    cv::Mat nonLawn;
    double referenceLuma = 128;
};
PhotoLuminance analyseLuminance(const cv::Mat& bgr);

struct Patch {
    cv::Rect rect_px;
    bool shadow = false;      ///< shadowIsCast(): a share of the crop is much darker than the photo
    double darkShare = 0;     ///< share of real pixels darker than kShadowLumaRatio x reference
    double fillShare = 0;     ///< share of rotation-fill pixels
    double nonLawnShare = 0;  ///< share of pixels unlike any lawn
    int objectIndex = -1;     ///< positives: the box it was cut for
    double objectShare = 0;   ///< positives: the box's larger side / crop side
};

/// A pixel is shadowed when its luma is below this share of the photo's reference luma.
inline constexpr double kShadowLumaRatio = 0.6;
/// A crop is tagged shadowed when at least this share of it is shadowed (or it is dark as a whole).
inline constexpr double kShadowShare = 0.25;
/// An item whose larger side is below this share of the crop side is tagged small (< 6 cm in 0.3 m).
inline constexpr double kSmallShare = 0.2;

/// Fills darkShare, fillShare and shadow for patch.rect_px.
void measurePatch(const PhotoLuminance& lum, Patch& patch);

/// Positive windows: each contains the whole box of one object.
std::vector<Patch> samplePositives(const PhotoLuminance& lum, const std::vector<cv::Rect2d>& boxes,
                                   const SamplerOptions& options, SeededRandom& random);
/// Negative windows: none overlaps any box (grown by negativeMargin_px) or has rotation fill.
std::vector<Patch> sampleNegatives(const PhotoLuminance& lum, const std::vector<cv::Rect2d>& boxes,
                                   const SamplerOptions& options, SeededRandom& random);

} // namespace parkbot::dataset
