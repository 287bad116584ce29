#include "patch_sampler.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace parkbot::dataset {
namespace {

double iou(const cv::Rect& a, const cv::Rect& b)
{
    const double inter = (a & b).area();
    return inter / (a.area() + b.area() - inter);
}

bool touchesAnyBox(const cv::Rect& r, const std::vector<cv::Rect2d>& boxes, int margin)
{
    const cv::Rect2d rd(r.x - margin, r.y - margin, r.width + 2.0 * margin, r.height + 2.0 * margin);
    return std::any_of(boxes.begin(), boxes.end(), [&](const cv::Rect2d& b) { return (rd & b).area() > 0; });
}

} // namespace

PhotoLuminance analyseLuminance(const cv::Mat& bgr)
{
    PhotoLuminance lum;
    cv::cvtColor(bgr, lum.luma, cv::COLOR_BGR2GRAY);
    // Rotation fill: exactly (or JPEG-nearly) black in all channels. Real hard shadow on grass
    // keeps some colour, so a max-channel test separates them.
    cv::Mat maxChannel;
    std::vector<cv::Mat> ch;
    cv::split(bgr, ch);
    cv::max(ch[0], ch[1], maxChannel);
    cv::max(maxChannel, ch[2], maxChannel);
    cv::compare(maxChannel, 8, lum.fill, cv::CMP_LE);
    // Lawn hues (OpenCV's 0..180 scale): yellow-green to brown, 8..95. Outside them and saturated,
    // or white and unsaturated: something else (a plastic bottle, paper, clothing).
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    lum.nonLawn = cv::Mat::zeros(bgr.size(), CV_8U);
    for (int y = 0; y < hsv.rows; ++y)
        for (int x = 0; x < hsv.cols; ++x) {
            const auto v = hsv.at<cv::Vec3b>(y, x);
            const bool oddHue = (v[0] < 8 || v[0] > 95) && v[1] > 90 && v[2] > 50;
            const bool white = v[1] < 25 && v[2] > 235;
            lum.nonLawn.at<uchar>(y, x) = (oddHue || white) ? 255 : 0;
        }
    int count = 0;
    std::vector<int> bins(256, 0);
    for (int y = 0; y < lum.luma.rows; ++y)
        for (int x = 0; x < lum.luma.cols; ++x)
            if (!lum.fill.at<uchar>(y, x)) {
                ++bins[lum.luma.at<uchar>(y, x)];
                ++count;
            }
    int seen = 0;
    for (int v = 0; v < 256; ++v) {
        seen += bins[static_cast<std::size_t>(v)];
        if (seen * 2 >= count) {
            lum.referenceLuma = std::max(v, 1);
            break;
        }
    }
    return lum;
}

void measurePatch(const PhotoLuminance& lum, Patch& patch)
{
    const cv::Mat luma = lum.luma(patch.rect_px), fill = lum.fill(patch.rect_px);
    patch.nonLawnShare = cv::countNonZero(lum.nonLawn(patch.rect_px)) / static_cast<double>(luma.total());
    const double threshold = kShadowLumaRatio * lum.referenceLuma;
    int real = 0, dark = 0, filled = 0;
    double sum = 0;
    for (int y = 0; y < luma.rows; ++y)
        for (int x = 0; x < luma.cols; ++x) {
            if (fill.at<uchar>(y, x)) {
                ++filled;
                continue;
            }
            const int v = luma.at<uchar>(y, x);
            ++real;
            sum += v;
            dark += v < threshold ? 1 : 0;
        }
    patch.fillShare = static_cast<double>(filled) / static_cast<double>(luma.total());
    patch.darkShare = real > 0 ? static_cast<double>(dark) / real : 0;
    const double meanLuma = real > 0 ? sum / real : 0;
    // Dark as a whole: a photo taken entirely in shade has a low reference; 70/255 is shade
    // by any standard.
    patch.shadow = patch.darkShare >= kShadowShare || meanLuma < 70;
}

std::vector<Patch> samplePositives(const PhotoLuminance& lum, const std::vector<cv::Rect2d>& boxes,
                                   const SamplerOptions& options, SeededRandom& random)
{
    const int width = lum.luma.cols, height = lum.luma.rows, limit = std::min(width, height);
    std::vector<Patch> patches;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const cv::Rect2d& b = boxes[i];
        const int needed = static_cast<int>(std::ceil(std::max(b.width, b.height) * 1.15));
        for (int k = 0; k < options.positivesPerObject; ++k) {
            Patch best;
            bool found = false;
            for (int attempt = 0; attempt < 8; ++attempt) { // least rotation fill of a few placements
                const int side = std::min(limit, std::max(needed, random.uniformInt(options.minSide_px, options.maxSide_px)));
                const int xLo = std::max(0, static_cast<int>(std::ceil(b.x + b.width)) - side);
                const int xHi = std::min(width - side, static_cast<int>(std::floor(b.x)));
                const int yLo = std::max(0, static_cast<int>(std::ceil(b.y + b.height)) - side);
                const int yHi = std::min(height - side, static_cast<int>(std::floor(b.y)));
                Patch p;
                p.rect_px = cv::Rect(random.uniformInt(xLo, std::max(xLo, xHi)), random.uniformInt(yLo, std::max(yLo, yHi)),
                                     side, side);
                p.objectIndex = static_cast<int>(i);
                p.objectShare = std::max(b.width, b.height) / side;
                measurePatch(lum, p);
                if (!found || p.fillShare < best.fillShare) {
                    best = p;
                    found = true;
                }
            }
            patches.push_back(best);
        }
    }
    return patches;
}

std::vector<Patch> sampleNegatives(const PhotoLuminance& lum, const std::vector<cv::Rect2d>& boxes,
                                   const SamplerOptions& options, SeededRandom& random)
{
    const int width = lum.luma.cols, height = lum.luma.rows, limit = std::min(width, height);
    std::vector<Patch> accepted;
    int plain = 0, shadowed = 0;
    for (int attempt = 0; attempt < 400; ++attempt) {
        if (plain >= options.negativesPerPhoto && shadowed >= options.extraShadowNegativesPerPhoto)
            break;
        const int side = std::min(limit, random.uniformInt(options.minSide_px, options.maxSide_px));
        Patch p;
        p.rect_px = cv::Rect(random.uniformInt(0, width - side), random.uniformInt(0, height - side), side, side);
        if (touchesAnyBox(p.rect_px, boxes, options.negativeMargin_px))
            continue;
        if (std::any_of(accepted.begin(), accepted.end(), [&](const Patch& a) { return iou(a.rect_px, p.rect_px) > 0.4; }))
            continue;
        measurePatch(lum, p);
        if (p.fillShare > options.maxNegativeFill || p.nonLawnShare > options.maxNegativeNonLawn)
            continue;
        if (plain < options.negativesPerPhoto) {
            ++plain;
        } else if (p.shadow && shadowed < options.extraShadowNegativesPerPhoto) {
            ++shadowed;
        } else {
            continue;
        }
        accepted.push_back(p);
    }
    return accepted;
}

} // namespace parkbot::dataset
