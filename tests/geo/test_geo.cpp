// Local frame against GeographicLib's own geodesics, polygon predicates and boolean ops.
#include "parkbot/core/error.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/geo/polygon.hpp"
#include "parkbot/geo/polygon_ops.hpp"

#include <GeographicLib/Geodesic.hpp>

#include <QTest>

#include <numbers>
#include <random>

using namespace parkbot;

class TestGeo : public QObject {
    Q_OBJECT
private slots:
    void localFrameMatchesGeodesicDistances_data();
    void localFrameMatchesGeodesicDistances();
    void toGeo2RoundTrips();
    void rejectsInvalidOrigin();
    void anglesWrapAndHeadings();
    void shoelaceAndContainment();
    void selfIntersectionFound();
    void randomStarPolygonsAreSimple();
    void booleanOperations();
    void offsetGrowsAndShrinks();
};

void TestGeo::localFrameMatchesGeodesicDistances_data()
{
    QTest::addColumn<double>("lat");
    QTest::addColumn<double>("lon");
    QTest::newRow("equator") << 0.0 << 10.0;
    QTest::newRow("sunnyvale") << 37.3688 << -122.0363;
    QTest::newRow("netherlands") << 51.51 << 6.06;
    QTest::newRow("south 45") << -45.0 << 170.0;
    QTest::newRow("north 70") << 70.0 << 25.0;
}

void TestGeo::localFrameMatchesGeodesicDistances()
{
    QFETCH(double, lat);
    QFETCH(double, lon);
    const LocalFrame frame({lat, lon, 0.0});
    const auto& geod = GeographicLib::Geodesic::WGS84();
    std::mt19937 rng(20261213);
    std::uniform_real_distribution<double> azimuth(-180.0, 180.0);
    double worst_m = 0.0;
    for (double distance : {10.0, 100.0, 1000.0, 5000.0}) {
        for (int i = 0; i < 50; ++i) {
            double lat2 = 0, lon2 = 0;
            geod.Direct(lat, lon, azimuth(rng), distance, lat2, lon2);
            const Point2 p = frame.toLocal2({lat2, lon2, 0.0});
            const double err = std::abs(norm(p) - distance);
            worst_m = std::max(worst_m, err);
            QVERIFY2(err < 1e-3, qPrintable(QStringLiteral("error %1 m at %2 m").arg(err).arg(distance)));
            QVERIFY(std::abs(geodesicDistance_m({lat, lon, 0}, {lat2, lon2, 0}) - distance) < 1e-6);
        }
    }
    qInfo("worst horizontal distance error at <= 5 km: %.3g mm", worst_m * 1e3);
}

void TestGeo::toGeo2RoundTrips()
{
    const LocalFrame frame({37.3688, -122.0363, 12.0});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(-3000.0, 3000.0);
    for (int i = 0; i < 200; ++i) {
        const Point2 p{coord(rng), coord(rng)};
        const GeoPoint g = frame.toGeo2(p);
        QCOMPARE(g.height_m, 12.0);
        const Point2 back = frame.toLocal2(g);
        QVERIFY2(distance_m(p, back) < 1e-6, qPrintable(QString::number(distance_m(p, back))));
    }
}

void TestGeo::rejectsInvalidOrigin()
{
    QVERIFY_THROWS_EXCEPTION(Error, LocalFrame({91.0, 0.0, 0.0}));
    QVERIFY_THROWS_EXCEPTION(Error, LocalFrame({0.0, 181.0, 0.0}));
    QVERIFY_THROWS_EXCEPTION(Error, LocalFrame({std::nan(""), 0.0, 0.0}));
    try {
        LocalFrame({95.5, 3.0, 0.0});
        QFAIL("no exception");
    } catch (const Error& e) {
        QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("95.5")));
    }
}

void TestGeo::anglesWrapAndHeadings()
{
    constexpr double pi = std::numbers::pi;
    QVERIFY(std::abs(wrapAngle_rad(3 * pi) - pi) < 1e-12);
    QVERIFY(std::abs(wrapAngle_rad(-3 * pi) - pi) < 1e-12);
    QVERIFY(std::abs(wrapAngle_rad(0.5)) - 0.5 < 1e-15);
    // East is yaw 0 and heading 90 degrees; north is yaw pi/2 and heading 0.
    QVERIFY(std::abs(bearingCcwFromEast_rad({0, 0}, {1, 0})) < 1e-15);
    QVERIFY(std::abs(headingCwFromNorth_rad({0, 0}, {1, 0}) - pi / 2) < 1e-15);
    QVERIFY(std::abs(headingCwFromNorth_rad({0, 0}, {0, 1})) < 1e-15);
    QVERIFY(std::abs(headingCwFromNorth_rad({0, 0}, {-1, 0}) - 1.5 * pi) < 1e-15);
}

