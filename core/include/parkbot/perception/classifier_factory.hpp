#pragma once
// The classifier a command line names (--model M): "colour" (the colour classifier, the
// baseline), "default" (the model shipped with Parkbot, resources/models/parkbot-default.onnx)
// or the path of an ONNX model with its card beside it.

#include "parkbot/perception/classifier.hpp"
#include "parkbot/perception/model_identity.hpp"

#include <memory>
#include <string>
#include <vector>

namespace parkbot::perception {

/// File name of the shipped model, in resources/models/ (source tree) or share/parkbot/models/ (installed).
inline constexpr const char* kDefaultModelFile = "parkbot-default.onnx";

struct LoadedClassifier {
    std::unique_ptr<Classifier> classifier;
    ModelIdentity identity;
    std::string path; ///< the ONNX file, empty for colour
    /// p(trash) at which a frame counts as trash: a model's card threshold (calibrated on val, the
    /// operating point `parkbot evaluate` reports), the paper's 0.5 for the colour classifier.
    double frameThreshold = 0.5;
};

/// Builds the classifier spec names. Throws parkbot::Error (one line) when the model cannot be
/// found, read or loaded.
PARKBOT_CORE_EXPORT LoadedClassifier makeClassifier(const std::string& spec);

/// Where "default" is looked for, in order: $PARKBOT_MODEL_DIR, <executable>/../share/parkbot/models
/// (installed), <executable>/../resources/models, the source tree's resources/models.
PARKBOT_CORE_EXPORT std::vector<std::string> defaultModelSearchPaths();
/// The first of those that exists; throws parkbot::Error naming every place looked at.
PARKBOT_CORE_EXPORT std::string defaultModelPath();

} // namespace parkbot::perception
