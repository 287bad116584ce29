// The planning panel driven like an operator: real fields from the shared data, the Plan
// button clicked, the worker thread waited for, the digest compared with what the real
// `parkbot plan` executable prints; cancel on the 50 ha lawn; stale after a change; the
// path layer's waypoints; the QGroundControl mission from the panel and from
// `parkbot plan --qgc-plan`; a start picked by a click on the map; warnings on a field
// with a neck.
#include "process_run.hpp"
#include "random_field.hpp"
#include "test_data.hpp"

#include "parkbot/field/field_io.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/planning/cell_raster_layer.hpp"
#include "parkbot/ui/planning/pick_start_tool.hpp"
#include "parkbot/ui/planning/plan_layers.hpp"
#include "parkbot/ui/planning/plan_worker.hpp"
#include "parkbot/ui/planning/planning_panel.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace parkbot;
using namespace parkbot::ui;
using namespace parkbot::ui::planning;

namespace {

Field loadShared(const QString& name)
{
    const FieldBuildResult r = loadFieldFile(test::sharedData(QStringLiteral("fields/") + name).toStdString());
    if (!r.ok() || r.fields.empty())
        qFatal("cannot load %s", qPrintable(name));
    return r.fields.front();
}

QJsonObject runPlanJson(const QStringList& args)
{
    const test::ProcessResult r = test::runParkbot(QStringList{QStringLiteral("plan")} + args + QStringList{QStringLiteral("--json")});
    if (r.exitCode != 0)
        qWarning("parkbot plan failed: %s", r.err.constData());
    return QJsonDocument::fromJson(r.out).object();
}

QJsonObject readJson(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// A panel with a map, shown (offscreen), the map fitted to the field.
struct Desk {
    map::MapView view;
    PlanningPanel panel;
    Desk()
    {
        view.resize(900, 700);
        panel.attachMap(&view);
        view.show();
        panel.show();
    }
    void open(const Field& f)
    {
        view.setOrigin(f.frame().origin());
        panel.setField(f);
        QRectF r;
        for (Point2 p : f.boundary())
            r = r.united(QRectF(map::MapFrame::localToScene(p), QSizeF(1e-6, 1e-6)));
        view.fitSceneRect(r);
    }
    template <typename T> T* child(const char* name) const { return panel.findChild<T*>(QLatin1String(name)); }
    /// Clicks Plan and waits for the result (true when a plan came back).
    bool planByClick(int timeout_ms = 60000)
    {
        QSignalSpy ready(&panel, &PlanningPanel::planReady);
        auto* button = child<QPushButton>("planButton");
        if (!button || !button->isEnabled())
            return false;
        QTest::mouseClick(button, Qt::LeftButton);
        return ready.wait(timeout_ms) || ready.count() == 1;
    }
};

} // namespace

class TestPlanningPanel : public QObject {
    Q_OBJECT
private slots:
    void digestEqualsCli();
    void noFieldDisablesPlan();
    void parameterChangeMakesStale();
    void cancelLargeField();
    void qgcPlanFromPanelAndCli();
    void pickStartByClick();
    void neckAndUnreachableWarnings();
    void viewDestroyedFirst();
    void plannerProgressKeepsDigest();
    void resultsWrapAtDockWidth();
    void pathAsCoverageWhereLanesMerge();
    void magnifiedCellsOnTheirPixels();
    void regressionAWeeksLongPlanSaysToSplitTheField();
};

void TestPlanningPanel::digestEqualsCli()
{
    Desk d;
    const QString file = test::sharedData(QStringLiteral("fields/demo-park.geojson"));
    d.open(loadShared(QStringLiteral("demo-park.geojson")));
    // Non-default parameters, set in the widgets as an operator would.
    d.child<QComboBox>("patternCombo")->setCurrentIndex(1); // spiral
    d.child<QDoubleSpinBox>("angleSpin")->setValue(20.0);
    d.child<QDoubleSpinBox>("clearanceSpin")->setValue(0.15);
    QVERIFY(d.planByClick());
    const QJsonObject cli = runPlanJson({file, QStringLiteral("--pattern"), QStringLiteral("spiral"), QStringLiteral("--angle"),
                                         QStringLiteral("20"), QStringLiteral("--clearance"), QStringLiteral("0.15")});
    QVERIFY(!cli.isEmpty());
    QCOMPARE(d.child<QLineEdit>("digestEdit")->text(), cli.value(QStringLiteral("digest")).toString());
    QCOMPARE(d.panel.digest().size(), 16);
    QVERIFY(!d.panel.isStale());
    // The path layer holds every waypoint, and the result labels are filled in.
    const auto plan = d.panel.plan();
    QVERIFY(plan);
    QCOMPARE(static_cast<int>(plan->report.waypoints), cli.value(QStringLiteral("waypoints")).toInt());
    QVERIFY(d.panel.pathLayer()->polyline());
    QCOMPARE(d.panel.pathLayer()->polyline()->points().size(), static_cast<qsizetype>(plan->waypoints_local.size()));
    const QPointF first = d.panel.pathLayer()->polyline()->points().front();
    QVERIFY(std::abs(first.x() - plan->waypoints_local.front().x) < 1e-6);
    QVERIFY(std::abs(first.y() + plan->waypoints_local.front().y) < 1e-6);
    QVERIFY(d.child<QLabel>("coverageValue")->text().contains(QLatin1String("%")));
    QVERIFY(d.child<QLabel>("etaValue")->text().contains(QLatin1String("min")));
    QCOMPARE(d.child<QProgressBar>("progressBar")->value(), 1000);
    // The clearance band warning is listed; clicking it shows the field on the map.
    auto* list = d.child<QListWidget>("warningsList");
    QVERIFY(list->count() >= 1);
    QSignalSpy show(&d.panel, &PlanningPanel::showOnMap);
    QListWidgetItem* band = nullptr;
    for (int k = 0; k < list->count(); ++k)
        if (list->item(k)->text().contains(QLatin1String("Edge band")))
            band = list->item(k);
    QVERIFY(band);
    list->scrollToItem(band);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(band).center());
    QCOMPARE(show.count(), 1);
    QVERIFY(!show.first().first().toRectF().isEmpty());
    QVERIFY(d.panel.warningsLayer()->highlighted() >= 0);
}

