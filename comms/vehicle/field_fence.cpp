#include "parkbot/comms/vehicle/field_fence.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/field/field_builder.hpp"
#include "parkbot/field/raw_field.hpp"

namespace parkbot::comms::vehicle {

namespace {

RawRing rawRing(const std::vector<GeoPoint>& ring, const std::string& where)
{
    RawRing r;
    r.where = where;
    r.mustBeClosed = false; // fence polygons are open rings
    for (const GeoPoint& g : ring)
        r.coords.push_back({g.lon_deg, g.lat_deg});
    return r;
}

} // namespace

FencePolygons fieldToFence(const Field& field)
{
    FencePolygons fence;
    fence.inclusion = field.toGeo(field.boundary());
    for (const Obstacle& o : field.obstacles())
        fence.exclusions.push_back(field.toGeo(o.ring));
    return fence;
}

Field fieldFromFence(const FencePolygons& fence, const std::string& name)
{
    RawFieldDocument doc;
    doc.name = name;
    doc.format = "mavlink-fence";
    RawPolygon boundary;
    boundary.name = name;
    boundary.outer = rawRing(fence.inclusion, "fence inclusion polygon");
    doc.boundaries.push_back(std::move(boundary));
    for (std::size_t i = 0; i < fence.exclusions.size(); ++i) {
        RawPolygon obstacle;
        obstacle.name = "exclusion " + std::to_string(i + 1);
        obstacle.outer = rawRing(fence.exclusions[i], "fence exclusion polygon " + std::to_string(i + 1));
        doc.obstacles.push_back(std::move(obstacle));
    }
    FieldBuildResult built = buildFields(doc);
    for (const Problem& p : built.problems)
        if (p.severity == Severity::Error)
            throw Error("fence: " + describe(p));
    if (built.fields.size() != 1)
        throw Error("fence: gives " + std::to_string(built.fields.size()) + " fields, expected one");
    return std::move(built.fields.front());
}

Field fieldAsTheRobotSeesIt(const Field& field)
{
    return fieldFromFence(itemsToFence(fenceToItems(fieldToFence(field))), field.name());
}

} // namespace parkbot::comms::vehicle
