#pragma once
// Seeded randomness for the simulator. Every model owns one, derived from the trial seed
// and a model-specific stream number, so adding draws to one model never changes another's.

#include <cstdint>
#include <random>

namespace parkbot::sim {

class RandomSource {
public:
    RandomSource(std::uint64_t seed, std::uint64_t stream)
        : engine_(seed * 0x9E3779B97F4A7C15ULL + stream * 0xBF58476D1CE4E5B9ULL + 1)
    {
    }
    /// Normal draw with the given standard deviation (0 -> 0).
    double gaussian(double sigma)
    {
        if (sigma <= 0.0)
            return 0.0;
        return std::normal_distribution<double>(0.0, sigma)(engine_);
    }
    /// Uniform draw in [lo, hi).
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
    bool chance(double probability) { return uniform(0.0, 1.0) < probability; }

private:
    std::mt19937_64 engine_;
};

} // namespace parkbot::sim
