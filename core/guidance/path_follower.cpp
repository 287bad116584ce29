#include "parkbot/guidance/path_follower.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace parkbot::guidance {

namespace {

double legHeading(Point2 a, Point2 b) { return std::atan2(b.y - a.y, b.x - a.x); }

} // namespace

PathFollower::PathFollower(std::vector<Point2> waypoints, const FollowerParameters& parameters)
    : p_(parameters)
{
    // Drop repeated points: a zero-length leg has no direction to follow.
    for (const Point2& w : waypoints) {
        if (!std::isfinite(w.x) || !std::isfinite(w.y))
            throw Error("path waypoint " + std::to_string(waypoints_.size()) + " is not a finite position");
        if (waypoints_.empty() || distance_m(waypoints_.back(), w) > 1e-6)
            waypoints_.push_back(w);
    }
    if (waypoints_.size() < 2)
        throw Error("a path needs at least two distinct waypoints, got " + std::to_string(waypoints_.size()));
    const std::pair<double, const char*> positive[] = {{p_.cruiseSpeed_mps, "cruise speed"},
                                                       {p_.maxYawRate_radps, "maximum yaw rate"},
                                                       {p_.decel_mps2, "deceleration"},
                                                       {p_.lookAhead_m, "look-ahead"},
                                                       {p_.turnGain_per_s, "turn gain"},
                                                       {p_.arrivalTolerance_m, "arrival tolerance"}};
    for (const auto& [value, what] : positive)
        if (!(value > 0.0) || !std::isfinite(value))
            throw Error(std::string("path follower ") + what + " " + std::to_string(value) + " must be positive");
    if (!(p_.pointTurnMaxYawRate_radps >= 0.0) || !std::isfinite(p_.pointTurnMaxYawRate_radps))
        throw Error("path follower point-turn yaw rate " + std::to_string(p_.pointTurnMaxYawRate_radps) +
                    " must be >= 0 (0: the maximum yaw rate)");
    cumulative_m_.push_back(0.0);
    for (std::size_t i = 1; i < waypoints_.size(); ++i)
        cumulative_m_.push_back(cumulative_m_.back() + distance_m(waypoints_[i - 1], waypoints_[i]));
}

void PathFollower::resumeAt(std::size_t leg)
{
    if (leg >= legCount())
        throw Error("cannot resume at leg " + std::to_string(leg) + ": the path has " +
                    std::to_string(legCount()) + " legs");
    leg_ = leg;
    mode_ = FollowerMode::Following;
}

bool PathFollower::cornerNeedsPointTurn(std::size_t leg) const
{
    if (leg + 2 >= waypoints_.size())
        return true; // the end of the path: stop there
    const double turn = wrapAngle_rad(legHeading(waypoints_[leg + 1], waypoints_[leg + 2]) -
                                      legHeading(waypoints_[leg], waypoints_[leg + 1]));
    return std::abs(turn) > p_.pointTurnAbove_rad;
}

GuidanceOutput PathFollower::update(Point2 position_m, double yaw_rad)
{
    GuidanceOutput out;
    if (mode_ == FollowerMode::Done) {
        out.mode = mode_;
        out.leg = leg_;
        out.distanceDone_m = pathLength_m();
        return out;
    }
    for (;;) {
        const Point2 a = waypoints_[leg_], b = waypoints_[leg_ + 1];
        const double length = distance_m(a, b);
        const Point2 dir = (1.0 / length) * (b - a);
        const Point2 rel = position_m - a;
        const double along = dot(rel, dir);
        const double heading = legHeading(a, b);
        out.leg = leg_;
        out.crossTrack_m = cross(dir, rel);
        out.headingError_rad = wrapAngle_rad(heading - yaw_rad);
        out.distanceDone_m = cumulative_m_[leg_] + std::clamp(along, 0.0, length);

        const double remaining = length - along;
        const bool stopAtEnd = cornerNeedsPointTurn(leg_);
        if (remaining <= p_.arrivalTolerance_m) {
            if (leg_ + 1 >= legCount()) {
                mode_ = FollowerMode::Done;
                out.mode = mode_;
                out.distanceDone_m = pathLength_m();
                out.speed_mps = out.yawRate_radps = 0.0;
                return out;
            }
            ++leg_;
            mode_ = stopAtEnd ? FollowerMode::PointTurn : FollowerMode::Following;
            continue; // evaluate the next leg at once
        }
        // Pure pursuit towards a point look-ahead metres along the leg, clamped to its end.
        const double targetAlong = std::clamp(along + p_.lookAhead_m, 0.0, length);
        const Point2 target = a + targetAlong * dir;
        const Point2 toTarget = target - position_m;
        const double dist = std::max(norm(toTarget), 1e-3);
        const double alpha = wrapAngle_rad(std::atan2(toTarget.y, toTarget.x) - yaw_rad);

        // After a sharp corner, at the start, or far off course: turn in place to face the
        // pursuit point. Not in the last look-ahead of a leg, where that point is too close
        // for its bearing to mean much.
        if (mode_ == FollowerMode::Following && std::abs(alpha) > p_.pointTurnAbove_rad && remaining > p_.lookAhead_m)
            mode_ = FollowerMode::PointTurn;
        if (mode_ == FollowerMode::PointTurn) {
            if (std::abs(alpha) > p_.alignedBelow_rad) {
                out.mode = mode_;
                const double limit = p_.pointTurnMaxYawRate_radps > 0.0
                                         ? std::min(p_.pointTurnMaxYawRate_radps, p_.maxYawRate_radps)
                                         : p_.maxYawRate_radps;
                out.yawRate_radps = std::clamp(p_.turnGain_per_s * alpha, -limit, limit);
                return out;
            }
            mode_ = FollowerMode::Following;
        }
        const double curvature = 2.0 * std::sin(alpha) / dist;

        double speed = p_.cruiseSpeed_mps;
        if (stopAtEnd) // v^2 = 2 a d: arrive at the vertex able to stop on it
            speed = std::min(speed, std::max(p_.minSpeed_mps, std::sqrt(2.0 * p_.decel_mps2 * remaining)));
        double yawRate = speed * curvature;
        if (std::abs(yawRate) > p_.maxYawRate_radps) {
            // Keep the path's curvature by slowing down rather than by turning less.
            speed *= p_.maxYawRate_radps / std::abs(yawRate);
            yawRate = std::copysign(p_.maxYawRate_radps, yawRate);
        }
        out.speed_mps = speed;
        out.yawRate_radps = yawRate;
        out.mode = mode_;
        return out;
    }
}

} // namespace parkbot::guidance