void TestPlanningPanel::noFieldDisablesPlan()
{
    Desk d;
    auto* plan = d.child<QPushButton>("planButton");
    QVERIFY(!plan->isEnabled());
    QVERIFY(d.child<QLabel>("statusLabel")->text().contains(QLatin1String("No field")));
    d.panel.setFieldUnavailable(QStringLiteral("boundary ring 0 crosses itself at vertex 3"));
    QVERIFY(!plan->isEnabled());
    QVERIFY(d.child<QLabel>("statusLabel")->text().contains(QLatin1String("crosses itself at vertex 3")));
    d.open(loadShared(QStringLiteral("paper-trial-field.geojson")));
    QVERIFY(plan->isEnabled());
    // Regression (audit): "Cannot plan: ... No boundary yet" stayed once the field was valid.
    QVERIFY2(!d.child<QLabel>("statusLabel")->text().contains(QLatin1String("Cannot plan")),
             qPrintable(d.child<QLabel>("statusLabel")->text()));
    // A grid far over the cell limit: refused before planning, with the reason.
    d.child<QDoubleSpinBox>("cellSpin")->setValue(0.06);
    d.panel.setField(loadShared(QStringLiteral("f2c-test1.xml")));
    QVERIFY(!plan->isEnabled());
    QVERIFY2(d.child<QLabel>("statusLabel")->text().contains(QLatin1String("larger cell")),
             qPrintable(d.child<QLabel>("statusLabel")->text()));
}

