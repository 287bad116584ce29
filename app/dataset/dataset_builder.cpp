#include "dataset_builder.hpp"

#include "synthetic_litter.hpp"
#include "yolo_labels.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/perception/image_file.hpp"
#include "parkbot/sim/patch_compositor.hpp"
#include "parkbot/sim/sim_world.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace parkbot::dataset {
namespace {

/// The ground side of the robot's camera view (DESIGN.md §1: 0.3 m seen as 300 x 300 px).
constexpr double kCameraView_m = 0.3;
/// The simulator's trash kinds in turn, bottle caps twice: the smallest item, the hardest to learn.
constexpr sim::ItemKind kSimTrashTurns[] = {sim::ItemKind::Bottle,   sim::ItemKind::BottleCap, sim::ItemKind::Can,
                                            sim::ItemKind::Wrapper,  sim::ItemKind::Cup,       sim::ItemKind::BottleCap,
                                            sim::ItemKind::PaperBag, sim::ItemKind::Napkin};

struct Photo {
    std::string name, stem;
    cv::Mat bgr;
    std::vector<cv::Rect2d> boxes;
    Subset set = Subset::Train;
    std::string group;
};

struct ManifestRow {
    std::string file, label, set, photo;
    cv::Rect rect;
    std::string item, tags;
};

bool isImage(const fs::path& p)
{
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".jpg" || ext == ".jpeg" || ext == ".png";
}

std::vector<Photo> loadPhotos(const fs::path& src, int maxPhotos)
{
    std::error_code ec;
    if (!fs::is_directory(src, ec))
        throw Error(src.string() + ": no such folder (SRC must hold images/ and labels/)");
    const fs::path images = src / "images", labels = src / "labels";
    if (!fs::is_directory(images, ec))
        throw Error(images.string() + ": no such folder (SRC must hold images/ and labels/)");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(images))
        if (e.is_regular_file() && isImage(e.path()))
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty())
        throw Error(images.string() + ": no .jpg or .png photos");
    if (maxPhotos > 0 && static_cast<int>(files.size()) > maxPhotos)
        files.resize(static_cast<std::size_t>(maxPhotos));

    std::vector<Photo> photos;
    for (const fs::path& f : files) {
        Photo p;
        p.name = f.filename().string();
        p.stem = f.stem().string();
        p.bgr = perception::readImageFile(f.string());
        const fs::path label = labels / (p.stem + ".txt");
        if (fs::exists(label, ec))
            for (const LabelledBox& b : readYoloLabels(label.string(), p.bgr.cols, p.bgr.rows))
                p.boxes.push_back(b.box_px);
        if (std::min(p.bgr.cols, p.bgr.rows) < 64)
            throw Error(f.string() + ": photo smaller than 64 px");
        photos.push_back(std::move(p));
    }
    return photos;
}

std::string joinTags(std::initializer_list<std::pair<bool, const char*>> tags)
{
    std::string s;
    for (const auto& [on, name] : tags)
        if (on)
            s += (s.empty() ? "" : ";") + std::string(name);
    return s;
}

class Writer {
public:
    Writer(fs::path out, const BuildOptions& options) : out_(std::move(out)), options_(options) {}

    void write(const cv::Mat& cropPhotoPx, const ManifestRow& rowIn, BuildSummary& summary)
    {
        cv::Mat resized;
        cv::resize(cropPhotoPx, resized, cv::Size(options_.size_px, options_.size_px), 0, 0,
                   cropPhotoPx.cols > options_.size_px ? cv::INTER_AREA : cv::INTER_LINEAR);
        const fs::path path = out_ / rowIn.file;
        if (!cv::imwrite(path.string(), resized, {cv::IMWRITE_JPEG_QUALITY, options_.jpegQuality}))
            throw Error(path.string() + ": cannot write the crop");
        rows_.push_back(rowIn);
        ++summary.crops[rowIn.set + "/" + rowIn.label];
    }

