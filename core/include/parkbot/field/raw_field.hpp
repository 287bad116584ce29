#pragma once
// What a field file says, before any checking: rings as the file gives them.
// Readers (field_io.hpp) produce a RawFieldDocument; buildFields() turns it into
// checked Fields.

#include "parkbot/field/problem.hpp"
#include "parkbot/geo/point.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace parkbot {

enum class CoordinateKind {
    LonLat,      ///< (longitude, latitude) in degrees, WGS84 (GeoJSON, KML, GML order)
    LocalMetres, ///< (east, north) in metres from an origin given elsewhere
};

struct RawRing {
    std::vector<std::array<double, 2>> coords; ///< as in the file, closing vertex included if present
    bool mustBeClosed = true;                  ///< the format requires first == last
    std::string where;                         ///< e.g. "feature 1 ('lawn') ring 0"
};

struct RawPolygon {
    std::string name;
    RawRing outer;
    std::vector<RawRing> holes; ///< obstacles when the polygon is a boundary
};

struct RawFieldDocument {
    std::string name;
    std::string format; ///< "geojson", "kml", "gml", "openmower"
    CoordinateKind kind = CoordinateKind::LonLat;
    std::optional<GeoPoint> datum; ///< origin stated by the file itself (OpenMower datum)
    std::vector<RawPolygon> boundaries;
    std::vector<RawPolygon> obstacles; ///< standalone obstacles, assigned to a boundary later
    std::vector<Problem> problems;     ///< format-level problems found while reading
};

} // namespace parkbot
