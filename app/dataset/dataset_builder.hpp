#pragma once
// `parkbot dataset build SRC OUT`: from photos of objects on grass with YOLO boxes
// (SRC/images/*.jpg|png, SRC/labels/<stem>.txt; a photo without a label file has no object) to
// the paper's folder layout of patch crops:
//   OUT/<train|val|test>/trash/*.jpg and OUT/<set>/no-trash/*.jpg
//   OUT/split.csv      photo,set,group          (group: the first photo of its near-duplicate group)
//   OUT/manifest.csv   file,label,set,photo,x_px,y_px,side_px,item,tags
//                      (x, y, side: the crop's square in the source photo's pixels; item: object,
//                      grass, cutout, a rendered kind or sim-<kind>; tags: ';'-separated shadow, small, synthetic,
//                      distractor)
//   OUT/build.json     the options, seed and counts
// Crops are positives with a whole labelled object, negatives that touch no box (shadowed grass
// tagged, and sought), and synthetic positives (cut-outs and rendered litter pasted with a shadow
// onto this set's negative crops; the simulator's litter sprites likewise) and synthetic
// negatives (the simulator's leaves, twigs and flowers on grass, tagged distractor), also cut by the
// crop's edge (tagged edge). Synthetic crops go to the training set only by default, so val
// and test are real photos only. Deterministic for a seed: same inputs, same bytes.

#include "patch_sampler.hpp"
#include "photo_split.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace parkbot::dataset {

struct BuildOptions {
    std::uint64_t seed = 1;
    int size_px = 300;            ///< side of the written crops (the paper's frames are 300x300)
    SamplerOptions sampler;
    int cutoutsPerGrassCrop = 1;  ///< synthetic positives per negative crop of a synthetic set's photo
    int renderedPerGrassCrop = 1;
    /// The simulator's own litter sprites (sim::compositeItem, every trash kind in turn, bottle
    /// caps twice) and its distractors (leaf, twig, flower) as synthetic negatives, per negative
    /// crop of a synthetic set's photo, drawn at the camera's scale (the crop taken as the 0.3 m
    /// view): what the simulated camera shows, so a model trained here is not surprised by it,
    /// and learns that a leaf on the lawn is not litter.
    int simItemsPerGrassCrop = 1;
    int distractorsPerGrassCrop = 1;
    /// As many again with the item's centre near the crop's edge, up to half of it outside
    /// (sim::SyntheticItemOptions::acrossEdge, tagged edge): what the camera shows of an item the
    /// robot passes at the side of its lane. Distractors likewise, so a part-seen leaf stays no-trash.
    int simEdgeItemsPerGrassCrop = 1;
    int edgeDistractorsPerGrassCrop = 1;
    std::vector<Subset> syntheticSets{Subset::Train};
    SplitFractions fractions;
    int jpegQuality = 92;
    int maxPhotos = 0;            ///< only the first N photos by name (0: all), for quick runs
    bool replace = false;         ///< OUT may hold a dataset built before (it is removed first)
};

struct BuildSummary {
    int photos = 0;
    std::map<std::string, int> photosPerSet;                 ///< "train" -> n
    std::map<std::string, int> crops;                        ///< "train/trash" -> n
    int shadowNegatives = 0, smallPositives = 0, syntheticPositives = 0, syntheticNegatives = 0;
};

using ProgressFn = std::function<void(const std::string&)>;

/// OUT made ready for a dataset: created with train|val|test/trash|no-trash; a non-empty OUT is
/// an error unless replace and it holds a manifest.csv (a dataset made before, then removed).
void prepareDatasetFolder(const std::filesystem::path& out, bool replace);

/// Builds the dataset; throws parkbot::Error naming the file (and line) for bad input: a missing
/// SRC or SRC/images, a photo that does not decode, a malformed label line, an OUT that is not empty.
BuildSummary buildDataset(const std::string& src, const std::string& out, const BuildOptions& options,
                          const ProgressFn& progress = {});

} // namespace parkbot::dataset
