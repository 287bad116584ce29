#pragma once
// Seeded random lawns for planner tests and benchmarks: a concave star-shaped boundary
// (radii varying 0.6..1.0 of the maximum) with round holes (regular polygons) placed
// inside its inscribed disc, never overlapping. Same seed -> same field.

#include "parkbot/field/field.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace parkbot::test {

struct RandomFieldSpec {
    unsigned seed = 1;
    double area_m2 = 5000.0; ///< approximate boundary area
    int boundaryVertices = 40;
    int holes = 10;
    double holeRadius_m = 2.0; ///< mean radius of a hole
    int minHoleVertices = 8;   ///< 3 gives triangles too; >= 8 is 'round'
};

inline Field randomField(const RandomFieldSpec& spec)
{
    std::mt19937 rng(spec.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int n = std::max(8, spec.boundaryVertices);
    std::vector<double> radius(static_cast<std::size_t>(n));
    for (double& r : radius)
        r = 0.6 + 0.4 * unit(rng);
    // Area of the star polygon for R = 1, to scale it to the requested area.
    double a1 = 0.0;
    const double step = 2.0 * std::numbers::pi / n;
    for (int k = 0; k < n; ++k)
        a1 += 0.5 * radius[static_cast<std::size_t>(k)] * radius[static_cast<std::size_t>((k + 1) % n)] * std::sin(step);
    const double R = std::sqrt(spec.area_m2 / a1);
    Ring boundary;
    for (int k = 0; k < n; ++k)
        boundary.push_back({R * radius[static_cast<std::size_t>(k)] * std::cos(k * step),
                            R * radius[static_cast<std::size_t>(k)] * std::sin(k * step)});
    // Every edge stays outside the disc of radius 0.6 R cos(step / 2).
    const double inscribed = 0.6 * R * std::cos(step / 2.0);
    struct Disc {
        Point2 c;
        double r;
    };
    std::vector<Disc> discs;
    std::vector<Obstacle> obstacles;
    for (int tries = 0; static_cast<int>(discs.size()) < spec.holes && tries < 2000; ++tries) {
        const double r = spec.holeRadius_m * (0.5 + unit(rng));
        const double rho = (inscribed - r - 1.0) * std::sqrt(unit(rng));
        if (rho <= 0)
            continue;
        const double phi = 2.0 * std::numbers::pi * unit(rng);
        const Point2 c{rho * std::cos(phi), rho * std::sin(phi)};
        bool clash = false;
        for (const Disc& d : discs)
            clash = clash || distance_m(c, d.c) < r + d.r + 1.0;
        if (clash)
            continue;
        discs.push_back({c, r});
        const int m = spec.minHoleVertices + static_cast<int>(unit(rng) * (17 - spec.minHoleVertices));
        Ring hole;
        for (int k = m - 1; k >= 0; --k) // clockwise
            hole.push_back({c.x + r * std::cos(2.0 * std::numbers::pi * k / m), c.y + r * std::sin(2.0 * std::numbers::pi * k / m)});
        obstacles.push_back({"hole " + std::to_string(discs.size()), hole});
    }
    return Field("random-" + std::to_string(spec.seed), LocalFrame(GeoPoint{37.3688, -122.0363, 0.0}), boundary,
                 obstacles);
}

} // namespace parkbot::test
