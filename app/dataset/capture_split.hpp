#pragma once
// `parkbot dataset split CAPTURE OUT`: a robot's capture folder (capture_index.hpp) made into a
// training dataset in the paper's layout (OUT/train|val|test/trash|no-trash/), so `parkbot train`
// and `parkbot evaluate` take the park's own frames. Consecutive frames overlap (the robot moves
// centimetres between them), so the split is by time block, never by frame: the frames of each
// label are cut into blocks of block_s seconds, whole blocks are drawn to val and test with the
// seed (per label, so both sets get both labels), and frames within guard_s of a block's edge go
// nowhere, so no test frame is the twin of a training frame. OUT/split.csv lists the blocks,
// OUT/manifest.csv every frame (the builder's columns; tags "shadow" when the frame is mostly in
// shade: dark_share >= 0.25 or luma_mean < 70, the builder's rule for crops).

#include "dataset_builder.hpp"

#include <map>
#include <string>

namespace parkbot::dataset {

struct CaptureSplitOptions {
    std::uint64_t seed = 1;
    double block_s = 20.0; ///< length of a time block
    double guard_s = 1.0;  ///< frames this close to a block's edge are left out
    SplitFractions fractions;
    bool replace = false;  ///< OUT may hold a dataset made before (it is removed first)
};

struct CaptureSplitSummary {
    int frames = 0, leftOut = 0;             ///< frames read; frames in guard bands
    std::map<std::string, int> blocks;       ///< "train/trash" -> blocks
    std::map<std::string, int> crops;        ///< "train/trash" -> frames
    int shadowed = 0;
};

/// Throws parkbot::Error naming the file (and line) for a bad index, a frame the index names but
/// the folder lacks, a label with fewer than 3 blocks (no val and test can be drawn), or an OUT
/// that is not empty.
CaptureSplitSummary splitCapture(const std::string& capture, const std::string& out, const CaptureSplitOptions& options);

} // namespace parkbot::dataset
