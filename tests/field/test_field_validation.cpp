// buildFields(): each problem gets its precise message; changes are reported.
#include "field_test_util.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/geo/polygon_ops.hpp"

#include <QTest>

#include <numbers>
#include <random>

using namespace parkbot;
using namespace parkbot::test;

namespace {

const GeoPoint kOrigin{37.3688, -122.0363, 0.0};

FieldBuildResult buildLocal(const QStringList& features)
{
    FieldBuildOptions options;
    options.localOrigin = kOrigin;
    return buildFields(readGeoJson(collectionJson(features)), options);
}

const Problem* findProblem(const FieldBuildResult& r, const std::string& code)
{
    for (const Problem& p : r.problems)
        if (p.code == code)
            return &p;
    return nullptr;
}

QString dump(const FieldBuildResult& r)
{
    QStringList lines;
    for (const Problem& p : r.problems)
        lines << QString::fromStdString(p.code + " | " + describe(p));
    return lines.join(QStringLiteral("\n"));
}

const Coords kSquare20{{0, 0}, {20, 0}, {20, 20}, {0, 20}};

} // namespace

class TestFieldValidation : public QObject {
    Q_OBJECT
private slots:
    void validSquareWithObstacle();
    void errorsNameTheProblem_data();
    void errorsNameTheProblem();
    void notClosedNamesBothVertices();
    void selfIntersectionNamesEdges();
    void plainMetresNeedAnOrigin();
    void duplicateVerticesDropped();
    void clockwiseBoundaryNormalised();
    void obstacleOutsideDropped();
    void obstacleCrossingCutOut();
    void overlappingObstaclesMerged();
    void obstacleSplittingFieldRefused();
    void obstacleCoveringFieldRefused();
    void largeFieldWarned();
    void polygonHolesAreObstacles();
    void randomFieldsStayConsistent();
};

void TestFieldValidation::validSquareWithObstacle()
{
    const auto r = buildLocal({featureJson("boundary", "lawn", ringJson(kSquare20)),
                               featureJson("obstacle", "tree", ringJson({{5, 5}, {7, 5}, {7, 7}, {5, 7}}))});
    QVERIFY2(r.ok(), qPrintable(dump(r)));
    QCOMPARE(r.fields.size(), std::size_t(1));
    const Field& f = r.fields[0];
    QCOMPARE(f.name(), std::string("lawn"));
    QVERIFY(std::abs(f.area_m2() - 396.0) < 1e-9);
    QCOMPARE(f.obstacles().size(), std::size_t(1));
    QVERIFY(signedArea_m2(f.boundary()) > 0);
    QVERIFY(signedArea_m2(f.obstacles()[0].ring) < 0);
    QVERIFY(r.problems.empty());
}

void TestFieldValidation::errorsNameTheProblem_data()
{
    QTest::addColumn<QString>("rings");
    QTest::addColumn<QString>("code");
    QTest::addColumn<QString>("text");
    QTest::newRow("two vertices") << ringJson({{0, 0}, {1, 0}}) << "too-few-vertices" << "2 distinct vertices";
    QTest::newRow("repeated vertices only") << ringJson({{0, 0}, {1, 0}, {1, 0}, {0, 0}}) << "too-few-vertices"
                                            << "at least 3";
    QTest::newRow("collinear") << ringJson({{0, 0}, {1, 1}, {2, 2}}) << "zero-area" << "no area";
    QTest::newRow("bow tie") << ringJson({{0, 0}, {10, 10}, {10, 0}, {0, 6}}) << "self-intersection" << "crosses";
    QTest::newRow("empty ring") << QStringLiteral("[]") << "too-few-vertices" << "no vertices";
}

