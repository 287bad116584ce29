#pragma once
// The simulated park seen from above, as an orthophoto the station can use as its map
// background: the lawn with its grass patches, a gravel path around it, the obstacles
// (benches, beds, signs), tree canopies and their shadows, at a chosen ground resolution. The
// litter and distractors are never drawn (the operator's map must not give them away). Its
// georeference is a world file in WGS84 degrees (EPSG:4326) from the field's own frame, so
// it lines up with the simulated robot's positions for the same field and seed.

#include "parkbot/sim/sim_world.hpp"

#include <opencv2/core/mat.hpp>

#include <array>
#include <string>

namespace parkbot::sim {

struct WorldImageOptions {
    double resolution_m = 0.1; ///< ground size of one pixel, 0.01 .. 10 m
    double margin_m = 6.0;     ///< drawn around the field's bounding box
    double pathWidth_m = 2.0;  ///< the gravel path along the outside of the boundary
    int samplesPerPixel = 4;   ///< grass samples averaged per pixel (1..16): smooths the blades
};

struct WorldImage {
    cv::Mat bgr;               ///< CV_8UC3, north up, east right
    double resolution_m = 0.1;
    Point2 upperLeft_m;        ///< local ENU of the image's upper-left corner (pixel edge)

    /// Local ENU (field frame) of the centre of pixel (column, row).
    Point2 pixelCentre_m(int column, int row) const;
    /// Pixel (column, row) whose area holds a local ENU point (may be outside the image).
    std::array<int, 2> pixelOf(Point2 p_m) const;
};

/// Renders the world (throws parkbot::Error for a resolution out of range or an image
/// above 200 million pixels).
WorldImage renderWorldImage(const SimWorld& world, const WorldImageOptions& options = {});

/// World file terms A D B E C F (pixel centres -> longitude, latitude degrees) of an image
/// of the world, in the field's frame.
std::array<double, 6> worldFileWgs84(const WorldImage& image, const LocalFrame& frame);
/// The world file's text (six lines).
std::string worldFileText(const std::array<double, 6>& terms);
/// The world file beside an image: a.png -> a.pgw, a.jpg -> a.jgw, a.tif -> a.tfw, else a.wld.
std::string worldFilePathFor(const std::string& imagePath);

/// Renders and writes imagePath (PNG/JPEG/TIFF by suffix, OpenCV) and its world file;
/// returns the rendered image. Throws parkbot::Error naming the file on failure.
WorldImage writeWorldImage(const SimWorld& world, const WorldImageOptions& options, const std::string& imagePath);

} // namespace parkbot::sim
