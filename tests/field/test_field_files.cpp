// Every shared field file loads (or is refused with the right message); areas against
// independent computations; round trips through every writable format.
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_builder.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/geo/polygon_ops.hpp"
#include "test_data.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/PolygonArea.hpp>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>

using namespace parkbot;

namespace {

const GeoPoint kGardenOrigin{47.0, 8.0, 0.0};

FieldBuildResult load(const QString& relative, std::optional<GeoPoint> origin = std::nullopt)
{
    FieldBuildOptions options;
    options.localOrigin = origin;
    return loadFieldFile(test::sharedData(relative).toStdString(), options);
}

bool hasCode(const FieldBuildResult& r, const std::string& code)
{
    return std::any_of(r.problems.begin(), r.problems.end(), [&](const Problem& p) { return p.code == code; });
}

// Geodesic area of a GeoJSON ring (lon, lat pairs) on the WGS84 ellipsoid.
double geodesicArea_m2(const QJsonArray& ring)
{
    GeographicLib::PolygonArea poly(GeographicLib::Geodesic::WGS84());
    for (qsizetype i = 0; i + 1 < ring.size(); ++i) // the closing vertex is repeated
        poly.AddPoint(ring[i].toArray()[1].toDouble(), ring[i].toArray()[0].toDouble());
    double perimeter = 0, area = 0;
    poly.Compute(false, true, perimeter, area);
    return area;
}

// The shortcut that yields the brief's 44.87 m^2: an equirectangular projection on a sphere of
// radius 6378137 m around the ring's mean latitude, then the shoelace formula.
double sphericalEquirectangularArea_m2(const QJsonArray& ring)
{
    constexpr double radius_m = 6378137.0;
    constexpr double degToRad = 3.14159265358979323846 / 180.0;
    const qsizetype n = ring.size() - 1; // the closing vertex is repeated
    double meanLat_deg = 0;
    for (qsizetype i = 0; i < n; ++i)
        meanLat_deg += ring[i].toArray()[1].toDouble() / double(n);
    double twiceArea = 0;
    for (qsizetype i = 0; i < n; ++i) {
        const QJsonArray a = ring[i].toArray(), b = ring[i + 1].toArray();
        const double xa = a[0].toDouble() * degToRad * radius_m * std::cos(meanLat_deg * degToRad);
        const double xb = b[0].toDouble() * degToRad * radius_m * std::cos(meanLat_deg * degToRad);
        twiceArea += xa * b[1].toDouble() * degToRad * radius_m - xb * a[1].toDouble() * degToRad * radius_m;
    }
    return std::abs(twiceArea) / 2;
}

QJsonObject readJson(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

// Largest distance between corresponding vertices of two field lists, metres (geodesic).
double worstVertexDistance_m(const std::vector<Field>& a, const std::vector<Field>& b)
{
    double worst = 0;
    auto compare = [&](const Field& fa, const Ring& ra, const Field& fb, const Ring& rb) {
        if (ra.size() != rb.size())
            return 1e9;
        Ring ccwA = ra, ccwB = rb;
        orient(ccwA, true);
        orient(ccwB, true);
        const auto ga = fa.toGeo(ccwA), gb = fb.toGeo(ccwB);
        double w = 0;
        for (std::size_t i = 0; i < ga.size(); ++i)
            w = std::max(w, geodesicDistance_m(ga[i], gb[i]));
        return w;
    };
    if (a.size() != b.size())
        return 1e9;
    for (std::size_t i = 0; i < a.size(); ++i) {
        worst = std::max(worst, compare(a[i], a[i].boundary(), b[i], b[i].boundary()));
        if (a[i].obstacles().size() != b[i].obstacles().size())
            return 1e9;
        for (std::size_t k = 0; k < a[i].obstacles().size(); ++k)
            worst = std::max(worst, compare(a[i], a[i].obstacles()[k].ring, b[i], b[i].obstacles()[k].ring));
    }
    return worst;
}

} // namespace

class TestFieldFiles : public QObject {
    Q_OBJECT
private slots:
    void everySharedFieldLoadsOrIsRefused_data();
    void everySharedFieldLoadsOrIsRefused();
    void paperFieldArea();
    void fields2CoverParcelArea();
    void gmlParcelMatchesItsStatedArea();
    void openMowerAreasMatchTheirPolygons();
    void roundTrips_data();
    void roundTrips();
    void syntaxErrorsSayWhere();
    void missingAndEmptyFiles();
    void regressionJsonLibraryErrorsBecomeErrors();
    void regressionHostileFilesAreRefusedNotCrashed();
};

void TestFieldFiles::everySharedFieldLoadsOrIsRefused_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("withOrigin");
    QTest::addColumn<int>("fields");
    QTest::addColumn<QString>("errorCode");
    QTest::newRow("paper") << "fields/paper-trial-field.geojson" << false << 1 << "";
    QTest::newRow("demo park") << "fields/demo-park.geojson" << false << 1 << "";
    QTest::newRow("f2c test") << "fields/f2c-test.json" << false << 1 << "";
    QTest::newRow("f2c two cells") << "fields/f2c-test_2_cell.json" << false << 2 << "";
    QTest::newRow("f2c gml") << "fields/f2c-test1.xml" << false << 1 << "";
    QTest::newRow("f2c strips (open rings)") << "fields/f2c-strips.geojson" << false << 0 << "ring-not-closed";
    QTest::newRow("f2c ring, no origin") << "fields/f2c-test_ring.json" << false << 0 << "implausible-lon-lat";
    QTest::newRow("f2c ring, origin") << "fields/f2c-test_ring.json" << true << 1 << "";
    QTest::newRow("openmower, no origin") << "fields/openmower-garden-map.json" << false << 0 << "needs-origin";
    QTest::newRow("openmower, origin") << "fields/openmower-garden-map.json" << true << 6 << "";
}

