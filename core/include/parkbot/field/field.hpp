#pragma once
// A field: the lawn to clean. A boundary polygon and the obstacles inside it (no-go
// areas: trees, benches, beds), in a local ENU frame around the field's origin, with
// the WGS84 view derived through that frame. A Field is always valid: it is only
// built by buildFields() (field_builder.hpp), which checks and normalises the input.

#include "parkbot/core_export.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/geo/polygon.hpp"

#include <string>
#include <vector>

namespace parkbot {

struct Obstacle {
    std::string name;
    Ring ring; ///< local ENU metres, clockwise (a hole of the field)
};

class PARKBOT_CORE_EXPORT Field {
public:
    /// boundary: local ENU metres, counter-clockwise; obstacles: clockwise, inside the
    /// boundary, disjoint. Not checked here: use buildFields() for untrusted input.
    Field(std::string name, LocalFrame frame, Ring boundary, std::vector<Obstacle> obstacles);

    const std::string& name() const { return name_; }
    const LocalFrame& frame() const { return frame_; }
    const Ring& boundary() const { return boundary_; }
    const std::vector<Obstacle>& obstacles() const { return obstacles_; }

    /// Boundary area minus obstacle areas, m^2.
    double area_m2() const;
    /// Area inside the boundary alone, m^2.
    double boundaryArea_m2() const;
    /// The free area as one polygon with holes (boundary and obstacle rings).
    PolygonWithHoles polygon() const;

    /// A local ring in WGS84 (vertices at the origin's height).
    std::vector<GeoPoint> toGeo(const Ring& ring) const;

private:
    std::string name_;
    LocalFrame frame_;
    Ring boundary_;
    std::vector<Obstacle> obstacles_;
};

} // namespace parkbot
