// GeoJSON (RFC 7946) fields: reading and writing.
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"

#include "json_support.hpp"

#include <cmath>
#include <sstream>

namespace parkbot {
namespace {

using nlohmann::json;
using detail::anyMember;
using detail::objectMember;
using detail::parseJson;
using detail::stringProperty;

RawRing readRing(const json& ring, const std::string& where)
{
    if (!ring.is_array())
        throw Error(where + ": a ring must be an array of positions");
    RawRing out;
    out.where = where;
    out.mustBeClosed = true;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const json& pos = ring[i];
        if (!pos.is_array() || pos.size() < 2 || !pos[0].is_number() || !pos[1].is_number())
            throw Error(where + ": vertex " + std::to_string(i) + " is not a position [x, y]");
        out.coords.push_back({pos[0].get<double>(), pos[1].get<double>()});
    }
    return out;
}

RawPolygon readPolygon(const json& rings, const std::string& where, const std::string& name)
{
    if (!rings.is_array() || rings.empty())
        throw Error(where + ": a Polygon needs at least one ring");
    RawPolygon poly;
    poly.name = name;
    poly.outer = readRing(rings[0], where + " ring 0");
    for (std::size_t r = 1; r < rings.size(); ++r)
        poly.holes.push_back(readRing(rings[r], where + " ring " + std::to_string(r)));
    return poly;
}

/// GeometryCollections nest; deeper than this is not a field but an attack on the stack.
constexpr int kMaxGeometryNesting = 32;

void readGeometry(const json& geometry, const std::string& where, const std::string& name, const std::string& role,
                  RawFieldDocument& doc, int depth = 0)
{
    if (depth > kMaxGeometryNesting)
        throw Error((where.size() > 60 ? where.substr(0, 60) + "..." : where) + ": GeometryCollections nested deeper than "
                    + std::to_string(kMaxGeometryNesting) + " levels");
    if (!geometry.is_object())
        throw Error(where + ": geometry is missing or not an object");
    const std::string type = stringProperty(geometry, {"type"});
    std::vector<RawPolygon> polys;
    if (type == "Polygon") {
        polys.push_back(readPolygon(anyMember(geometry, "coordinates"), where, name));
    } else if (type == "MultiPolygon") {
        const json& all = anyMember(geometry, "coordinates");
        if (!all.is_array())
            throw Error(where + ": MultiPolygon coordinates must be an array of polygons");
        for (std::size_t i = 0; i < all.size(); ++i)
            polys.push_back(readPolygon(all[i], where + " polygon " + std::to_string(i),
                                        all.size() > 1 ? name + " " + std::to_string(i + 1) : name));
    } else if (type == "GeometryCollection") {
        const json& geoms = anyMember(geometry, "geometries");
        if (!geoms.is_array())
            throw Error(where + ": GeometryCollection without a \"geometries\" array");
        for (std::size_t i = 0; i < geoms.size(); ++i)
            readGeometry(geoms[i], where + " geometry " + std::to_string(i), name, role, doc, depth + 1);
        return;
    } else {
        doc.problems.push_back({Severity::Info, "ignored-geometry", where,
                                "geometry type '" + type + "' is not a polygon: ignored"});
        return;
    }
    for (RawPolygon& p : polys) {
        if (role == "obstacle")
            doc.obstacles.push_back(std::move(p));
        else
            doc.boundaries.push_back(std::move(p));
    }
}

void readFeature(const json& feature, std::size_t index, RawFieldDocument& doc)
{
    if (!feature.is_object())
        throw Error("feature " + std::to_string(index) + ": not a JSON object");
    const json& props = objectMember(feature, "properties");
    const std::string name = stringProperty(props, {"name", "Name", "NAME"});
    std::string where = "feature " + std::to_string(index);
    if (!name.empty())
        where += " ('" + name + "')";
    if (props.is_object() && props.contains("role") && !props["role"].is_string() && !props["role"].is_null())
        throw Error(where + ": role must be a string (\"boundary\" or \"obstacle\"), got " + props["role"].dump().substr(0, 40));
    std::string role = stringProperty(props, {"role"});
    if (!role.empty() && role != "boundary" && role != "obstacle")
        throw Error(where + ": unknown role '" + role + "' (expected \"boundary\" or \"obstacle\")");
    readGeometry(anyMember(feature, "geometry"), where, name, role, doc);
}

} // namespace

RawFieldDocument readGeoJson(const std::string& content)
{
    const json root = parseJson(content);
    if (!root.is_object())
        throw Error("GeoJSON: the top level must be an object");
    RawFieldDocument doc;
    doc.format = "geojson";
    doc.kind = CoordinateKind::LonLat;
    doc.name = stringProperty(objectMember(root, "properties"), {"name", "Name"});
    if (doc.name.empty())
        doc.name = stringProperty(root, {"name"});
    const std::string type = stringProperty(root, {"type"});
    if (type == "FeatureCollection") {
        const json& features = anyMember(root, "features");
        if (!features.is_array())
            throw Error("GeoJSON: FeatureCollection without a \"features\" array");
        for (std::size_t i = 0; i < features.size(); ++i)
            readFeature(features[i], i, doc);
    } else if (type == "Feature") {
        readFeature(root, 0, doc);
    } else if (type == "Polygon" || type == "MultiPolygon" || type == "GeometryCollection") {
        readGeometry(root, "geometry", "", "", doc);
    } else {
        throw Error("GeoJSON: unsupported top-level type '" + type + "' (FeatureCollection, Feature or Polygon)");
    }
    return doc;
}

namespace {

json ringToJson(const Field& field, const Ring& ring, bool ccw)
{
    Ring r = ring;
    orient(r, ccw);
    json coords = json::array();
    auto roundTo = [](double v) { return std::round(v * 1e9) / 1e9; };
    for (const GeoPoint& g : field.toGeo(r))
        coords.push_back({roundTo(g.lon_deg), roundTo(g.lat_deg)});
    coords.push_back(coords.front());
    return coords;
}

json feature(const std::string& role, const std::string& name, const std::string& fieldName, json rings)
{
    json props = {{"role", role}, {"name", name}};
    if (role == "obstacle")
        props["field"] = fieldName;
    return {{"type", "Feature"},
            {"properties", props},
            {"geometry", {{"type", "Polygon"}, {"coordinates", json::array({std::move(rings)})}}}};
}

} // namespace

std::string writeGeoJson(const std::vector<Field>& fields)
{
    json features = json::array();
    for (const Field& f : fields) {
        features.push_back(feature("boundary", f.name(), f.name(), ringToJson(f, f.boundary(), true)));
        for (const Obstacle& o : f.obstacles())
            features.push_back(feature("obstacle", o.name, f.name(), ringToJson(f, o.ring, true)));
    }
    json root = {{"type", "FeatureCollection"}, {"features", features}};
    if (fields.size() == 1)
        root["properties"] = {{"name", fields[0].name()}};
    return root.dump(1) + "\n";
}

} // namespace parkbot
