#include "yolo_labels.hpp"

#include "parkbot/core/error.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

namespace parkbot::dataset {
namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& what)
{
    throw Error(file + ":" + std::to_string(line) + ": " + what);
}

double parseNumber(const std::string& word, const std::string& file, int line, const char* field)
{
    double value = 0;
    const char* end = word.data() + word.size();
    const auto [ptr, ec] = std::from_chars(word.data(), end, value);
    if (ec != std::errc() || ptr != end)
        fail(file, line, std::string(field) + " '" + word + "' is not a number");
    return value;
}

} // namespace

std::vector<LabelledBox> parseYoloLabels(const std::string& text, const std::string& file, int width_px,
                                         int height_px)
{
    std::vector<LabelledBox> boxes;
    std::istringstream lines(text);
    std::string lineText;
    int lineNo = 0;
    while (std::getline(lines, lineText)) {
        ++lineNo;
        std::istringstream words(lineText);
        std::vector<std::string> w;
        for (std::string word; words >> word;)
            w.push_back(word);
        if (w.empty())
            continue;
        if (w.size() != 5)
            fail(file, lineNo,
                 "expected 'class cx cy w h' (5 fields), got " + std::to_string(w.size()) + " fields");
        const double cls = parseNumber(w[0], file, lineNo, "class");
        if (cls < 0 || cls != static_cast<double>(static_cast<int>(cls)))
            fail(file, lineNo, "class '" + w[0] + "' is not a non-negative integer");
        const double cx = parseNumber(w[1], file, lineNo, "cx"), cy = parseNumber(w[2], file, lineNo, "cy");
        const double bw = parseNumber(w[3], file, lineNo, "w"), bh = parseNumber(w[4], file, lineNo, "h");
        if (cx < 0 || cx > 1 || cy < 0 || cy > 1)
            fail(file, lineNo, "box centre (" + w[1] + ", " + w[2] + ") is outside 0..1");
        if (bw <= 0 || bw > 1 || bh <= 0 || bh > 1)
            fail(file, lineNo, "box size (" + w[3] + " x " + w[4] + ") is not in (0, 1]");
        // Exports round boxes that touch the border slightly past it: clip to the image.
        const double x0 = std::max(0.0, (cx - bw / 2) * width_px), y0 = std::max(0.0, (cy - bh / 2) * height_px);
        const double x1 = std::min<double>(width_px, (cx + bw / 2) * width_px);
        const double y1 = std::min<double>(height_px, (cy + bh / 2) * height_px);
        boxes.push_back({static_cast<int>(cls), cv::Rect2d(x0, y0, x1 - x0, y1 - y0)});
    }
    return boxes;
}

std::vector<LabelledBox> readYoloLabels(const std::string& path, int width_px, int height_px)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path + ": cannot read the label file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseYoloLabels(text.str(), path, width_px, height_px);
}

} // namespace parkbot::dataset
