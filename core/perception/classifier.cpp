#include "parkbot/perception/classifier.hpp"

#include "parkbot/core/error.hpp"

#include <opencv2/core.hpp>

#include <string>

namespace parkbot::perception {

Classifier::~Classifier() = default;

void requireFrame(const cv::Mat& frameBgr, const char* who)
{
    if (frameBgr.empty())
        throw Error(std::string(who) + ": empty frame");
    if (frameBgr.cols != kFrameSize_px || frameBgr.rows != kFrameSize_px || frameBgr.type() != CV_8UC3)
        throw Error(std::string(who) + ": frame must be 300x300 BGR 8-bit, got " + std::to_string(frameBgr.cols) +
                    "x" + std::to_string(frameBgr.rows) + " with " + std::to_string(frameBgr.channels()) +
                    " channel(s) of depth " + std::to_string(frameBgr.depth()));
}

} // namespace parkbot::perception
