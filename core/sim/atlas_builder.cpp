#include "parkbot/sim/atlas_builder.hpp"

#include "parkbot/core/error.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace parkbot::sim {

namespace fs = std::filesystem;

namespace {

struct Candidate {
    std::string source;
    cv::Mat pixels;     ///< CV_8UC3, tileSize x tileSize, already brightness-normalised
    double dryness = 0, luma = 0;
    bool shadowEdge = false;
    int order = 0;      ///< position in the photo scan (deterministic tie-break)
    cv::Point at;       ///< where it was cut from its photo
};

double meanLuma(const cv::Mat& bgr)
{
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    return cv::mean(grey)[0];
}

/// Dryness from the tile's mean hue: green grass ~ 40-60 (OpenCV's 0..180 hue), straw ~ 20-28, brown < 20.
double drynessOf(const cv::Mat& hsv)
{
    const cv::Scalar m = cv::mean(hsv);
    return std::clamp((48.0 - m[0]) / 28.0, 0.0, 1.0);
}

/// Grass: mostly hues from brown to green with some colour, in every border strip and quadrant too
/// (no horizon, soil or object creeping in at a side), textured (blades) and sharp, not a flat wall.
bool looksLikeGrass(const cv::Mat& bgr, const cv::Mat& hsv)
{
    cv::Mat ok;
    cv::Mat orange; // bare soil, bricks, wood: vivid orange-brown
    cv::inRange(hsv, cv::Scalar(13, 30, 25), cv::Scalar(95, 255, 255), ok);
    cv::inRange(hsv, cv::Scalar(0, 110, 25), cv::Scalar(21, 255, 255), orange);
    ok &= ~orange;
    const int n = ok.cols, s = n / 8;
    const cv::Rect parts[] = {{0, 0, n, n},         {0, 0, n, s},         {0, n - s, n, s},     {0, 0, s, n},
                              {n - s, 0, s, n},     {0, 0, n / 2, n / 2}, {n / 2, 0, n / 2, n / 2},
                              {0, n / 2, n / 2, n / 2}, {n / 2, n / 2, n / 2, n / 2}};
    for (std::size_t i = 0; i < std::size(parts); ++i)
        if (cv::countNonZero(ok(parts[i])) < (i >= 1 && i <= 4 ? 0.95 : 0.88) * parts[i].area())
            return false;
    cv::Mat grey, lap;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::Scalar mean, sd;
    cv::meanStdDev(grey, mean, sd);
    cv::Laplacian(grey, lap, CV_32F);
    cv::Scalar lm, lsd;
    cv::meanStdDev(lap, lm, lsd);
    return sd[0] > 9.0 && mean[0] > 35.0 && lsd[0] > 13.0;
}

/// A hard shadow edge crosses the square: its smoothed luma splits into a clearly darker and a
/// lighter part, each covering a good share of it.
bool hasShadowEdge(const cv::Mat& bgr)
{
    cv::Mat grey, smooth;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::GaussianBlur(grey, smooth, {0, 0}, 6.0);
    std::vector<std::uint8_t> v(smooth.begin<std::uint8_t>(), smooth.end<std::uint8_t>());
    std::sort(v.begin(), v.end());
    const double p15 = v[v.size() * 15 / 100], p85 = v[v.size() * 85 / 100];
    return p85 > 1.45 * std::max(p15, 1.0) && p85 - p15 > 28;
}

} // namespace

std::vector<cv::Rect> readYoloBoxes(const std::string& labelPath, cv::Size size)
{
    std::vector<cv::Rect> boxes;
    std::ifstream in(labelPath);
    if (!in)
        return boxes; // no label file: no object in the photo
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.find_first_not_of(" \t\r") == std::string::npos)
            continue;
        std::istringstream fields(line);
        int cls = 0;
        double cx = 0, cy = 0, w = 0, h = 0;
        if (!(fields >> cls >> cx >> cy >> w >> h) || cx < 0 || cx > 1 || cy < 0 || cy > 1 || w <= 0 || w > 1 || h <= 0 || h > 1)
            throw Error(labelPath + ":" + std::to_string(lineNo) + ": not a YOLO box 'class cx cy w h' with values in 0..1");
        const int x0 = static_cast<int>(std::floor((cx - 0.5 * w) * size.width));
        const int y0 = static_cast<int>(std::floor((cy - 0.5 * h) * size.height));
        const int x1 = static_cast<int>(std::ceil((cx + 0.5 * w) * size.width));
        const int y1 = static_cast<int>(std::ceil((cy + 0.5 * h) * size.height));
        boxes.emplace_back(cv::Point(x0, y0), cv::Point(x1, y1));
    }
    return boxes;
}

