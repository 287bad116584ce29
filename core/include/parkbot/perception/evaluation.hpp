#pragma once
// Measuring a classifier on a labelled image folder (the paper's layout, DESIGN.md §8):
//   DATASET/trash/...       images that show litter
//   DATASET/no-trash/...    images that do not
// Images may sit in subfolders; each subfolder name below trash/ or no-trash/ tags the images
// in it (no-trash/shadow/a.jpg is tagged "shadow"). An optional manifest.csv in DATASET (or in
// the folder above it, as `parkbot dataset build` writes it for train/ val/ test/) adds tags: a
// header line naming a "path" or "file" column (relative to the manifest's folder) and a "tags"
// column (';'-separated, e.g. "shadow;small"); other columns are ignored. The metrics are reported for
// the whole set and again for each tag (shadowed-grass negatives, small items).
// Every image is resized to the 300 x 300 frame the robot's camera gives (INTER_AREA).

#include "parkbot/core_export.hpp"
#include "parkbot/perception/classifier.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace parkbot::perception {

struct LabelledImage {
    std::string path; ///< absolute or as found under the dataset folder
    bool trash = false;
    std::vector<std::string> tags;
};

/// Lists DATASET's images. Throws parkbot::Error when trash/ or no-trash/ is missing, when the
/// set is empty, or when manifest.csv is malformed (naming its line).
PARKBOT_CORE_EXPORT std::vector<LabelledImage> loadLabelledFolder(const std::string& folder);

/// A 95 % (z = 1.96) Wilson score interval of a proportion successes / n, as shares in [0, 1].
struct Interval {
    double low = 0.0, high = 0.0;
};
PARKBOT_CORE_EXPORT Interval wilsonInterval(int successes, int n, double z = 1.959963984540054);

struct PARKBOT_CORE_EXPORT BinaryMetrics {
    int tn = 0, fp = 0, fn = 0, tp = 0;
    int n() const { return tn + fp + fn + tp; }
    int positives() const { return tp + fn; }
    int negatives() const { return tn + fp; }
    double accuracy() const;
    /// (recall + specificity) / 2; for a set with one class only, the rate of that class.
    double balancedAccuracy() const;
    double precision() const; ///< tp / (tp + fp); 0 when nothing was called trash
    double recall() const;    ///< tp / (tp + fn)
    double specificity() const;
    double falsePositiveRate() const { return negatives() ? double(fp) / negatives() : 0.0; }
    double f1() const;
    double auc = 0.5; ///< area under the ROC curve (ties count half); 0.5 when one class is missing
};

/// Confusion at the threshold (p >= threshold is trash) and the ROC AUC of the scores.
PARKBOT_CORE_EXPORT BinaryMetrics binaryMetrics(const std::vector<bool>& truth, const std::vector<double>& p,
                                                double threshold);

struct Evaluation {
    BinaryMetrics all;
    std::map<std::string, BinaryMetrics> byTag;
    std::vector<double> p; ///< per image, in the dataset's order
    double msPerImage = 0.0; ///< the classifier alone (decoding and resizing the file excluded)
    double threshold = 0.5;
};

/// Runs the classifier over every image. progress(done, total) is called after each image.
/// Throws parkbot::Error naming an image that cannot be read.
PARKBOT_CORE_EXPORT Evaluation evaluateClassifier(Classifier& classifier, const std::vector<LabelledImage>& images,
                                                  double threshold,
                                                  const std::function<void(int, int)>& progress = {});

/// A file read as the 300 x 300 BGR frame a classifier takes; throws parkbot::Error naming it.
PARKBOT_CORE_EXPORT cv::Mat readFrame(const std::string& path);

} // namespace parkbot::perception
