#pragma once
// Which photos go to train, val and test. The split is by photo, never by crop, so no crop of
// a test photo is ever seen in training; near-duplicate photos (consecutive shots of one scene,
// found by comparing 16x16 thumbnails) are kept together, and the draw is stratified by the
// photo's family (its name up to the first digit: "shadow_0846_jpg" -> "shadow") and by whether
// it has an object, so every set gets shadowed, dry and empty-lawn photos.

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace parkbot::dataset {

enum class Subset { Train, Val, Test };
const char* subsetName(Subset s);

struct SplitFractions {
    double train = 0.70, val = 0.15; ///< test gets the rest
};

struct PhotoForSplit {
    std::string name;     ///< file name, e.g. "shadow_0846_jpg.jpg"
    bool hasObject = false;
    cv::Mat thumbnail;    ///< photoThumbnail() of the photo
};

/// The photo's family: its name up to the first digit without trailing '_' or '-'.
std::string photoFamily(const std::string& name);
/// 16x16 grey thumbnail scaled to zero mean, unit variance (CV_32F), for near-duplicate tests.
cv::Mat photoThumbnail(const cv::Mat& bgr);
/// Thumbnails' correlation in [-1, 1].
double thumbnailCorrelation(const cv::Mat& a, const cv::Mat& b);

/// Near-duplicates: photos whose thumbnails correlate at least this much share a set.
inline constexpr double kNearDuplicateCorrelation = 0.90;

/// One subset per photo (same order as photos). Deterministic for seed and the set of names,
/// whatever the order of photos.
std::vector<Subset> splitPhotos(const std::vector<PhotoForSplit>& photos, std::uint64_t seed,
                                const SplitFractions& fractions = {});

} // namespace parkbot::dataset
