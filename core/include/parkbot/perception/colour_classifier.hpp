#pragma once
// A classifier that really looks at the pixels, without learning: litter is mostly not the
// colour of grass, and the natural things that are not grass either (leaves, twigs, flowers)
// have tell-tale shapes, sizes and colours. Steps, on the frame averaged down to 3 mm pixels
// (the sensor noise would otherwise speckle the masks):
//  1. a pixel is a candidate when it is not turf: hue outside the grass band, pale, brighter
//     than turf ever is, or a yellow more saturated than dry grass. Dark pixels are shade and
//     count neither way; pale is judged relative to brightness, so a white item in tree shade
//     still counts (the paper's CNN gave false positives in shadows).
//  2. the candidates are opened (speckles of a dry blade are not litter) and split into blobs.
//  3. a blob is natural, not trash, when it is a twig (long and thin, brown), a leaf or a flower
//     (small and earth-coloured: brown, orange, yellow; or small and magenta). A small white disc
//     can be a daisy or a bottle cap: it counts as trash (a colour classifier cannot tell).
//  4. a blob cut by the patch's left or right edge whose visible part lies well off the centre
//     belongs to the neighbouring lane: its centre is out of the rake's reach from here.
// The largest remaining blob's share of the frame gives p through a logistic curve.

#include "parkbot/perception/classifier.hpp"

namespace parkbot::perception {

struct ColourClassifierParameters {
    int grassHueMin = 22, grassHueMax = 95; ///< OpenCV hue (0-179) range of turf
    int minValue = 60;                      ///< darker pixels are shadow: not evidence either way
    int paleBelowSaturation = 60;           ///< pixels this unsaturated (and not dark) are white/grey litter
    int brightAbove = 190;                  ///< turf is never this bright: printed colours are
    int vividAbove = 205;                   ///< saturation no turf reaches (dry grass ~170): yellow print
    int dullBelowSaturation = 150;          ///< lit pixels less saturated than turf (>= ~167): green glass, grey
    int dullMinValue = 100;                 ///< ... judged only this bright (dimmer turf is too noisy)
    double share50 = 0.004;                 ///< blob share of the frame at which p = 0.5 (a 3 cm cap is 0.8 %)
    double shareScale = 0.0012;             ///< logistic scale of the share
    double patch_m = 0.3;                   ///< side of the ground patch the frame shows
    double twigMaxWidth_m = 0.025;          ///< a brown blob thinner than this ...
    double twigMinElongation = 4.0;         ///< ... and this many times longer than wide is a twig
    double naturalMaxArea_m2 = 0.0035;      ///< earth-coloured or magenta blobs smaller: leaf, flower
    int earthHueMin = 5, earthHueMax = 32;  ///< brown, orange, yellow
    int magentaHueMin = 130, magentaHueMax = 170;
    double edgeBlobMaxOffset = 0.4;         ///< edge-cut blobs further off-centre (share of the side) are next lane's
};

/// What the classifier found in the last frame (for tests, thumbnails and debugging).
struct BlobReport {
    int blobs = 0;       ///< candidate blobs after the opening
    int natural = 0;     ///< of those, judged natural (leaf, twig, flower)
    int offLane = 0;     ///< of those, cut by a side edge and off-centre
    double share = 0.0;  ///< share of the frame of the largest blob that counted
};

class PARKBOT_CORE_EXPORT ColourClassifier final : public Classifier {
public:
    explicit ColourClassifier(const ColourClassifierParameters& parameters = {});
    double trashProbability(const cv::Mat& frameBgr) override;
    std::string name() const override { return "colour-v2"; }
    /// The centroid of the blob that gave the last probability (none when no blob counted).
    std::optional<cv::Point2d> lastTrashOffset() const override { return offset_; }
    /// The mask of candidate pixels of the last frame, 100 x 100 (for thumbnails and debugging).
    const cv::Mat& lastMask() const { return mask_; }
    const BlobReport& lastReport() const { return report_; }

private:
    ColourClassifierParameters p_;
    cv::Mat small_, hsv_, mask_, labels_, stats_, centroids_;
    std::optional<cv::Point2d> offset_;
    BlobReport report_;
};

} // namespace parkbot::perception
