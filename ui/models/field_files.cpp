#include "parkbot/ui/models/field_files.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/field/field_builder.hpp"

#include <QFile>
#include <QFileInfo>
#include <QMimeData>
#include <QUrl>

#include <algorithm>
#include <functional>

namespace parkbot::ui::models {

namespace {

// Problems that leave nothing to edit: the coordinates themselves cannot be placed.
bool isUnplaceable(const Problem& p)
{
    static const char* const kCodes[] = {"needs-origin", "implausible-lon-lat", "bad-coordinate", "not-lon-lat",
                                         "no-boundary"};
    return p.severity == Severity::Error
        && std::any_of(std::begin(kCodes), std::end(kCodes), [&](const char* c) { return p.code == c; });
}

QString problemLine(const Problem& p)
{
    return QString::fromUtf8(severityName(p.severity)) + QStringLiteral(": ") + QString::fromStdString(describe(p));
}

Ring openRing(const RawRing& raw, const std::function<Point2(const std::array<double, 2>&)>& toLocal)
{
    Ring ring;
    for (const auto& c : raw.coords)
        ring.push_back(toLocal(c));
    if (ring.size() >= 2 && ring.front() == ring.back())
        ring.pop_back();
    return ring;
}

} // namespace

QStringList FieldFiles::openSuffixes()
{
    return {QStringLiteral("geojson"), QStringLiteral("json"), QStringLiteral("kml"), QStringLiteral("gml"),
            QStringLiteral("xml")};
}

QString FieldFiles::openFilter()
{
    return tr("Field files (*.geojson *.json *.kml *.gml *.xml);;GeoJSON (*.geojson *.json);;KML (*.kml);;"
              "GML (*.gml *.xml);;OpenMower map (*.json);;All files (*)");
}

QString FieldFiles::saveFilter()
{
    return tr("GeoJSON (*.geojson);;KML (*.kml);;OpenMower map (*.json)");
}

std::optional<FieldFormat> FieldFiles::saveFormatFor(const QString& path, const QString& selectedFilter)
{
    if (selectedFilter.contains(QLatin1String("*.geojson")))
        return FieldFormat::GeoJson;
    if (selectedFilter.contains(QLatin1String("*.kml")))
        return FieldFormat::Kml;
    if (selectedFilter.contains(QLatin1String("*.json")))
        return FieldFormat::OpenMower;
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("geojson"))
        return FieldFormat::GeoJson;
    if (suffix == QLatin1String("kml"))
        return FieldFormat::Kml;
    if (suffix == QLatin1String("json"))
        return FieldFormat::OpenMower; // a plain .json is what OpenMower calls map.json
    return std::nullopt;
}

QString FieldFiles::withSuffixFor(const QString& path, FieldFormat format)
{
    if (isFieldFileName(path))
        return path;
    switch (format) {
    case FieldFormat::GeoJson: return path + QStringLiteral(".geojson");
    case FieldFormat::Kml: return path + QStringLiteral(".kml");
    case FieldFormat::OpenMower: return path + QStringLiteral(".json");
    case FieldFormat::Gml: return path + QStringLiteral(".gml");
    }
    return path;
}

Field FieldFiles::asSavedGeoJson(const Field& field)
{
    try {
        FieldBuildResult back = buildFields(readGeoJson(writeGeoJson({field})), {});
        if (back.ok() && back.fields.size() == 1)
            return std::move(back.fields.front());
    } catch (const std::exception&) {
    }
    return field;
}

bool FieldFiles::isFieldFileName(const QString& path)
{
    return openSuffixes().contains(QFileInfo(path).suffix().toLower());
}

QString FieldFiles::fieldFileFromMime(const QMimeData* mime, QString* error)
{
    const auto fail = [&](const QString& why) {
        if (error)
            *error = why;
        return QString();
    };
    if (!mime || !mime->hasUrls())
        return fail(tr("Only field files can be dropped here."));
    const QList<QUrl> urls = mime->urls();
    if (urls.size() != 1)
        return fail(tr("Drop one field file at a time (%n files dropped).", nullptr, static_cast<int>(urls.size())));
    if (!urls.front().isLocalFile())
        return fail(tr("%1 is not a local file.").arg(urls.front().toString()));
    const QString path = urls.front().toLocalFile();
    if (!isFieldFileName(path))
        return fail(tr("%1 is not a field file (GeoJSON, KML, GML or OpenMower map.json).")
                        .arg(QFileInfo(path).fileName()));
    if (error)
        error->clear();
    return path;
}

OpenedField FieldFiles::open(const QString& path, GeoPoint fallbackOrigin)
{
    OpenedField out;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        out.error = tr("%1: cannot open the file (%2).").arg(path, file.errorString());
        return out;
    }
    const QByteArray bytes = file.readAll();
    const std::string content(bytes.constData(), static_cast<std::size_t>(bytes.size()));
    if (content.find_first_not_of(" \t\r\n") == std::string::npos) {
        out.error = tr("%1: the file is empty.").arg(path);
        return out;
    }
    try {
        const FieldFormat format = detectFieldFormat(path.toStdString(), content);
        return fromDocument(readFieldDocument(format, content), format, path, fallbackOrigin);
    } catch (const Error& e) {
        out.error = tr("%1: %2").arg(path, QString::fromUtf8(e.what()));
        return out;
    }
}

