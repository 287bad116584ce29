// The editor's QtCore side: the draft checked by the core on every change, problems located
// on rings and vertices (also straight from the core), the problems table model (checked by
// QAbstractItemModelTester), field files of every shared format, and drag-and-drop names.
#include "parkbot/field/field_io.hpp"
#include "parkbot/ui/models/field_draft.hpp"
#include "parkbot/ui/models/field_files.hpp"
#include "parkbot/ui/models/problem_list_model.hpp"
#include "test_data.hpp"

#include <QAbstractItemModelTester>
#include <QFile>
#include <QMimeData>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include <cmath>

using namespace parkbot;
using namespace parkbot::ui::models;

namespace {

const GeoPoint kOrigin{48.137, 11.575, 520.0};

Ring square(double x0, double y0, double size)
{
    return {{x0, y0}, {x0 + size, y0}, {x0 + size, y0 + size}, {x0, y0 + size}};
}

// Files store no height: compare horizontal positions at the field origin's height.
GeoPoint atHeight(GeoPoint g, const Field& f)
{
    g.height_m = f.frame().origin().height_m;
    return g;
}

const DraftProblem* find(const FieldDraft& d, const std::string& code)
{
    for (const DraftProblem& p : d.problems())
        if (p.problem.code == code)
            return &p;
    return nullptr;
}

} // namespace

class TestFieldModels : public QObject {
    Q_OBJECT
private slots:
    void draftIsCheckedOnEveryChange();
    void selfIntersectionIsLocatedOnTheRing();
    void obstacleProblemsNameTheObstacle();
    void coreLocationsCountVerticesAsGiven();
    void problemModelFollowsTheDraft();
    void opensEverySharedFormat();
    void refusedGeometryOpensAsGiven();
    void writableFormatsRoundTrip();
    void dropAcceptsOneFieldFile();
};

void TestFieldModels::draftIsCheckedOnEveryChange()
{
    FieldDraft draft(kOrigin);
    QVERIFY(!draft.isValid());
    QVERIFY(find(draft, "no-boundary"));
    QSignalSpy validity(&draft, &FieldDraft::validityChanged);
    QSignalSpy stats(&draft, &FieldDraft::statsChanged);
    draft.setRing(RingRef::boundary(), square(0, 0, 10));
    QVERIFY(draft.isValid());
    QCOMPARE(validity.count(), 1);
    QCOMPARE(stats.count(), 1);
    QVERIFY(std::abs(draft.area_m2() - 100.0) < 1e-9);
    QVERIFY(std::abs(draft.perimeter_m() - 40.0) < 1e-9);
    draft.insertObstacle(0, Obstacle{"bench", square(2, 2, 2)});
    QVERIFY(draft.isValid());
    QVERIFY(std::abs(draft.area_m2() - 96.0) < 1e-6);
    QCOMPARE(draft.toField()->obstacles().size(), std::size_t(1));
    QCOMPARE(draft.toField()->obstacles()[0].name, std::string("bench"));
    QVERIFY(std::abs(draft.toField()->frame().origin().lat_deg - kOrigin.lat_deg) < 1e-12);
    draft.removeObstacle(0);
    QVERIFY(std::abs(draft.area_m2() - 100.0) < 1e-9);
}

void TestFieldModels::selfIntersectionIsLocatedOnTheRing()
{
    FieldDraft draft(kOrigin);
    // A bow tie: edge 1-2 crosses edge 3-0 at (5, 5).
    draft.setRing(RingRef::boundary(), {{0, 0}, {10, 0}, {0, 10}, {10, 10}});
    QVERIFY(!draft.isValid());
    const DraftProblem* p = find(draft, "self-intersection");
    QVERIFY(p);
    QCOMPARE(p->problem.severity, Severity::Error);
    QVERIFY(p->ring && p->ring->isBoundary());
    QVERIFY(p->edge && p->otherEdge);
    QCOMPARE(std::min(*p->edge, *p->otherEdge), 1);
    QCOMPARE(std::max(*p->edge, *p->otherEdge), 3);
    QVERIFY(p->at_m);
    QVERIFY(std::abs(p->at_m->x - 5.0) < 1e-9 && std::abs(p->at_m->y - 5.0) < 1e-9);
    QCOMPARE(ProblemListModel::locationText(draft, *p), QStringLiteral("Boundary, edge 1-2 crosses edge 3-0"));
    // Fixing the ring clears it.
    draft.setRing(RingRef::boundary(), square(0, 0, 10));
    QVERIFY(!find(draft, "self-intersection"));
    QVERIFY(draft.isValid());
}