void TestGeo::shoelaceAndContainment()
{
    Ring square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    QCOMPARE(signedArea_m2(square), 100.0);
    Ring cw(square.rbegin(), square.rend());
    QCOMPARE(signedArea_m2(cw), -100.0);
    orient(cw, true);
    QCOMPARE(signedArea_m2(cw), 100.0);
    QVERIFY(containsPoint(square, {5, 5}));
    QVERIFY(!containsPoint(square, {15, 5}));
    // Concave "U": the notch is outside.
    Ring u{{0, 0}, {9, 0}, {9, 9}, {6, 9}, {6, 3}, {3, 3}, {3, 9}, {0, 9}};
    QVERIFY(!containsPoint(u, {4.5, 6}));
    QVERIFY(containsPoint(u, {1.5, 6}));
    QCOMPARE(perimeter_m(square), 40.0);
    // Far from the origin the shoelace stays exact (relative to the first vertex).
    Ring far{{1e6, 1e6}, {1e6 + 1, 1e6}, {1e6 + 1, 1e6 + 1}, {1e6, 1e6 + 1}};
    QCOMPARE(signedArea_m2(far), 1.0);
}

void TestGeo::selfIntersectionFound()
{
    Ring bowtie{{0, 0}, {10, 10}, {10, 0}, {0, 10}};
    const auto hit = findSelfIntersection(bowtie);
    QVERIFY(hit.has_value());
    QCOMPARE(hit->edgeA, std::size_t(0));
    QCOMPARE(hit->edgeB, std::size_t(2));
    QVERIFY(distance_m(hit->where, {5, 5}) < 1e-9);
    // A vertex touching another edge counts too.
    Ring touching{{0, 0}, {10, 0}, {10, 10}, {5, 0}, {0, 10}};
    QVERIFY(findSelfIntersection(touching).has_value());
    Ring u{{0, 0}, {9, 0}, {9, 9}, {6, 9}, {6, 3}, {3, 3}, {3, 9}, {0, 9}};
    QVERIFY(!findSelfIntersection(u).has_value());
}

void TestGeo::randomStarPolygonsAreSimple()
{
    // Star-shaped polygons (sorted angles, positive radii) are simple by construction;
    // swapping two vertices of a large one almost always makes it cross itself.
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> radius(5.0, 50.0);
    int crossedAfterSwap = 0;
    for (int trial = 0; trial < 200; ++trial) {
        // Evenly spaced angles with jitter keep every gap below pi (star-shaped about 0).
        const int n = 3 + trial % 60;
        const double step = 2 * std::numbers::pi / n;
        Ring ring;
        for (int i = 0; i < n; ++i) {
            const double a = step * (i + std::uniform_real_distribution<double>(0.0, 0.9)(rng));
            const double r = radius(rng);
            ring.push_back({r * std::cos(a), r * std::sin(a)});
        }
        QVERIFY2(!findSelfIntersection(ring).has_value(), qPrintable(QStringLiteral("trial %1").arg(trial)));
        if (ring.size() >= 10) {
            std::swap(ring[1], ring[ring.size() / 2]);
            crossedAfterSwap += findSelfIntersection(ring).has_value() ? 1 : 0;
        }
    }
    QVERIFY(crossedAfterSwap > 150);
}

void TestGeo::booleanOperations()
{
    const Ring a{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    const Ring b{{5, 5}, {15, 5}, {15, 15}, {5, 15}};
    const Ring c{{20, 20}, {21, 20}, {21, 21}};
    QVERIFY(std::abs(area_m2(unionOf({a, b})) - 175.0) < 1e-6);
    QCOMPARE(unionOf({a, b, c}).size(), std::size_t(2));
    const PolygonSet setA{PolygonWithHoles{a, {}}};
    QVERIFY(std::abs(area_m2(intersectionOf(setA, {b})) - 25.0) < 1e-6);
    QVERIFY(std::abs(area_m2(differenceOf(setA, {b})) - 75.0) < 1e-6);
    // A hole: the difference keeps it as a clockwise ring.
    const Ring inner{{2, 2}, {4, 2}, {4, 4}, {2, 4}};
    const PolygonSet holed = differenceOf(setA, {inner});
    QCOMPARE(holed.size(), std::size_t(1));
    QCOMPARE(holed[0].holes.size(), std::size_t(1));
    QVERIFY(signedArea_m2(holed[0].holes[0]) < 0);
    QVERIFY(std::abs(area_m2(holed) - 96.0) < 1e-6);
}

void TestGeo::offsetGrowsAndShrinks()
{
    const PolygonSet square{PolygonWithHoles{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {}}};
    // Grown by 1 m with round corners: 100 + 4*10 + pi.
    const double grown = area_m2(offsetOf(square, 1.0, 0.001));
    QVERIFY2(std::abs(grown - (140.0 + std::numbers::pi)) < 0.01, qPrintable(QString::number(grown)));
    QVERIFY(std::abs(area_m2(offsetOf(square, -1.0)) - 64.0) < 1e-6);
    QVERIFY(offsetOf(square, -6.0).empty());
}

QTEST_GUILESS_MAIN(TestGeo)
#include "test_geo.moc"
