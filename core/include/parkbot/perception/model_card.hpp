#pragma once
// The model card: the JSON file beside every ONNX model (MODEL.onnx -> MODEL.card.json) that says
// how to feed the network and how to read it, and where it came from. A model without a readable,
// complete card is refused (OnnxClassifier). Schema (docs/perception-inference.md "Model card"):
//   {
//     "name": "parkbot-default",
//     "input": {"width": 96, "height": 96, "channel_order": "RGB" | "BGR",
//               "scale": 0.00392156862745098,          // 8-bit value x scale ...
//               "mean": [0.485, 0.456, 0.406],          // ... minus mean, divided by std,
//               "std": [0.229, 0.224, 0.225]},          //     per channel in channel_order
//     "output": {"layout": "softmax", "trash_index": 1}  // N-class logits (softmax applied here)
//             | {"layout": "probabilities", "trash_index": 1} // the network's own softmax output
//             | {"layout": "sigmoid"},                   // one logit, p = 1 / (1 + e^-x)
//     "class_names": ["no-trash", "trash"],
//     "threshold": 0.5,                     // p(trash) the model was calibrated for
//     "dataset": {"name": "...", "hash": "sha256:..."},
//     "training_command": "...",
//     "metrics": {...},                     // any object: what the model reached, as trained
//     "preprocessing": {                    // optional: the measured improvements (docs/perception-inference.md)
//       "tiling": {"grid": 2, "crop": 0.6},  // also grid x grid overlapping crops; p = max
//       "shadow_normalisation": "none" | "luminance"}
//   }
// Every error is one line naming the card file and the field.

#include "parkbot/core_export.hpp"

#include <array>
#include <string>
#include <vector>

namespace parkbot::perception {

enum class ChannelOrder { Rgb, Bgr };
enum class OutputLayout {
    Softmax, ///< the network gives one score per class; p(trash) = softmax(scores)[trashIndex]
    Probabilities, ///< the network ends in its own softmax: scores[trashIndex] is p(trash)
    Sigmoid        ///< the network gives one logit; p(trash) = 1 / (1 + exp(-logit))
};
enum class ShadowNormalisation {
    None,
    Luminance ///< divide the frame's lightness by its blurred self (shadows are smooth), see frame_preprocessing.hpp
};

/// Overlapping crops of the frame, each classified alone; the frame's p is the largest (a small
/// item is a larger share of a crop). grid 0: off.
struct TilingOptions {
    int grid = 0;       ///< grid x grid crops (0: none), besides the whole frame
    double crop = 0.6;  ///< side of a crop as a share of the frame's side, in (0, 1)
    bool enabled() const { return grid > 0; }
};

struct ModelCard {
    std::string name;
    int inputWidth_px = 0, inputHeight_px = 0;
    ChannelOrder channelOrder = ChannelOrder::Rgb;
    double scale = 1.0 / 255.0;
    std::array<double, 3> mean{0, 0, 0}, std{1, 1, 1}; ///< in channel_order
    OutputLayout output = OutputLayout::Softmax;
    int trashIndex = 1;                  ///< with Softmax / Probabilities: which score is "trash"
    std::vector<std::string> classNames; ///< with Softmax / Probabilities: one per score
    double threshold = 0.5;
    std::string datasetName, datasetHash, trainingCommand;
    std::string metricsJson = "{}"; ///< the card's "metrics" object, compact
    TilingOptions tiling;
    ShadowNormalisation shadow = ShadowNormalisation::None;
};

/// Parses a card's text; file names the card in the messages. Throws parkbot::Error
/// ("FILE: FIELD: what is wrong") for bad JSON, a missing or mistyped field, or a value out of range.
PARKBOT_CORE_EXPORT ModelCard parseModelCard(const std::string& jsonText, const std::string& file);
/// Reads and parses the card file; throws parkbot::Error when it cannot be read.
PARKBOT_CORE_EXPORT ModelCard loadModelCard(const std::string& cardPath);
/// The card beside a model: "dir/m.onnx" -> "dir/m.card.json".
PARKBOT_CORE_EXPORT std::string cardPathFor(const std::string& modelPath);

PARKBOT_CORE_EXPORT const char* shadowNormalisationName(ShadowNormalisation s);

} // namespace parkbot::perception