    void writeManifest() const
    {
        std::ofstream m(out_ / "manifest.csv", std::ios::binary);
        m << "file,label,set,photo,x_px,y_px,side_px,item,tags\n";
        for (const ManifestRow& r : rows_)
            m << r.file << ',' << r.label << ',' << r.set << ',' << r.photo << ',' << r.rect.x << ',' << r.rect.y << ','
              << r.rect.width << ',' << r.item << ',' << r.tags << '\n';
        if (!m)
            throw Error((out_ / "manifest.csv").string() + ": cannot write");
    }

private:
    fs::path out_;
    const BuildOptions& options_;
    std::vector<ManifestRow> rows_;
};

struct CutOutRef {
    std::size_t photo;
    LitterItem item;
};

void writeSplit(const fs::path& out, const std::vector<Photo>& photos)
{
    std::ofstream s(out / "split.csv", std::ios::binary);
    s << "photo,set,group\n";
    for (const Photo& p : photos)
        s << p.name << ',' << subsetName(p.set) << ',' << p.group << '\n';
    if (!s)
        throw Error((out / "split.csv").string() + ": cannot write");
}

void writeBuildJson(const fs::path& out, const fs::path& src, const BuildOptions& o, const BuildSummary& summary)
{
    std::ofstream j(out / "build.json", std::ios::binary);
    j << "{\n  \"source\": \"" << src.filename().string() << "\",\n  \"seed\": " << o.seed << ",\n  \"size_px\": " << o.size_px
      << ",\n  \"crop_side_px\": [" << o.sampler.minSide_px << ", " << o.sampler.maxSide_px << "],\n  \"photos\": "
      << summary.photos << ",\n  \"photos_per_set\": {";
    bool first = true;
    for (const auto& [k, v] : summary.photosPerSet) {
        j << (first ? "" : ", ") << '"' << k << "\": " << v;
        first = false;
    }
    j << "},\n  \"crops\": {";
    first = true;
    for (const auto& [k, v] : summary.crops) {
        j << (first ? "" : ", ") << '"' << k << "\": " << v;
        first = false;
    }
    j << "},\n  \"shadow_negatives\": " << summary.shadowNegatives << ",\n  \"small_positives\": " << summary.smallPositives
      << ",\n  \"synthetic_positives\": " << summary.syntheticPositives
      << ",\n  \"synthetic_negatives\": " << summary.syntheticNegatives << "\n}\n";
}

} // namespace

void prepareDatasetFolder(const fs::path& out, bool replace)
{
    std::error_code ec;
    if (fs::exists(out, ec)) {
        if (!fs::is_directory(out, ec))
            throw Error(out.string() + ": exists and is not a folder");
        if (!fs::is_empty(out, ec)) {
            if (!replace)
                throw Error(out.string() + ": folder is not empty (--replace replaces a dataset built before)");
            if (!fs::exists(out / "manifest.csv", ec))
                throw Error(out.string() + ": not empty and holds no manifest.csv: not replacing a folder "
                                           "that is not a dataset");
            fs::remove_all(out, ec);
            if (ec)
                throw Error(out.string() + ": cannot remove the old dataset: " + ec.message());
        }
    }
    for (const char* set : {"train", "val", "test"})
        for (const char* label : {"trash", "no-trash"}) {
            fs::create_directories(out / set / label, ec);
            if (ec)
                throw Error((out / set / label).string() + ": cannot create: " + ec.message());
        }
}

