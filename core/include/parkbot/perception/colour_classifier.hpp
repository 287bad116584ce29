#pragma once
// A classifier that really looks at the pixels, without learning: litter is mostly not the
// colour of grass. It counts the pixels whose hue is outside the grass band or that are too
// pale or too saturated-bright to be turf, and maps the largest such blob's share of the frame
// to a probability with a logistic curve. Shadows darken grass without changing its hue, so
// dark pixels are ignored rather than counted (the paper's CNN gave false positives there).

#include "parkbot/perception/classifier.hpp"

namespace parkbot::perception {

struct ColourClassifierParameters {
    int grassHueMin = 25, grassHueMax = 95; ///< OpenCV hue (0-179) range of turf
    int minValue = 60;                      ///< darker pixels are shadow: not evidence either way
    int paleBelowSaturation = 45;           ///< bright pixels this unsaturated are white/grey litter
    int brightAbove = 190;                  ///< turf is never this bright: printed colours are
    double share50 = 0.005;                 ///< blob share of the frame at which p = 0.5 (a 3 cm cap is 0.8 %)
    double shareScale = 0.0015;             ///< logistic scale of the share
};

class PARKBOT_CORE_EXPORT ColourClassifier final : public Classifier {
public:
    explicit ColourClassifier(const ColourClassifierParameters& parameters = {});
    double trashProbability(const cv::Mat& frameBgr) override;
    std::string name() const override { return "colour-v1"; }
    /// The mask of non-grass pixels of the last frame (for thumbnails and debugging).
    const cv::Mat& lastMask() const { return mask_; }

private:
    ColourClassifierParameters p_;
    cv::Mat hsv_, mask_;
};

} // namespace parkbot::perception
