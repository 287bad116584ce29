#include "parkbot/sim/litter_cutouts.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/sim/atlas_builder.hpp"
#include "parkbot/sim/grass_atlas.hpp"
#include "parkbot/sim/random_source.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>

namespace parkbot::sim {

namespace fs = std::filesystem;

namespace {

constexpr const char* kIndexName = "litter-cutouts.json";
constexpr const char* kFormat = "parkbot-litter-cutouts/1";
constexpr double kPi = 3.14159265358979323846;

/// The object inside its box: GrabCut seeded by the box (the margin around it is background),
/// the largest foreground component, its edge softened over a pixel. Empty when it fails.
cv::Mat cutOut(const cv::Mat& photo, const cv::Rect& box, int margin)
{
    const cv::Rect crop = cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
                          cv::Rect(0, 0, photo.cols, photo.rows);
    const cv::Mat img = photo(crop).clone();
    cv::Mat mask(img.size(), CV_8UC1, cv::Scalar(cv::GC_BGD)), bgd, fgd;
    const cv::Rect inner = (box - crop.tl()) & cv::Rect(0, 0, img.cols, img.rows);
    if (inner.width < 4 || inner.height < 4)
        return {};
    cv::setRNGSeed(12345); // GrabCut's k-means draws from OpenCV's global RNG: the same cut every time
    try {
        cv::grabCut(img, mask, inner, bgd, fgd, 4, cv::GC_INIT_WITH_RECT);
    } catch (const cv::Exception&) {
        return {};
    }
    cv::Mat fg = (mask == cv::GC_FGD) | (mask == cv::GC_PR_FGD);
    cv::morphologyEx(fg, fg, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(fg, labels, stats, centroids, 8);
    int best = 0, bestArea = 0;
    for (int i = 1; i < n; ++i)
        if (stats.at<int>(i, cv::CC_STAT_AREA) > bestArea)
            best = i, bestArea = stats.at<int>(i, cv::CC_STAT_AREA);
    // Implausible cuts (almost nothing, or the whole box: GrabCut found no object) are dropped.
    if (best == 0 || bestArea < 0.12 * inner.area() || bestArea > 0.92 * inner.area())
        return {};
    cv::Mat alpha = labels == best;
    cv::GaussianBlur(alpha, alpha, {0, 0}, 0.8);
    const cv::Rect tight = cv::boundingRect(labels == best);
    const cv::Rect keep = cv::Rect(tight.x - 2, tight.y - 2, tight.width + 4, tight.height + 4) & cv::Rect(0, 0, img.cols, img.rows);
    std::vector<cv::Mat> ch;
    cv::split(img(keep), ch);
    ch.push_back(alpha(keep));
    cv::Mat bgra;
    cv::merge(ch, bgra);
    return bgra;
}

} // namespace

LitterCutouts LitterCutouts::load(const std::string& directory)
{
    const fs::path indexPath = fs::path(directory) / kIndexName;
    std::ifstream in(indexPath);
    if (!in)
        throw Error("litter cut-outs: cannot read " + indexPath.string() + " (make it with `parkbot sim textures SRC OUT`)");
    LitterCutouts c;
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        if (j.value("format", std::string()) != kFormat)
            throw Error("litter cut-outs: " + indexPath.string() + ": format is not " + kFormat);
        const fs::path sheetPath = fs::path(directory) / j.at("image").get<std::string>();
        c.sheet_ = cv::imread(sheetPath.string(), cv::IMREAD_UNCHANGED);
        if (c.sheet_.empty() || c.sheet_.type() != CV_8UC4)
            throw Error("litter cut-outs: cannot read " + sheetPath.string() + " as a BGRA PNG");
        int k = 0;
        for (const auto& t : j.at("cutouts")) {
            LitterCutout cut;
            cut.area_px = {t.at("x").get<int>(), t.at("y").get<int>(), t.at("w").get<int>(), t.at("h").get<int>()};
            cut.source = t.value("source", std::string());
            cut.pixel_m = t.at("pixel_m").get<double>();
            if ((cut.area_px & cv::Rect(0, 0, c.sheet_.cols, c.sheet_.rows)) != cut.area_px || cut.area_px.empty() ||
                !(cut.pixel_m > 0.0))
                throw Error("litter cut-outs: " + indexPath.string() + ": cut-out " + std::to_string(k) +
                            " lies outside the sheet or has no size");
            c.cutouts_.push_back(cut);
            ++k;
        }
    } catch (const nlohmann::json::exception& e) {
        throw Error("litter cut-outs: " + indexPath.string() + ": " + e.what());
    }
    if (c.cutouts_.empty())
        throw Error("litter cut-outs: " + indexPath.string() + " lists none");
    return c;
}

const LitterCutouts& LitterCutouts::standard()
{
    static std::once_flag once;
    static std::unique_ptr<LitterCutouts> cutouts;
    std::call_once(once, [] { cutouts = std::make_unique<LitterCutouts>(load(defaultSimAssetsDirectory())); });
    return *cutouts;
}

CutoutBuildReport buildLitterCutouts(const std::string& sourceDirectory, const std::string& outDirectory,
                                     const CutoutBuildOptions& o)
{
    const fs::path images = fs::path(sourceDirectory) / "images", labels = fs::path(sourceDirectory) / "labels";
    if (!fs::is_directory(images))
        throw Error("cut-outs: " + images.string() + " is not a folder (expected SRC/images and SRC/labels)");
    std::vector<fs::path> photos;
    for (const auto& e : fs::directory_iterator(images))
        if (e.is_regular_file())
            photos.push_back(e.path());
    std::sort(photos.begin(), photos.end());
    CutoutBuildReport report;
    struct Cut {
        cv::Mat bgra;
        std::string source;
        double pixel_m;
    };
    std::vector<Cut> cuts;
    for (const fs::path& photo : photos) {
        const cv::Mat img = cv::imread(photo.string(), cv::IMREAD_COLOR);
        if (img.empty())
            continue; // not an image (atlas_builder reports unreadable photos)
        for (const cv::Rect& box : readYoloBoxes((labels / photo.stem()).string() + ".txt", img.size())) {
            ++report.boxes;
            const cv::Rect inside = box & cv::Rect(0, 0, img.cols, img.rows);
            // Boxes cut by the photo's edge show part of the object: skipped.
            if (inside != box || std::min(box.width, box.height) < o.minSide_px || static_cast<int>(cuts.size()) >= o.maxCutouts)
                continue;
            cv::Mat bgra = cutOut(img, box, 8);
            if (bgra.empty())
                continue;
            double px = o.texel_m;
            const int side = std::max(bgra.cols, bgra.rows);
            if (side > o.maxSide_px) {
                const double k = double(o.maxSide_px) / side;
                cv::resize(bgra, bgra, {}, k, k, cv::INTER_AREA);
                px /= k;
            }
            cuts.push_back({bgra, photo.filename().string(), px});
        }
    }
    if (cuts.empty())
        throw Error("cut-outs: no object could be cut out of the photos in " + images.string());
    // Shelf packing into a sheet 1024 px wide, in the order found.
    const int width = 1024;
    int x = 0, y = 0, shelf = 0;
    std::vector<cv::Rect> at;
    for (const Cut& c : cuts) {
        if (x + c.bgra.cols > width)
            x = 0, y += shelf, shelf = 0;
        at.emplace_back(x, y, c.bgra.cols, c.bgra.rows);
        x += c.bgra.cols;
        shelf = std::max(shelf, c.bgra.rows);
    }
    cv::Mat sheet(y + shelf, width, CV_8UC4, cv::Scalar::all(0));
    nlohmann::json index;
    index["format"] = kFormat;
    index["image"] = "litter-cutouts.png";
    index["made_by"] = "parkbot sim textures " + fs::path(sourceDirectory).filename().string() + " OUT";
    index["cutouts"] = nlohmann::json::array();
    for (std::size_t i = 0; i < cuts.size(); ++i) {
        cuts[i].bgra.copyTo(sheet(at[i]));
        index["cutouts"].push_back({{"x", at[i].x}, {"y", at[i].y}, {"w", at[i].width}, {"h", at[i].height},
                                    {"source", cuts[i].source}, {"pixel_m", std::round(cuts[i].pixel_m * 1e6) / 1e6}});
    }
    fs::create_directories(outDirectory);
    report.sheetPath = (fs::path(outDirectory) / "litter-cutouts.png").string();
    report.indexPath = (fs::path(outDirectory) / kIndexName).string();
    if (!cv::imwrite(report.sheetPath, sheet, {cv::IMWRITE_PNG_COMPRESSION, 9}))
        throw Error("cut-outs: cannot write " + report.sheetPath);
    std::ofstream out(report.indexPath, std::ios::trunc);
    out << index.dump(1) << "\n";
    out.close();
    if (!out)
        throw Error("cut-outs: cannot write " + report.indexPath);
    report.cutouts = static_cast<int>(cuts.size());
    report.sheetBytes = static_cast<long long>(fs::file_size(report.sheetPath));
    return report;
}

SyntheticItem compositeCutout(const cv::Mat& grassBgr, const LitterCutouts& cutouts, std::uint64_t seed,
                              const SyntheticItemOptions& o, const std::function<bool(const LitterCutout&)>& allowed)
{
    if (grassBgr.empty() || grassBgr.type() != CV_8UC3)
        throw Error("compositor: the grass image must be a non-empty 8-bit BGR image");
    std::vector<int> pool;
    for (int k = 0; k < cutouts.count(); ++k)
        if (!allowed || allowed(cutouts.cutout(k)))
            pool.push_back(k);
    if (pool.empty())
        throw Error("compositor: no cut-out is allowed");
    RandomSource random(seed, 301);
    const int n = static_cast<int>(pool.size());
    const int i = pool[static_cast<std::size_t>(std::min(n - 1, static_cast<int>(random.uniform(0, n))))];
    const LitterCutout& cut = cutouts.cutout(i);
    SyntheticItem out;
    const double scale = random.uniform(0.9, 1.1);
    out.appearance.length_m = cut.area_px.width * cut.pixel_m * scale;
    out.appearance.width_m = cut.area_px.height * cut.pixel_m * scale;
    out.appearance.lookSeed = static_cast<std::uint64_t>(i);
    out.placement.pixel_m = o.patchSize_m / grassBgr.cols;
    out.placement.centre_px = {(0.5 + random.uniform(-o.maxCentreOffset, o.maxCentreOffset)) * grassBgr.cols - 0.5,
                               (0.5 + random.uniform(-o.maxCentreOffset, o.maxCentreOffset)) * grassBgr.rows - 0.5};
    out.placement.yaw_rad = random.uniform(-kPi, kPi);
    const double sun = random.uniform(-kPi, kPi);
    out.placement.shadowDirection = {std::cos(sun), std::sin(sun)};
    out.placement.shadowStrength = 0.3; // the photo's own object already carries its shading
    out.bgr = grassBgr.clone();
    out.mask = compositeSprite(out.bgr, cutouts.sprite(i).clone(), cut.pixel_m * scale, out.placement);
    return out;
}

} // namespace parkbot::sim
