#include "parkbot/sim/grass_atlas.hpp"

#include "parkbot/core/error.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numeric>

#ifndef PARKBOT_SIM_SOURCE_ASSETS_DIR
#define PARKBOT_SIM_SOURCE_ASSETS_DIR ""
#endif

namespace parkbot::sim {

namespace fs = std::filesystem;

namespace {

constexpr const char* kIndexName = "grass-atlas.json";
constexpr const char* kFormat = "parkbot-grass-atlas/1";

} // namespace

GrassAtlas GrassAtlas::load(const std::string& directory)
{
    const fs::path indexPath = fs::path(directory) / kIndexName;
    std::ifstream in(indexPath);
    if (!in)
        throw Error("grass atlas: cannot read " + indexPath.string() +
                    " (make it with `parkbot sim textures SRC OUT`, or set PARKBOT_SIM_ASSETS to the folder that holds it)");
    nlohmann::json j;
    try {
        in >> j;
    } catch (const nlohmann::json::exception& e) {
        throw Error("grass atlas: " + indexPath.string() + " is not JSON: " + e.what());
    }
    GrassAtlas a;
    try {
        if (j.value("format", std::string()) != kFormat)
            throw Error("grass atlas: " + indexPath.string() + ": format is not " + kFormat);
        a.tileSize_px_ = j.at("tile_px").get<int>();
        a.texel_m_ = j.at("texel_m").get<double>();
        const fs::path imagePath = fs::path(directory) / j.at("image").get<std::string>();
        a.image_ = cv::imread(imagePath.string(), cv::IMREAD_COLOR);
        if (a.image_.empty())
            throw Error("grass atlas: cannot read the image " + imagePath.string());
        if (a.tileSize_px_ < 16 || a.tileSize_px_ > 1024 || !(a.texel_m_ > 0.0005 && a.texel_m_ < 0.05))
            throw Error("grass atlas: " + indexPath.string() + ": tile_px must be 16..1024 and texel_m 0.0005..0.05 m");
        int k = 0;
        for (const auto& t : j.at("tiles")) {
            GrassTile tile;
            tile.area_px = {t.at("x").get<int>(), t.at("y").get<int>(), a.tileSize_px_, a.tileSize_px_};
            tile.source = t.value("source", std::string());
            tile.photoOrigin_px = {t.value("photo_x", -1), t.value("photo_y", -1)};
            tile.dryness = t.value("dryness", 0.5);
            tile.luma = t.value("luma", 0.0);
            tile.shadowEdge = t.value("shadow_edge", false);
            if ((tile.area_px & cv::Rect(0, 0, a.image_.cols, a.image_.rows)) != tile.area_px)
                throw Error("grass atlas: " + indexPath.string() + ": tile " + std::to_string(k) + " at (" +
                            std::to_string(tile.area_px.x) + ", " + std::to_string(tile.area_px.y) +
                            ") lies outside the " + std::to_string(a.image_.cols) + " x " +
                            std::to_string(a.image_.rows) + " image");
            const cv::Scalar m = cv::mean(a.image_(tile.area_px));
            tile.meanBgr = {m[0], m[1], m[2]};
            a.tiles_.push_back(tile);
            ++k;
        }
    } catch (const nlohmann::json::exception& e) {
        throw Error("grass atlas: " + indexPath.string() + ": " + e.what());
    }
    if (a.tiles_.empty())
        throw Error("grass atlas: " + indexPath.string() + " lists no tiles");
    a.byDryness_.resize(a.tiles_.size());
    std::iota(a.byDryness_.begin(), a.byDryness_.end(), 0);
    std::stable_sort(a.byDryness_.begin(), a.byDryness_.end(),
                     [&](int x, int y) { return a.tiles_[std::size_t(x)].dryness < a.tiles_[std::size_t(y)].dryness; });
    return a;
}

const GrassAtlas& GrassAtlas::standard()
{
    static std::once_flag once;
    static std::unique_ptr<GrassAtlas> atlas;
    std::call_once(once, [] { atlas = std::make_unique<GrassAtlas>(load(defaultSimAssetsDirectory())); });
    return *atlas;
}

std::string defaultSimAssetsDirectory()
{
    if (const char* env = std::getenv("PARKBOT_SIM_ASSETS"); env && *env)
        return env;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "parkbot" / "sim";
        if (fs::exists(installed / kIndexName, ec))
            return installed.string();
    }
    return PARKBOT_SIM_SOURCE_ASSETS_DIR;
}

} // namespace parkbot::sim
