// KML fields (Google Earth): Placemarks with Polygons, reading and writing.
#include "parkbot/field/field_io.hpp"
#include "xml_support.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace parkbot {
namespace detail {

namespace {
std::vector<double> parseNumbers(const std::string& text, char separator, const std::string& where)
{
    std::vector<double> values;
    const char* p = text.c_str();
    while (*p) {
        while (*p && (std::isspace(static_cast<unsigned char>(*p)) || *p == separator))
            ++p;
        if (!*p)
            break;
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(p, &end);
        if (end == p) {
            std::string token(p, std::strcspn(p, " \t\r\n,"));
            throw Error(where + ": '" + token + "' is not a number");
        }
        values.push_back(v);
        p = end;
    }
    return values;
}
} // namespace

std::vector<std::array<double, 2>> parseCoordinateTuples(const std::string& text, const std::string& where)
{
    std::vector<std::array<double, 2>> out;
    std::istringstream in(text);
    std::string tuple;
    while (in >> tuple) {
        const auto values = parseNumbers(tuple, ',', where);
        if (values.size() < 2 || values.size() > 3)
            throw Error(where + ": coordinate tuple '" + tuple + "' is not x,y or x,y,z");
        out.push_back({values[0], values[1]});
    }
    return out;
}

std::vector<std::array<double, 2>> parsePosList(const std::string& text, int dimension, const std::string& where)
{
    const auto values = parseNumbers(text, ' ', where);
    if (dimension < 2 || values.size() % static_cast<std::size_t>(dimension) != 0)
        throw Error(where + ": posList has " + std::to_string(values.size()) + " numbers, not a multiple of its dimension "
                    + std::to_string(dimension));
    std::vector<std::array<double, 2>> out;
    for (std::size_t i = 0; i < values.size(); i += static_cast<std::size_t>(dimension))
        out.push_back({values[i], values[i + 1]});
    return out;
}

} // namespace detail

namespace {

using detail::child;

RawRing kmlRing(const pugi::xml_node& boundaryIs, const std::string& where)
{
    RawRing ring;
    ring.where = where;
    ring.mustBeClosed = true; // KML 2.2: "the first and last coordinates must be the same"
    const pugi::xml_node coords = child(child(boundaryIs, "LinearRing"), "coordinates");
    if (!coords)
        throw Error(where + ": LinearRing without <coordinates>");
    ring.coords = detail::parseCoordinateTuples(coords.child_value(), where);
    return ring;
}

std::string kmlRole(const pugi::xml_node& placemark)
{
    for (pugi::xml_node data : child(placemark, "ExtendedData").children())
        if (detail::isNamed(data, "Data") && std::string(data.attribute("name").value()) == "role")
            return child(data, "value").child_value();
    return {};
}

} // namespace

RawFieldDocument readKml(const std::string& content)
{
    const pugi::xml_document xml = detail::parseXml(content, "KML");
    RawFieldDocument doc;
    doc.format = "kml";
    doc.kind = CoordinateKind::LonLat;
    std::vector<pugi::xml_node> placemarks;
    detail::descendants(xml, "Placemark", placemarks);
    if (const pugi::xml_node d = child(child(xml, "kml"), "Document"))
        doc.name = child(d, "name").child_value();
    for (std::size_t i = 0; i < placemarks.size(); ++i) {
        const pugi::xml_node pm = placemarks[i];
        const std::string name = child(pm, "name").child_value();
        const std::string role = kmlRole(pm);
        std::string where = "Placemark " + std::to_string(i) + (name.empty() ? "" : " ('" + name + "')");
        if (!role.empty() && role != "boundary" && role != "obstacle")
            throw Error(where + ": unknown role '" + role + "' (expected boundary or obstacle)");
        std::vector<pugi::xml_node> polygons;
        detail::descendants(pm, "Polygon", polygons);
        if (polygons.empty()) {
            doc.problems.push_back({Severity::Info, "ignored-geometry", where, "no Polygon: ignored"});
            continue;
        }
        for (std::size_t k = 0; k < polygons.size(); ++k) {
            const std::string pw = polygons.size() > 1 ? where + " Polygon " + std::to_string(k) : where;
            RawPolygon poly;
            poly.name = polygons.size() > 1 ? name + " " + std::to_string(k + 1) : name;
            const pugi::xml_node outer = child(polygons[k], "outerBoundaryIs");
            if (!outer)
                throw Error(pw + ": Polygon without <outerBoundaryIs>");
            poly.outer = kmlRing(outer, pw + " outerBoundaryIs");
            std::size_t h = 0;
            for (pugi::xml_node inner : polygons[k].children())
                if (detail::isNamed(inner, "innerBoundaryIs"))
                    poly.holes.push_back(kmlRing(inner, pw + " innerBoundaryIs " + std::to_string(h++)));
            (role == "obstacle" ? doc.obstacles : doc.boundaries).push_back(std::move(poly));
        }
    }
    return doc;
}

namespace {

std::string escapeXml(const std::string& s)
{
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

void writePlacemark(std::ostringstream& s, const Field& field, const std::string& name, const std::string& role,
                    const Ring& ring)
{
    Ring r = ring;
    orient(r, true);
    const std::vector<GeoPoint> geo = field.toGeo(r);
    s << "  <Placemark>\n    <name>" << escapeXml(name) << "</name>\n"
      << "    <ExtendedData><Data name=\"role\"><value>" << role << "</value></Data>"
      << "<Data name=\"field\"><value>" << escapeXml(field.name()) << "</value></Data></ExtendedData>\n"
      << "    <Polygon><outerBoundaryIs><LinearRing><coordinates>\n";
    s.setf(std::ios::fixed);
    s.precision(9);
    for (std::size_t i = 0; i <= geo.size(); ++i) {
        const GeoPoint& g = geo[i % geo.size()];
        s << "      " << g.lon_deg << ',' << g.lat_deg << ",0\n";
    }
    s << "    </coordinates></LinearRing></outerBoundaryIs></Polygon>\n  </Placemark>\n";
}

} // namespace

std::string writeKml(const std::vector<Field>& fields)
{
    std::ostringstream s;
    s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n"
      << "  <name>" << escapeXml(fields.size() == 1 ? fields[0].name() : std::string("Parkbot fields")) << "</name>\n";
    for (const Field& f : fields) {
        writePlacemark(s, f, f.name(), "boundary", f.boundary());
        for (const Obstacle& o : f.obstacles())
            writePlacemark(s, f, o.name, "obstacle", o.ring);
    }
    s << "</Document>\n</kml>\n";
    return s.str();
}

} // namespace parkbot
