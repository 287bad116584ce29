#pragma once
// A random source whose sequence is the same on every platform and standard library for a
// given seed: std::mt19937_64's output is specified by the standard, the distributions are not,
// so the draws are made here from its raw 64-bit output.

#include <cstdint>
#include <random>
#include <string_view>

namespace parkbot::dataset {

class SeededRandom {
public:
    explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}
    /// Seed derived from a base seed and a name (e.g. a photo's file name), so each photo's
    /// crops do not depend on which other photos are in the folder or their order.
    SeededRandom(std::uint64_t seed, std::string_view name) : engine_(mix(seed, name)) {}

    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
    /// Uniform integer in [lo, hi] (inclusive); lo when hi < lo.
    int uniformInt(int lo, int hi)
    {
        if (hi <= lo)
            return lo;
        const auto span = static_cast<std::uint64_t>(hi - lo) + 1U;
        return lo + static_cast<int>(engine_() % span);
    }
    bool chance(double p) { return unit() < p; }
    std::uint64_t next() { return engine_(); }

    /// FNV-1a of the name folded into the seed (stable across runs and platforms).
    static std::uint64_t mix(std::uint64_t seed, std::string_view name)
    {
        std::uint64_t h = 1469598103934665603ULL ^ (seed * 0x9E3779B97F4A7C15ULL);
        for (const char c : name) {
            h ^= static_cast<unsigned char>(c);
            h *= 1099511628211ULL;
        }
        return h;
    }

private:
    double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    std::mt19937_64 engine_;
};

} // namespace parkbot::dataset
