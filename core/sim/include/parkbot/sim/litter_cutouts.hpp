#pragma once
// Real objects cut out of the labelled photos (../shared/data/images/grass-objects: mostly dog
// waste, a few bottles and other litter), each with an alpha mask from GrabCut seeded by its YOLO
// box, packed into one BGRA PNG with a JSON index in resources/sim/ (`parkbot sim textures` makes
// it beside the grass atlas). For synthetic positives in `parkbot dataset build`: a real object on
// other real grass (compositeCutout); the simulated world's kinds are drawn (item_sprites.hpp).

#include "parkbot/sim/patch_compositor.hpp"

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace parkbot::sim {

struct LitterCutout {
    cv::Rect area_px;     ///< where it lies in the sheet
    std::string source;   ///< photo it was cut from
    double pixel_m = 0.003; ///< ground size of one of its pixels
};

class LitterCutouts {
public:
    /// Reads DIR/litter-cutouts.json and its PNG; throws parkbot::Error naming the file.
    static LitterCutouts load(const std::string& directory);
    /// The cut-outs of defaultSimAssetsDirectory(), loaded once.
    static const LitterCutouts& standard();
    int count() const { return static_cast<int>(cutouts_.size()); }
    const LitterCutout& cutout(int i) const { return cutouts_.at(static_cast<std::size_t>(i)); }
    /// CV_8UC4 view into the sheet.
    cv::Mat sprite(int i) const { return sheet_(cutout(i).area_px); }

private:
    cv::Mat sheet_;
    std::vector<LitterCutout> cutouts_;
};

struct CutoutBuildOptions {
    int maxCutouts = 96;
    int maxSide_px = 96;     ///< larger objects are scaled down (their pixel_m grows)
    int minSide_px = 12;
    double texel_m = 0.003;  ///< ground size of a photo pixel (as the grass atlas)
};

struct CutoutBuildReport {
    int boxes = 0, cutouts = 0;
    std::string sheetPath, indexPath;
    long long sheetBytes = 0;
};

/// Builds OUT/litter-cutouts.png and .json from SRC/images and SRC/labels. Deterministic.
CutoutBuildReport buildLitterCutouts(const std::string& sourceDirectory, const std::string& outDirectory,
                                     const CutoutBuildOptions& options = {});

/// One cut-out (chosen, turned, scaled 0.9..1.1 and placed by seed) on a copy of grassBgr, which
/// covers options.patchSize_m of ground; appearance.kind is meaningless here (a photographed object).
/// allowed (optional) picks among the cut-outs, e.g. only those from the training photos of a
/// split (cutout(i).source); throws parkbot::Error when it allows none.
SyntheticItem compositeCutout(const cv::Mat& grassBgr, const LitterCutouts& cutouts, std::uint64_t seed,
                              const SyntheticItemOptions& options = {},
                              const std::function<bool(const LitterCutout&)>& allowed = {});

} // namespace parkbot::sim
