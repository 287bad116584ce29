#include "capture_split.hpp"

#include "capture_index.hpp"
#include "seeded_random.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <vector>

namespace parkbot::dataset {

namespace fs = std::filesystem;

namespace {

struct Block {
    std::string label;
    std::int64_t index = 0; ///< floor(utc / block)
    std::vector<std::size_t> rows;
    Subset set = Subset::Train;
};

bool shadowed(const CaptureRow& r) { return r.darkShare >= 0.25 || r.lumaMean < 70.0; }

} // namespace

CaptureSplitSummary splitCapture(const std::string& captureText, const std::string& outText, const CaptureSplitOptions& o)
{
    if (!(o.block_s > 0) || !(o.guard_s >= 0) || 2 * o.guard_s >= o.block_s)
        throw Error("--block-s must be above 0 and more than twice --guard-s");
    const fs::path capture(captureText), out(outText);
    const std::vector<CaptureRow> rows = readCaptureIndex(capture);
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (!fs::is_regular_file(capture / rows[i].file))
            throw Error((capture / kCaptureIndexName).string() + ":" + std::to_string(i + 2) + ": " + rows[i].file +
                        " is not in the folder");
    if (fs::weakly_canonical(out) == fs::weakly_canonical(capture))
        throw Error(out.string() + ": OUT must not be the capture folder");

    CaptureSplitSummary summary;
    summary.frames = static_cast<int>(rows.size());
    const auto block_ms = static_cast<std::int64_t>(std::llround(o.block_s * 1000));
    const auto guard_ms = static_cast<std::int64_t>(std::llround(o.guard_s * 1000));
    std::map<std::pair<std::string, std::int64_t>, Block> blocks;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const std::int64_t t = rows[i].utc_ms;
        const std::int64_t b = t >= 0 ? t / block_ms : -((-t + block_ms - 1) / block_ms);
        const std::int64_t into = t - b * block_ms;
        if (into < guard_ms || into >= block_ms - guard_ms) { // the twin of a frame next door
            ++summary.leftOut;
            continue;
        }
        Block& k = blocks[{rows[i].label, b}];
        k.label = rows[i].label;
        k.index = b;
        k.rows.push_back(i);
    }

    // Per label, whole blocks to test and val, drawn with the seed (order-independent: each
    // block's draw key comes from its label and index).
    for (const std::string label : {"trash", "no-trash"}) {
        std::vector<Block*> mine;
        for (auto& [key, block] : blocks)
            if (key.first == label)
                mine.push_back(&block);
        if (mine.empty())
            continue;
        if (mine.size() < 3)
            throw Error(capture.string() + ": only " + std::to_string(mine.size()) + " block(s) of " + label +
                        " frames; a split needs at least 3 (capture longer, or a smaller --block-s)");
        std::vector<std::pair<std::uint64_t, Block*>> keyed;
        for (Block* b : mine)
            keyed.push_back({SeededRandom(o.seed, label + "/" + std::to_string(b->index)).next(), b});
        std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        const double n = static_cast<double>(keyed.size());
        const std::size_t nTest = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(n * (1 - o.fractions.train - o.fractions.val))));
        const std::size_t nVal = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(n * o.fractions.val)));
        for (std::size_t i = 0; i < keyed.size(); ++i)
            keyed[i].second->set = i < nTest ? Subset::Test : i < nTest + nVal ? Subset::Val : Subset::Train;
    }

    prepareDatasetFolder(out, o.replace);
    std::ofstream split(out / "split.csv", std::ios::binary), manifest(out / "manifest.csv", std::ios::binary);
    split << "block,set,label,first_utc,frames\n";
    manifest << "file,label,set,photo,x_px,y_px,side_px,item,tags\n";
    for (const auto& [key, block] : blocks) {
        const std::string set = subsetName(block.set);
        const std::string name = block.label + "-" + std::to_string(block.index);
        split << name << ',' << set << ',' << block.label << ',' << formatUtc(rows[block.rows.front()].utc_ms) << ','
              << block.rows.size() << '\n';
        ++summary.blocks[set + "/" + block.label];
        for (const std::size_t i : block.rows) {
            const CaptureRow& r = rows[i];
            const fs::path from = capture / r.file;
            const std::string rel = set + "/" + r.label + "/" + from.filename().string();
            std::error_code ec;
            fs::create_hard_link(from, out / rel, ec); // the same bytes, no second copy on the card
            if (ec && !fs::copy_file(from, out / rel, fs::copy_options::overwrite_existing, ec))
                throw Error((out / rel).string() + ": cannot write: " + ec.message());
            const bool shade = shadowed(r);
            summary.shadowed += shade ? 1 : 0;
            ++summary.crops[set + "/" + r.label];
            manifest << rel << ',' << r.label << ',' << set << ',' << name << ",0,0,0,capture," << (shade ? "shadow" : "") << '\n';
        }
    }
    if (!split || !manifest)
        throw Error(out.string() + ": cannot write split.csv or manifest.csv");
    return summary;
}

} // namespace parkbot::dataset
