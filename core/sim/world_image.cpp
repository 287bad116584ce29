#include "parkbot/sim/world_image.hpp"

#include "parkbot/core/error.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace parkbot::sim {

namespace {

std::uint64_t hash2(std::int64_t x, std::int64_t y, std::uint64_t salt)
{
    std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4FULL ^ salt;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    return h;
}

/// Per-pixel texture in [0, 1), fixed by the pixel's position (not its index: the same
/// ground point gets the same grain at any image origin).
double grain(Point2 p, double cell_m, std::uint64_t salt)
{
    const auto ix = static_cast<std::int64_t>(std::floor(p.x / cell_m));
    const auto iy = static_cast<std::int64_t>(std::floor(p.y / cell_m));
    return double(hash2(ix, iy, salt) >> 11) * (1.0 / 9007199254740992.0);
}

double distanceToRing_m(const Ring& ring, Point2 p)
{
    double best = 1e300;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Point2 a = ring[i], b = ring[(i + 1) % ring.size()];
        const Point2 d = b - a;
        const double t = std::clamp(dot(p - a, d) / std::max(dot(d, d), 1e-12), 0.0, 1.0);
        best = std::min(best, distance_m(p, a + t * d));
    }
    return best;
}

bool nameHas(const std::string& name, std::initializer_list<const char*> words)
{
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const char* w : words)
        if (lower.find(w) != std::string::npos)
            return true;
    return false;
}

struct Bgr {
    double b, g, r;
};

/// An obstacle seen from above, by what its name says it is.
Bgr obstacleLook(const Obstacle& o, Point2 p, std::uint64_t seed)
{
    const double n = grain(p, 0.1, seed + 11);
    if (nameHas(o.name, {"bench", "table", "deck"})) // wooden slats along x
        return {40 + 15 * n, 80 + 20 * n, 125 + 25 * n - 25 * (std::fmod(std::abs(p.y), 0.15) < 0.03)};
    if (nameHas(o.name, {"bed", "flower", "shrub", "hedge"})) { // soil with blooms
        if (grain(p, 0.2, seed + 12) > 0.8)
            return {60 + 120 * n, 60 + 150 * (1 - n), 200 + 40 * n};
        return {35 + 15 * n, 55 + 20 * n, 80 + 25 * n};
    }
    if (nameHas(o.name, {"pond", "water", "fountain"}))
        return {150 + 30 * n, 110 + 20 * n, 60 + 10 * n};
    if (nameHas(o.name, {"tree", "oak", "maple", "beech", "birch", "lime", "pine", "chestnut", "trunk"}))
        return {30 + 10 * n, 50 + 15 * n, 70 + 20 * n}; // bark, seen from above
    return {150 + 30 * n, 150 + 30 * n, 155 + 30 * n}; // concrete, stone
}

} // namespace

Point2 WorldImage::pixelCentre_m(int column, int row) const
{
    return {upperLeft_m.x + (column + 0.5) * resolution_m, upperLeft_m.y - (row + 0.5) * resolution_m};
}

std::array<int, 2> WorldImage::pixelOf(Point2 p) const
{
    return {static_cast<int>(std::floor((p.x - upperLeft_m.x) / resolution_m)),
            static_cast<int>(std::floor((upperLeft_m.y - p.y) / resolution_m))};
}

