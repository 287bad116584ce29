#pragma once
// Guidance for a skid-steer robot along a coverage path of straight legs (the planner's
// simplified waypoints, 0.3 m apart at the lane ends). Legs are followed with pure pursuit
// whose look-ahead point never leaves the current leg, so corners are not cut; at a corner
// sharper than the point-turn threshold the robot slows to a stop on the vertex and turns in
// place, as the paper's robot does. Frames: local ENU metres, yaw counter-clockwise from east.

#include "parkbot/core_export.hpp"
#include "parkbot/geo/point.hpp"

#include <cstddef>
#include <vector>

namespace parkbot::guidance {

struct FollowerParameters {
    double cruiseSpeed_mps = 0.4;         ///< speed on straight legs
    double maxYawRate_radps = 1.0;        ///< command limit
    double decel_mps2 = 0.4;              ///< planned deceleration towards a stop at a corner
    double lookAhead_m = 0.35;            ///< pure-pursuit look-ahead distance
    double pointTurnAbove_rad = 0.5;      ///< corners sharper than this (~29 deg) are turned in place
    double turnGain_per_s = 2.5;          ///< yaw-rate per radian of heading error in a point turn
    double alignedBelow_rad = 0.03;       ///< a point turn ends below this heading error
    double arrivalTolerance_m = 0.03;     ///< a vertex counts as reached within this (along the leg)
    double minSpeed_mps = 0.05;           ///< creep speed for the last centimetres before a vertex
    /// Yaw-rate limit in point turns; 0 = maxYawRate_radps. The mission slows its turns so the
    /// camera's patch, sweeping an arc ahead, keeps litter in view for the decision rule's frames.
    double pointTurnMaxYawRate_radps = 0.0;
};

enum class FollowerMode { Following, PointTurn, Done };

/// The command for the drive and what the station wants to see about it.
struct GuidanceOutput {
    double speed_mps = 0.0;        ///< forward speed command
    double yawRate_radps = 0.0;    ///< yaw-rate command, counter-clockwise
    double crossTrack_m = 0.0;     ///< signed distance from the current leg, left of it positive
    double headingError_rad = 0.0; ///< leg direction minus yaw
    std::size_t leg = 0;           ///< index of the leg being driven (waypoint leg -> leg + 1)
    double distanceDone_m = 0.0;   ///< path length completed up to the projection on the current leg
    FollowerMode mode = FollowerMode::Following;
};

class PARKBOT_CORE_EXPORT PathFollower {
public:
    /// waypoints: at least two distinct points, local metres. Throws parkbot::Error otherwise or on
    /// invalid parameters.
    PathFollower(std::vector<Point2> waypoints, const FollowerParameters& parameters = {});

    /// One control step from the current pose estimate.
    GuidanceOutput update(Point2 position_m, double yaw_rad);
    /// Continue from a given leg (resuming after a pickup or a pause starts where it left off).
    void resumeAt(std::size_t leg);

    std::size_t legCount() const { return waypoints_.size() - 1; }
    double pathLength_m() const { return cumulative_m_.back(); }
    bool done() const { return mode_ == FollowerMode::Done; }
    const std::vector<Point2>& waypoints() const { return waypoints_; }
    const FollowerParameters& parameters() const { return p_; }

private:
    bool cornerNeedsPointTurn(std::size_t leg) const;

    std::vector<Point2> waypoints_;
    std::vector<double> cumulative_m_;
    FollowerParameters p_;
    std::size_t leg_ = 0;
    FollowerMode mode_ = FollowerMode::Following;
};

} // namespace parkbot::guidance