void TestFieldModels::obstacleProblemsNameTheObstacle()
{
    FieldDraft draft(kOrigin);
    draft.setRing(RingRef::boundary(), square(0, 0, 10));
    draft.insertObstacle(0, Obstacle{"tree", square(2, 2, 1)});
    draft.insertObstacle(1, Obstacle{"far", square(50, 50, 2)});
    const DraftProblem* p = find(draft, "obstacle-outside");
    QVERIFY(p);
    QCOMPARE(p->problem.severity, Severity::Warning);
    QVERIFY(p->ring && *p->ring == RingRef::obstacle(1));
    QVERIFY(p->at_m && std::abs(p->at_m->x - 51.0) < 1e-9 && std::abs(p->at_m->y - 51.0) < 1e-9);
    QCOMPARE(draft.ringLabel(RingRef::obstacle(1)), QStringLiteral("Obstacle 2 'far'"));
    // A bow-tie obstacle: located on obstacle 0.
    draft.setRing(RingRef::obstacle(0), {{2, 2}, {4, 2}, {2, 4}, {4, 4}});
    p = find(draft, "self-intersection");
    QVERIFY(p && p->ring && *p->ring == RingRef::obstacle(0));
}

void TestFieldModels::coreLocationsCountVerticesAsGiven()
{
    // Straight through the core: a repeated vertex before the crossing shifts the core's
    // internal indices, but locations count the ring as the file gives it.
    RawFieldDocument doc;
    doc.kind = CoordinateKind::LocalMetres;
    RawPolygon b;
    b.outer.coords = {{0, 0}, {0, 0}, {10, 0}, {0, 10}, {10, 10}, {0, 0}};
    b.outer.where = "ring A";
    doc.boundaries.push_back(b);
    FieldBuildOptions options;
    options.localOrigin = kOrigin;
    const FieldBuildResult r = buildFields(doc, options);
    const Problem* cross = nullptr;
    const Problem* dup = nullptr;
    for (const Problem& p : r.problems) {
        if (p.code == "self-intersection")
            cross = &p;
        if (p.code == "duplicate-vertices")
            dup = &p;
    }
    QVERIFY(cross && dup);
    QCOMPARE(dup->location.vertex.value(), std::size_t(1));
    // Kept vertices 0,2,3,4 (as given): edge 1-2 of the kept ring is raw edge 2, edge 3-0 is raw 4.
    QCOMPARE(std::min(*cross->location.edge, *cross->location.otherEdge), std::size_t(2));
    QCOMPARE(std::max(*cross->location.edge, *cross->location.otherEdge), std::size_t(4));
    QVERIFY(cross->location.at_m);
    // An unclosed ring names its last vertex.
    RawFieldDocument open = doc;
    open.boundaries[0].outer.coords = {{0, 0}, {10, 0}, {10, 10}};
    const FieldBuildResult r2 = buildFields(open, options);
    QVERIFY(!r2.problems.empty());
    QCOMPARE(r2.problems[0].code, std::string("ring-not-closed"));
    QCOMPARE(r2.problems[0].location.vertex.value(), std::size_t(2));
}

void TestFieldModels::problemModelFollowsTheDraft()
{
    FieldDraft draft(kOrigin);
    ProblemListModel model(&draft);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 1); // no boundary yet
    draft.setRing(RingRef::boundary(), {{0, 0}, {10, 0}, {0, 10}, {10, 10}});
    QVERIFY(model.rowCount() >= 1);
    QCOMPARE(model.data(model.index(0, ProblemListModel::SeverityColumn)).toString(), QStringLiteral("Error"));
    QVERIFY(model.data(model.index(0, ProblemListModel::LocationColumn)).toString().startsWith(QStringLiteral("Boundary")));
    QVERIFY(model.data(model.index(0, ProblemListModel::MessageColumn)).toString().contains(QStringLiteral("intersects")));
    QCOMPARE(model.data(model.index(0, 0), ProblemListModel::CodeRole).toString(), QStringLiteral("self-intersection"));
    QCOMPARE(model.data(model.index(0, 0), ProblemListModel::SeverityRole).toInt(), int(Severity::Error));
    draft.setRing(RingRef::boundary(), square(0, 0, 10));
    QCOMPARE(model.rowCount(), 0);
    draft.insertObstacle(0, Obstacle{"far", square(50, 50, 2)});
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(model.data(model.index(0, 0)).toString(), QStringLiteral("Warning"));
}

