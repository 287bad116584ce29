#pragma once
// The geofence: the robot must be able to stop with its whole body inside the field and
// outside every obstacle. It checks the point where the robot would come to rest if it
// braked now (reaction time plus v^2 / 2a along its heading), against the free area shrunk
// by the body's half-width less a tolerance for localisation noise. The planner keeps lanes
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

    /// position_m: robot reference point; yaw_rad: heading (ENU, ccw from east); speed_mps: forward (signed).
    GeofenceCheck check(Point2 position_m, double yaw_rad, double speed_mps) const;
    const PolygonSet& allowedArea() const { return allowed_; }

private:
    GeofenceParameters p_;
    PolygonSet allowed_;
};

} // namespace parkbot::safety