OpenedField FieldFiles::fromGeoJson(const std::string& geojson, const QString& what)
{
    try {
        return fromDocument(readGeoJson(geojson), FieldFormat::GeoJson, what, GeoPoint{});
    } catch (const Error& e) {
        OpenedField out;
        out.error = tr("%1: %2").arg(what, QString::fromUtf8(e.what()));
        return out;
    }
}

OpenedField FieldFiles::fromDocument(const RawFieldDocument& doc, FieldFormat format, const QString& what,
                                     GeoPoint fallbackOrigin)
{
    OpenedField out;
    out.format = format;
    FieldBuildOptions options;
    if (doc.kind == CoordinateKind::LocalMetres && !doc.datum) {
        options.localOrigin = fallbackOrigin;
        out.notes << tr("The file gives local metres without an origin: placed around the map's origin "
                        "(%1, %2).")
                         .arg(fallbackOrigin.lat_deg, 0, 'f', 7)
                         .arg(fallbackOrigin.lon_deg, 0, 'f', 7);
    }
    FieldBuildResult result = buildFields(doc, options);
    const auto implausible = [](const Problem& p) { return p.code == "implausible-lon-lat"; };
    if (!options.localOrigin && std::any_of(result.problems.begin(), result.problems.end(), implausible)) {
        // "Degrees" spanning kilometres are local metres (f2c-test_ring.json): the same
        // answer as `parkbot field check --local-origin`, around the map's origin.
        options.localOrigin = fallbackOrigin;
        result = buildFields(doc, options);
        out.notes << tr("The coordinates are too large for degrees: read as local metres around the map's origin "
                        "(%1, %2).")
                         .arg(fallbackOrigin.lat_deg, 0, 'f', 7)
                         .arg(fallbackOrigin.lon_deg, 0, 'f', 7);
    }
    for (const Problem& p : result.problems)
        if (isUnplaceable(p)) {
            out.error = tr("%1: %2").arg(what, QString::fromStdString(describe(p)));
            return out;
        }

    if (!result.fields.empty()) {
        const Field& field = result.fields.front();
        out.state.name = field.name();
        out.state.origin = field.frame().origin();
        out.state.boundary = field.boundary();
        out.state.obstacles = field.obstacles();
        if (result.fields.size() > 1)
            out.notes << tr("The file holds %1 fields; the first, '%2', is opened.")
                             .arg(result.fields.size())
                             .arg(QString::fromStdString(field.name()));
        // What the checker changed (obstacles dropped, merged, clipped) is in the geometry
        // now and will not show again: say it once.
        for (const Problem& p : result.problems)
            out.notes << problemLine(p);
        out.ok = true;
        return out;
    }

    // The checker refused the geometry: open the rings as the file gives them so the
    // draft's own check shows the problems on the map.
    const RawPolygon& b = doc.boundaries.front();
    GeoPoint origin{};
    if (options.localOrigin)
        origin = *options.localOrigin;
    else if (doc.kind == CoordinateKind::LocalMetres && doc.datum)
        origin = *doc.datum;
    else {
        double minLon = 1e9, maxLon = -1e9, minLat = 1e9, maxLat = -1e9;
        for (const auto& c : b.outer.coords) {
            minLon = std::min(minLon, c[0]);
            maxLon = std::max(maxLon, c[0]);
            minLat = std::min(minLat, c[1]);
            maxLat = std::max(maxLat, c[1]);
        }
        origin = GeoPoint{0.5 * (minLat + maxLat), 0.5 * (minLon + maxLon), 0.0};
    }
    const bool local = doc.kind == CoordinateKind::LocalMetres || options.localOrigin.has_value();
    const LocalFrame frame(origin);
    const auto toLocal = [&](const std::array<double, 2>& c) {
        return local ? Point2{c[0], c[1]} : frame.toLocal2(GeoPoint{c[1], c[0], origin.height_m});
    };
    out.state.name = !b.name.empty() ? b.name : doc.name;
    out.state.origin = origin;
    out.state.boundary = openRing(b.outer, toLocal);
    for (std::size_t h = 0; h < b.holes.size(); ++h)
        out.state.obstacles.push_back({"hole " + std::to_string(h + 1), openRing(b.holes[h], toLocal)});
    for (const RawPolygon& o : doc.obstacles)
        out.state.obstacles.push_back({o.name, openRing(o.outer, toLocal)});
    out.notes << tr("The field has errors; it is opened as the file gives it so they can be fixed.");
    if (doc.boundaries.size() > 1)
        out.notes << tr("The file holds %1 boundaries; the first is opened.").arg(doc.boundaries.size());
    out.ok = true;
    return out;
}

QString FieldFiles::save(const QString& path, FieldFormat format, const Field& field)
{
    if (format == FieldFormat::Gml)
        return tr("%1: GML is read only here; save as GeoJSON, KML or OpenMower map.json.").arg(path);
    try {
        saveFieldFile(path.toStdString(), format, {field});
    } catch (const Error& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace parkbot::ui::models