WorldImage renderWorldImage(const SimWorld& world, const WorldImageOptions& o)
{
    if (!(o.resolution_m >= 0.01 && o.resolution_m <= 10.0))
        throw Error("world image: resolution must be 0.01 .. 10 m per pixel, not " + std::to_string(o.resolution_m));
    if (!(o.margin_m >= 0 && o.margin_m <= 1000) || !(o.pathWidth_m >= 0))
        throw Error("world image: margin must be 0 .. 1000 m and the path width not negative");
    const Field& field = world.field();
    const Box2 box = boundingBox(field.boundary());
    const double w_m = box.width() + 2 * o.margin_m, h_m = box.height() + 2 * o.margin_m;
    const double cols = std::ceil(w_m / o.resolution_m), rows = std::ceil(h_m / o.resolution_m);
    if (cols * rows > 200e6)
        throw Error("world image: " + std::to_string(static_cast<long long>(cols)) + " x "
                    + std::to_string(static_cast<long long>(rows))
                    + " pixels is too large (at most 200 million); choose a coarser --resolution");
    WorldImage img;
    img.resolution_m = o.resolution_m;
    img.upperLeft_m = {box.min.x - o.margin_m, box.max.y + o.margin_m};
    img.bgr.create(static_cast<int>(rows), static_cast<int>(cols), CV_8UC3);

    const std::uint64_t seed = world.parameters().seed;
    const int samples = std::clamp(o.samplesPerPixel, 1, 16);
    const auto& obstacles = field.obstacles();
    std::vector<Box2> obstacleBoxes;
    for (const Obstacle& ob : obstacles)
        obstacleBoxes.push_back(boundingBox(ob.ring));
    const Point2 sun{std::cos(world.parameters().sunAzimuthCcwFromEast_rad), std::sin(world.parameters().sunAzimuthCcwFromEast_rad)};

    for (int r = 0; r < img.bgr.rows; ++r) {
        auto* row = img.bgr.ptr<cv::Vec3b>(r);
        for (int c = 0; c < img.bgr.cols; ++c) {
            const Point2 p = img.pixelCentre_m(c, r);
            Bgr col{0, 0, 0};
            const Obstacle* inObstacle = nullptr;
            for (std::size_t i = 0; i < obstacles.size() && !inObstacle; ++i)
                if (p.x >= obstacleBoxes[i].min.x && p.x <= obstacleBoxes[i].max.x && p.y >= obstacleBoxes[i].min.y
                    && p.y <= obstacleBoxes[i].max.y && containsPoint(obstacles[i].ring, p))
                    inObstacle = &obstacles[i];
            const bool inLawn = containsPoint(field.boundary(), p);
            if (inObstacle) {
                col = obstacleLook(*inObstacle, p, seed);
            } else {
                // Grass: the world's own colour (the one the robot's camera sees), averaged
                // over sub-samples so the millimetre blades do not alias into speckle.
                for (int s = 0; s < samples; ++s) {
                    const double jx = (s % 2 + 0.5) / 2.0 - 0.5, jy = (s / 2 % 2 + 0.5) / 2.0 - 0.5;
                    std::uint8_t g[3];
                    world.grassColour({p.x + jx * o.resolution_m, p.y + jy * o.resolution_m}, g);
                    col.b += g[0];
                    col.g += g[1];
                    col.r += g[2];
                }
                col = {col.b / samples, col.g / samples, col.r / samples};
                if (!inLawn) {
                    const double d = distanceToRing_m(field.boundary(), p);
                    const double n = grain(p, 0.05, seed + 21);
                    if (d <= o.pathWidth_m) // gravel path, a darker kerb at the lawn's edge
                        col = d < 0.12 ? Bgr{95, 105, 110} : Bgr{140 + 30 * n, 165 + 30 * n, 180 + 30 * n};
                    else // unmown meadow beyond the path: darker, more yellow
                        col = {col.b * 0.8, col.g * 0.82, col.r * 1.05};
                }
            }
            double light = world.treeLight(p);
            // Canopies over everything, lit from the sun's side.
            for (const Tree& t : world.trees()) {
                const double d = distance_m(p, t.centre_m);
                if (d < t.canopyRadius_m) {
                    const double n = grain(p, 0.25, seed + 31);
                    const double side = dot(p - t.centre_m, sun) / t.canopyRadius_m; // -1 .. 1
                    const double lit = 0.75 + 0.25 * side + 0.2 * (n - 0.5);
                    col = {40 * lit, 105 * lit, 55 * lit};
                    light = 1.0;
                }
            }
            row[c] = cv::Vec3b(static_cast<std::uint8_t>(std::clamp(col.b * light, 0.0, 255.0)),
                               static_cast<std::uint8_t>(std::clamp(col.g * light, 0.0, 255.0)),
                               static_cast<std::uint8_t>(std::clamp(col.r * light, 0.0, 255.0)));
        }
    }
    return img;
}

std::array<double, 6> worldFileWgs84(const WorldImage& image, const LocalFrame& frame)
{
    // The grid is the field frame's (ENU): over a park the map from it to degrees is affine
    // to well below a millimetre, so three far-apart pixel centres fix the six terms.
    const int w = std::max(2, image.bgr.cols), h = std::max(2, image.bgr.rows);
    const GeoPoint p0 = frame.toGeo2(image.pixelCentre_m(0, 0));
    const GeoPoint p1 = frame.toGeo2(image.pixelCentre_m(w - 1, 0));
    const GeoPoint p2 = frame.toGeo2(image.pixelCentre_m(0, h - 1));
    const double a = (p1.lon_deg - p0.lon_deg) / (w - 1), d = (p1.lat_deg - p0.lat_deg) / (w - 1);
    const double b = (p2.lon_deg - p0.lon_deg) / (h - 1), e = (p2.lat_deg - p0.lat_deg) / (h - 1);
    return {a, d, b, e, p0.lon_deg, p0.lat_deg};
}

std::string worldFileText(const std::array<double, 6>& t)
{
    std::string out;
    char line[64];
    for (double v : t) {
        std::snprintf(line, sizeof line, "%.17g\n", v);
        out += line;
    }
    return out;
}

std::string worldFilePathFor(const std::string& imagePath)
{
    const auto dotPos = imagePath.find_last_of('.');
    const auto slash = imagePath.find_last_of("/\\");
    if (dotPos == std::string::npos || (slash != std::string::npos && dotPos < slash))
        return imagePath + ".wld";
    std::string ext = imagePath.substr(dotPos + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const std::string base = imagePath.substr(0, dotPos);
    if (ext == "png")
        return base + ".pgw";
    if (ext == "jpg" || ext == "jpeg")
        return base + ".jgw";
    if (ext == "tif" || ext == "tiff")
        return base + ".tfw";
    return base + ".wld";
}

WorldImage writeWorldImage(const SimWorld& world, const WorldImageOptions& options, const std::string& imagePath)
{
    WorldImage img = renderWorldImage(world, options);
    bool ok = false;
    try {
        ok = cv::imwrite(imagePath, img.bgr);
    } catch (const cv::Exception& e) {
        throw Error("world image " + imagePath + ": cannot write: " + e.what());
    }
    if (!ok)
        throw Error("world image " + imagePath + ": cannot write it (unknown suffix or folder not writable)");
    const std::string worldPath = worldFilePathFor(imagePath);
    std::ofstream out(worldPath, std::ios::trunc);
    out << worldFileText(worldFileWgs84(img, world.field().frame()));
    out.close();
    if (!out)
        throw Error("world file " + worldPath + ": cannot write it");
    return img;
}

} // namespace parkbot::sim
