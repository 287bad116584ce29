#pragma once
// A learned classifier: an ONNX network run by OpenCV's dnn module (CPU), fed and read as its
// model card says (model_card.hpp). Loading checks everything it can and refuses the model
// with one line naming what is wrong: an unreadable file, a file OpenCV cannot import (the
// first line of OpenCV's message), no readable card beside it, a card whose input size is not
// the network's, an output that does not fit the card's layout (one dummy forward at load).
//
// Threads: OpenCV's dnn uses cv::getNumThreads() threads per forward; the onboard loop runs on
// one core, so callers choose cv::setNumThreads(1) there (benchmarks/classifier_latency_bench
// measures both). One instance is not safe to use from two threads at once.

#include "parkbot/perception/classifier.hpp"
#include "parkbot/perception/model_card.hpp"
#include "parkbot/perception/model_identity.hpp"

#include <memory>

namespace parkbot::perception {

class PARKBOT_CORE_EXPORT OnnxClassifier final : public Classifier {
public:
    /// Loads modelPath and the card beside it (cardPathFor). Throws parkbot::Error.
    explicit OnnxClassifier(const std::string& modelPath);
    /// Loads the network from bytes already read (identity: their SHA-256) with a given card;
    /// source names the model in messages. Throws parkbot::Error.
    OnnxClassifier(const std::string& onnxBytes, const ModelCard& card, const std::string& source);
    ~OnnxClassifier() override;
    OnnxClassifier(const OnnxClassifier&) = delete;
    OnnxClassifier& operator=(const OnnxClassifier&) = delete;

    double trashProbability(const cv::Mat& frameBgr) override;
    std::string name() const override { return card_.name; }
    /// With tiling: the centre of the crop that scored highest, when a crop beat the whole frame
    /// and reached the card's threshold.
    std::optional<cv::Point2d> lastTrashOffset() const override { return offset_; }

    const ModelCard& card() const { return card_; }
    const ModelIdentity& identity() const { return identity_; }
    /// Override the card's preprocessing (the CLI's --tiling / --shadow-norm, for measuring).
    void setTiling(const TilingOptions& tiling) { card_.tiling = tiling; }
    void setShadowNormalisation(ShadowNormalisation s) { card_.shadow = s; }

private:
    struct Network;
    void load(const std::string& onnxBytes, const std::string& source);
    /// p(trash) per network output row.
    std::vector<double> probabilities(const cv::Mat& output, const std::string& where) const;

    ModelCard card_;
    ModelIdentity identity_;
    std::unique_ptr<Network> net_;
    std::optional<cv::Point2d> offset_;
};

} // namespace parkbot::perception
