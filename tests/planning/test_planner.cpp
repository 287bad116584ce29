// The coverage planner on generated fields: invariants on seeded random concave fields
// with up to 30 holes, exact counts on simple shapes, determinism, bad input.
#include "plan_checks.hpp"
#include "random_field.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/planning/coverage_grid.hpp"
#include "parkbot/planning/coverage_planner.hpp"

#include <QRegularExpression>
#include <QTest>

using namespace parkbot;
using namespace parkbot::planning;

namespace {

Field rectangle(double w, double h, std::vector<Obstacle> obstacles = {})
{
    return Field("rect", LocalFrame(GeoPoint{37.3688, -122.0363, 0}), Ring{{0, 0}, {w, 0}, {w, h}, {0, h}},
                 std::move(obstacles));
}

PlannerParams params(Pattern p = Pattern::Scan, double clearance = 0.0)
{
    PlannerParams q;
    q.pattern = p;
    q.clearance_m = clearance;
    return q;
}

} // namespace

class TestPlanner : public QObject {
    Q_OBJECT
private slots:
    void alignedSquareHasExactCells();
    void fullBlocksGiveHamiltonianCycle_data();
    void fullBlocksGiveHamiltonianCycle();
    void oddRectangleCoversPartialBlocks();
    void randomConcaveFields_data();
    void randomConcaveFields();
    void randomLawnsNearLowerBound();
    void sameInputSameDigest();
    void digestIsStableAcrossRuns();
    void disconnectedRegionIsReported();
    void neckJoinsTwoLawns();
    void startIsNearestFreeCell();
    void autoAngleFollowsTiltedField();
    void badInput_data();
    void badInput();
    void rasteriseCountsMatchArea();
    void regressionGridSuggestionReallyFits();
    void regressionDiagonalPinchIsJoined();
    void staggeredLaneEndSplicesSingle();
    void regressionNoDiagonalAcrossReflexCorner();
    void transitThroughSlantedCorridor();
    void regressionDefaultStartInLargestPart();
    void boustrophedonWalkCountsRealMoves();
    void lanesJoinAlongSlantedBoundary();
};

void TestPlanner::alignedSquareHasExactCells()
{
    // Regression: grid lines on the boundary edges must not lose the cells along them.
    const Field f = rectangle(3.0, 3.0);
    const CoveragePlan plan = planCoverage(f, params());
    QCOMPARE(plan.report.free_cells, std::size_t(100));
    QVERIFY(parkbot::test::checkPlanInvariants(f, plan));
    QCOMPARE(plan.report.area_coverage, 1.0);
}

void TestPlanner::fullBlocksGiveHamiltonianCycle_data()
{
    QTest::addColumn<int>("pattern");
    QTest::newRow("scan") << int(Pattern::Scan);
    QTest::newRow("spiral") << int(Pattern::Spiral);
}

void TestPlanner::fullBlocksGiveHamiltonianCycle()
{
    // 6 m x 4.8 m = 20 x 16 cells, all in complete blocks: STC visits each exactly once.
    QFETCH(int, pattern);
    const Field f = rectangle(6.0, 4.8);
    const CoveragePlan plan = planCoverage(f, params(Pattern(pattern)));
    QVERIFY(parkbot::test::checkPlanInvariants(f, plan));
    QCOMPARE(plan.report.covered_cells, std::size_t(320));
    QCOMPARE(plan.report.revisited_cells, std::size_t(0));
    QCOMPARE(plan.report.redundant_moves, std::size_t(0));
    QCOMPARE(plan.report.length_m, plan.report.lower_bound_m);
    if (Pattern(pattern) == Pattern::Scan) // 8 lane pairs: 2 (16 - 1) = 30 row-run turns
        QVERIFY2(plan.report.turns <= 1.3 * plan.report.reference_turns,
                 qPrintable(QString("%1 turns vs %2").arg(plan.report.turns).arg(plan.report.reference_turns)));
}

