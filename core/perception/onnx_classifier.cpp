#include "parkbot/perception/onnx_classifier.hpp"

#include "onnx_graph_inputs.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/perception/frame_preprocessing.hpp"

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace parkbot::perception {

struct OnnxClassifier::Network {
    cv::dnn::Net net;
    std::vector<cv::Mat> inputs; ///< one normalised float image per region (reused)
    cv::Mat resized, blob, shadowFree;
    bool batchable = true; ///< the regions of a frame go through as one batch
};

namespace {

/// The first line of an OpenCV exception's own description (not its "OpenCV(4.6.0) /path:line" prefix).
std::string firstLine(const cv::Exception& e)
{
    std::string text = e.err.empty() ? std::string(e.what()) : e.err;
    const auto newline = text.find('\n');
    if (newline != std::string::npos)
        text.resize(newline);
    return text;
}

/// OpenCV's importer logs its own errors on stderr before it throws; the one-line message we
/// throw says it all, so the log is quiet while a model loads.
class QuietOpenCvLog {
public:
    QuietOpenCvLog() : previous_(cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT)) {}
    ~QuietOpenCvLog() { cv::utils::logging::setLogLevel(previous_); }
    QuietOpenCvLog(const QuietOpenCvLog&) = delete;
    QuietOpenCvLog& operator=(const QuietOpenCvLog&) = delete;

private:
    cv::utils::logging::LogLevel previous_;
};

std::string readBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path + ": cannot read the model file");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

std::string shapeText(const std::vector<std::int64_t>& dims)
{
    std::string s;
    for (std::size_t i = 0; i < dims.size(); ++i)
        s += (i ? "x" : "") + (dims[i] < 0 ? std::string("?") : std::to_string(dims[i]));
    return s;
}

} // namespace

OnnxClassifier::OnnxClassifier(const std::string& modelPath)
{
    const std::string bytes = readBytes(modelPath); // first: a missing model is not a missing card
    card_ = loadModelCard(cardPathFor(modelPath));
    load(bytes, modelPath);
}

OnnxClassifier::OnnxClassifier(const std::string& onnxBytes, const ModelCard& card, const std::string& source)
    : card_(card)
{
    load(onnxBytes, source);
}

OnnxClassifier::~OnnxClassifier() = default;

void OnnxClassifier::load(const std::string& onnxBytes, const std::string& source)
{
    identity_ = {card_.name, sha256Hex(onnxBytes)};
    net_ = std::make_unique<Network>();
    const QuietOpenCvLog quiet;
    try {
        net_->net = cv::dnn::readNetFromONNX(onnxBytes.data(), onnxBytes.size());
    } catch (const cv::Exception& e) {
        throw Error(source + ": OpenCV cannot import this ONNX model: " + firstLine(e));
    }
    if (net_->net.empty())
        throw Error(source + ": OpenCV imported no layers from this ONNX model");
    net_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);

    const std::string card = cardPathFor(source);
    // The declared input must be N x 3 x H x W with the card's H and W (where it is fixed).
    if (const auto input = detail::firstGraphInput(onnxBytes); input && !input->dims.empty()) {
        const auto& d = input->dims;
        if (d.size() != 4 || (d[1] >= 0 && d[1] != 3))
            throw Error(source + ": the network's input '" + input->name + "' is " + shapeText(d) +
                        ", not N x 3 x H x W (a colour image)");
        if ((d[3] >= 0 && d[3] != card_.inputWidth_px) || (d[2] >= 0 && d[2] != card_.inputHeight_px))
            throw Error(card + ": input.width/height: the card says " + std::to_string(card_.inputWidth_px) + "x" +
                        std::to_string(card_.inputHeight_px) + " but the network takes " + shapeText(d));
    }
    // One dummy forward at the card's size: catches what the declared shape does not say.
    const int dims[] = {1, 3, card_.inputHeight_px, card_.inputWidth_px};
    const cv::Mat zeros(4, dims, CV_32F, cv::Scalar(0));
    cv::Mat out;
    try {
        net_->net.setInput(zeros);
        out = net_->net.forward().clone();
    } catch (const cv::Exception& e) {
        throw Error(source + ": a forward pass at the card's input size " + std::to_string(card_.inputWidth_px) + "x" +
                    std::to_string(card_.inputHeight_px) + " fails: " + firstLine(e));
    }
    (void)probabilities(out, card);
    if (card_.output == OutputLayout::Probabilities) {
        // A network that ends in scores (logits) under a card that says probabilities would have
        // its scores clamped into p(trash) without a word: its outputs must be probabilities.
        const cv::Mat row = out.reshape(1, 1);
        double sum = 0, lo = 1, hi = 0;
        for (int i = 0; i < row.cols; ++i) {
            const double v = row.at<float>(0, i);
            sum += v;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        if (!(lo >= -1e-4 && hi <= 1 + 1e-4 && std::abs(sum - 1) <= 1e-3)) {
            std::ostringstream o;
            o.precision(4);
            o << card << ": output.layout: the card says probabilities, but for a blank frame the network gives values from "
              << lo << " to " << hi << " summing to " << sum << ": scores, not probabilities (is the layout softmax?)";
            throw Error(o.str());
        }
    }
}