void TestPlanningPanel::parameterChangeMakesStale()
{
    Desk d;
    d.open(loadShared(QStringLiteral("paper-trial-field.geojson")));
    QVERIFY(d.planByClick());
    QVERIFY(!d.panel.isStale());
    QSignalSpy stale(&d.panel, &PlanningPanel::planStale);
    auto* cell = d.child<QDoubleSpinBox>("cellSpin");
    cell->setFocus();
    QTest::keyClick(cell, Qt::Key_Up); // 0.30 -> 0.35 m
    QCOMPARE(cell->value(), 0.35);
    QVERIFY(d.panel.isStale());
    QCOMPARE(stale.count(), 1);
    QVERIFY(d.panel.pathLayer()->isStale());
    QVERIFY(d.child<QLabel>("statusLabel")->text().contains(QLatin1String("Stale")));
    QCOMPARE(d.child<QProgressBar>("progressBar")->value(), 0); // a full bar beside a stale plan read "planned"
    // Planning again clears it; a new field makes it stale again.
    QVERIFY(d.planByClick());
    QVERIFY(!d.panel.isStale());
    QCOMPARE(d.panel.plan()->report.cell_m, 0.35);
    d.panel.setField(loadShared(QStringLiteral("demo-park.geojson")));
    QVERIFY(d.panel.isStale());
    QCOMPARE(stale.count(), 2);
}