void TestFieldModels::opensEverySharedFormat()
{
    struct Case {
        const char* file;
        FieldFormat format;
    };
    const Case cases[] = {{"fields/demo-park.geojson", FieldFormat::GeoJson},
                          {"fields/paper-trial-field.geojson", FieldFormat::GeoJson},
                          {"fields/f2c-test1.xml", FieldFormat::Gml},
                          {"fields/openmower-garden-map.json", FieldFormat::OpenMower},
                          {"fields/f2c-test_ring.json", FieldFormat::GeoJson},
                          {"fields/f2c-test.json", FieldFormat::GeoJson},
                          {"fields/f2c-test_2_cell.json", FieldFormat::GeoJson}};
    for (const Case& c : cases) {
        const QString path = test::sharedData(QString::fromLatin1(c.file));
        QVERIFY(!path.isEmpty());
        const OpenedField opened = FieldFiles::open(path, kOrigin);
        QVERIFY2(opened.ok, qPrintable(opened.error));
        QCOMPARE(opened.format, c.format);
        QVERIFY2(opened.state.boundary.size() >= 3, c.file);
        FieldDraft draft(kOrigin);
        draft.setState(opened.state);
        QVERIFY2(draft.isValid(), c.file);
        // The same area as the core's own loader gives.
        FieldBuildOptions options;
        if (c.format == FieldFormat::OpenMower || QString::fromLatin1(c.file).contains(QLatin1String("test_ring")))
            options.localOrigin = kOrigin; // local metres without a datum
        const FieldBuildResult direct = loadFieldFile(path.toStdString(), options);
        QVERIFY(!direct.fields.empty());
        QVERIFY2(std::abs(draft.area_m2() - direct.fields[0].area_m2()) < 1e-6 * direct.fields[0].area_m2() + 1e-6, c.file);
    }
    // The local-metres file without a datum says where it was put.
    const OpenedField ring = FieldFiles::open(test::sharedData(QStringLiteral("fields/f2c-test_ring.json")), kOrigin);
    QVERIFY(!ring.notes.isEmpty());
    QVERIFY2(ring.notes.front().contains(QLatin1String("local metres")), qPrintable(ring.notes.front()));
    QVERIFY(std::abs(ring.state.origin.lat_deg - kOrigin.lat_deg) < 1e-12);
    // A file that is not there: an error naming it.
    const OpenedField missing = FieldFiles::open(QStringLiteral("/nonexistent/field.geojson"));
    QVERIFY(!missing.ok);
    QVERIFY(missing.error.contains(QLatin1String("/nonexistent/field.geojson")));
}

void TestFieldModels::refusedGeometryOpensAsGiven()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bowtie.geojson"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"name":"bow"},
        "geometry":{"type":"Polygon","coordinates":[[[11.575,48.137],[11.5752,48.137],[11.575,48.1372],
        [11.5752,48.1372],[11.575,48.137]]]}}]})");
    f.close();
    const OpenedField opened = FieldFiles::open(path, kOrigin);
    QVERIFY2(opened.ok, qPrintable(opened.error));
    QCOMPARE(opened.state.boundary.size(), std::size_t(4)); // the closing vertex dropped
    FieldDraft draft(kOrigin);
    draft.setState(opened.state);
    QVERIFY(!draft.isValid());
    QVERIFY(find(draft, "self-intersection"));
    // Garbage: a clear error with the file name and the parser's position.
    const QString bad = dir.filePath(QStringLiteral("bad.geojson"));
    QFile g(bad);
    QVERIFY(g.open(QIODevice::WriteOnly));
    g.write("{\"type\": \"FeatureCollection\", \"features\": [");
    g.close();
    const OpenedField broken = FieldFiles::open(bad, kOrigin);
    QVERIFY(!broken.ok);
    QVERIFY2(broken.error.startsWith(bad), qPrintable(broken.error));
}