void TestFieldValidation::errorsNameTheProblem()
{
    QFETCH(QString, rings);
    QFETCH(QString, code);
    QFETCH(QString, text);
    const auto r = buildLocal({featureJson("boundary", "bad", rings)});
    QVERIFY(!r.ok());
    const Problem* p = findProblem(r, code.toStdString());
    QVERIFY2(p, qPrintable(dump(r)));
    QCOMPARE(p->severity, Severity::Error);
    QVERIFY2(QString::fromStdString(p->message).contains(text), qPrintable(dump(r)));
    QCOMPARE(QString::fromStdString(p->where), QStringLiteral("feature 0 ('bad') ring 0"));
}

void TestFieldValidation::notClosedNamesBothVertices()
{
    const auto doc = readGeoJson(collectionJson({featureJson(
        "boundary", "open", ringJson({{-122.0363, 37.3688}, {-122.0362, 37.3688}, {-122.0362, 37.3689}}, false))}));
    const auto r = buildFields(doc);
    const Problem* p = findProblem(r, "ring-not-closed");
    QVERIFY2(p, qPrintable(dump(r)));
    const QString msg = QString::fromStdString(p->message);
    QVERIFY2(msg.contains(QStringLiteral("-122.03620000, 37.36890000")) && msg.contains(QStringLiteral("-122.03630000, 37.36880000")),
             qPrintable(msg));
}

void TestFieldValidation::selfIntersectionNamesEdges()
{
    const auto r = buildLocal({featureJson("boundary", "bow", ringJson({{0, 0}, {10, 10}, {10, 0}, {0, 6}}))});
    const Problem* p = findProblem(r, "self-intersection");
    QVERIFY(p);
    QVERIFY2(QString::fromStdString(p->message).contains(QStringLiteral("edge 0-1")), p->message.c_str());
    QVERIFY2(QString::fromStdString(p->message).contains(QStringLiteral("edge 2-3")), p->message.c_str());
    QVERIFY2(QString::fromStdString(p->message).contains(QStringLiteral("(3.750, 3.750)")), p->message.c_str());
}

void TestFieldValidation::plainMetresNeedAnOrigin()
{
    const std::string text = collectionJson({featureJson("boundary", "metres", ringJson(kSquare20))});
    const auto withoutOrigin = buildFields(readGeoJson(text));
    const Problem* p = findProblem(withoutOrigin, "implausible-lon-lat");
    QVERIFY2(p, qPrintable(dump(withoutOrigin)));
    QVERIFY(QString::fromStdString(p->message).contains(QStringLiteral("--local-origin")));
    const auto outOfRange = buildFields(readGeoJson(
        collectionJson({featureJson("boundary", "x", ringJson({{200, 0.01}, {200.001, 0.01}, {200.001, 0.02}}))})));
    QVERIFY(findProblem(outOfRange, "not-lon-lat") || findProblem(outOfRange, "implausible-lon-lat"));
    FieldBuildOptions options;
    options.localOrigin = kOrigin;
    const auto withOrigin = buildFields(readGeoJson(text), options);
    QVERIFY(withOrigin.ok());
    QCOMPARE(withOrigin.fields[0].frame().origin().lat_deg, kOrigin.lat_deg);
}

void TestFieldValidation::duplicateVerticesDropped()
{
    const auto r = buildLocal({featureJson("boundary", "dup", ringJson({{0, 0}, {20, 0}, {20, 0}, {20, 20}, {0, 20}, {0, 20}}))});
    QVERIFY(r.ok());
    QCOMPARE(r.fields[0].boundary().size(), std::size_t(4));
    const Problem* p = findProblem(r, "duplicate-vertices");
    QVERIFY(p);
    QCOMPARE(p->severity, Severity::Info);
    QVERIFY(QString::fromStdString(p->message).startsWith(QStringLiteral("2 ")));
}

void TestFieldValidation::clockwiseBoundaryNormalised()
{
    Coords cw(kSquare20.rbegin(), kSquare20.rend());
    const auto r = buildLocal({featureJson("boundary", "cw", ringJson(cw))});
    QVERIFY(r.ok());
    QVERIFY(signedArea_m2(r.fields[0].boundary()) > 0);
}

