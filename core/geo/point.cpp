#include "parkbot/geo/point.hpp"

#include <numbers>

namespace parkbot {

double wrapAngle_rad(double angle_rad)
{
    constexpr double twoPi = 2.0 * std::numbers::pi;
    double a = std::fmod(angle_rad, twoPi);
    if (a <= -std::numbers::pi)
        a += twoPi;
    else if (a > std::numbers::pi)
        a -= twoPi;
    return a;
}

double headingCwFromNorth_rad(Point2 a, Point2 b)
{
    double h = std::atan2(b.x - a.x, b.y - a.y);
    if (h < 0)
        h += 2.0 * std::numbers::pi;
    return h;
}

} // namespace parkbot
