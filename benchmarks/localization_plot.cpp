#include "localization_plot.hpp"

#include "parkbot/core/error.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace parkbot::bench {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickFont = 0.45, kLabelFont = 0.55, kTitleFont = 0.6;
const cv::Scalar kInk(30, 30, 30), kGrid(225, 225, 225);

/// A "nice" tick step (1, 2 or 5 x 10^k) giving about `target` ticks over `span`.
double niceStep(double span, int target)
{
    const double raw = span / std::max(1, target);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw)
            return m * mag;
    return 10.0 * mag;
}

std::string tickText(double v, double step)
{
    char buf[32];
    const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-12 ? 0.0 : v);
    return buf;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& c = kInk, int thick = 1)
{
    cv::putText(img, s, at, kFont, scale, c, thick, cv::LINE_AA);
}

cv::Size textSize(const std::string& s, double scale, int thick = 1)
{
    int base = 0;
    return cv::getTextSize(s, kFont, scale, thick, &base);
}

} // namespace

Plot::Plot(std::string title, std::string xLabel, std::string yLabel, bool equalAspect)
    : title_(std::move(title))
    , xLabel_(std::move(xLabel))
    , yLabel_(std::move(yLabel))
    , equalAspect_(equalAspect)
{
}

Limits Plot::dataLimits() const
{
    if (limits_)
        return *limits_;
    Limits l{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    auto grow = [&](Point2 p) {
        l.x0 = std::min(l.x0, p.x);
        l.x1 = std::max(l.x1, p.x);
        l.y0 = std::min(l.y0, p.y);
        l.y1 = std::max(l.y1, p.y);
    };
    for (const Series& s : series_) {
        for (Point2 p : s.points)
            grow(p);
    }
    if (!std::isfinite(l.x0))
        return {0, 1, 0, 1};
    const double mx = std::max(1e-6, 0.04 * (l.x1 - l.x0)), my = std::max(1e-6, 0.06 * (l.y1 - l.y0));
    return {l.x0 - mx, l.x1 + mx, l.y0 - my, l.y1 + my};
}

void Plot::render(cv::Mat& canvas, cv::Rect area) const
{
    cv::Mat img = canvas(area);
    img.setTo(cv::Scalar(255, 255, 255));
    const int left = 78, right = 16, top = 34, bottom = 52;
    cv::Rect box(left, top, area.width - left - right, area.height - top - bottom);
    Limits l = dataLimits();
    if (equalAspect_) {
        // Same metres per pixel on both axes: widen the tighter range about its centre.
        const double sx = (l.x1 - l.x0) / box.width, sy = (l.y1 - l.y0) / box.height;
        const double s = std::max(sx, sy);
        const double cx = 0.5 * (l.x0 + l.x1), cy = 0.5 * (l.y0 + l.y1);
        l = {cx - 0.5 * s * box.width, cx + 0.5 * s * box.width, cy - 0.5 * s * box.height, cy + 0.5 * s * box.height};
    }
    if (!(l.x1 > l.x0))
        l.x1 = l.x0 + 1;
    if (!(l.y1 > l.y0))
        l.y1 = l.y0 + 1;
    constexpr int kShift = 4;
    auto px = [&](Point2 p) {
        const double u = box.x + (p.x - l.x0) / (l.x1 - l.x0) * box.width;
        const double v = box.y + (l.y1 - p.y) / (l.y1 - l.y0) * box.height;
        return cv::Point(static_cast<int>(std::lround(u * 16)), static_cast<int>(std::lround(v * 16)));
    };

    for (const Band& b : bands_) {
        const cv::Point a = px({std::max(b.from, l.x0), l.y1}), c = px({std::min(b.to, l.x1), l.y0});
        cv::rectangle(img, a, c, b.colour, cv::FILLED, cv::LINE_8, kShift);
    }
    // Grid and ticks.
    const double xs = niceStep(l.x1 - l.x0, std::max(3, box.width / 90));
    const double ys = niceStep(l.y1 - l.y0, std::max(3, box.height / 60));
    for (double x = std::ceil(l.x0 / xs) * xs; x <= l.x1 + 1e-9; x += xs) {
        const int u = box.x + static_cast<int>(std::lround((x - l.x0) / (l.x1 - l.x0) * box.width));
        cv::line(img, {u, box.y}, {u, box.y + box.height}, kGrid, 1);
        const std::string t = tickText(x, xs);
        text(img, t, {u - textSize(t, kTickFont).width / 2, box.y + box.height + 18}, kTickFont);
    }
    for (double y = std::ceil(l.y0 / ys) * ys; y <= l.y1 + 1e-9; y += ys) {
        const int v = box.y + static_cast<int>(std::lround((l.y1 - y) / (l.y1 - l.y0) * box.height));
        cv::line(img, {box.x, v}, {box.x + box.width, v}, kGrid, 1);
        const std::string t = tickText(y, ys);
        text(img, t, {box.x - 8 - textSize(t, kTickFont).width, v + 5}, kTickFont);
    }
    // Series, clipped to the box.
    cv::Mat inner = img(box);
    const cv::Point offset(box.x * 16, box.y * 16);
    for (const Series& s : series_) {
        std::vector<std::vector<cv::Point>> lines;
        auto toPx = [&](const std::vector<Point2>& pts) {
            std::vector<cv::Point> out;
            out.reserve(pts.size());
            for (Point2 p : pts)
                out.push_back(px(p) - offset);
            return out;
        };
        lines.push_back(toPx(s.points));
        if (s.line)
            cv::polylines(inner, lines, false, s.colour, s.thickness, cv::LINE_AA, kShift);
        for (const auto& line : lines)
            for (const cv::Point& q : line) {
                if (s.markers)
                    cv::circle(inner, q, 4 * 16, s.colour, s.thickness, cv::LINE_AA, kShift);
                if (s.crosses) {
                    const int d = 5 * 16;
                    cv::line(inner, q + cv::Point(-d, -d), q + cv::Point(d, d), s.colour, s.thickness, cv::LINE_AA, kShift);
                    cv::line(inner, q + cv::Point(-d, d), q + cv::Point(d, -d), s.colour, s.thickness, cv::LINE_AA, kShift);
                }
            }
    }
    cv::rectangle(img, box, kInk, 1);
    // Labels and title.
    text(img, xLabel_, {box.x + box.width / 2 - textSize(xLabel_, kLabelFont).width / 2, area.height - 12}, kLabelFont);
    {
        const cv::Size ts = textSize(yLabel_, kLabelFont);
        cv::Mat label(ts.height + 10, ts.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
        text(label, yLabel_, {2, ts.height + 2}, kLabelFont);
        cv::Mat rotated;
        cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
        const int y0 = std::max(0, box.y + box.height / 2 - rotated.rows / 2);
        if (y0 + rotated.rows <= img.rows && rotated.cols + 4 <= img.cols)
            rotated.copyTo(img(cv::Rect(4, y0, rotated.cols, rotated.rows)));
    }
    text(img, title_, {box.x, 22}, kTitleFont, kInk, 1);
    // Legend, top left inside the box.
    std::vector<std::pair<std::string, const Series*>> entries;
    for (const Series& s : series_)
        if (!s.label.empty())
            entries.emplace_back(s.label, &s);
    int widest = 0;
    for (const auto& [label, s] : entries)
        widest = std::max(widest, textSize(label, kTickFont).width);
    for (const Band& b : bands_)
        if (!b.label.empty())
            widest = std::max(widest, textSize(b.label, kTickFont).width);
    const int rows = static_cast<int>(entries.size()) +
                     static_cast<int>(std::count_if(bands_.begin(), bands_.end(), [](const Band& b) { return !b.label.empty(); }));
    if (rows == 0)
        return;
    cv::Rect legend(box.x + 8, box.y + 8, widest + 52, rows * 20 + 8);
    cv::rectangle(img, legend, cv::Scalar(255, 255, 255), cv::FILLED);
    cv::rectangle(img, legend, cv::Scalar(160, 160, 160), 1);
    int row = 0;
    for (const auto& [label, s] : entries) {
        const int y = legend.y + 14 + 20 * row++;
        const cv::Point a(legend.x + 6, y), b(legend.x + 36, y);
        if (s->line)
            cv::line(img, a, b, s->colour, s->thickness, cv::LINE_AA);
        if (s->markers)
            cv::circle(img, (a + b) / 2, 4, s->colour, s->thickness, cv::LINE_AA);
        if (s->crosses) {
            const cv::Point c = (a + b) / 2;
            cv::line(img, c + cv::Point(-5, -5), c + cv::Point(5, 5), s->colour, s->thickness, cv::LINE_AA);
            cv::line(img, c + cv::Point(-5, 5), c + cv::Point(5, -5), s->colour, s->thickness, cv::LINE_AA);
        }
        text(img, label, {legend.x + 44, y + 5}, kTickFont);
    }
    for (const Band& b : bands_) {
        if (b.label.empty())
            continue;
        const int y = legend.y + 14 + 20 * row++;
        cv::rectangle(img, cv::Point(legend.x + 6, y - 6), cv::Point(legend.x + 36, y + 6), b.colour, cv::FILLED);
        text(img, b.label, {legend.x + 44, y + 5}, kTickFont);
    }
}

void writePanels(const std::string& path, const std::vector<const Plot*>& panels, int panelWidth_px, int height_px)
{
    if (panels.empty())
        throw Error("plot " + path + ": no panels");
    cv::Mat canvas(height_px, panelWidth_px * static_cast<int>(panels.size()), CV_8UC3, cv::Scalar(255, 255, 255));
    for (std::size_t i = 0; i < panels.size(); ++i)
        panels[i]->render(canvas, cv::Rect(static_cast<int>(i) * panelWidth_px, 0, panelWidth_px, height_px));
    try {
        if (!cv::imwrite(path, canvas))
            throw Error("plot " + path + ": cannot write the PNG file");
    } catch (const cv::Exception& e) {
        throw Error("plot " + path + ": " + e.what());
    }
}

} // namespace parkbot::bench