void TestFieldValidation::obstacleOutsideDropped()
{
    const auto r = buildLocal({featureJson("boundary", "lawn", ringJson(kSquare20)),
                               featureJson("obstacle", "far", ringJson({{30, 30}, {31, 30}, {31, 31}}))});
    QVERIFY(r.ok());
    QCOMPARE(r.fields[0].obstacles().size(), std::size_t(0));
    const Problem* p = findProblem(r, "obstacle-outside");
    QVERIFY(p);
    QCOMPARE(p->severity, Severity::Warning);
    QVERIFY(QString::fromStdString(p->message).contains(QStringLiteral("'far'")));
}

void TestFieldValidation::obstacleCrossingCutOut()
{
    const auto r = buildLocal({featureJson("boundary", "lawn", ringJson(kSquare20)),
                               featureJson("obstacle", "hedge", ringJson({{18, 5}, {22, 5}, {22, 9}, {18, 9}}))});
    QVERIFY2(r.ok(), qPrintable(dump(r)));
    QVERIFY(findProblem(r, "obstacle-crosses-boundary"));
    QCOMPARE(r.fields[0].obstacles().size(), std::size_t(0));
    QVERIFY2(std::abs(r.fields[0].area_m2() - (400.0 - 8.0)) < 1e-6, qPrintable(QString::number(r.fields[0].area_m2())));
    QVERIFY(signedArea_m2(r.fields[0].boundary()) > 0);
}

void TestFieldValidation::overlappingObstaclesMerged()
{
    const auto r = buildLocal({featureJson("boundary", "lawn", ringJson(kSquare20)),
                               featureJson("obstacle", "a", ringJson({{2, 2}, {6, 2}, {6, 6}, {2, 6}})),
                               featureJson("obstacle", "b", ringJson({{4, 4}, {8, 4}, {8, 8}, {4, 8}})),
                               featureJson("obstacle", "c", ringJson({{12, 12}, {14, 12}, {14, 14}}))});
    QVERIFY(r.ok());
    const auto& obstacles = r.fields[0].obstacles();
    QCOMPARE(obstacles.size(), std::size_t(2));
    const Problem* p = findProblem(r, "obstacles-merged");
    QVERIFY(p);
    QVERIFY2(QString::fromStdString(p->message).contains(QStringLiteral("a+b")), p->message.c_str());
    QVERIFY(std::abs(r.fields[0].area_m2() - (400.0 - 28.0 - 2.0)) < 1e-6);
    for (const auto& o : obstacles)
        QVERIFY(signedArea_m2(o.ring) < 0);
}

void TestFieldValidation::obstacleSplittingFieldRefused()
{
    const auto r = buildLocal({featureJson("boundary", "lawn", ringJson(kSquare20)),
                               featureJson("obstacle", "path", ringJson({{9, -1}, {11, -1}, {11, 21}, {9, 21}}))});
    QVERIFY(!r.ok());
    const Problem* p = findProblem(r, "field-split");
    QVERIFY2(p, qPrintable(dump(r)));
    QVERIFY(QString::fromStdString(p->message).contains(QStringLiteral("2 parts")));
}

void TestFieldValidation::obstacleCoveringFieldRefused()
{
    const auto r = buildLocal({featureJson("boundary", "lawn", ringJson(kSquare20)),
                               featureJson("obstacle", "all", ringJson({{-1, -1}, {21, -1}, {21, 21}, {-1, 21}}))});
    QVERIFY(!r.ok());
    QVERIFY2(findProblem(r, "no-free-area"), qPrintable(dump(r)));
}

void TestFieldValidation::largeFieldWarned()
{
    const auto r = buildLocal({featureJson("boundary", "huge", ringJson({{0, 0}, {1500, 0}, {1500, 1000}, {0, 1000}}))});
    QVERIFY(r.ok());
    const Problem* p = findProblem(r, "large-field");
    QVERIFY(p);
    QVERIFY2(QString::fromStdString(p->message).contains(QStringLiteral("16.7 M cells")), p->message.c_str());
}

