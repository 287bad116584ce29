#include "parkbot/perception/evaluation.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/perception/image_file.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

namespace parkbot::perception {

namespace fs = std::filesystem;

namespace {

bool isImage(const fs::path& p)
{
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    static const std::set<std::string> kImages{".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp"};
    return kImages.count(ext) > 0;
}

std::vector<std::string> split(const std::string& s, char sep)
{
    std::vector<std::string> out;
    std::string item;
    std::istringstream in(s);
    while (std::getline(in, item, sep)) {
        while (!item.empty() && (item.back() == '\r' || item.back() == ' '))
            item.pop_back();
        while (!item.empty() && item.front() == ' ')
            item.erase(item.begin());
        out.push_back(item);
    }
    if (!s.empty() && s.back() == sep)
        out.emplace_back();
    return out;
}

/// manifest.csv: "path" (or "file") and "tags" columns; returns path relative to the manifest's folder -> tags.
std::map<std::string, std::vector<std::string>> readManifest(const fs::path& file)
{
    std::map<std::string, std::vector<std::string>> tags;
    std::ifstream in(file);
    if (!in)
        return tags;
    std::string line;
    if (!std::getline(in, line))
        return tags;
    const std::vector<std::string> header = split(line, ',');
    const auto column = [&](const char* name) {
        const auto it = std::find(header.begin(), header.end(), name);
        return it == header.end() ? -1 : static_cast<int>(it - header.begin());
    };
    const int pathColumn = column("path") >= 0 ? column("path") : column("file");
    const int tagsColumn = column("tags");
    if (pathColumn < 0)
        throw Error(file.string() + ": line 1: the header names no \"path\" (or \"file\") column");
    int lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty() || line == "\r")
            continue;
        const std::vector<std::string> cells = split(line, ',');
        if (static_cast<int>(cells.size()) <= pathColumn)
            throw Error(file.string() + ": line " + std::to_string(lineNo) + ": " + std::to_string(cells.size()) +
                        " column(s), the header has " + std::to_string(header.size()));
        auto& t = tags[fs::path(cells[pathColumn]).lexically_normal().generic_string()];
        if (tagsColumn >= 0 && tagsColumn < static_cast<int>(cells.size()))
            for (const std::string& tag : split(cells[tagsColumn], ';'))
                if (!tag.empty())
                    t.push_back(tag);
    }
    return tags;
}

} // namespace

std::vector<LabelledImage> loadLabelledFolder(const std::string& folder)
{
    const fs::path root(folder);
    std::error_code ec;
    if (!fs::is_directory(root, ec))
        throw Error(folder + ": not a folder (expected one with trash/ and no-trash/ subfolders)");
    // The manifest of this folder, or of the one above (`parkbot dataset build` writes one for
    // its train/, val/ and test/ sets together, paths relative to it).
    fs::path manifestDir = root;
    if (!fs::is_regular_file(root / "manifest.csv", ec) && fs::is_regular_file(root.parent_path() / "manifest.csv", ec))
        manifestDir = root.parent_path();
    const auto manifest = readManifest(manifestDir / "manifest.csv");
    std::vector<LabelledImage> images;
    for (const auto& [sub, trash] : {std::pair{"no-trash", false}, std::pair{"trash", true}}) {
        const fs::path dir = root / sub;
        if (!fs::is_directory(dir, ec))
            throw Error(folder + ": no " + sub + "/ subfolder (a dataset has trash/ and no-trash/)");
        std::vector<fs::path> files;
        // Linked folders are followed (a dataset assembled from links), but one that leads back
        // to a folder already listed or above it would count photos twice or under the wrong label.
        const fs::path realRoot = fs::weakly_canonical(root, ec), realDir = fs::weakly_canonical(dir, ec);
        std::set<fs::path> listed{realDir};
        for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::follow_directory_symlink, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
            if (it->is_directory(ec)) {
                std::error_code ec2;
                const fs::path real = fs::weakly_canonical(it->path(), ec2);
                const auto within = [](const fs::path& inner, const fs::path& outer) {
                    const auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
                    return o == outer.end();
                };
                if (ec2 || !listed.insert(real).second || within(realRoot, real)
                    || (within(real, realRoot) && !within(real, realDir)))
                    throw Error(it->path().string() + ": a linked folder that leads back into the dataset (a loop, a "
                                                      "second copy or the other label's folder): refused");
            } else if (it->is_regular_file(ec) && isImage(it->path())) {
                files.push_back(it->path());
            }
        }
        if (ec)
            throw Error(dir.string() + ": cannot list: " + ec.message());
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) {
            LabelledImage image;
            image.path = f.string();
            image.trash = trash;
            const fs::path relative = f.lexically_relative(dir);
            for (auto part = relative.begin(); part != relative.end() && std::next(part) != relative.end(); ++part)
                image.tags.push_back(part->string());
            if (const auto m = manifest.find(f.lexically_relative(manifestDir).generic_string()); m != manifest.end())
                image.tags.insert(image.tags.end(), m->second.begin(), m->second.end());
            std::sort(image.tags.begin(), image.tags.end());
            image.tags.erase(std::unique(image.tags.begin(), image.tags.end()), image.tags.end());
            images.push_back(std::move(image));
        }
    }
    if (images.empty())
        throw Error(folder + ": no images in trash/ or no-trash/");
    return images;
}

