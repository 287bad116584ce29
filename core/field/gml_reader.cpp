// GML polygons (GML 2 outerBoundaryIs/coordinates as in Fields2Cover's test1.xml, and
// GML 3 exterior/posList). Read only.
#include "parkbot/field/field_io.hpp"
#include "xml_support.hpp"

namespace parkbot {
namespace {

using detail::child;

// GML 3 with an EPSG URN uses the CRS's own axis order: latitude first for EPSG:4326/4258.
bool latitudeFirst(const std::string& srsName)
{
    return srsName.find("urn:ogc:def:crs:EPSG::4326") != std::string::npos
        || srsName.find("urn:ogc:def:crs:EPSG::4258") != std::string::npos
        || srsName.find("opengis.net/def/crs/EPSG/0/4326") != std::string::npos;
}

RawRing gmlRing(const pugi::xml_node& boundary, bool swapAxes, const std::string& where)
{
    RawRing ring;
    ring.where = where;
    ring.mustBeClosed = true; // GML LinearRing: first and last positions coincide
    const pugi::xml_node lr = child(boundary, "LinearRing");
    if (!lr)
        throw Error(where + ": no <LinearRing>");
    if (const pugi::xml_node coords = child(lr, "coordinates")) {
        ring.coords = detail::parseCoordinateTuples(coords.child_value(), where);
    } else if (const pugi::xml_node pos = child(lr, "posList")) {
        const int dim = pos.attribute("srsDimension").as_int(2);
        ring.coords = detail::parsePosList(pos.child_value(), dim, where);
    } else {
        std::string flat;
        for (pugi::xml_node p : lr.children())
            if (detail::isNamed(p, "pos"))
                flat += std::string(p.child_value()) + " ";
        if (flat.empty())
            throw Error(where + ": LinearRing without coordinates, posList or pos");
        ring.coords = detail::parsePosList(flat, 2, where);
    }
    if (swapAxes)
        for (auto& c : ring.coords)
            std::swap(c[0], c[1]);
    return ring;
}

} // namespace

RawFieldDocument readGml(const std::string& content)
{
    const pugi::xml_document xml = detail::parseXml(content, "GML");
    RawFieldDocument doc;
    doc.format = "gml";
    doc.kind = CoordinateKind::LonLat;
    std::vector<pugi::xml_node> polygons;
    detail::descendants(xml, "Polygon", polygons);
    for (std::size_t i = 0; i < polygons.size(); ++i) {
        const pugi::xml_node poly = polygons[i];
        const std::string srs = poly.attribute("srsName").value();
        // The polygon's owner (e.g. <Field id="boundary">) names it when it has an id.
        std::string name;
        for (pugi::xml_node p = poly.parent(); p && name.empty(); p = p.parent())
            name = p.attribute("id").value();
        const std::string where = "Polygon " + std::to_string(i) + (name.empty() ? "" : " ('" + name + "')");
        if (!srs.empty() && srs.find("4326") == std::string::npos && srs.find("4258") == std::string::npos
            && srs.find("CRS84") == std::string::npos)
            throw Error(where + ": coordinate system '" + srs
                        + "' is not supported (WGS84 / ETRS89 longitude-latitude: EPSG:4326, EPSG:4258)");
        if (srs.find("4258") != std::string::npos)
            doc.problems.push_back({Severity::Info, "etrs89", where,
                                    "ETRS89 (EPSG:4258) read as WGS84: they differ by well under a metre in Europe"});
        const bool swap = latitudeFirst(srs);
        pugi::xml_node outer = child(poly, "outerBoundaryIs");
        if (!outer)
            outer = child(poly, "exterior");
        if (!outer)
            throw Error(where + ": Polygon without outerBoundaryIs / exterior");
        RawPolygon rp;
        rp.name = name;
        rp.outer = gmlRing(outer, swap, where + " exterior");
        std::size_t h = 0;
        for (pugi::xml_node inner : poly.children())
            if (detail::isNamed(inner, "innerBoundaryIs") || detail::isNamed(inner, "interior"))
                rp.holes.push_back(gmlRing(inner, swap, where + " interior " + std::to_string(h++)));
        doc.boundaries.push_back(std::move(rp));
    }
    return doc;
}

} // namespace parkbot
