#pragma once
// Shared by the station benchmarks: the 50 ha lawn of bench_planning and frame statistics.

#include "random_field.hpp"

#include <QString>

#include <algorithm>
#include <vector>

namespace parkbot::bench {

/// The generated 50 ha lawn of bench_planning (seed 2026, 60 vertices, 20 round holes).
inline Field lawn50ha()
{
    parkbot::test::RandomFieldSpec spec;
    spec.seed = 2026;
    spec.area_m2 = 50e4;
    spec.boundaryVertices = 60;
    spec.holes = 20;
    spec.holeRadius_m = 4.0;
    return parkbot::test::randomField(spec);
}

struct Stats {
    double median = 0, p95 = 0, max = 0, mean = 0;
};

inline Stats stats(std::vector<double> v)
{
    Stats s;
    if (v.empty())
        return s;
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))]; };
    s.median = at(0.5);
    s.p95 = at(0.95);
    s.max = v.back();
    double sum = 0;
    for (double x : v)
        sum += x;
    s.mean = sum / static_cast<double>(v.size());
    return s;
}

} // namespace parkbot::bench