Interval wilsonInterval(int successes, int n, double z)
{
    if (n <= 0)
        return {0.0, 1.0};
    const double p = double(successes) / n, z2 = z * z;
    const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double BinaryMetrics::accuracy() const { return n() ? double(tp + tn) / n() : 0.0; }
double BinaryMetrics::precision() const { return tp + fp ? double(tp) / (tp + fp) : 0.0; }
double BinaryMetrics::recall() const { return positives() ? double(tp) / positives() : 0.0; }
double BinaryMetrics::specificity() const { return negatives() ? double(tn) / negatives() : 0.0; }
double BinaryMetrics::balancedAccuracy() const
{
    if (!positives())
        return specificity();
    if (!negatives())
        return recall();
    return 0.5 * (recall() + specificity());
}
double BinaryMetrics::f1() const
{
    const double p = precision(), r = recall();
    return p + r > 0 ? 2.0 * p * r / (p + r) : 0.0;
}

BinaryMetrics binaryMetrics(const std::vector<bool>& truth, const std::vector<double>& p, double threshold)
{
    if (truth.size() != p.size())
        throw Error("metrics: " + std::to_string(truth.size()) + " labels for " + std::to_string(p.size()) + " scores");
    BinaryMetrics m;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const bool called = p[i] >= threshold;
        (truth[i] ? (called ? m.tp : m.fn) : (called ? m.fp : m.tn))++;
    }
    if (m.positives() && m.negatives()) {
        // Mann-Whitney U from average ranks: the share of (positive, negative) pairs ranked right.
        std::vector<std::size_t> order(p.size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
        double positiveRanks = 0.0;
        for (std::size_t i = 0; i < order.size();) {
            std::size_t j = i;
            while (j < order.size() && p[order[j]] == p[order[i]])
                ++j;
            const double rank = 0.5 * double(i + 1 + j); // mean of ranks i+1 .. j
            for (std::size_t k = i; k < j; ++k)
                if (truth[order[k]])
                    positiveRanks += rank;
            i = j;
        }
        const double np = m.positives(), nn = m.negatives();
        m.auc = (positiveRanks - np * (np + 1.0) / 2.0) / (np * nn);
    }
    return m;
}

cv::Mat readFrame(const std::string& path)
{
    cv::Mat image = readImageFile(path);
    if (image.cols != kFrameSize_px || image.rows != kFrameSize_px)
        cv::resize(image, image, {kFrameSize_px, kFrameSize_px}, 0, 0, cv::INTER_AREA);
    return image;
}

Evaluation evaluateClassifier(Classifier& classifier, const std::vector<LabelledImage>& images, double threshold,
                              const std::function<void(int, int)>& progress)
{
    Evaluation e;
    e.threshold = threshold;
    e.p.reserve(images.size());
    std::vector<bool> truth;
    double classify_s = 0.0;
    for (std::size_t i = 0; i < images.size(); ++i) {
        const cv::Mat frame = readFrame(images[i].path);
        const auto t0 = std::chrono::steady_clock::now();
        e.p.push_back(classifier.trashProbability(frame));
        classify_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        truth.push_back(images[i].trash);
        if (progress)
            progress(static_cast<int>(i + 1), static_cast<int>(images.size()));
    }
    e.all = binaryMetrics(truth, e.p, threshold);
    e.msPerImage = images.empty() ? 0.0 : 1000.0 * classify_s / double(images.size());
    std::map<std::string, std::pair<std::vector<bool>, std::vector<double>>> tagged;
    for (std::size_t i = 0; i < images.size(); ++i)
        for (const std::string& tag : images[i].tags) {
            tagged[tag].first.push_back(truth[i]);
            tagged[tag].second.push_back(e.p[i]);
        }
    for (const auto& [tag, set] : tagged)
        e.byTag[tag] = binaryMetrics(set.first, set.second, threshold);
    return e;
}

} // namespace parkbot::perception