void TestFieldFiles::everySharedFieldLoadsOrIsRefused()
{
    QFETCH(QString, file);
    QFETCH(bool, withOrigin);
    QFETCH(int, fields);
    QFETCH(QString, errorCode);
    const auto r = load(file, withOrigin ? std::optional<GeoPoint>(kGardenOrigin) : std::nullopt);
    if (errorCode.isEmpty()) {
        QVERIFY(r.ok());
    } else {
        QVERIFY(!r.ok());
        QVERIFY2(hasCode(r, errorCode.toStdString()), qPrintable(errorCode));
    }
    QCOMPARE(static_cast<int>(r.fields.size()), fields);
}

void TestFieldFiles::paperFieldArea()
{
    const QString path = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    const auto r = load(QStringLiteral("fields/paper-trial-field.geojson"));
    QVERIFY(r.ok());
    const Field& f = r.fields[0];
    QCOMPARE(f.boundary().size(), std::size_t(4));
    QCOMPARE(f.obstacles().size(), std::size_t(1));
    QCOMPARE(f.obstacles()[0].ring.size(), std::size_t(3));
    // Independent: GeographicLib's geodesic polygon area on the ellipsoid.
    const QJsonArray features = readJson(path)[QStringLiteral("features")].toArray();
    const double boundaryGeodesic = geodesicArea_m2(
        features[0].toObject()[QStringLiteral("geometry")].toObject()[QStringLiteral("coordinates")].toArray()[0].toArray());
    const double obstacleGeodesic = std::abs(geodesicArea_m2(
        features[1].toObject()[QStringLiteral("geometry")].toObject()[QStringLiteral("coordinates")].toArray()[0].toArray()));
    qInfo("paper field: boundary %.4f m^2 (geodesic %.4f), net %.4f m^2", f.boundaryArea_m2(), boundaryGeodesic,
          f.area_m2());
    QVERIFY(std::abs(f.boundaryArea_m2() - boundaryGeodesic) < 0.01);
    QVERIFY(std::abs(f.area_m2() - (boundaryGeodesic - obstacleGeodesic)) < 0.01);
    // The brief's 44.87 m^2 is the spherical (R = 6378137 m) figure; on WGS84 the lawn is
    // 44.79 m^2 (docs/file-formats.md explains the 0.18 % difference).
    QVERIFY(std::abs(f.boundaryArea_m2() - 44.79) < 0.01);
    const double spherical = sphericalEquirectangularArea_m2(
        features[0].toObject()[QStringLiteral("geometry")].toObject()[QStringLiteral("coordinates")].toArray()[0].toArray());
    QVERIFY2(std::abs(spherical - 44.87) < 0.01, qPrintable(QString::number(spherical, 'f', 4)));
}

