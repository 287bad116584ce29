#pragma once
// The geofence: the robot must be able to stop with its whole body inside the field and
// outside every obstacle. It checks the point where the robot would come to rest if it
// braked now (reaction time plus v^2 / 2a along its heading, with a small floor), against the
// free area shrunk by the body's half-width less a tolerance for localisation noise. The planner keeps lanes
// a half-width from edges, so a robot on its path has `tolerance_m` of slack.

#include "parkbot/core_export.hpp"
#include "parkbot/field/field.hpp"
#include "parkbot/geo/polygon_ops.hpp"

namespace parkbot::safety {

struct GeofenceParameters {
    double bodyHalfWidth_m = 0.25; ///< half the robot's width (its footprint radius to the side)
    double tolerance_m = 0.05;     ///< how far the body may poke out before it is a breach
    double decel_mps2 = 0.8;       ///< braking deceleration
    double reaction_s = 0.2;       ///< time from the check to the brakes acting
    /// Least look-ahead of a robot with any speed, however small: a robot stopped by the fence and
    /// released creeps on; told to go from rest it covers about 1/2 a t^2 within the reaction time
    /// and as much again braking (2 x 1/2 x 0.8 x 0.2^2 = 0.032 m). Without this floor it crept
    /// up to the allowed area's edge and the estimate's error carried the body past the tolerance.
    double minLookAhead_m = 0.03;
    /// Below this speed the look-ahead is checked both ways: at rest the estimated speed flickers
    /// around 0, and following its sign released a robot held at the fence whenever it dipped
    /// below 0 (geofence_bench: thousands of holds, the body 9 cm past the boundary).
    double eitherWayBelow_mps = 0.1;
    /// The stop point must clear the allowed area's edge by this many sigmas of the position
    /// estimate: the fence acts on the estimate, and the true body is off by its error
    /// (geofence_bench: without it the estimate's 1-3.5 cm carried 65 of 1000 bodies past the
    /// tolerance).
    double uncertaintySigmas = 2.0;
};

struct GeofenceCheck {
    bool breach = false;
    Point2 stopPoint_m;       ///< where the robot would stop if it braked now
    double stoppingDistance_m = 0.0;
    double clearance_m = 0.0; ///< distance of the stop point from the allowed area's edge; < 0 outside
};

class PARKBOT_CORE_EXPORT Geofence {
public:
    /// Throws parkbot::Error when the margins leave no allowed area or a parameter is invalid.
    Geofence(const Field& field, const GeofenceParameters& parameters = {});

    /// position_m: robot reference point; yaw_rad: heading (ENU, ccw from east); speed_mps: forward
    /// (signed). A speed of exactly 0 checks the point itself (a position test, as for the true
    /// pose); any other speed looks ahead at least minLookAhead_m in its direction, and below
    /// eitherWayBelow_mps both ways. positionSigma_m: the estimate's 1-sigma position uncertainty
    /// (0 for a true pose); the stop point must clear the edge by uncertaintySigmas of it.
    GeofenceCheck check(Point2 position_m, double yaw_rad, double speed_mps, double positionSigma_m = 0.0) const;
    const PolygonSet& allowedArea() const { return allowed_; }

private:
    /// Distance of p from the allowed area's edge; < 0 outside.
    double clearanceOf(Point2 p) const;

    GeofenceParameters p_;
    PolygonSet allowed_;
};

} // namespace parkbot::safety
