#pragma once
// YOLO label files ("class cx cy w h" per line, normalised to 0..1 of the image's width and
// height) read into pixel boxes. A malformed line is an error naming the file and line number.

#include <opencv2/core/types.hpp>

#include <string>
#include <vector>

namespace parkbot::dataset {

struct LabelledBox {
    int classId = 0;
    cv::Rect2d box_px; ///< in the photo's pixels (x, y: top-left)
};

/// Parses a label file's text for an image of width x height px. Blank lines are skipped.
/// Throws parkbot::Error "FILE:LINE: what is wrong" for a line that is not five numbers, a class
/// that is not a non-negative integer, or a box outside 0..1.
std::vector<LabelledBox> parseYoloLabels(const std::string& text, const std::string& file, int width_px,
                                         int height_px);
/// Reads and parses the file; throws parkbot::Error when it cannot be read.
std::vector<LabelledBox> readYoloLabels(const std::string& path, int width_px, int height_px);

} // namespace parkbot::dataset
