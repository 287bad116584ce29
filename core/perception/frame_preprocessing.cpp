#include "parkbot/perception/frame_preprocessing.hpp"

#include "parkbot/core/error.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace parkbot::perception {

namespace {

/// Blur of the lightness taken as the illumination, as a share of the frame's side: wider
/// than any item a frame is classified for (a bottle is ~25 % of the side), narrow enough to
/// follow the edge of a shadow across the frame.
constexpr double kIlluminationSigmaShare = 0.15;
constexpr int kIlluminationDownscale = 5;

} // namespace

void normaliseShadows(const cv::Mat& frameBgr, cv::Mat& out)
{
    if (frameBgr.empty() || frameBgr.type() != CV_8UC3)
        throw Error("shadow normalisation: expected a BGR 8-bit frame");
    // Buffers kept between calls: allocating (and page-faulting) ~2 MB of images a frame cost
    // more than the arithmetic (~10 ms against ~1.5 ms measured).
    thread_local cv::Mat lab, lightness, reduced, illumination, flattened;
    thread_local std::vector<cv::Mat> channels;
    cv::cvtColor(frameBgr, lab, cv::COLOR_BGR2Lab);
    cv::split(lab, channels);
    channels[0].convertTo(lightness, CV_32F);
    // The illumination is smooth: blurred at a fifth of the resolution and scaled back up.
    const cv::Size small(std::max(1, frameBgr.cols / kIlluminationDownscale), std::max(1, frameBgr.rows / kIlluminationDownscale));
    cv::resize(lightness, reduced, small, 0, 0, cv::INTER_AREA);
    const double sigma = kIlluminationSigmaShare * std::max(small.width, small.height);
    cv::GaussianBlur(reduced, reduced, {0, 0}, sigma, sigma, cv::BORDER_REFLECT);
    cv::resize(reduced, illumination, lightness.size(), 0, 0, cv::INTER_LINEAR);
    const double meanLightness = cv::mean(lightness)[0];
    cv::max(illumination, 8.0, illumination); // a black frame stays black, no division blow-up
    cv::divide(lightness, illumination, flattened, meanLightness);
    flattened.convertTo(channels[0], CV_8U); // saturates at 255
    cv::merge(channels, lab);
    cv::cvtColor(lab, out, cv::COLOR_Lab2BGR);
}

cv::Mat normaliseShadows(const cv::Mat& frameBgr)
{
    cv::Mat out;
    normaliseShadows(frameBgr, out);
    return out;
}

std::vector<cv::Rect> classificationRegions(cv::Size frame, const TilingOptions& tiling)
{
    std::vector<cv::Rect> regions{cv::Rect({0, 0}, frame)};
    if (!tiling.enabled())
        return regions;
    const int w = std::max(1, static_cast<int>(std::lround(tiling.crop * frame.width)));
    const int h = std::max(1, static_cast<int>(std::lround(tiling.crop * frame.height)));
    for (int gy = 0; gy < tiling.grid; ++gy)
        for (int gx = 0; gx < tiling.grid; ++gx) {
            const int x = tiling.grid == 1 ? (frame.width - w) / 2 : gx * (frame.width - w) / (tiling.grid - 1);
            const int y = tiling.grid == 1 ? (frame.height - h) / 2 : gy * (frame.height - h) / (tiling.grid - 1);
            regions.emplace_back(x, y, w, h);
        }
    return regions;
}

} // namespace parkbot::perception
