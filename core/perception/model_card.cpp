#include "parkbot/perception/model_card.hpp"

#include "parkbot/core/error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace parkbot::perception {

using nlohmann::json;

namespace {

/// Reads the fields of one card, each error naming the file and the field's path ("input.width").
class CardReader {
public:
    explicit CardReader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& what) const
    {
        throw Error(file_ + ": " + field + ": " + what);
    }

    const json& member(const json& object, const std::string& path, const char* key) const
    {
        const std::string field = path.empty() ? key : path + "." + key;
        const auto it = object.find(key);
        if (it == object.end())
            fail(field, "missing");
        return *it;
    }
    const json& object(const json& object, const std::string& path, const char* key) const
    {
        const json& v = member(object, path, key);
        if (!v.is_object())
            fail(join(path, key), "expected an object");
        return v;
    }
    std::string text(const json& object, const std::string& path, const char* key) const
    {
        const json& v = member(object, path, key);
        if (!v.is_string())
            fail(join(path, key), "expected a string");
        return v.get<std::string>();
    }
    double number(const json& object, const std::string& path, const char* key, double lo, double hi) const
    {
        const json& v = member(object, path, key);
        if (!v.is_number())
            fail(join(path, key), "expected a number");
        const double d = v.get<double>();
        if (!std::isfinite(d) || d < lo || d > hi)
            fail(join(path, key), "value " + v.dump() + " is outside " + describeRange(lo, hi));
        return d;
    }
    int integer(const json& object, const std::string& path, const char* key, int lo, int hi) const
    {
        const json& v = member(object, path, key);
        if (!v.is_number_integer())
            fail(join(path, key), "expected an integer");
        const auto i = v.get<long long>();
        if (i < lo || i > hi)
            fail(join(path, key), "value " + std::to_string(i) + " is outside " + describeRange(lo, hi));
        return static_cast<int>(i);
    }
    std::array<double, 3> triple(const json& object, const std::string& path, const char* key, bool positive) const
    {
        const json& v = member(object, path, key);
        if (!v.is_array() || v.size() != 3)
            fail(join(path, key), "expected an array of 3 numbers (one per channel)");
        std::array<double, 3> out{};
        for (std::size_t i = 0; i < 3; ++i) {
            if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
                fail(join(path, key) + "[" + std::to_string(i) + "]", "expected a number");
            out[i] = v[i].get<double>();
            if (positive && !(out[i] > 0))
                fail(join(path, key) + "[" + std::to_string(i) + "]", "must be > 0");
        }
        return out;
    }

private:
    static std::string join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }
    static std::string describeRange(double lo, double hi)
    {
        std::ostringstream s;
        s << "[" << lo << ", " << hi << "]";
        return s.str();
    }
    std::string file_;
};

// nlohmann's messages start with "[json.exception.x.NNN] ": keep what follows.
std::string withoutTag(const std::string& message)
{
    const auto close = message.find("] ");
    return close == std::string::npos ? message : message.substr(close + 2);
}

} // namespace

const char* shadowNormalisationName(ShadowNormalisation s)
{
    return s == ShadowNormalisation::Luminance ? "luminance" : "none";
}

ModelCard parseModelCard(const std::string& jsonText, const std::string& file)
{
    json doc;
    try {
        doc = json::parse(jsonText);
    } catch (const json::exception& e) {
        throw Error(file + ": not valid JSON: " + withoutTag(e.what()));
    }
    const CardReader r(file);
    if (!doc.is_object())
        r.fail("(top level)", "expected a JSON object");
    ModelCard c;
    c.name = r.text(doc, "", "name");
    if (c.name.empty() || c.name.find_first_of(" \t\r\n") != std::string::npos)
        r.fail("name", "must be a non-empty word (no spaces): it names the model in trial records");

    const json& input = r.object(doc, "", "input");
    c.inputWidth_px = r.integer(input, "input", "width", 8, 4096);
    c.inputHeight_px = r.integer(input, "input", "height", 8, 4096);
    const std::string order = r.text(input, "input", "channel_order");
    if (order == "RGB" || order == "rgb")
        c.channelOrder = ChannelOrder::Rgb;
    else if (order == "BGR" || order == "bgr")
        c.channelOrder = ChannelOrder::Bgr;
    else
        r.fail("input.channel_order", "'" + order + "' is neither RGB nor BGR");
    c.scale = r.number(input, "input", "scale", 1e-9, 1e3);
    c.mean = r.triple(input, "input", "mean", false);
    c.std = r.triple(input, "input", "std", true);

    const json& output = r.object(doc, "", "output");
    const std::string layout = r.text(output, "output", "layout");
    const json& names = r.member(doc, "", "class_names");
    if (!names.is_array() || names.empty())
        r.fail("class_names", "expected a non-empty array of strings");
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (!names[i].is_string())
            r.fail("class_names[" + std::to_string(i) + "]", "expected a string");
        c.classNames.push_back(names[i].get<std::string>());
    }
    if (layout == "softmax" || layout == "probabilities") {
        c.output = layout == "softmax" ? OutputLayout::Softmax : OutputLayout::Probabilities;
        c.trashIndex = r.integer(output, "output", "trash_index", 0, 999);
        if (c.classNames.size() < 2)
            r.fail("class_names", "a softmax or probabilities output needs at least 2 class names");
        if (static_cast<std::size_t>(c.trashIndex) >= c.classNames.size())
            r.fail("output.trash_index", std::to_string(c.trashIndex) + " is not an index of class_names (" +
                                             std::to_string(c.classNames.size()) + " names)");
    } else if (layout == "sigmoid") {
        c.output = OutputLayout::Sigmoid;
        c.trashIndex = 0;
    } else {
        r.fail("output.layout", "'" + layout + "' is not softmax, probabilities or sigmoid");
    }

    c.threshold = r.number(doc, "", "threshold", 0.0, 1.0);
    const json& dataset = r.object(doc, "", "dataset");
    c.datasetName = r.text(dataset, "dataset", "name");
    c.datasetHash = r.text(dataset, "dataset", "hash");
    c.trainingCommand = r.text(doc, "", "training_command");
    c.metricsJson = r.object(doc, "", "metrics").dump();

    if (const auto pre = doc.find("preprocessing"); pre != doc.end()) {
        if (!pre->is_object())
            r.fail("preprocessing", "expected an object");
        if (const auto tiling = pre->find("tiling"); tiling != pre->end() && !tiling->is_null()) {
            if (!tiling->is_object())
                r.fail("preprocessing.tiling", "expected an object (or null)");
            c.tiling.grid = r.integer(*tiling, "preprocessing.tiling", "grid", 0, 8);
            c.tiling.crop = r.number(*tiling, "preprocessing.tiling", "crop", 0.05, 0.99);
        }
        if (pre->contains("shadow_normalisation")) {
            const std::string s = r.text(*pre, "preprocessing", "shadow_normalisation");
            if (s == "luminance")
                c.shadow = ShadowNormalisation::Luminance;
            else if (s != "none")
                r.fail("preprocessing.shadow_normalisation", "'" + s + "' is neither none nor luminance");
        }
    }
    return c;
}

ModelCard loadModelCard(const std::string& cardPath)
{
    std::ifstream in(cardPath, std::ios::binary);
    if (!in)
        throw Error(cardPath + ": cannot read the model card (every model needs one beside it)");
    std::ostringstream text;
    text << in.rdbuf();
    return parseModelCard(text.str(), cardPath);
}

std::string cardPathFor(const std::string& modelPath)
{
    std::filesystem::path p(modelPath);
    p.replace_extension(".card.json");
    return p.string();
}

} // namespace parkbot::perception