void TestPlanningPanel::cancelLargeField()
{
    parkbot::test::RandomFieldSpec spec; // the 50 ha lawn of bench_planning
    spec.seed = 2026;
    spec.area_m2 = 50e4;
    spec.boundaryVertices = 60;
    spec.holes = 20;
    spec.holeRadius_m = 4.0;
    Desk d;
    d.open(parkbot::test::randomField(spec));
    QSignalSpy cancelled(&d.panel, &PlanningPanel::planCancelled);
    QSignalSpy ready(&d.panel, &PlanningPanel::planReady);
    QTest::mouseClick(d.child<QPushButton>("planButton"), Qt::LeftButton);
    QVERIFY(d.panel.isPlanning());
    auto* cancel = d.child<QPushButton>("cancelButton");
    QVERIFY(cancel->isEnabled());
    QVERIFY(!d.child<QPushButton>("planButton")->isEnabled());
    // Wait until the planner has reported progress (it is really working), then cancel.
    QTRY_VERIFY_WITH_TIMEOUT(d.child<QProgressBar>("progressBar")->value() > 0, 30000);
    QTest::mouseClick(cancel, Qt::LeftButton);
    QVERIFY(cancelled.wait(20000));
    QCOMPARE(ready.count(), 0);
    QVERIFY(!d.panel.isPlanning());
    QVERIFY(!d.panel.plan());
    QVERIFY(d.child<QPushButton>("planButton")->isEnabled());
    QVERIFY(d.child<QLabel>("statusLabel")->text().contains(QLatin1String("cancelled")));

    // Regression (audit): cancelled over an older plan, its figures stayed without a word that
    // they no longer fit.
    d.open(loadShared(QStringLiteral("paper-trial-field.geojson")));
    QVERIFY(d.planByClick());
    d.panel.setField(parkbot::test::randomField(spec));
    QTest::mouseClick(d.child<QPushButton>("planButton"), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(d.child<QProgressBar>("progressBar")->value() > 0, 30000);
    QTest::mouseClick(cancel, Qt::LeftButton);
    QVERIFY(cancelled.wait(20000));
    QVERIFY(d.panel.plan()); // the paper field's, kept
    QVERIFY2(d.child<QLabel>("statusLabel")->text().contains(QLatin1String("stale")), qPrintable(d.child<QLabel>("statusLabel")->text()));
}

void TestPlanningPanel::qgcPlanFromPanelAndCli()
{
    QTemporaryDir dir;
    const QString file = test::sharedData(QStringLiteral("fields/demo-park.geojson"));
    const Field field = loadShared(QStringLiteral("demo-park.geojson"));
    Desk d;
    d.open(field);
    QVERIFY(d.planByClick());
    const QString fromPanel = dir.filePath(QStringLiteral("panel.plan"));
    QString error;
    QVERIFY2(d.panel.exportQgcPlan(fromPanel, &error), qPrintable(error));
    const QJsonObject doc = readJson(fromPanel);
    QCOMPARE(doc.value(QStringLiteral("fileType")).toString(), QStringLiteral("Plan"));
    QCOMPARE(doc.value(QStringLiteral("version")).toInt(), 1);
    const QJsonObject mission = doc.value(QStringLiteral("mission")).toObject();
    QCOMPARE(mission.value(QStringLiteral("vehicleType")).toInt(), 10);
    const QJsonArray items = mission.value(QStringLiteral("items")).toArray();
    const auto plan = d.panel.plan();
    QCOMPARE(items.size(), static_cast<qsizetype>(plan->report.waypoints));
    const QJsonObject item = items.first().toObject();
    QCOMPARE(item.value(QStringLiteral("type")).toString(), QStringLiteral("SimpleItem"));
    QCOMPARE(item.value(QStringLiteral("command")).toInt(), 16);
    QCOMPARE(item.value(QStringLiteral("frame")).toInt(), 3);
    const QJsonArray params = item.value(QStringLiteral("params")).toArray();
    QCOMPARE(params.size(), 7);
    QVERIFY(params[3].isNull());
    QCOMPARE(params[4].toDouble(), plan->waypoints_geo.front().lat_deg);
    QCOMPARE(params[5].toDouble(), plan->waypoints_geo.front().lon_deg);
    QCOMPARE(mission.value(QStringLiteral("plannedHomePosition")).toArray().size(), 3);
    const QJsonArray fence = doc.value(QStringLiteral("geoFence")).toObject().value(QStringLiteral("polygons")).toArray();
    QCOMPARE(fence.size(), static_cast<qsizetype>(1 + field.obstacles().size()));
    QVERIFY(fence[0].toObject().value(QStringLiteral("inclusion")).toBool());
    for (qsizetype k = 1; k < fence.size(); ++k)
        QVERIFY(!fence[k].toObject().value(QStringLiteral("inclusion")).toBool());
    QCOMPARE(fence[0].toObject().value(QStringLiteral("polygon")).toArray().size(), static_cast<qsizetype>(field.boundary().size()));

    // The same writer behind `parkbot plan --qgc-plan` and `--out`: the same bytes, the same path.
    const QString fromCli = dir.filePath(QStringLiteral("cli.plan"));
    const QString geoCli = dir.filePath(QStringLiteral("cli.geojson"));
    const QJsonObject cli = runPlanJson({file, QStringLiteral("--qgc-plan"), fromCli, QStringLiteral("--out"), geoCli});
    QCOMPARE(cli.value(QStringLiteral("digest")).toString(), d.panel.digest());
    QCOMPARE(readAll(fromCli), readAll(fromPanel));
    const QString geoPanel = dir.filePath(QStringLiteral("panel.geojson"));
    QVERIFY(d.panel.exportGeoJson(geoPanel, &error));
    auto pathOf = [](const QJsonObject& o) {
        return o.value(QStringLiteral("features")).toArray()[0].toObject().value(QStringLiteral("geometry")).toObject();
    };
    QCOMPARE(pathOf(readJson(geoPanel)), pathOf(readJson(geoCli)));
    // A file that cannot be written: an error in the panel, not a crash.
    QVERIFY(!d.panel.exportQgcPlan(dir.filePath(QStringLiteral("no/such/dir/x.plan")), &error));
    QVERIFY(error.contains(QLatin1String("cannot")));
    QVERIFY(d.child<QLabel>("statusLabel")->text().startsWith(QLatin1String("Error")));
}

void TestPlanningPanel::pickStartByClick()
{
    const QString file = test::sharedData(QStringLiteral("fields/demo-park.geojson"));
    Desk d;
    d.open(loadShared(QStringLiteral("demo-park.geojson")));
    QVERIFY(d.planByClick());
    const auto first = d.panel.plan();
    // Click on the map at a waypoint half-way along the tour.
    const Point2 target = first->waypoints_local[first->waypoints_local.size() / 2];
    const QPoint px = d.view.mapFromScene(map::MapFrame::localToScene(target));
    QVERIFY(d.view.viewport()->rect().contains(px));
    QTest::mouseClick(d.child<QPushButton>("pickStartButton"), Qt::LeftButton);
    QCOMPARE(d.view.tool(), static_cast<map::MapTool*>(d.panel.pickStartTool()));
    QTest::mouseClick(d.view.viewport(), Qt::LeftButton, {}, px);
    QVERIFY(d.view.tool() != d.panel.pickStartTool()); // one click, then back
    QVERIFY(d.panel.startPoint().has_value());
    QVERIFY(d.panel.isStale());
    QVERIFY(d.planByClick());
    const auto second = d.panel.plan();
    // The tour now starts at the cell under the click (within a pixel plus half a cell).
    const Point2 picked = d.panel.plannedField()->frame().toLocal2(*d.panel.startPoint());
    const double tolerance = 1.0 / d.view.pixelsPerMetre() + second->report.cell_m;
    QVERIFY(std::hypot(second->start.x - picked.x, second->start.y - picked.y) < tolerance);
    QVERIFY(std::hypot(second->start.x - first->start.x, second->start.y - first->start.y) > 1.0);
    QCOMPARE(d.panel.pathLayer()->start().value(), map::MapFrame::localToScene(second->start));
    // And `parkbot plan --start` with the same position gives the same plan.
    const GeoPoint g = *d.panel.startPoint();
    const QJsonObject cli = runPlanJson({file, QStringLiteral("--start"),
                                         QString::number(g.lat_deg, 'f', 10) + QLatin1Char(',') + QString::number(g.lon_deg, 'f', 10)});
    QCOMPARE(cli.value(QStringLiteral("digest")).toString(), d.panel.digest());
    // Default clears it again.
    QTest::mouseClick(d.child<QPushButton>("clearStartButton"), Qt::LeftButton);
    QVERIFY(!d.panel.startPoint());
}

void TestPlanningPanel::neckAndUnreachableWarnings()
{
    // Two lawns joined by a 0.4 m corridor: narrower than the 0.5 m robot.
    const Ring boundary{{0, 0}, {20, 0}, {20, 9.8}, {26, 9.8}, {26, 0}, {34, 0}, {34, 20}, {26, 20}, {26, 10.2},
                        {20, 10.2}, {20, 20}, {0, 20}};
    Desk d;
    d.open(Field("dumbbell", LocalFrame(GeoPoint{48.137, 11.575, 520.0}), boundary, {}));
    QVERIFY(d.planByClick());
    const auto& warnings = d.panel.warningsLayer()->warnings();
    const auto neck = std::find_if(warnings.begin(), warnings.end(), [](const PlanWarning& w) { return w.kind == PlanWarning::Kind::Neck; });
    QVERIFY(neck != warnings.end());
    QVERIFY(neck->sceneRect.left() > 19 && neck->sceneRect.right() < 27); // in the corridor
    const auto unreachable = std::find_if(warnings.begin(), warnings.end(),
                                          [](const PlanWarning& w) { return w.kind == PlanWarning::Kind::Unreachable; });
    QVERIFY(unreachable != warnings.end());
    QCOMPARE(unreachable->cells, d.panel.plan()->report.unreachable_cells);
    QVERIFY(unreachable->area_m2 > 100 && unreachable->area_m2 < 160); // the 8 x 20 m lawn minus its clearance
    QVERIFY(!d.panel.unreachableLayer()->raster().isEmpty());
    auto* list = d.child<QListWidget>("warningsList");
    QVERIFY(list->item(0)->text().contains(QLatin1String("Unreachable")));
    bool listed = false;
    for (int k = 0; k < list->count(); ++k)
        listed = listed || list->item(k)->text().contains(QLatin1String("Neck narrower than the robot"));
    QVERIFY(listed);
}

void TestPlanningPanel::viewDestroyedFirst()
{
    // The main window may delete the map before the panel: the panel keeps working.
    auto* view = new map::MapView;
    PlanningPanel panel;
    panel.attachMap(view);
    QVERIFY(view->layer(QStringLiteral("path")));
    delete view;
    panel.setField(loadShared(QStringLiteral("paper-trial-field.geojson")));
    QSignalSpy ready(&panel, &PlanningPanel::planReady);
    panel.startPlanning();
    QVERIFY(ready.wait(30000));
    QVERIFY(panel.pathLayer()->polyline());
    QVERIFY(!panel.pathLayer()->scene());
}

void TestPlanningPanel::plannerProgressKeepsDigest()
{
    // The core's progress callback (what the worker uses): monotonic fractions ending at 1,
    // the same digest as without it, and a false return cancels with PlanCancelled.
    const Field field = loadShared(QStringLiteral("demo-park.geojson"));
    for (const bool autoAngle : {false, true}) {
        parkbot::planning::PlannerParams p;
        p.autoAngle = autoAngle;
        const std::string plain = parkbot::planning::planCoverage(field, p).report.digest;
        std::vector<double> seen;
        p.progress = [&](double f) {
            seen.push_back(f);
            return true;
        };
        QCOMPARE(parkbot::planning::planCoverage(field, p).report.digest, plain);
        QVERIFY(seen.size() >= 5);
        QVERIFY(std::is_sorted(seen.begin(), seen.end()));
        QCOMPARE(seen.front(), 0.0);
        QCOMPARE(seen.back(), 1.0);
        int calls = 0;
        p.progress = [&](double) { return ++calls < 3; };
        QVERIFY_THROWS_EXCEPTION(parkbot::planning::PlanCancelled, parkbot::planning::planCoverage(field, p));
        QCOMPARE(calls, 3);
    }
}

void TestPlanningPanel::resultsWrapAtDockWidth()
{
    Desk d;
    d.open(loadShared(QStringLiteral("demo-park.geojson")));
    QVERIFY(d.planByClick());
    // The lane-angle row has a real mnemonic (no literal '&') bound to the spin box.
    bool angleBuddy = false;
    for (QLabel* l : d.panel.findChildren<QLabel*>())
        if (l->buddy() == d.child<QDoubleSpinBox>("angleSpin"))
            angleBuddy = l->text().contains(QLatin1String("&g"));
    QVERIFY(angleBuddy);
    const char* values[] = {"coverageValue", "areaCoverageValue", "lengthValue", "lowerBoundValue",
                            "turnsValue", "etaValue", "planTimeValue"};
    auto* scroll = d.panel.findChild<QWidget*>(QStringLiteral("planningScroll"));
    QVERIFY(scroll);
    // Dock widths of 300-360 px, and a short dock: wrapped results get every line they need
    // (the panel scrolls instead of squeezing them) and stay inside the panel's width.
    for (int width : {300, 330, 360}) {
        for (int height : {1200, 420}) {
            d.panel.resize(width, height);
            QCoreApplication::processEvents();
            for (const char* name : values) {
                QLabel* l = d.child<QLabel>(name);
                QVERIFY(l);
                QVERIFY2(!l->text().isEmpty() && l->text() != QStringLiteral("–"), name); // filled in
                const QString where = QStringLiteral("%1 at %2 x %3").arg(QLatin1String(name)).arg(width).arg(height);
                QVERIFY2(l->height() >= l->heightForWidth(l->width()), qPrintable(where));
                QVERIFY2(l->mapTo(&d.panel, QPoint(l->width(), 0)).x() <= d.panel.width(), qPrintable(where));
                // Every word on a line of its own at most as wide as the label.
                const QFontMetrics fm(l->font());
                for (const QString& word : l->text().split(QLatin1Char(' '), Qt::SkipEmptyParts))
                    QVERIFY2(fm.horizontalAdvance(word) <= l->contentsRect().width(), qPrintable(where + QLatin1Char(' ') + word));
            }
        }
    }
}

void TestPlanningPanel::pathAsCoverageWhereLanesMerge()
{
    Desk d;
    d.open(loadShared(QStringLiteral("demo-park.geojson")));
    QVERIFY(d.planByClick());
    QImage image(d.view.viewport()->size(), QImage::Format_ARGB32_Premultiplied);
    // Whole field: 0.3 m lanes under 3 px apart are drawn as the light coverage fill with a
    // few arrows, not as lanes.
    d.view.setPixelsPerMetre(2.5 / 0.3);
    d.view.viewport()->render(&image);
    QVERIFY(d.panel.pathLayer()->lastPaintUsedCoverage());
    QVERIFY(d.panel.pathLayer()->lastPaint().arrows >= 1);
    QVERIFY(d.panel.pathLayer()->lastPaint().arrows <= 24);
    QCOMPARE(d.panel.pathLayer()->lastPaint().points, 0);
    // The fill is translucent: a pixel inside the field, away from obstacles and arrows, is
    // not the path's own colour (the field's green shows through).
    const QColor pathBlue(0x0b, 0x3d, 0xc8);
    int pathColoured = 0, sampled = 0;
    for (int y = 0; y < image.height(); y += 7)
        for (int x = 0; x < image.width(); x += 7, ++sampled)
            if (QColor(image.pixel(x, y)) == pathBlue)
                ++pathColoured;
    QVERIFY2(pathColoured * 50 < sampled, qPrintable(QString::number(pathColoured)));
    // Closer in, lanes 3 px apart and more: the lanes themselves.
    d.view.setPixelsPerMetre(4.0 / 0.3);
    d.view.viewport()->render(&image);
    QVERIFY(!d.panel.pathLayer()->lastPaintUsedCoverage());
    QVERIFY(d.panel.pathLayer()->lastPaint().points > 0);
}

void TestPlanningPanel::magnifiedCellsOnTheirPixels()
{
    // A 4 x 3 raster of 0.5 m cells at scene (10, 20): green, transparent, red in turns.
    QImage cells(4, 3, QImage::Format_ARGB32_Premultiplied);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x)
            cells.setPixel(x, y, (x + y) % 3 == 0 ? qRgba(0, 200, 0, 255) : (x + y) % 3 == 1 ? 0u : qRgba(200, 0, 0, 255));
    CellRaster raster;
    raster.levels.push_back(cells);
    raster.imageToScene = QTransform::fromScale(0.5, 0.5) * QTransform::fromTranslate(10, 20);
    const double ppm = 40; // 20 px per cell
    QImage out(200, 100, QImage::Format_ARGB32_Premultiplied);
    out.fill(Qt::white);
    QPainter p(&out);
    p.setTransform(QTransform::fromTranslate(-10, -20) * QTransform::fromScale(ppm, ppm) * QTransform::fromTranslate(5, 7));
    QCOMPARE(drawCellRaster(&p, raster, 0.5, ppm, QRectF(10, 20, 5, 2.5), true), 0);
    p.end();
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) {
            const QColor c = out.pixelColor(5 + 20 * x + 10, 7 + 20 * y + 10); // the cell's middle
            const QString where = QStringLiteral("cell %1,%2").arg(x).arg(y);
            if ((x + y) % 3 == 0)
                QVERIFY2(c == QColor(0, 200, 0), qPrintable(where));
            else if ((x + y) % 3 == 1)
                QVERIFY2(c == QColor(Qt::white), qPrintable(where));
            else
                QVERIFY2(c == QColor(200, 0, 0), qPrintable(where));
        }
    // Outlines (20 px cells) on the cell edges, none inside; nothing outside the raster.
    QVERIFY(out.pixelColor(5 + 20, 7 + 10).value() < 200);
    QCOMPARE(out.pixelColor(5 + 40 + 5, 7 + 10), QColor(200, 0, 0));
    QCOMPARE(out.pixelColor(5 + 80 + 10, 7 + 10), QColor(Qt::white));
    QCOMPARE(out.pixelColor(5 + 10, 7 + 60 + 10), QColor(Qt::white));
}