void TestFieldValidation::polygonHolesAreObstacles()
{
    const auto r = buildLocal({featureJson(
        "boundary", "ring", ringJson(kSquare20) + QStringLiteral(",") + ringJson({{5, 5}, {5, 10}, {10, 10}, {10, 5}}))});
    QVERIFY(r.ok());
    QCOMPARE(r.fields[0].obstacles().size(), std::size_t(1));
    QCOMPARE(r.fields[0].obstacles()[0].name, std::string("ring hole 1"));
    QVERIFY(std::abs(r.fields[0].area_m2() - 375.0) < 1e-9);
}

void TestFieldValidation::randomFieldsStayConsistent()
{
    // Seeded random star-shaped lawns with random square obstacles anywhere (inside,
    // crossing, outside, overlapping): never a throw; the result is always disjoint
    // obstacles strictly within the boundary, and the area adds up.
    std::mt19937 rng(1213);
    std::uniform_real_distribution<double> radius(20.0, 60.0);
    std::uniform_real_distribution<double> pos(-70.0, 70.0);
    std::uniform_real_distribution<double> size(0.5, 12.0);
    for (int trial = 0; trial < 150; ++trial) {
        const int n = 3 + trial % 40;
        // Evenly spaced angles with jitter: gaps stay below pi, so the lawn is simple.
        const double step = 2 * std::numbers::pi / n;
        Coords boundary;
        for (int i = 0; i < n; ++i) {
            const double a = step * (i + std::uniform_real_distribution<double>(0.0, 0.9)(rng));
            const double r = radius(rng);
            boundary.push_back({r * std::cos(a), r * std::sin(a)});
        }
        QStringList features{featureJson("boundary", "lawn", ringJson(boundary))};
        const int obstacles = trial % 12;
        for (int k = 0; k < obstacles; ++k) {
            const double x = pos(rng), y = pos(rng), s = size(rng);
            features << featureJson("obstacle", QStringLiteral("o%1").arg(k),
                                    ringJson({{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}}));
        }
        FieldBuildResult r;
        try {
            r = buildLocal(features);
        } catch (const std::exception& e) {
            QFAIL(qPrintable(QStringLiteral("trial %1 threw: %2").arg(trial).arg(QString::fromUtf8(e.what()))));
        }
        if (!r.ok()) {
            // Only the field-level refusals are acceptable for random input.
            QVERIFY2(findProblem(r, "field-split") || findProblem(r, "no-free-area")
                         || findProblem(r, "zero-area") || findProblem(r, "self-intersection"),
                     qPrintable(dump(r)));
            continue;
        }
        const Field& f = r.fields[0];
        const PolygonSet outline{PolygonWithHoles{f.boundary(), {}}};
        std::vector<Ring> rings;
        double obstacleArea = 0;
        for (const auto& o : f.obstacles()) {
            rings.push_back(o.ring);
            obstacleArea += std::abs(signedArea_m2(o.ring));
            // Exactly inside: no edge crossing and every vertex within the boundary.
            QVERIFY2(!ringsCross(f.boundary(), o.ring), qPrintable(QStringLiteral("trial %1").arg(trial)));
            for (Point2 v : o.ring)
                QVERIFY2(containsPoint(f.boundary(), v), qPrintable(QStringLiteral("trial %1").arg(trial)));
        }
        for (std::size_t i = 0; i < rings.size(); ++i)
            for (std::size_t k = i + 1; k < rings.size(); ++k) // disjoint: neither crosses nor contains
                QVERIFY2(!ringsCross(rings[i], rings[k]) && !containsPoint(rings[i], rings[k][0])
                             && !containsPoint(rings[k], rings[i][0]),
                         qPrintable(QStringLiteral("trial %1 overlap").arg(trial)));
        QVERIFY(std::abs(f.area_m2() - (f.boundaryArea_m2() - obstacleArea)) < 1e-9);
        QVERIFY(f.area_m2() > 0);
    }
}

int runFieldValidationTests(int argc, char** argv)
{
    TestFieldValidation t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_field_validation.moc"
