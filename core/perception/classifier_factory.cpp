#include "parkbot/perception/classifier_factory.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/perception/colour_classifier.hpp"
#include "parkbot/perception/onnx_classifier.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace parkbot::perception {

namespace fs = std::filesystem;

std::vector<std::string> defaultModelSearchPaths()
{
    std::vector<std::string> paths;
    if (const char* dir = std::getenv("PARKBOT_MODEL_DIR"); dir && *dir)
        paths.push_back((fs::path(dir) / kDefaultModelFile).string());
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path prefix = exe.parent_path().parent_path();
        paths.push_back((prefix / "share/parkbot/models" / kDefaultModelFile).string());
        paths.push_back((prefix / "resources/models" / kDefaultModelFile).string());
    }
#ifdef PARKBOT_SOURCE_MODELS_DIR
    paths.push_back((fs::path(PARKBOT_SOURCE_MODELS_DIR) / kDefaultModelFile).string());
#endif
    return paths;
}

std::string defaultModelPath()
{
    const std::vector<std::string> paths = defaultModelSearchPaths();
    std::string looked;
    for (const std::string& p : paths) {
        std::error_code ec;
        if (fs::is_regular_file(p, ec))
            return p;
        looked += (looked.empty() ? "" : ", ") + p;
    }
    throw Error("the default model " + std::string(kDefaultModelFile) + " is not installed (looked in " + looked +
                "); train it (docs/perception.md) or name a model file");
}

LoadedClassifier makeClassifier(const std::string& spec)
{
    LoadedClassifier out;
    if (spec == "colour" || spec == "color") {
        out.classifier = std::make_unique<ColourClassifier>();
        out.identity = {"colour", ""};
        return out;
    }
    if (spec.empty())
        throw Error("model: expected a model file, \"default\" or \"colour\"");
    out.path = spec == "default" ? defaultModelPath() : spec;
    auto onnx = std::make_unique<OnnxClassifier>(out.path);
    out.identity = onnx->identity();
    out.frameThreshold = onnx->card().threshold;
    out.classifier = std::move(onnx);
    return out;
}

} // namespace parkbot::perception