BuildSummary buildDataset(const std::string& srcText, const std::string& outText, const BuildOptions& options,
                          const ProgressFn& progress)
{
    if (options.size_px < 16 || options.size_px > 1024)
        throw Error("--size " + std::to_string(options.size_px) + ": must be 16..1024 px");
    const fs::path src(srcText), out(outText);
    std::vector<Photo> photos = loadPhotos(src, options.maxPhotos);
    if (progress)
        progress("dataset: " + std::to_string(photos.size()) + " photos read from " + src.string());

    // Split by photo, near-duplicates together.
    std::vector<PhotoForSplit> forSplit;
    for (const Photo& p : photos)
        forSplit.push_back({p.name, !p.boxes.empty(), photoThumbnail(p.bgr)});
    const std::vector<Subset> sets = splitPhotos(forSplit, options.seed, options.fractions);
    for (std::size_t i = 0; i < photos.size(); ++i) {
        photos[i].set = sets[i];
        photos[i].group = photos[i].name;
        for (std::size_t j = 0; j < i; ++j) // first near-duplicate by name order (photos are sorted)
            if (thumbnailCorrelation(forSplit[i].thumbnail, forSplit[j].thumbnail) >= kNearDuplicateCorrelation) {
                photos[i].group = photos[j].group;
                break;
            }
    }

    prepareDatasetFolder(out, options.replace);
    BuildSummary summary;
    summary.photos = static_cast<int>(photos.size());
    for (const Photo& p : photos)
        ++summary.photosPerSet[subsetName(p.set)];

    const auto synthetic = [&](Subset s) {
        return std::find(options.syntheticSets.begin(), options.syntheticSets.end(), s) != options.syntheticSets.end();
    };
    // Cut-outs of every object of the synthetic sets' photos (by name order), pasted only within their set.
    std::map<Subset, std::vector<CutOutRef>> cutouts;
    for (std::size_t i = 0; i < photos.size(); ++i)
        if (synthetic(photos[i].set))
            for (const cv::Rect2d& b : photos[i].boxes) {
                const cv::Rect r(cv::Point(static_cast<int>(b.x), static_cast<int>(b.y)),
                                 cv::Point(static_cast<int>(std::ceil(b.x + b.width)), static_cast<int>(std::ceil(b.y + b.height))));
                if (r.width >= 8 && r.height >= 8)
                    cutouts[photos[i].set].push_back({i, cutOutObject(photos[i].bgr, r)});
            }

    Writer writer(out, options);
    std::size_t simTrashTurn = 0, simDistractorTurn = 0; // every kind in turn, across photos
    for (const Photo& photo : photos) {
        SeededRandom random(options.seed, photo.name);
        const std::string set = subsetName(photo.set);
        const PhotoLuminance lum = analyseLuminance(photo.bgr);

        int k = 0;
        for (const Patch& p : samplePositives(lum, photo.boxes, options.sampler, random)) {
            const bool small = p.objectShare < kSmallShare;
            summary.smallPositives += small ? 1 : 0;
            writer.write(photo.bgr(p.rect_px),
                         {set + "/trash/" + photo.stem + "_p" + std::to_string(k++) + ".jpg", "trash", set, photo.name, p.rect_px,
                          "object", joinTags({{p.shadow, "shadow"}, {small, "small"}})},
                         summary);
        }
        k = 0;
        const std::vector<Patch> negatives = sampleNegatives(lum, photo.boxes, options.sampler, random);
        for (const Patch& p : negatives) {
            summary.shadowNegatives += p.shadow ? 1 : 0;
            writer.write(photo.bgr(p.rect_px),
                         {set + "/no-trash/" + photo.stem + "_n" + std::to_string(k++) + ".jpg", "no-trash", set, photo.name,
                          p.rect_px, "grass", joinTags({{p.shadow, "shadow"}})},
                         summary);
        }
        if (!synthetic(photo.set))
            continue;

        // Synthetic positives on this photo's grass crops.
        const std::vector<CutOutRef>& pool = cutouts[photo.set];
        k = 0;
        int d = 0;
        for (const Patch& grassPatch : negatives) {
            const int cut = pool.empty() ? 0 : options.cutoutsPerGrassCrop;
            for (int n = 0; n < cut + options.renderedPerGrassCrop; ++n) {
                LitterItem rendered;
                const LitterItem* item = nullptr;
                if (n < cut) {
                    item = &pool[static_cast<std::size_t>(random.uniformInt(0, static_cast<int>(pool.size()) - 1))].item;
                } else {
                    const int kinds = static_cast<int>(std::size(kRenderedKinds));
                    rendered = renderLitter(kRenderedKinds[random.uniformInt(0, kinds - 1)], random.uniform(0.85, 1.15), random);
                    item = &rendered;
                }
                const int side = grassPatch.rect_px.width;
                const double extent = std::max(item->bgr.cols, item->bgr.rows);
                // The item keeps its photo scale (about 1 px/mm) unless it would not fit the crop.
                double scale = (item->kind == "cutout" ? random.uniform(0.8, 1.2) : 1.0);
                scale = std::min(scale, 0.85 * side / extent);
                const double half = extent * scale / 2 * 0.75; // the rotated item's bulk stays inside
                const cv::Point2d centre(random.uniform(half, std::max(half + 1, side - half)),
                                         random.uniform(half, std::max(half + 1, side - half)));
                cv::Mat crop = photo.bgr(grassPatch.rect_px).clone();
                const cv::Rect pasted = compositeWithShadow(crop, *item, centre, random.uniform(0, 360), scale, random);
                const bool small = std::max(pasted.width, pasted.height) < kSmallShare * side;
                summary.smallPositives += small ? 1 : 0;
                ++summary.syntheticPositives;
                writer.write(crop,
                             {set + "/trash/" + photo.stem + "_s" + std::to_string(k++) + ".jpg", "trash", set, photo.name,
                              grassPatch.rect_px, item->kind,
                              joinTags({{grassPatch.shadow, "shadow"}, {small, "small"}, {true, "synthetic"}})},
                             summary);
            }
            // The simulator's items, drawn as the simulated camera draws them: the crop stands for the
            // camera's whole 0.3 m view, so an item takes the share of the crop it takes of a frame
            // (a bottle cap a tenth of the side), whatever the crop's size in the photo.
            sim::SyntheticItemOptions simOptions, edgeOptions;
            simOptions.patchSize_m = edgeOptions.patchSize_m = kCameraView_m;
            edgeOptions.acrossEdge = true;
            const cv::Mat grass = photo.bgr(grassPatch.rect_px); // compositeItem draws on its own copy
            for (int n = 0; n < options.simItemsPerGrassCrop + options.simEdgeItemsPerGrassCrop; ++n) {
                const bool edge = n >= options.simItemsPerGrassCrop;
                const sim::ItemKind kind = kSimTrashTurns[simTrashTurn++ % std::size(kSimTrashTurns)];
                const sim::SyntheticItem item = sim::compositeItem(grass, kind, random.next(), edge ? edgeOptions : simOptions);
                const cv::Rect box = cv::boundingRect(item.mask);
                const bool small = std::max(box.width, box.height) < kSmallShare * grass.cols;
                summary.smallPositives += small ? 1 : 0;
                ++summary.syntheticPositives;
                writer.write(item.bgr,
                             {set + "/trash/" + photo.stem + "_s" + std::to_string(k++) + ".jpg", "trash", set, photo.name,
                              grassPatch.rect_px, "sim-" + sim::itemKindName(kind),
                              joinTags({{grassPatch.shadow, "shadow"}, {small, "small"}, {true, "synthetic"}, {edge, "edge"}})},
                             summary);
            }
            for (int n = 0; n < options.distractorsPerGrassCrop + options.edgeDistractorsPerGrassCrop; ++n) {
                const bool edge = n >= options.distractorsPerGrassCrop;
                const sim::ItemKind kind = sim::kDistractorKinds[simDistractorTurn++ % std::size(sim::kDistractorKinds)];
                const sim::SyntheticItem item = sim::compositeItem(grass, kind, random.next(), edge ? edgeOptions : simOptions);
                ++summary.syntheticNegatives;
                writer.write(item.bgr,
                             {set + "/no-trash/" + photo.stem + "_d" + std::to_string(d++) + ".jpg", "no-trash", set,
                              photo.name, grassPatch.rect_px, "sim-" + sim::itemKindName(kind),
                              joinTags({{grassPatch.shadow, "shadow"}, {true, "synthetic"}, {true, "distractor"}, {edge, "edge"}})},
                             summary);
            }
        }
    }
    writer.writeManifest();
    writeSplit(out, photos);
    writeBuildJson(out, src, options, summary);
    if (progress) {
        std::ostringstream s;
        s << "dataset: wrote";
        for (const auto& [key, n] : summary.crops)
            s << ' ' << key << '=' << n;
        s << " (shadowed negatives " << summary.shadowNegatives << ", small positives " << summary.smallPositives
          << ", synthetic " << summary.syntheticPositives << ", synthetic distractors " << summary.syntheticNegatives << ")";
        progress(s.str());
    }
    return summary;
}

} // namespace parkbot::dataset