void TestPlanner::oddRectangleCoversPartialBlocks()
{
    // 21 x 15 cells: the last column and row are partial blocks, covered by dominoes.
    const Field f = rectangle(6.3, 4.5);
    for (Pattern p : {Pattern::Scan, Pattern::Spiral}) {
        const CoveragePlan plan = planCoverage(f, params(p));
        QVERIFY(parkbot::test::checkPlanInvariants(f, plan));
        QCOMPARE(plan.report.covered_cells, std::size_t(315));
        QVERIFY(plan.report.dominoes > 0);
        // An odd cell count cannot have a closed tour without a revisit; one is enough.
        QVERIFY2(plan.report.redundant_moves <= 1, qPrintable(QString::number(plan.report.redundant_moves)));
    }
}

void TestPlanner::randomConcaveFields_data()
{
    QTest::addColumn<unsigned>("seed");
    QTest::addColumn<int>("holes");
    QTest::addColumn<int>("pattern");
    QTest::addColumn<double>("clearance");
    for (unsigned s = 1; s <= 24; ++s)
        QTest::newRow(qPrintable(QString("seed %1").arg(s))) << s << int((s * 7) % 31) << int(s % 2) << (s % 3) * 0.1;
}

void TestPlanner::randomConcaveFields()
{
    QFETCH(unsigned, seed);
    QFETCH(int, holes);
    QFETCH(int, pattern);
    QFETCH(double, clearance);
    parkbot::test::RandomFieldSpec spec;
    spec.seed = seed;
    spec.area_m2 = 1500.0 + 300.0 * seed;
    spec.holes = holes;
    spec.holeRadius_m = 1.0 + (seed % 4);
    spec.minHoleVertices = 3;
    spec.boundaryVertices = 12 + static_cast<int>(seed * 3);
    const Field f = parkbot::test::randomField(spec);
    PlannerParams p = params(Pattern(pattern), clearance);
    p.angle_deg = seed * 13.0;
    const CoveragePlan plan = planCoverage(f, p);
    QVERIFY(parkbot::test::checkPlanInvariants(f, plan));
    // Same input, same plan.
    QCOMPARE(planCoverage(f, p).report.digest, plan.report.digest);
}

void TestPlanner::randomLawnsNearLowerBound()
{
    // Lawn-like: 0.5..1.5 ha with round holes, Scan-STC along the x axis.
    for (unsigned seed = 100; seed < 106; ++seed) {
        parkbot::test::RandomFieldSpec spec;
        spec.seed = seed;
        spec.area_m2 = 5000.0 + 2000.0 * (seed - 100);
        spec.holes = 5 + static_cast<int>(seed % 10);
        spec.holeRadius_m = 1.5;
        const Field f = parkbot::test::randomField(spec);
        const CoveragePlan plan = planCoverage(f, params(Pattern::Scan, 0.1));
        QVERIFY(parkbot::test::checkPlanInvariants(f, plan));
        const double ratio = plan.report.length_m / plan.report.lower_bound_m;
        qInfo("random lawn %u: %zu cells, length ratio %.4f, turns %zu vs reference %zu, boustrophedon %zu", seed,
              plan.report.free_cells, ratio, plan.report.turns, plan.report.reference_turns,
              plan.report.boustrophedon_turns);
        QVERIFY2(ratio <= 1.05, qPrintable(QString("seed %1 ratio %2").arg(seed).arg(ratio)));
        QVERIFY2(plan.report.turns <= parkbot::test::kTurnRatioGuard * plan.report.reference_turns,
                 qPrintable(QString("seed %1: %2 turns vs %3").arg(seed).arg(plan.report.turns).arg(plan.report.reference_turns)));
        QVERIFY2(plan.report.turns <= parkbot::test::kIssueTurnRatio * plan.report.boustrophedon_turns,
                 qPrintable(QString("seed %1: %2 turns vs a real boustrophedon's %3")
                                .arg(seed)
                                .arg(plan.report.turns)
                                .arg(plan.report.boustrophedon_turns)));
    }
}

void TestPlanner::sameInputSameDigest()
{
    parkbot::test::RandomFieldSpec spec;
    spec.seed = 7;
    spec.holes = 12;
    const Field a = parkbot::test::randomField(spec);
    const Field b = parkbot::test::randomField(spec);
    const PlannerParams p = params();
    const std::string da = planCoverage(a, p).report.digest;
    QCOMPARE(planCoverage(b, p).report.digest, da);
    PlannerParams turned = p;
    turned.angle_deg = 10.0;
    QVERIFY(planCoverage(a, turned).report.digest != da);
    PlannerParams spiral = p;
    spiral.pattern = Pattern::Spiral;
    QVERIFY(planCoverage(a, spiral).report.digest != da);
}