void TestFieldFiles::fields2CoverParcelArea()
{
    const auto r = load(QStringLiteral("fields/f2c-test.json"));
    QVERIFY(r.ok());
    const double ha = r.fields[0].area_m2() / 1e4;
    QVERIFY2(std::abs(ha - 3.58) < 0.0358, qPrintable(QString::number(ha)));
}

void TestFieldFiles::gmlParcelMatchesItsStatedArea()
{
    // f2c-test1.xml states area="17.2581" (ha) on its <Field>.
    const auto r = load(QStringLiteral("fields/f2c-test1.xml"));
    QVERIFY(r.ok());
    const double ha = r.fields[0].area_m2() / 1e4;
    QVERIFY2(std::abs(ha - 17.2581) < 0.01 * 17.2581, qPrintable(QString::number(ha)));
    QCOMPARE(r.fields[0].name(), std::string("boundary"));
}

void TestFieldFiles::openMowerAreasMatchTheirPolygons()
{
    // Independent shoelace over the file's own outlines (read here with QJson).
    const QJsonArray areas = readJson(test::sharedData(QStringLiteral("fields/openmower-garden-map.json")))[QStringLiteral("areas")].toArray();
    std::vector<double> mowAreas;
    for (const auto& a : areas) {
        const QJsonObject o = a.toObject();
        if (o[QStringLiteral("properties")].toObject()[QStringLiteral("type")].toString() != QLatin1String("mow"))
            continue;
        const QJsonArray outline = o[QStringLiteral("outline")].toArray();
        double twice = 0;
        for (qsizetype i = 0; i < outline.size(); ++i) {
            const QJsonObject p = outline[i].toObject(), q = outline[(i + 1) % outline.size()].toObject();
            twice += p[QStringLiteral("x")].toDouble() * q[QStringLiteral("y")].toDouble()
                - q[QStringLiteral("x")].toDouble() * p[QStringLiteral("y")].toDouble();
        }
        mowAreas.push_back(std::abs(twice) / 2);
    }
    const auto r = load(QStringLiteral("fields/openmower-garden-map.json"), kGardenOrigin);
    QVERIFY(r.ok());
    QCOMPARE(r.fields.size(), mowAreas.size());
    for (std::size_t i = 0; i < mowAreas.size(); ++i) {
        const Field& f = r.fields[i];
        const bool cut = std::any_of(r.problems.begin(), r.problems.end(), [&](const Problem& p) {
            return p.code == "obstacle-crosses-boundary" && p.message.find("'" + f.name() + "'") != std::string::npos;
        });
        if (cut) // obstacles crossing the outline were cut out of it
            QVERIFY(f.boundaryArea_m2() < mowAreas[i]);
        else
            QVERIFY2(std::abs(f.boundaryArea_m2() - mowAreas[i]) < 1e-9 * mowAreas[i] + 1e-9,
                     qPrintable(QStringLiteral("%1: %2 vs %3").arg(QString::fromStdString(f.name())).arg(f.boundaryArea_m2()).arg(mowAreas[i])));
    }
}

void TestFieldFiles::roundTrips_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("format");
    for (const char* file : {"fields/paper-trial-field.geojson", "fields/demo-park.geojson", "fields/f2c-test.json",
                             "fields/f2c-test_2_cell.json", "fields/f2c-test1.xml"})
        for (const char* format : {"kml", "geojson", "openmower"})
            QTest::newRow((std::string(file) + " via " + format).c_str()) << file << format;
}

void TestFieldFiles::roundTrips()
{
    QFETCH(QString, file);
    QFETCH(QString, format);
    const auto original = load(file);
    QVERIFY(original.ok());
    QTemporaryDir dir;
    const std::string out = dir.filePath(QStringLiteral("field.") + format).toStdString();
    saveFieldFile(out, fieldFormatFromName(format.toStdString()), original.fields);
    const auto once = loadFieldFile(out);
    QVERIFY2(once.ok(), once.problems.empty() ? "" : describe(once.problems[0]).c_str());
    // ... and back to GeoJSON.
    const std::string back = dir.filePath(QStringLiteral("back.geojson")).toStdString();
    saveFieldFile(back, FieldFormat::GeoJson, once.fields);
    const auto twice = loadFieldFile(back);
    QVERIFY(twice.ok());
    const double worst = worstVertexDistance_m(original.fields, twice.fields);
    QVERIFY2(worst < 1e-3, qPrintable(QStringLiteral("worst vertex moved %1 m").arg(worst)));
    for (std::size_t i = 0; i < original.fields.size(); ++i) {
        QCOMPARE(twice.fields[i].name(), original.fields[i].name());
        // Vertices move by at most ~0.1 mm (9 decimals), so the area by at most that times the perimeter.
        const double tolerance_m2 = 1e-4 * perimeter_m(original.fields[i].boundary()) + 1e-6;
        const double diff = std::abs(twice.fields[i].area_m2() - original.fields[i].area_m2());
        QVERIFY2(diff < tolerance_m2, qPrintable(QStringLiteral("area changed by %1 m^2").arg(diff)));
    }
}

