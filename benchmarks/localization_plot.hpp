#pragma once
// Small x/y line plots drawn with OpenCV for the localisation benchmark's figures: axes with
// ticks in the data's units, grid, legend, optional equal aspect (paths in metres) and shaded
// x bands (a GNSS outage). Several plots can share one canvas (panels side by side).

#include "parkbot/geo/point.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace parkbot::bench {

struct Series {
    std::string label;
    cv::Scalar colour;               ///< BGR
    std::vector<Point2> points;
    int thickness = 2;
    bool line = true;                ///< joined by a line
    bool markers = false;            ///< a small circle at every point
    bool crosses = false;            ///< a cross at every point (rejected fixes)
};

/// A series drawn as a line.
inline Series lineSeries(std::string label, cv::Scalar colour, std::vector<Point2> points, int thickness = 2)
{
    Series s;
    s.label = std::move(label);
    s.colour = colour;
    s.points = std::move(points);
    s.thickness = thickness;
    return s;
}

/// A series drawn as unjoined circles, or crosses.
inline Series markerSeries(std::string label, cv::Scalar colour, std::vector<Point2> points, bool crosses = false)
{
    Series s = lineSeries(std::move(label), colour, std::move(points), 2);
    s.line = false;
    s.markers = !crosses;
    s.crosses = crosses;
    return s;
}

struct Band {
    double from, to;
    cv::Scalar colour;
    std::string label;
};

struct Limits {
    double x0, x1, y0, y1;
};

class Plot {
public:
    Plot(std::string title, std::string xLabel, std::string yLabel, bool equalAspect);
    void add(Series s) { series_.push_back(std::move(s)); }
    void band(Band b) { bands_.push_back(std::move(b)); }
    /// Fixed data limits instead of the series' bounding box.
    void limits(Limits l) { limits_ = l; }
    /// Draws into `area` of `canvas` (CV_8UC3).
    void render(cv::Mat& canvas, cv::Rect area) const;

private:
    Limits dataLimits() const;

    std::string title_, xLabel_, yLabel_;
    bool equalAspect_;
    std::vector<Series> series_;
    std::vector<Band> bands_;
    std::optional<Limits> limits_;
};

/// Renders panels side by side (each panelWidth x height) and writes a PNG; throws
/// parkbot::Error naming the file when it cannot be written.
void writePanels(const std::string& path, const std::vector<const Plot*>& panels, int panelWidth_px, int height_px);

} // namespace parkbot::bench
