#include "parkbot/perception/colour_classifier.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace parkbot::perception {

namespace {

/// Side of the frame the masks are made at: the simulated and the real camera's noise is
/// mostly finer than 3 mm, and a cap is still 10 pixels across.
constexpr int kWorkSize_px = 100;

struct BlobColour {
    double hue = 0, saturation = 0;
};

/// Mean hue (circular, OpenCV's 0-179) and saturation of the pixels of one label.
BlobColour meanColour(const cv::Mat& hsv, const cv::Mat& labels, int label, const cv::Rect& box)
{
    double sx = 0, sy = 0, ss = 0;
    int n = 0;
    for (int r = box.y; r < box.y + box.height; ++r) {
        const cv::Vec3b* in = hsv.ptr<cv::Vec3b>(r);
        const int* lab = labels.ptr<int>(r);
        for (int c = box.x; c < box.x + box.width; ++c) {
            if (lab[c] != label)
                continue;
            const double a = in[c][0] * (2.0 * std::numbers::pi / 180.0);
            sx += std::cos(a);
            sy += std::sin(a);
            ss += in[c][1];
            ++n;
        }
    }
    BlobColour out;
    if (n == 0)
        return out;
    double hue = std::atan2(sy, sx) * (180.0 / (2.0 * std::numbers::pi));
    out.hue = hue < 0 ? hue + 180.0 : hue;
    out.saturation = ss / n;
    return out;
}

} // namespace

ColourClassifier::ColourClassifier(const ColourClassifierParameters& parameters)
    : p_(parameters)
{
}

double ColourClassifier::trashProbability(const cv::Mat& frameBgr)
{
    requireFrame(frameBgr, "colour classifier");
    cv::resize(frameBgr, small_, {kWorkSize_px, kWorkSize_px}, 0, 0, cv::INTER_AREA);
    cv::GaussianBlur(small_, small_, {3, 3}, 0);
    cv::cvtColor(small_, hsv_, cv::COLOR_BGR2HSV);
    mask_.create(hsv_.size(), CV_8U);
    for (int r = 0; r < hsv_.rows; ++r) {
        const cv::Vec3b* in = hsv_.ptr<cv::Vec3b>(r);
        std::uint8_t* out = mask_.ptr<std::uint8_t>(r);
        for (int c = 0; c < hsv_.cols; ++c) {
            const int h = in[c][0], s = in[c][1], v = in[c][2];
            const bool dark = v < p_.minValue;
            const bool pale = s < p_.paleBelowSaturation;
            const bool offHue = (h < p_.grassHueMin || h > p_.grassHueMax) && !pale;
            const bool bright = v > p_.brightAbove;
            const bool vivid = s > p_.vividAbove;
            const bool dull = s < p_.dullBelowSaturation && v >= p_.dullMinValue;
            out[c] = (!dark && (pale || offHue || bright || vivid || dull)) ? 255 : 0;
        }
    }
    // Speckles (a dry blade, noise) are not litter.
    cv::morphologyEx(mask_, mask_, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
    const int n = cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8, CV_32S);
    const double pixel_m = p_.patch_m / kWorkSize_px;
    report_ = {};
    report_.blobs = n - 1;
    offset_.reset();
    int largest = 0;
    for (int i = 1; i < n; ++i) {
        const int area = stats_.at<int>(i, cv::CC_STAT_AREA);
        const cv::Rect box(stats_.at<int>(i, cv::CC_STAT_LEFT), stats_.at<int>(i, cv::CC_STAT_TOP),
                           stats_.at<int>(i, cv::CC_STAT_WIDTH), stats_.at<int>(i, cv::CC_STAT_HEIGHT));
        const cv::Point2d offset(centroids_.at<double>(i, 0) / kWorkSize_px - 0.5,
                                 0.5 - centroids_.at<double>(i, 1) / kWorkSize_px);
        const bool sideCut = box.x == 0 || box.x + box.width == kWorkSize_px;
        if (sideCut && std::abs(offset.x) > p_.edgeBlobMaxOffset) {
            ++report_.offLane;
            continue;
        }
        const BlobColour colour = meanColour(hsv_, labels_, i, box);
        const bool pale = colour.saturation < p_.paleBelowSaturation;
        const bool earth = !pale && colour.hue >= p_.earthHueMin && colour.hue <= p_.earthHueMax;
        const bool magenta = !pale && colour.hue >= p_.magentaHueMin && colour.hue <= p_.magentaHueMax;
        // Width and length of the blob from its second moments (a rectangle's variance is w^2/12).
        const cv::Moments m = cv::moments(labels_(box) == i, true);
        const double a = m.mu20 / m.m00, b = m.mu02 / m.m00, cxy = m.mu11 / m.m00;
        const double root = std::sqrt(std::max(0.0, 0.25 * (a - b) * (a - b) + cxy * cxy));
        const double major = std::sqrt(12.0 * std::max(0.0, 0.5 * (a + b) + root));
        const double minor = std::sqrt(12.0 * std::max(0.0, 0.5 * (a + b) - root));
        const bool twig = earth && minor * pixel_m < p_.twigMaxWidth_m && major > p_.twigMinElongation * minor;
        const bool small = area * pixel_m * pixel_m < p_.naturalMaxArea_m2;
        if (twig || (small && (earth || magenta))) {
            ++report_.natural;
            continue;
        }
        if (area > largest) {
            largest = area;
            offset_ = offset;
        }
    }
    const double share = double(largest) / double(mask_.total());
    report_.share = share;
    return 1.0 / (1.0 + std::exp(-(share - p_.share50) / p_.shareScale));
}

} // namespace parkbot::perception