void TestFieldFiles::syntaxErrorsSayWhere()
{
    try {
        readGeoJson("{\n  \"type\": \"FeatureCollection\",\n  \"features\": [ oops ]\n}");
        QFAIL("no exception");
    } catch (const Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("line 3")), e.what());
    }
    try {
        readKml("<kml><Document><Placemark></Document></kml>");
        QFAIL("no exception");
    } catch (const Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("line 1")), e.what());
    }
    QVERIFY_THROWS_EXCEPTION(Error, readGeoJson(R"({"type":"Feature","properties":{"role":"lake"},"geometry":{"type":"Polygon","coordinates":[]}})"));
    QVERIFY_THROWS_EXCEPTION(Error, readGeoJson(R"({"type":"Polygon","coordinates":[[[0,0],[1,"x"],[1,1],[0,0]]]})"));
    QVERIFY_THROWS_EXCEPTION(Error, readOpenMower(R"({"areas":[{"properties":{"type":"lake"},"outline":[]}]})"));
}

void TestFieldFiles::missingAndEmptyFiles()
{
    QTemporaryDir dir;
    const QString missing = dir.filePath(QStringLiteral("nope.geojson"));
    try {
        loadFieldFile(missing.toStdString());
        QFAIL("no exception");
    } catch (const Error& e) {
        QVERIFY(QString::fromUtf8(e.what()).contains(missing));
    }
    QFile empty(dir.filePath(QStringLiteral("empty.geojson")));
    QVERIFY(empty.open(QIODevice::WriteOnly));
    empty.close();
    QVERIFY_THROWS_EXCEPTION(Error, loadFieldFile(empty.fileName().toStdString()));
}

// Found by fuzz_field: nlohmann-json throws out_of_range (not parse_error) for number
// literals beyond a double, and type_error for members of an unexpected type; both
// escaped the readers and terminated the process.
void TestFieldFiles::regressionJsonLibraryErrorsBecomeErrors()
{
    const std::string huge = "{\"type\":\"Polygon\",\"coordinates\":[[[1" + std::string(400, '0') + ",0]]]}";
    for (const std::string& text : {huge, std::string(R"({"areas":[{"outline":[{"x":1)") + std::string(400, '9') + "}]}]}"})
        for (auto reader : {&readGeoJson, &readOpenMower}) {
            try {
                reader(text);
                QFAIL("accepted");
            } catch (const Error& e) {
                QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("not valid JSON")), e.what());
            }
        }
    // Members of the wrong type read as absent, with the readers' own messages.
    QVERIFY_THROWS_EXCEPTION(Error, readGeoJson(R"({"type":5})"));
    QVERIFY_THROWS_EXCEPTION(Error, readGeoJson(R"({"type":"FeatureCollection","features":[7]})"));
    const auto oddGeometry = readGeoJson(R"({"type":"Feature","geometry":{"type":[1]}})");
    QVERIFY(oddGeometry.boundaries.empty());
    QCOMPARE(oddGeometry.problems.size(), std::size_t(1));
    QCOMPARE(oddGeometry.problems[0].code, std::string("ignored-geometry"));
    QVERIFY_THROWS_EXCEPTION(Error, readGeoJson(R"({"type":"GeometryCollection","geometries":3})"));
    QVERIFY_THROWS_EXCEPTION(Error, readOpenMower(R"({"areas":[{"properties":{"type":"mow"},"outline":[{"x":"1","y":2}]}]})"));
    QVERIFY_THROWS_EXCEPTION(Error, readOpenMower(R"({"areas":[],"datum":{"lat":"north"}})"));
    const auto props = readGeoJson(R"({"type":"Feature","properties":[1,2],"geometry":{"type":"Polygon","coordinates":[[[0,0],[1,0],[1,1],[0,0]]]}})");
    QCOMPARE(props.boundaries.size(), std::size_t(1));
}