void TestPlanner::digestIsStableAcrossRuns()
{
    // The digest is a function of the waypoints alone (FNV-1a over millimetres): pinned
    // values catch any change of the hash or of its input encoding.
    // Pinned from an independent Python FNV-1a over the same int64 encoding.
    QCOMPARE(planDigest({}), std::string("a8c7f832281a39c5"));
    QCOMPARE(planDigest({{1.5, -2.25}, {0, 0}}), std::string("1d252e82e5cf8335"));
    const std::vector<Point2> w{{0, 0}, {1.0004, 2}, {0, 0}};
    QCOMPARE(planDigest(w), planDigest({{0.0001, 0}, {1.0, 2.0004}, {0, 0}})); // same millimetres
    QVERIFY(planDigest(w) != planDigest({{0, 0}, {1.001, 2}, {0, 0}}));
}

void TestPlanner::disconnectedRegionIsReported()
{
    // A U-shaped lawn whose two arms meet only through a 0.3 m strip along the top.
    const Field u("u-shape", LocalFrame(GeoPoint{37.3688, -122.0363, 0}),
                  Ring{{0, 0}, {4.8, 0}, {4.8, 3.9}, {5.1, 3.9}, {5.1, 0}, {9.9, 0}, {9.9, 4.2}, {0, 4.2}}, {});
    PlannerParams p = params(Pattern::Scan, 0.0);
    const CoveragePlan joined = planCoverage(u, p);
    QCOMPARE(joined.report.unreachable_cells, std::size_t(0)); // joined through the 0.3 m wide top strip
    p.clearance_m = 0.1;                                        // now no cell fits in the strip
    const CoveragePlan split = planCoverage(u, p);
    QVERIFY(split.report.unreachable_cells > 0);
    QCOMPARE(split.report.covered_cells + split.report.unreachable_cells, split.report.free_cells);
    QCOMPARE(split.report.invalid_segments, std::size_t(0));
}

void TestPlanner::neckJoinsTwoLawns()
{
    // Two 3 m squares joined by a 0.3 m wide, 1.5 m long neck: covered through the neck.
    const Field f("neck", LocalFrame(GeoPoint{37.3688, -122.0363, 0}),
                  Ring{{0, 0}, {3, 0}, {3, 1.5}, {4.5, 1.5}, {4.5, 0}, {7.5, 0}, {7.5, 3}, {4.5, 3}, {4.5, 1.8},
                       {3, 1.8}, {3, 3}, {0, 3}},
                  {});
    const CoveragePlan plan = planCoverage(f, params(Pattern::Scan, 0.0));
    QVERIFY(parkbot::test::checkPlanInvariants(f, plan, 1.0));
    QCOMPARE(plan.report.free_cells, std::size_t(205));
    // The neck is driven there and back: its 5 cells are visited twice.
    QVERIFY(plan.report.revisited_cells >= 5);
}

void TestPlanner::startIsNearestFreeCell()
{
    const Field f = rectangle(6.0, 6.0);
    PlannerParams p = params();
    p.start = Point2{4.4, 1.0};
    const CoveragePlan plan = planCoverage(f, p);
    QVERIFY(std::fabs(plan.start.x - 4.35) < 1e-9 && std::fabs(plan.start.y - 1.05) < 1e-9);
    QVERIFY(plan.waypoints_local.front() == plan.start);
    QVERIFY(plan.waypoints_local.back() == plan.start);
}