AtlasBuildReport buildGrassAtlas(const std::string& sourceDirectory, const std::string& outDirectory,
                                 const AtlasBuildOptions& o)
{
    const fs::path images = fs::path(sourceDirectory) / "images", labels = fs::path(sourceDirectory) / "labels";
    if (!fs::is_directory(images))
        throw Error("textures: " + images.string() + " is not a folder (expected SRC/images/*.jpg and SRC/labels/*.txt)");
    if (o.tileSize_px < 32 || o.maxTiles < 1 || o.columns < 1 || o.maxPerPhoto < 1)
        throw Error("textures: tile size must be >= 32 px and the tile counts positive");
    std::vector<fs::path> photos;
    for (const auto& e : fs::directory_iterator(images)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (e.is_regular_file() && (ext == ".jpg" || ext == ".jpeg" || ext == ".png"))
            photos.push_back(e.path());
    }
    std::sort(photos.begin(), photos.end());
    AtlasBuildReport report;
    report.photos = static_cast<int>(photos.size());
    const int n = o.tileSize_px, stride = n / 2;
    std::map<std::string, std::vector<Candidate>> byPhoto;
    for (const fs::path& photo : photos) {
        const cv::Mat img = cv::imread(photo.string(), cv::IMREAD_COLOR);
        if (img.empty())
            throw Error("textures: cannot read the photo " + photo.string());
        const std::vector<cv::Rect> boxes = readYoloBoxes((labels / photo.stem()).string() + ".txt", img.size());
        // Forbidden: every box grown by the margin, and near-black borders (rotated photos).
        cv::Mat forbidden(img.size(), CV_8UC1, cv::Scalar(0));
        for (const cv::Rect& b : boxes)
            cv::rectangle(forbidden, {b.x - o.boxMargin_px, b.y - o.boxMargin_px, b.width + 2 * o.boxMargin_px,
                                      b.height + 2 * o.boxMargin_px},
                          cv::Scalar(255), cv::FILLED);
        cv::Mat grey, black;
        cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
        cv::threshold(grey, black, 12, 255, cv::THRESH_BINARY_INV);
        cv::dilate(black, black, cv::getStructuringElement(cv::MORPH_RECT, {9, 9}));
        forbidden |= black;
        cv::Mat integral;
        cv::integral(forbidden, integral, CV_32S);
        const double photoLuma = cv::mean(grey)[0];
        int order = 0;
        for (int y = 0; y + n <= img.rows; y += stride)
            for (int x = 0; x + n <= img.cols; x += stride) {
                const int blocked = integral.at<int>(y + n, x + n) - integral.at<int>(y, x + n) -
                                    integral.at<int>(y + n, x) + integral.at<int>(y, x);
                if (blocked != 0)
                    continue;
                cv::Mat tile = img(cv::Rect(x, y, n, n)).clone(), hsv;
                cv::cvtColor(tile, hsv, cv::COLOR_BGR2HSV);
                if (!looksLikeGrass(tile, hsv))
                    continue;
                Candidate c;
                c.source = photo.filename().string();
                c.dryness = drynessOf(hsv);
                c.shadowEdge = hasShadowEdge(tile);
                // Photos differ in exposure: bring each tile towards one brightness, but only so far,
                // so a tile in shade stays darker than one in sun (relative to its photo).
                const double luma = meanLuma(tile);
                const double target = 118.0 * std::clamp(luma / std::max(photoLuma, 1.0), 0.6, 1.2);
                tile.convertTo(tile, -1, std::clamp(target / std::max(luma, 1.0), 0.75, 1.5), 0.0);
                c.luma = meanLuma(tile);
                c.pixels = tile;
                c.order = order++;
                c.at = {x, y};
                byPhoto[c.source].push_back(std::move(c));
                ++report.candidates;
            }
    }
    // Spread the choice over dryness: bins from lush to dry, filled round-robin, at most
    // maxPerPhoto squares per photo (non-overlapping: every other candidate of the scan).
    constexpr int kBins = 8;
    std::vector<std::vector<Candidate>> bins(kBins);
    int shadowKept = 0;
    for (auto& [name, list] : byPhoto) {
        int kept = 0;
        int lastOrder = -10;
        for (Candidate& c : list) {
            if (kept >= o.maxPerPhoto)
                break;
            if (c.order - lastOrder < 2)
                continue;
            if (c.shadowEdge && shadowKept >= o.maxShadowTiles)
                continue;
            shadowKept += c.shadowEdge;
            lastOrder = c.order;
            ++kept;
            bins[static_cast<std::size_t>(std::min(kBins - 1, static_cast<int>(c.dryness * kBins)))].push_back(std::move(c));
        }
    }
    // Within a bin, a fixed shuffle (a hash of photo and place), so the photos of one series do
    // not fill it; then the bins are taken in turn.
    const auto key = [](const Candidate& c) {
        std::uint64_t h = 1469598103934665603ULL;
        for (char ch : c.source + "#" + std::to_string(c.order))
            h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ULL;
        return h;
    };
    for (auto& bin : bins)
        std::sort(bin.begin(), bin.end(), [&](const Candidate& a, const Candidate& b) { return key(a) < key(b); });
    std::vector<Candidate> chosen;
    for (std::size_t round = 0; static_cast<int>(chosen.size()) < o.maxTiles; ++round) {
        bool any = false;
        for (auto& bin : bins)
            if (round < bin.size() && static_cast<int>(chosen.size()) < o.maxTiles) {
                chosen.push_back(std::move(bin[round]));
                any = true;
            }
        if (!any)
            break;
    }
    if (chosen.size() < 8)
        throw Error("textures: found only " + std::to_string(chosen.size()) + " object-free grass squares of " +
                    std::to_string(n) + " px in " + images.string() + " (need 8)");
    const int cols = std::min(o.columns, static_cast<int>(chosen.size()));
    const int rows = (static_cast<int>(chosen.size()) + cols - 1) / cols;
    cv::Mat atlas(rows * n, cols * n, CV_8UC3, cv::Scalar(0, 0, 0));
    nlohmann::json index;
    index["format"] = "parkbot-grass-atlas/1";
    index["image"] = "grass-atlas.jpg";
    index["tile_px"] = n;
    index["texel_m"] = o.texel_m;
    index["made_by"] = "parkbot sim textures " + fs::path(sourceDirectory).filename().string() + " OUT";
    index["tiles"] = nlohmann::json::array();
    std::set<std::string> used;
    for (std::size_t i = 0; i < chosen.size(); ++i) {
        const Candidate& c = chosen[i];
        const int x = static_cast<int>(i) % cols * n, y = static_cast<int>(i) / cols * n;
        c.pixels.copyTo(atlas(cv::Rect(x, y, n, n)));
        index["tiles"].push_back({{"x", x}, {"y", y}, {"source", c.source}, {"dryness", std::round(c.dryness * 1000) / 1000},
                                  {"luma", std::round(c.luma * 10) / 10}, {"shadow_edge", c.shadowEdge},
                                  {"photo_x", c.at.x}, {"photo_y", c.at.y}});
        used.insert(c.source);
        report.dryTiles += c.dryness > 0.5;
        report.shadowTiles += c.shadowEdge;
    }
    fs::create_directories(outDirectory);
    report.imagePath = (fs::path(outDirectory) / "grass-atlas.jpg").string();
    report.indexPath = (fs::path(outDirectory) / "grass-atlas.json").string();
    if (!cv::imwrite(report.imagePath, atlas, {cv::IMWRITE_JPEG_QUALITY, o.jpegQuality}))
        throw Error("textures: cannot write " + report.imagePath);
    std::ofstream out(report.indexPath, std::ios::trunc);
    out << index.dump(1) << "\n";
    out.close();
    if (!out)
        throw Error("textures: cannot write " + report.indexPath);
    report.tiles = static_cast<int>(chosen.size());
    report.photosUsed = static_cast<int>(used.size());
    report.imageBytes = static_cast<long long>(fs::file_size(report.imagePath));
    return report;
}

} // namespace parkbot::sim
