#include "parkbot/perception/colour_classifier.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace parkbot::perception {

ColourClassifier::ColourClassifier(const ColourClassifierParameters& parameters)
    : p_(parameters)
{
}

double ColourClassifier::trashProbability(const cv::Mat& frameBgr)
{
    requireFrame(frameBgr, "colour classifier");
    cv::cvtColor(frameBgr, hsv_, cv::COLOR_BGR2HSV);
    mask_.create(hsv_.size(), CV_8U);
    for (int r = 0; r < hsv_.rows; ++r) {
        const cv::Vec3b* in = hsv_.ptr<cv::Vec3b>(r);
        std::uint8_t* out = mask_.ptr<std::uint8_t>(r);
        for (int c = 0; c < hsv_.cols; ++c) {
            const int h = in[c][0], s = in[c][1], v = in[c][2];
            const bool dark = v < p_.minValue;
            const bool pale = s < p_.paleBelowSaturation && v > 140;
            const bool offHue = (h < p_.grassHueMin || h > p_.grassHueMax) && s >= p_.paleBelowSaturation;
            const bool bright = v > p_.brightAbove;
            out[c] = (!dark && (pale || offHue || bright)) ? 255 : 0;
        }
    }
    // Speckles (a daisy, a dry blade) are not litter: open, then take the largest blob.
    cv::morphologyEx(mask_, mask_, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask_, labels, stats, centroids, 8, CV_32S);
    int largest = 0;
    for (int i = 1; i < n; ++i)
        largest = std::max(largest, stats.at<int>(i, cv::CC_STAT_AREA));
    const double share = double(largest) / double(mask_.total());
    return 1.0 / (1.0 + std::exp(-(share - p_.share50) / p_.shareScale));
}

} // namespace parkbot::perception