// Found by a bad-input audit of the command line: each of these crashed `parkbot field check`
// (a stack overflow, Clipper's own exception through std::terminate) or silently dropped an
// obstacle.
void TestFieldFiles::regressionHostileFilesAreRefusedNotCrashed()
{
    // 20 000 nested GeometryCollections: refused at a depth of 32, not a stack overflow.
    std::string deep;
    for (int i = 0; i < 20000; ++i)
        deep += R"({"type":"GeometryCollection","geometries":[)";
    deep += R"({"type":"Polygon","coordinates":[[[0,0],[0.0001,0],[0.0001,0.0001],[0,0]]]})";
    for (int i = 0; i < 20000; ++i)
        deep += "]}";
    try {
        readGeoJson(deep);
        QFAIL("20 000 nested GeometryCollections accepted");
    } catch (const Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("nested deeper than 32 levels")), e.what());
        QVERIFY2(std::strlen(e.what()) < 200, e.what());
    }
    // 200 000 nested KML folders around one placemark: found, without recursion.
    std::string kml = R"(<?xml version="1.0"?><kml xmlns="http://www.opengis.net/kml/2.2"><Document>)";
    for (int i = 0; i < 200000; ++i)
        kml += "<Folder>";
    kml += "<Placemark><name>deep</name><Polygon><outerBoundaryIs><LinearRing><coordinates>8,47 8.0001,47 "
           "8.0001,47.0001 8,47</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>";
    for (int i = 0; i < 200000; ++i)
        kml += "</Folder>";
    kml += "</Document></kml>";
    const RawFieldDocument doc = readKml(kml);
    QCOMPARE(doc.boundaries.size(), std::size_t(1));
    QCOMPARE(doc.boundaries[0].name, std::string("deep"));

    // A role that is not a string used to read as "boundary": the obstacle became a second field.
    for (const char* role : {"true", "5", R"(["obstacle"])"}) {
        const std::string text = std::string(R"({"type":"FeatureCollection","features":[)")
            + R"({"type":"Feature","properties":{"name":"lawn"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[0.001,0],[0.001,0.001],[0,0]]]}},)"
            + R"({"type":"Feature","properties":{"name":"sign","role":)" + role
            + R"(},"geometry":{"type":"Polygon","coordinates":[[[0.0002,0.0001],[0.0003,0.0001],[0.0003,0.0002],[0.0002,0.0001]]]}}]})";
        try {
            readGeoJson(text);
            QFAIL(qPrintable(QStringLiteral("role %1 accepted").arg(QString::fromUtf8(role))));
        } catch (const Error& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("feature 1 ('sign'): role must be a string")), e.what());
        }
    }

    // Local metres far out (1e300, 1e13 m: typos) are refused with the vertex, before Clipper sees them.
    for (const double far : {1e300, 1e13, -2e4}) {
        RawFieldDocument raw;
        raw.format = "geojson";
        raw.kind = CoordinateKind::LocalMetres;
        RawPolygon p;
        p.outer.where = "feature 0 ring 0";
        p.outer.coords = {{0, 0}, {10, 0}, {far, 10}, {0, 10}};
        raw.boundaries.push_back(p);
        FieldBuildOptions options;
        options.localOrigin = kGardenOrigin;
        const FieldBuildResult r = buildFields(raw, options);
        QVERIFY(!r.ok());
        QVERIFY(hasCode(r, "implausible-local-metres"));
        const auto it = std::find_if(r.problems.begin(), r.problems.end(),
                                     [](const Problem& pr) { return pr.code == "implausible-local-metres"; });
        QVERIFY2(it->where == "feature 0 ring 0" && it->message.find("vertex 2") != std::string::npos, it->message.c_str());
        QVERIFY2(it->message.size() < 160, it->message.c_str());
    }
    // The polygon operations themselves refuse such a coordinate with the core's exception.
    QVERIFY_THROWS_EXCEPTION(Error, unionOf({Ring{{0, 0}, {1e300, 0}, {0, 1}}}));
}

int runFieldFileTests(int argc, char** argv)
{
    TestFieldFiles t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_field_files.moc"
