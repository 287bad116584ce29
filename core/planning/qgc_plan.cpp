// The plan as a QGroundControl `.plan` mission (plan_export.hpp). Format as QGroundControl's
// MissionController / GeoFenceController / RallyPointController save it (file version 1,
// mission version 2, geofence version 2, rally points version 2).
#include "parkbot/planning/plan_export.hpp"

#include "text_file.hpp"

#include <nlohmann/json.hpp>

namespace parkbot::planning {
namespace {

using nlohmann::json;

constexpr int kMavCmdNavWaypoint = 16;
constexpr int kMavFrameGlobalRelativeAlt = 3;
constexpr int kMavTypeGroundRover = 10;
constexpr int kAltitudeModeRelative = 1; // QGroundControl's QGroundControlQmlGlobal::AltitudeModeRelative

// A field ring as QGroundControl polygon vertices [lat, lon] (open ring).
json fencePolygon(const Field& field, const Ring& ring, bool inclusion)
{
    json vertices = json::array();
    for (const GeoPoint& g : field.toGeo(ring))
        vertices.push_back(json::array({g.lat_deg, g.lon_deg}));
    if (vertices.size() > 1 && vertices.front() == vertices.back())
        vertices.erase(vertices.end() - 1);
    return json{{"inclusion", inclusion}, {"polygon", vertices}, {"version", 1}};
}

} // namespace

std::string qgcPlanJson(const Field& field, const CoveragePlan& plan, const QgcPlanOptions& options)
{
    json items = json::array();
    int jumpId = 1;
    for (const GeoPoint& g : plan.waypoints_geo) {
        items.push_back(json{{"type", "SimpleItem"},
                             {"autoContinue", true},
                             {"command", kMavCmdNavWaypoint},
                             {"doJumpId", jumpId++},
                             {"frame", kMavFrameGlobalRelativeAlt},
                             {"params", json::array({0, 0, 0, nullptr, g.lat_deg, g.lon_deg, options.altitude_m})},
                             {"Altitude", options.altitude_m},
                             {"AltitudeMode", kAltitudeModeRelative},
                             {"AMSLAltAboveTerrain", nullptr}});
    }
    const GeoPoint home = field.frame().toGeo2(plan.start);
    json polygons = json::array();
    polygons.push_back(fencePolygon(field, field.boundary(), true));
    for (const Obstacle& o : field.obstacles())
        polygons.push_back(fencePolygon(field, o.ring, false));
    const json doc{
        {"fileType", "Plan"},
        {"version", 1},
        {"groundStation", "Parkbot"},
        {"mission",
         {{"version", 2},
          {"firmwareType", options.firmwareType},
          {"vehicleType", kMavTypeGroundRover},
          {"cruiseSpeed", options.cruiseSpeed_mps},
          {"hoverSpeed", options.cruiseSpeed_mps},
          {"globalPlanAltitudeMode", kAltitudeModeRelative},
          {"plannedHomePosition", json::array({home.lat_deg, home.lon_deg, field.frame().origin().height_m})},
          {"items", items}}},
        {"geoFence", {{"version", 2}, {"circles", json::array()}, {"polygons", polygons}}},
        {"rallyPoints", {{"version", 2}, {"points", json::array()}}}};
    return doc.dump(1) + "\n";
}

void writeQgcPlan(const std::string& path, const Field& field, const CoveragePlan& plan, const QgcPlanOptions& options)
{
    detail::writeTextFileAtomically(path, qgcPlanJson(field, plan, options));
}

} // namespace parkbot::planning
