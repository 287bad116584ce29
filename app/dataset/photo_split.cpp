#include "photo_split.hpp"

#include "seeded_random.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numeric>

namespace parkbot::dataset {

const char* subsetName(Subset s)
{
    switch (s) {
    case Subset::Train: return "train";
    case Subset::Val: return "val";
    case Subset::Test: return "test";
    }
    return "train";
}

std::string photoFamily(const std::string& name)
{
    std::string family;
    for (const char c : name) {
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.')
            break;
        family += c;
    }
    while (!family.empty() && (family.back() == '_' || family.back() == '-'))
        family.pop_back();
    return family.empty() ? std::string("other") : family;
}

cv::Mat photoThumbnail(const cv::Mat& bgr)
{
    cv::Mat grey, small, f;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::resize(grey, small, cv::Size(16, 16), 0, 0, cv::INTER_AREA);
    small.convertTo(f, CV_32F);
    cv::Scalar mean, sd;
    cv::meanStdDev(f, mean, sd);
    f = (f - mean[0]) / std::max(sd[0], 1e-6);
    return f;
}

double thumbnailCorrelation(const cv::Mat& a, const cv::Mat& b)
{
    return a.dot(b) / static_cast<double>(a.total());
}

std::vector<Subset> splitPhotos(const std::vector<PhotoForSplit>& photos, std::uint64_t seed,
                                const SplitFractions& fractions)
{
    const std::size_t n = photos.size();
    // Work in name order so the result does not depend on the caller's order.
    std::vector<std::size_t> byName(n);
    std::iota(byName.begin(), byName.end(), 0);
    std::sort(byName.begin(), byName.end(), [&](auto a, auto b) { return photos[a].name < photos[b].name; });

    // Union-find over near-duplicates.
    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](std::size_t i) {
        while (parent[i] != i)
            i = parent[i] = parent[parent[i]];
        return i;
    };
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
            if (thumbnailCorrelation(photos[byName[a]].thumbnail, photos[byName[b]].thumbnail)
                >= kNearDuplicateCorrelation)
                parent[root(b)] = root(a); // the group's root is its first name

    // Groups (by root, in name order), stratified by the root photo's family and object.
    std::map<std::size_t, std::vector<std::size_t>> groups; // root -> members (indices into byName)
    for (std::size_t k = 0; k < n; ++k)
        groups[root(k)].push_back(k);
    std::map<std::string, std::vector<std::size_t>> strata; // stratum -> group roots
    for (const auto& [r, members] : groups) {
        bool object = false;
        for (const std::size_t m : members)
            object = object || photos[byName[m]].hasObject;
        strata[photoFamily(photos[byName[r]].name) + (object ? "+object" : "-empty")].push_back(r);
    }

    std::vector<Subset> result(n, Subset::Train);
    for (auto& [stratum, roots] : strata) {
        SeededRandom random(seed, stratum);
        for (std::size_t i = roots.size(); i > 1; --i) // Fisher-Yates with the portable draw
            std::swap(roots[i - 1], roots[static_cast<std::size_t>(random.uniformInt(0, static_cast<int>(i) - 1))]);
        const auto count = static_cast<double>(roots.size());
        const auto trainEnd = static_cast<std::size_t>(std::lround(count * fractions.train));
        const auto valEnd = static_cast<std::size_t>(std::lround(count * (fractions.train + fractions.val)));
        for (std::size_t i = 0; i < roots.size(); ++i) {
            const Subset s = i < trainEnd ? Subset::Train : (i < valEnd ? Subset::Val : Subset::Test);
            for (const std::size_t m : groups[roots[i]])
                result[byName[m]] = s;
        }
    }
    return result;
}

} // namespace parkbot::dataset