void TestPlanner::autoAngleFollowsTiltedField()
{
    // A 20 m x 8 m rectangle turned by 30 degrees: auto finds its edge direction.
    const double a = 30.0 * M_PI / 180.0;
    auto rot = [&](double x, double y) { return Point2{x * std::cos(a) - y * std::sin(a), x * std::sin(a) + y * std::cos(a)}; };
    const Field f("tilted", LocalFrame(GeoPoint{37.3688, -122.0363, 0}),
                  Ring{rot(0, 0), rot(20, 0), rot(20, 8), rot(0, 8)}, {});
    PlannerParams p = params(Pattern::Scan, 0.0);
    p.autoAngle = true;
    const CoveragePlan best = planCoverage(f, p);
    QVERIFY(parkbot::test::checkPlanInvariants(f, best));
    const double mod = std::fmod(best.report.angle_deg + 360.0, 90.0);
    QVERIFY2(std::fabs(mod - 30.0) < 0.01, qPrintable(QString::number(best.report.angle_deg)));
    p.autoAngle = false;
    const CoveragePlan flat = planCoverage(f, p);
    QVERIFY(best.report.free_cells > flat.report.free_cells);
}

void TestPlanner::badInput_data()
{
    QTest::addColumn<double>("cell");
    QTest::addColumn<double>("width");
    QTest::addColumn<double>("startX");
    QTest::addColumn<QString>("message");
    QTest::newRow("cell 0.05 m") << 0.05 << 10.0 << 1.0 << "cell size 0.050 m is too small";
    QTest::newRow("cell negative") << -1.0 << 10.0 << 1.0 << "too small";
    // 1000 m x 500 m at 0.06 m: 138.9 M cells; 0.100 m gives 10000 x 5000 = 50.0 M.
    QTest::newRow("too many cells") << 0.06 << 1000.0 << 1.0 << "use --cell 0.100";
    QTest::newRow("start outside") << 0.3 << 10.0 << -3.0 << "outside the field";
    QTest::newRow("smaller than a block") << 0.3 << 0.5 << 0.2 << "smaller than one 2x2 block";
}

void TestPlanner::badInput()
{
    QFETCH(double, cell);
    QFETCH(double, width);
    QFETCH(double, startX);
    QFETCH(QString, message);
    const Field f = rectangle(width, width * 0.5);
    PlannerParams p = params();
    p.cell_m = cell;
    p.start = Point2{startX, 0.2};
    try {
        planCoverage(f, p);
        QFAIL("no error");
    } catch (const Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(message), e.what());
    }
}

void TestPlanner::rasteriseCountsMatchArea()
{
    // Property: free cells never exceed the region's area, and at fine cells approach it.
    parkbot::test::RandomFieldSpec spec;
    spec.seed = 42;
    spec.holes = 20;
    const Field f = parkbot::test::randomField(spec);
    const PolygonSet region{f.polygon()};
    double previous = 0.0;
    for (double d : {0.8, 0.4, 0.2}) {
        const CoverageGrid g = rasterise(region, GridSpec{d, 0.3, 0.0, 0.0}, 1e8);
        const double a = static_cast<double>(g.freeCount()) * d * d;
        QVERIFY(a <= f.area_m2());
        QVERIFY(a > previous);
        previous = a;
    }
    QVERIFY(previous > 0.95 * f.area_m2());
}

void TestPlanner::regressionGridSuggestionReallyFits()
{
    // Bug: the suggested cell size was the square-root estimate plus a guessed margin
    // (0.102 m here, 0.100 m fits), not the smallest size that fits. Now it is checked against the grid.
    const Field f = rectangle(1000.0, 500.0);
    PlannerParams p = params();
    p.cell_m = 0.06;
    QString message;
    try {
        planCoverage(f, p);
    } catch (const Error& e) {
        message = QString::fromUtf8(e.what());
    }
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("--cell ([0-9.]+)")).match(message);
    QVERIFY2(m.hasMatch(), qPrintable(message));
    const double fits = m.captured(1).toDouble();
    const PolygonSet region{f.polygon()};
    QVERIFY(estimateGridCells(region, GridSpec{fits, 0.0, 0.0, 0.0}) <= kMaxGridCells);
    QVERIFY(estimateGridCells(region, GridSpec{fits - 0.001, 0.0, 0.0, 0.0}) > kMaxGridCells);
}