void TestFieldModels::writableFormatsRoundTrip()
{
    FieldDraft draft(kOrigin);
    draft.setRing(RingRef::boundary(), {{-20.123, -15.456}, {20.5, -15.0}, {25.25, 18.75}, {-20.0, 15.0}});
    draft.insertObstacle(0, Obstacle{"oak", {{-5, -5}, {5, -5}, {0, 5.5}}});
    draft.setName("round trip");
    const Field field = *draft.toField();
    QTemporaryDir dir;
    for (const auto& [name, format] : {std::pair{"f.geojson", FieldFormat::GeoJson}, std::pair{"f.kml", FieldFormat::Kml},
                                       std::pair{"map.json", FieldFormat::OpenMower}}) {
        const QString path = dir.filePath(QString::fromLatin1(name));
        QCOMPARE(FieldFiles::saveFormatFor(path).value(), format);
        QVERIFY(FieldFiles::save(path, format, field).isEmpty());
        const OpenedField back = FieldFiles::open(path, kOrigin);
        QVERIFY2(back.ok, qPrintable(back.error));
        QCOMPARE(back.state.boundary.size(), field.boundary().size());
        QCOMPARE(back.state.obstacles.size(), std::size_t(1));
        const LocalFrame backFrame(back.state.origin);
        for (std::size_t i = 0; i < field.boundary().size(); ++i) {
            const Point2 p = field.frame().toLocal2(atHeight(backFrame.toGeo2(back.state.boundary[i]), field));
            QVERIFY2(distance_m(p, field.boundary()[i]) < 1e-3, name);
        }
        for (std::size_t i = 0; i < field.obstacles()[0].ring.size(); ++i) {
            const Point2 p = field.frame().toLocal2(atHeight(backFrame.toGeo2(back.state.obstacles[0].ring[i]), field));
            QVERIFY2(distance_m(p, field.obstacles()[0].ring[i]) < 1e-3, name);
        }
    }
    QVERIFY(!FieldFiles::saveFormatFor(QStringLiteral("x.gml")));
    // Regression (audit): "bigfield" typed in the GeoJSON filter was saved without a suffix, and
    // the Open dialog did not list it.
    QCOMPARE(FieldFiles::withSuffixFor(QStringLiteral("/d/bigfield"), FieldFormat::GeoJson), QStringLiteral("/d/bigfield.geojson"));
    QCOMPARE(FieldFiles::withSuffixFor(QStringLiteral("/d/park.v2"), FieldFormat::Kml), QStringLiteral("/d/park.v2.kml"));
    QCOMPARE(FieldFiles::withSuffixFor(QStringLiteral("/d/f.KML"), FieldFormat::Kml), QStringLiteral("/d/f.KML"));
    QCOMPARE(FieldFiles::withSuffixFor(QStringLiteral("/d/map.json"), FieldFormat::OpenMower), QStringLiteral("/d/map.json"));
    QVERIFY(FieldFiles::save(dir.filePath(QStringLiteral("x.gml")), FieldFormat::Gml, field).contains(QLatin1String("read only")));
    const QString unwritable = FieldFiles::save(QStringLiteral("/nonexistent/dir/f.geojson"), FieldFormat::GeoJson, field);
    QVERIFY(unwritable.contains(QLatin1String("/nonexistent/dir/f.geojson")));
}

void TestFieldModels::dropAcceptsOneFieldFile()
{
    QMimeData one;
    one.setUrls({QUrl::fromLocalFile(QStringLiteral("/data/park.kml"))});
    QString error;
    QCOMPARE(FieldFiles::fieldFileFromMime(&one, &error), QStringLiteral("/data/park.kml"));
    QVERIFY(error.isEmpty());
    QMimeData two;
    two.setUrls({QUrl::fromLocalFile(QStringLiteral("/a.geojson")), QUrl::fromLocalFile(QStringLiteral("/b.geojson"))});
    QVERIFY(FieldFiles::fieldFileFromMime(&two, &error).isEmpty());
    QVERIFY(error.contains(QLatin1String("one field file")));
    QMimeData text;
    text.setUrls({QUrl::fromLocalFile(QStringLiteral("/notes.txt"))});
    QVERIFY(FieldFiles::fieldFileFromMime(&text, &error).isEmpty());
    QVERIFY(error.contains(QLatin1String("notes.txt")));
    QMimeData web;
    web.setUrls({QUrl(QStringLiteral("https://example.org/park.geojson"))});
    QVERIFY(FieldFiles::fieldFileFromMime(&web, &error).isEmpty());
    QVERIFY(error.contains(QLatin1String("not a local file")));
    QMimeData plain;
    plain.setText(QStringLiteral("hello"));
    QVERIFY(FieldFiles::fieldFileFromMime(&plain, &error).isEmpty());
}

QTEST_GUILESS_MAIN(TestFieldModels)
#include "test_field_models.moc"
