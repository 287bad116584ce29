// OpenMower map.json: "areas" with properties.type mow / nav / obstacle and outlines
// as local x/y metres. The file has no datum of its own; Parkbot writes one ("datum":
// {"lat","lon"}) and reads it back, otherwise --local-origin is needed.
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"

#include "json_support.hpp"

namespace parkbot {

using nlohmann::json;

RawFieldDocument readOpenMower(const std::string& content)
{
    const json root = detail::parseJson(content);
    const json& areas = detail::anyMember(root, "areas");
    if (!areas.is_array())
        throw Error("OpenMower map: expected an object with an \"areas\" array");
    RawFieldDocument doc;
    doc.format = "openmower";
    doc.kind = CoordinateKind::LocalMetres;
    if (root.contains("datum")) {
        const json& d = root["datum"];
        GeoPoint datum;
        if (!detail::numberMember(d, "lat", datum.lat_deg) || !detail::numberMember(d, "lon", datum.lon_deg))
            throw Error("OpenMower map: \"datum\" must be {\"lat\": degrees, \"lon\": degrees}");
        detail::numberMember(d, "height_m", datum.height_m);
        doc.datum = datum;
    }
    std::size_t navAreas = 0;
    for (std::size_t i = 0; i < areas.size(); ++i) {
        const json& a = areas[i];
        const json& props = detail::objectMember(a, "properties");
        const std::string type = detail::stringProperty(props, {"type"});
        const std::string name = detail::stringProperty(props, {"name"});
        const std::string where = "area " + std::to_string(i) + " (" + (name.empty() ? "" : "'" + name + "', ") + type + ")";
        if (type == "nav") {
            ++navAreas;
            continue;
        }
        if (type != "mow" && type != "obstacle")
            throw Error(where + ": unknown area type '" + type + "' (mow, nav or obstacle)");
        const json& outline = detail::anyMember(a, "outline");
        if (!outline.is_array())
            throw Error(where + ": \"outline\" must be an array of {x, y}");
        RawPolygon poly;
        poly.name = name.empty() ? (type == "mow" ? "mow area " : "obstacle ") + std::to_string(i) : name;
        poly.outer.where = where;
        poly.outer.mustBeClosed = false; // outlines are implicitly closed
        for (std::size_t k = 0; k < outline.size(); ++k) {
            const json& p = outline[k];
            double x = 0, y = 0;
            if (!detail::numberMember(p, "x", x) || !detail::numberMember(p, "y", y))
                throw Error(where + ": outline point " + std::to_string(k) + " is not {\"x\": m, \"y\": m}");
            poly.outer.coords.push_back({x, y});
        }
        (type == "mow" ? doc.boundaries : doc.obstacles).push_back(std::move(poly));
    }
    if (navAreas > 0)
        doc.problems.push_back({Severity::Info, "nav-areas", "",
                                std::to_string(navAreas) + " navigation-only areas ignored (not lawn to clean)"});
    return doc;
}

namespace {

json outlineOf(const Ring& ring)
{
    Ring r = ring;
    orient(r, true);
    json out = json::array();
    for (Point2 p : r)
        out.push_back({{"x", p.x}, {"y", p.y}});
    return out;
}

} // namespace

std::string writeOpenMower(const std::vector<Field>& fields)
{
    if (fields.empty())
        throw Error("OpenMower map: nothing to write (no field)");
    // One datum for the whole map: every field is re-expressed in the first one's frame.
    const LocalFrame& frame = fields[0].frame();
    json areas = json::array();
    auto reexpress = [&](const Field& f, const Ring& ring) {
        Ring r;
        for (const GeoPoint& g : f.toGeo(ring))
            r.push_back(frame.toLocal2(g));
        return r;
    };
    for (const Field& f : fields) {
        areas.push_back({{"properties", {{"name", f.name()}, {"type", "mow"}}}, {"outline", outlineOf(reexpress(f, f.boundary()))}});
        for (const Obstacle& o : f.obstacles())
            areas.push_back({{"properties", {{"name", o.name}, {"type", "obstacle"}}}, {"outline", outlineOf(reexpress(f, o.ring))}});
    }
    const GeoPoint d = frame.origin();
    json root = {{"areas", areas}, {"datum", {{"lat", d.lat_deg}, {"lon", d.lon_deg}, {"height_m", d.height_m}}}};
    return root.dump(1) + "\n";
}

} // namespace parkbot