void TestPlanner::regressionDiagonalPinchIsJoined()
{
    // Bug: lawns whose cells meet only at a corner were left unreachable (found on the
    // OpenMower garden). Two 1.8 m squares joined by a 45 degree neck just wide enough
    // for the square to sweep from cell (5, 5) to cell (6, 6); no cell fits in the neck.
    const Field f("pinch", LocalFrame(GeoPoint{37.3688, -122.0363, 0}),
                  Ring{{0, 0}, {1.8, 0}, {1.8, 1.5}, {2.1, 1.8}, {3.6, 1.8}, {3.6, 3.6}, {1.8, 3.6}, {1.8, 2.1},
                       {1.5, 1.8}, {0, 1.8}},
                  {});
    const CoveragePlan plan = planCoverage(f, params(Pattern::Scan, 0.0));
    qInfo("pinch: %zu free, %zu unreachable, %zu diagonal links", plan.report.free_cells, plan.report.unreachable_cells,
          plan.report.diagonal_links);
    QCOMPARE(plan.report.free_cells, std::size_t(72));
    QCOMPARE(plan.report.diagonal_links, std::size_t(1));
    QVERIFY(parkbot::test::checkPlanInvariants(f, plan, 1.0));
}

void TestPlanner::staggeredLaneEndSplicesSingle()
{
    // A 2-row lane whose upper row is one cell longer (a 45 degree end): the extra cell
    // joins the lane's cycle by a diagonal move at the U-turn, so no excursion, no revisit
    // and the turns of a plain lane: 3 (the one at the start is not counted) (before: an
    // excursion, 1 revisit, 4 turns).
    const Field f("stagger", LocalFrame(GeoPoint{37.3688, -122.0363, 0}), Ring{{0, 0}, {6, 0}, {6.6, 0.6}, {0, 0.6}},
                  {});
    const CoveragePlan plan = planCoverage(f, params(Pattern::Scan, 0.0));
    QCOMPARE(plan.report.free_cells, std::size_t(41));
    QVERIFY(parkbot::test::checkPlanInvariants(f, plan, 1.0));
    QCOMPARE(plan.report.revisited_cells, std::size_t(0));
    QCOMPARE(plan.report.excursions, std::size_t(0));
    QCOMPARE(plan.report.turns, std::size_t(3));
}

void TestPlanner::regressionNoDiagonalAcrossReflexCorner()
{
    // Bug (found with the splice above): a diagonal move whose swept triangle lies in a
    // blocked cell with the boundary along both its legs (a reflex corner) was allowed,
    // though the triangle is outside the field. Upper row one cell longer, square corner.
    const Field f("corner", LocalFrame(GeoPoint{37.3688, -122.0363, 0}),
                  Ring{{0, 0}, {6, 0}, {6, 0.3}, {6.3, 0.3}, {6.3, 0.6}, {0, 0.6}}, {});
    const CoveragePlan plan = planCoverage(f, params(Pattern::Scan, 0.0));
    QCOMPARE(plan.report.free_cells, std::size_t(41));
    QVERIFY(parkbot::test::checkPlanInvariants(f, plan, 1.0));
    QCOMPARE(plan.report.invalid_segments, std::size_t(0));
}

void TestPlanner::transitThroughSlantedCorridor()
{
    // Two 3 m lawns joined by a 0.55 m wide corridor at 35 degrees: no grid cell fits in
    // it, but the 0.3 m square (0.42 m across at that angle) passes: a transit path.
    const Field f("corridor", LocalFrame(GeoPoint{37.3688, -122.0363, 0}),
                  Ring{{0.0, 0.0}, {3.0, 0.0}, {3.0, 0.9747}, {5.2056, 2.4087}, {5.0056, 1.8087}, {8.0056, 1.8087},
                       {8.0056, 4.8087}, {5.0056, 4.8087}, {4.8901, 2.8592}, {2.8423, 1.4253}, {3.0, 3.0}, {0.0, 3.0}},
                  {});
    const CoveragePlan plan = planCoverage(f, params(Pattern::Scan, 0.0));
    QVERIFY(plan.report.transit_links >= 1);
    QVERIFY(parkbot::test::checkPlanInvariants(f, plan, 1.0));
    // With 0.1 m clearance the corridor is 0.35 m wide: the far lawn is reported unreachable.
    const CoveragePlan narrow = planCoverage(f, params(Pattern::Scan, 0.1));
    QVERIFY(narrow.report.unreachable_cells > 50);
    QCOMPARE(narrow.report.invalid_segments, std::size_t(0));
}

