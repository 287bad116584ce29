#include "onboard_classifier.hpp"

#include "parkbot/perception/classifier_factory.hpp"
#include "parkbot/perception/colour_classifier.hpp"
#include "parkbot/perception/onnx_classifier.hpp"
#include "parkbot/core/error.hpp"

#include <opencv2/core/utility.hpp>

#include <fstream>
#include <sstream>

namespace parkbot::onboard {

OnboardClassifier::OnboardClassifier(const QString& spec)
{
    // Loads (and checks) through the same factory as `parkbot classify`.
    perception::LoadedClassifier loaded = perception::makeClassifier(spec.toStdString());
    identity_ = loaded.identity;
    path_ = loaded.path;
    frameThreshold_ = loaded.frameThreshold;
    if (path_.empty())
        return;
    card_ = static_cast<const perception::OnnxClassifier&>(*loaded.classifier).card();
    std::ifstream in(path_, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    onnxBytes_ = bytes.str();
    // The robot's computer gives the network one core; the control loop has the rest
    // (benchmarks/classifier_latency_bench measures both).
    cv::setNumThreads(1);
}

perception::DecisionParameters OnboardClassifier::decision() const
{
    perception::DecisionParameters d;
    d.frameThreshold = frameThreshold_;
    return d;
}

std::unique_ptr<perception::Classifier> OnboardClassifier::make() const
{
    if (path_.empty())
        return std::make_unique<perception::ColourClassifier>();
    auto onnx = std::make_unique<perception::OnnxClassifier>(onnxBytes_, card_, path_);
    if (!(onnx->identity() == identity_)) // the bytes read twice differed: refuse rather than misreport
        throw Error(path_ + ": the model file changed while it was loaded");
    return onnx;
}

} // namespace parkbot::onboard