// A whole park planned at once read "2221 h 05 min" and nothing more: past a working day of
// driving the estimate says to split the field.
void TestPlanningPanel::regressionAWeeksLongPlanSaysToSplitTheField()
{
    Desk d;
    d.open(loadShared(QStringLiteral("demo-park.geojson")));
    QVERIFY(d.planByClick());
    // The demo park at 0.5 m/s: 13.7 km and 773 turns, about 8.2 hours.
    QVERIFY2(d.panel.plan()->report.estimated_time_s > 8 * 3600.0, qPrintable(QString::number(d.panel.plan()->report.estimated_time_s)));
    const QString eta = d.child<QLabel>("etaValue")->text();
    QVERIFY2(eta.contains(QLatin1String("Longer than 8 hours")) && eta.contains(QLatin1String("split the field")), qPrintable(eta));
    // Twice as fast, within a day: no warning.
    auto* speed = d.child<QDoubleSpinBox>("speedSpin");
    speed->setFocus();
    speed->selectAll();
    QTest::keyClicks(speed, QStringLiteral("1.00"));
    QTest::keyClick(speed, Qt::Key_Enter);
    QCOMPARE(speed->value(), 1.0);
    QVERIFY(d.planByClick());
    QVERIFY(d.panel.plan()->report.estimated_time_s < 8 * 3600.0);
    QVERIFY2(!d.child<QLabel>("etaValue")->text().contains(QLatin1String("split")), qPrintable(d.child<QLabel>("etaValue")->text()));
}

QTEST_MAIN(TestPlanningPanel)
#include "test_planning_panel.moc"