void TestPlanner::regressionDefaultStartInLargestPart()
{
    // Bug (OpenMower mow areas 12 and 13: 1-2 % coverage): without a robot position the
    // tour started by the first boundary vertex, here in a 1.2 m lobe cut off by a neck that
    // the clearance closes, and the 6 m lawn was all "unreachable".
    const Field f("lobe", LocalFrame(GeoPoint{37.3688, -122.0363, 0}),
                  Ring{{0, 0}, {1.2, 0}, {1.2, 0.45}, {2, 0.45}, {2, -2}, {8, -2}, {8, 4}, {2, 4}, {2, 0.75},
                       {1.2, 0.75}, {1.2, 1.2}, {0, 1.2}},
                  {});
    const CoveragePlan plan = planCoverage(f, params(Pattern::Scan, 0.1));
    QVERIFY2(plan.start.x > 2.0, qPrintable(QString::number(plan.start.x)));
    QVERIFY2(plan.report.unreachable_cells <= 9, qPrintable(QString::number(plan.report.unreachable_cells)));
    QVERIFY(plan.report.coverage > 0.97);
    QCOMPARE(plan.report.invalid_segments, std::size_t(0));
    // An explicit start in the lobe is honoured: the robot is there.
    PlannerParams inLobe = params(Pattern::Scan, 0.1);
    inLobe.start = Point2{0.6, 0.6};
    QVERIFY(planCoverage(f, inLobe).report.covered_cells <= 9);
}

void TestPlanner::boustrophedonWalkCountsRealMoves()
{
    // The second reference walks the covered cells itself. On complete rows it equals the
    // row-run reference: 16 rows, 2 (16 - 1) = 30.
    const CoveragePlan full = planCoverage(rectangle(6.0, 4.8), params());
    QCOMPARE(full.report.boustrophedon_turns, std::size_t(30));
    QCOMPARE(full.report.reference_turns, std::size_t(30));
    // Two rows, the upper one 2 cells shorter at the east end (10 and 8 cells): after the
    // lower row the walk must go back 2 cells (a reversal), north, and west along the upper
    // row: 3 turns, where the row-run reference counts 2.
    const Field step("step", LocalFrame(GeoPoint{37.3688, -122.0363, 0}),
                     Ring{{0, 0}, {3.0, 0}, {3.0, 0.3}, {2.4, 0.3}, {2.4, 0.6}, {0, 0.6}}, {});
    const CoveragePlan plan = planCoverage(step, params());
    QCOMPARE(plan.report.covered_cells, std::size_t(18));
    QCOMPARE(plan.report.reference_turns, std::size_t(2));
    QCOMPARE(plan.report.boustrophedon_turns, std::size_t(3));
}

void TestPlanner::lanesJoinAlongSlantedBoundary()
{
    // A 12 m x 6 m lawn whose west side slants (1.5 m over 6 m): the lanes' cycles are
    // joined at their ends along the slant, diagonally where consecutive lanes end one
    // column apart (before: a straight spine with a spike into every lane end beyond it).
    // Measured 39 turns against a row-run reference of 2 (20 - 1) = 38 (was 63).
    const Field f("slant", LocalFrame(GeoPoint{37.3688, -122.0363, 0}), Ring{{0, 0}, {12, 0}, {12, 6}, {1.5, 6}}, {});
    const CoveragePlan plan = planCoverage(f, params());
    QVERIFY(parkbot::test::checkPlanInvariants(f, plan, 1.0));
    qInfo("slant: %zu turns, reference %zu, boustrophedon %zu, %zu excursions", plan.report.turns,
          plan.report.reference_turns, plan.report.boustrophedon_turns, plan.report.excursions);
    QVERIFY2(plan.report.turns <= parkbot::test::kIssueTurnRatio * plan.report.reference_turns,
             qPrintable(QString("%1 turns vs %2").arg(plan.report.turns).arg(plan.report.reference_turns)));
}

int runPlannerTests(int argc, char** argv)
{
    TestPlanner t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_planner.moc"
