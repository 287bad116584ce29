#pragma once
// Reading one photo or camera frame from a file for the perception tools (classify, evaluate,
// dataset build): every way a file can be bad ends in one parkbot::Error naming it, never in
// OpenCV's own exception or in a silently half-decoded picture.

#include "parkbot/core_export.hpp"

#include <opencv2/core.hpp>

#include <string>

namespace parkbot::perception {

/// The image at path as 8-bit BGR. Throws parkbot::Error "<path>: <what is wrong>" for a missing
/// or non-regular file, a file OpenCV cannot decode, one whose header claims more pixels than
/// OpenCV decodes (CV_IO_MAX_IMAGE_PIXELS, 2^30), and a JPEG cut short (no end-of-image marker
/// after its last scan: libjpeg would fill the rest with grey and only warn).
PARKBOT_CORE_EXPORT cv::Mat readImageFile(const std::string& path);

} // namespace parkbot::perception