std::vector<double> OnnxClassifier::probabilities(const cv::Mat& output, const std::string& where) const
{
    const int rows = output.dims >= 1 ? output.size[0] : 0;
    const std::size_t perRow = rows > 0 ? output.total() / static_cast<std::size_t>(rows) : 0;
    const std::size_t expected = card_.output == OutputLayout::Sigmoid ? 1 : card_.classNames.size();
    if (rows < 1 || perRow != expected || output.depth() != CV_32F)
        throw Error(where + ": output.layout: the network gives " + std::to_string(perRow) + " value(s) per image, the card's " +
                    (card_.output == OutputLayout::Sigmoid ? std::string("sigmoid layout needs 1")
                                                           : "class_names need " + std::to_string(expected)));
    const cv::Mat flat = output.reshape(1, rows);
    std::vector<double> p(static_cast<std::size_t>(rows));
    for (int r = 0; r < rows; ++r) {
        const float* v = flat.ptr<float>(r);
        switch (card_.output) {
        case OutputLayout::Sigmoid:
            p[r] = 1.0 / (1.0 + std::exp(-static_cast<double>(v[0])));
            break;
        case OutputLayout::Probabilities:
            p[r] = std::clamp(static_cast<double>(v[card_.trashIndex]), 0.0, 1.0);
            break;
        case OutputLayout::Softmax: {
            const double top = *std::max_element(v, v + perRow);
            double sum = 0;
            for (std::size_t i = 0; i < perRow; ++i)
                sum += std::exp(static_cast<double>(v[i]) - top);
            p[r] = std::exp(static_cast<double>(v[card_.trashIndex]) - top) / sum;
            break;
        }
        }
    }
    return p;
}

double OnnxClassifier::trashProbability(const cv::Mat& frameBgr)
{
    requireFrame(frameBgr, "ONNX classifier");
    Network& n = *net_;
    if (card_.shadow == ShadowNormalisation::Luminance)
        normaliseShadows(frameBgr, n.shadowFree);
    const cv::Mat& frame = card_.shadow == ShadowNormalisation::Luminance ? n.shadowFree : frameBgr;
    const std::vector<cv::Rect> regions = classificationRegions(frame.size(), card_.tiling);
    n.inputs.resize(regions.size());
    const cv::Scalar mean(card_.mean[0], card_.mean[1], card_.mean[2]);
    const cv::Scalar invStd(1.0 / card_.std[0], 1.0 / card_.std[1], 1.0 / card_.std[2]);
    const cv::Size inputSize(card_.inputWidth_px, card_.inputHeight_px);
    for (std::size_t i = 0; i < regions.size(); ++i) {
        cv::resize(frame(regions[i]), n.resized, inputSize, 0, 0, cv::INTER_AREA);
        if (card_.channelOrder == ChannelOrder::Rgb)
            cv::cvtColor(n.resized, n.resized, cv::COLOR_BGR2RGB);
        n.resized.convertTo(n.inputs[i], CV_32FC3, card_.scale);
        cv::subtract(n.inputs[i], mean, n.inputs[i]);
        cv::multiply(n.inputs[i], invStd, n.inputs[i]);
    }
    std::vector<double> p;
    if (n.batchable || n.inputs.size() == 1) {
        // All regions in one forward. A network whose export fixed the batch at 1 (a Reshape to
        // 1 x N) refuses a batch: it is run one region at a time from then on.
        try {
            cv::dnn::blobFromImages(n.inputs, n.blob, 1.0, cv::Size(), cv::Scalar(), false, false, CV_32F);
            n.net.setInput(n.blob);
            p = probabilities(n.net.forward(), card_.name);
        } catch (const cv::Exception& e) {
            if (n.inputs.size() == 1)
                throw Error("ONNX classifier " + card_.name + ": forward pass failed: " + firstLine(e));
            p.clear();
        } catch (const Error&) {
            if (n.inputs.size() == 1)
                throw;
            p.clear();
        }
        if (p.size() != n.inputs.size()) {
            p.clear();
            n.batchable = false;
        }
    }
    for (std::size_t i = p.size(); i < n.inputs.size(); ++i) {
        try {
            cv::dnn::blobFromImage(n.inputs[i], n.blob, 1.0, cv::Size(), cv::Scalar(), false, false, CV_32F);
            n.net.setInput(n.blob);
            p.push_back(probabilities(n.net.forward(), card_.name).at(0));
        } catch (const cv::Exception& e) {
            throw Error("ONNX classifier " + card_.name + ": forward pass failed: " + firstLine(e));
        }
    }
    const auto best = std::max_element(p.begin(), p.end());
    offset_.reset();
    if (best != p.begin() && *best >= card_.threshold) {
        const cv::Rect& r = regions[static_cast<std::size_t>(best - p.begin())];
        offset_ = cv::Point2d((r.x + 0.5 * r.width) / frame.cols - 0.5, 0.5 - (r.y + 0.5 * r.height) / frame.rows);
    }
    return *best;
}

} // namespace parkbot::perception
