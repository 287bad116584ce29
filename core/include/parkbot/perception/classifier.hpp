#pragma once
// The perception hook: a classifier turns one camera frame (the 0.3 m x 0.3 m patch ahead,
// resized to 300 x 300, BGR 8-bit as OpenCV delivers it) into a probability that it shows
// trash. The CNNs of the perception work and the simple colour classifier here implement it;
// the decision rule (decision_rule.hpp) turns the stream of probabilities into pickups.

#include "parkbot/core_export.hpp"

#include <opencv2/core/mat.hpp>

#include <optional>
#include <string>

namespace parkbot::perception {

/// Side of the square frame a classifier is given, pixels.
inline constexpr int kFrameSize_px = 300;

class PARKBOT_CORE_EXPORT Classifier {
public:
    virtual ~Classifier();
    /// p(trash) in [0, 1] for a 300 x 300 BGR frame. Throws parkbot::Error for a frame of
    /// another size or type (the message says what was given).
    virtual double trashProbability(const cv::Mat& frameBgr) = 0;
    /// Name and version for the trial record, e.g. "colour-v1".
    virtual std::string name() const = 0;
    /// Where the trash scored in the last frame lies, from the frame's centre as a share of its
    /// side: x towards the image's right, y towards its top (the robot's forward direction), each
    /// in [-0.5, 0.5]. Empty when the classifier cannot say (a whole-frame CNN) or saw none.
    /// The autonomy uses it to put the rake over the item rather than where the patch was.
    virtual std::optional<cv::Point2d> lastTrashOffset() const { return std::nullopt; }
};

/// Throws parkbot::Error unless frame is 300 x 300 CV_8UC3.
PARKBOT_CORE_EXPORT void requireFrame(const cv::Mat& frameBgr, const char* who);

} // namespace parkbot::perception
