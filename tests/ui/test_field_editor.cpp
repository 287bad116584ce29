// The field editor driven like an operator: real MapView, QTest mouse and key events at
// viewport pixels computed from scene positions. Draws a 4-vertex boundary and a 3-vertex
// obstacle, drags a vertex, inserts one at a midpoint, undoes and redoes back to each
// state, sees a self-intersection appear in the problems panel and go after undo, saves
// to each writable format and reopens, imports each shared format, keeps a saved field
// still outside edit mode, and stores versions in a real field library.
#include "parkbot/field/field_io.hpp"
#include "parkbot/records/database.hpp"
#include "parkbot/records/field_library.hpp"
#include "parkbot/ui/map/map_tool.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/models/field_files.hpp"
#include "parkbot/ui/models/problem_list_model.hpp"
#include "parkbot/ui/tools/draw_ring_tool.hpp"
#include "parkbot/ui/tools/edit_tool.hpp"
#include "parkbot/ui/tools/field_editor_controller.hpp"
#include "parkbot/ui/tools/field_layer.hpp"
#include "parkbot/ui/tools/field_library_dialog.hpp"
#include "parkbot/ui/tools/problems_panel.hpp"
#include "parkbot/ui/tools/vertex_coordinate_dialog.hpp"
#include "test_data.hpp"

#include <QAction>
#include <QApplication>
#include <QContextMenuEvent>
#include <QTimer>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMenu>
#include <QLabel>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

#include <cmath>

using namespace parkbot;
using namespace parkbot::ui;
using namespace parkbot::ui::tools;
using models::FieldDraftState;
using models::RingRef;

namespace {

const GeoPoint kOrigin{48.137, 11.575, 520.0};
// One pixel is 0.1 m: clicks land within 0.071 m of the aimed point.
constexpr double kPxPerMetre = 10.0;
constexpr double kClickTol_m = 0.08;

struct Editor {
    map::MapView view;
    FieldEditorController* controller = nullptr;
    QStringList questions;
    bool answer = true;

    Editor()
    {
        view.resize(1000, 800);
        view.setOrigin(kOrigin);
        view.setPixelsPerMetre(kPxPerMetre);
        view.centerOn(0, 0);
        view.show();
        controller = new FieldEditorController(&view, &view);
        controller->setDiscardConfirmation([this](const QString& q) {
            questions << q;
            return answer;
        });
    }
    models::FieldDraft& draft() { return *controller->draft(); }
    QPoint px(Point2 local_m) { return view.mapFromScene(controller->layer()->toScene(local_m)); }
    QWidget* vp() { return view.viewport(); }
    void click(Point2 p) { QTest::mouseClick(vp(), Qt::LeftButton, {}, px(p)); }
    void dclick(Point2 p) { QTest::mouseDClick(vp(), Qt::LeftButton, {}, px(p)); }
    void drag(Point2 from, Point2 to)
    {
        QTest::mousePress(vp(), Qt::LeftButton, {}, px(from));
        const QPoint a = px(from), b = px(to);
        for (int k = 1; k <= 8; ++k)
            QTest::mouseMove(vp(), a + (b - a) * k / 8);
        QTest::mouseRelease(vp(), Qt::LeftButton, {}, b);
    }
    void key(int k) { QTest::keyClick(vp(), static_cast<Qt::Key>(k)); }
};

bool near(Point2 a, Point2 b, double tol = kClickTol_m) { return distance_m(a, b) <= tol; }

bool ringNear(const Ring& r, const Ring& expected, double tol = kClickTol_m)
{
    if (r.size() != expected.size())
        return false;
    for (std::size_t i = 0; i < r.size(); ++i)
        if (!near(r[i], expected[i], tol))
            return false;
    return true;
}

const models::DraftProblem* findProblem(const models::FieldDraft& d, const std::string& code)
{
    for (const auto& p : d.problems())
        if (p.problem.code == code)
            return &p;
    return nullptr;
}

GeoPoint atHeight(GeoPoint g, double h)
{
    g.height_m = h;
    return g;
}

// Same field within tol metres, compared through WGS84 (frames may differ).
bool sameField(const Field& a, const FieldDraftState& b, double tol)
{
    const LocalFrame bf(b.origin);
    const auto same = [&](const Ring& ra, const Ring& rb) {
        if (ra.size() != rb.size())
            return false;
        for (std::size_t i = 0; i < ra.size(); ++i)
            if (distance_m(ra[i], a.frame().toLocal2(atHeight(bf.toGeo2(rb[i]), a.frame().origin().height_m))) > tol)
                return false;
        return true;
    };
    if (!same(a.boundary(), b.boundary) || a.obstacles().size() != b.obstacles.size())
        return false;
    for (std::size_t i = 0; i < b.obstacles.size(); ++i)
        if (!same(a.obstacles()[i].ring, b.obstacles[i].ring) || a.obstacles()[i].name != b.obstacles[i].name)
            return false;
    return true;
}

const Point2 A{-20, -15}, B{20, -15}, C{20, 15}, D{-20, 15};
const Point2 O1{-5, -5}, O2{5, -5}, O3{0, 5};

} // namespace

class TestFieldEditor : public QObject {
    Q_OBJECT
private slots:
    void drawEditUndoRedo();
    void selfIntersectionShowsInThePanelUntilUndone();
    void deleteVertexKeepsThree();
    void centreHandleMovesTheRing();
    void typedCoordinatesMoveTheVertex();
    void handlesKeepTheirPixelSize();
    void savedFieldCannotBeDraggedOutsideEditMode();
    void cancelAsksAndRestores();
    void saveAndReopenEachWritableFormat();
    void importEachSharedFormat();
    void fieldLibraryKeepsVersions();
    void namePlatesAreWholeAndAboveThePlan();
};

void TestFieldEditor::drawEditUndoRedo()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    QSignalSpy editMode(e.controller, &FieldEditorController::editModeChanged);
    QSignalSpy valid(e.controller, &FieldEditorController::validFieldChanged);
    QSignalSpy stats(e.controller, &FieldEditorController::statsChanged);
    QVERIFY(e.controller->newField());
    QCOMPARE(editMode.count(), 1);
    QVERIFY(e.controller->isEditing());
    QCOMPARE(e.view.tool(), static_cast<map::MapTool*>(e.controller->boundaryTool()));
    const FieldDraftState s0 = e.draft().state();

    // Boundary: three clicks and a double-click on the fourth corner.
    e.click(A);
    e.click(B);
    QTest::mouseMove(e.vp(), e.px(C));
    QVERIFY(e.controller->statsText().startsWith(QStringLiteral("Drawing: 2 vertices")));
    QVERIFY(stats.count() > 0 && stats.last().at(0).toDouble() > 500.0); // A, B and the cursor at C: 600 m^2
    e.click(C);
    QVERIFY(!e.draft().hasBoundary()); // not a change until closed
    e.dclick(D);
    QVERIFY2(ringNear(e.draft().ring(RingRef::boundary()), {A, B, C, D}), "boundary as clicked");
    QCOMPARE(e.controller->undoStack()->count(), 1);
    QCOMPARE(e.view.tool(), static_cast<map::MapTool*>(e.controller->editTool()));
    QVERIFY(e.draft().isValid());
    QVERIFY(valid.count() > 0 && valid.last().at(0).toBool());
    QVERIFY(std::abs(e.draft().area_m2() - 1200.0) < 10.0);
    QVERIFY(e.controller->statsText().contains(QStringLiteral("perimeter 140.")));
    const FieldDraftState s1 = e.draft().state();

    // Obstacle: three clicks, a fourth taken back with Backspace, Enter closes.
    e.controller->drawObstacle();
    QCOMPARE(e.view.tool(), static_cast<map::MapTool*>(e.controller->obstacleTool()));
    e.click(O1);
    e.click(O2);
    e.click(O3);
    e.click(Point2{8, 8});
    QCOMPARE(e.controller->obstacleTool()->vertices().size(), std::size_t(4));
    e.key(Qt::Key_Backspace);
    QCOMPARE(e.controller->obstacleTool()->vertices().size(), std::size_t(3));
    // Undo while drawing takes back the last vertex, not the boundary.
    e.click(Point2{8, 8});
    QVERIFY(e.controller->undoAction()->isEnabled());
    e.controller->undoAction()->trigger();
    QCOMPARE(e.controller->obstacleTool()->vertices().size(), std::size_t(3));
    QVERIFY(e.draft().state() == s1);
    e.key(Qt::Key_Return);
    QCOMPARE(e.draft().obstacleCount(), 1);
    QVERIFY(ringNear(e.draft().ring(RingRef::obstacle(0)), {O1, O2, O3}));
    QCOMPARE(e.controller->undoStack()->count(), 2);
    QVERIFY(e.draft().isValid());
    QVERIFY(std::abs(e.draft().area_m2() - 1150.0) < 10.0);
    const FieldDraftState s2 = e.draft().state();

    // Esc cancels a ring being drawn: nothing changes.
    e.controller->drawObstacle();
    e.click(Point2{10, 0});
    e.click(Point2{12, 0});
    e.key(Qt::Key_Escape);
    QVERIFY(e.draft().state() == s2);
    QCOMPARE(e.controller->undoStack()->count(), 2);
    e.controller->editVertices();

    // Drag corner C: one command for the whole drag.
    const Point2 C2{25, 18};
    e.drag(C, C2);
    QCOMPARE(e.controller->undoStack()->count(), 3);
    QVERIFY(ringNear(e.draft().ring(RingRef::boundary()), {A, B, C2, D}));
    const FieldDraftState s3 = e.draft().state();

    // Click the "+" in the middle of edge A-B: a vertex is inserted there.
    const Point2 mid{0, -15};
    QVERIFY(e.controller->editTool()->hitAt(e.px(mid)).has_value());
    QCOMPARE(int(e.controller->editTool()->hitAt(e.px(mid))->kind), int(Handle::Kind::Midpoint));
    e.click(mid);
    QCOMPARE(e.controller->undoStack()->count(), 4);
    const Ring withMid = e.draft().ring(RingRef::boundary());
    QCOMPARE(withMid.size(), std::size_t(5));
    QVERIFY(near(withMid[1], mid, 0.01)); // exactly the midpoint of the ring's own vertices
    QCOMPARE(e.controller->editTool()->selection()->vertex, 1);
    const FieldDraftState s4 = e.draft().state();

    // Undo back to every state, then redo forward again: exact states each time.
    const std::vector<FieldDraftState> states{s0, s1, s2, s3, s4};
    for (int i = 3; i >= 0; --i) {
        e.controller->undoAction()->trigger();
        QVERIFY2(e.draft().state() == states[static_cast<std::size_t>(i)], qPrintable(QString::number(i)));
    }
    QVERIFY(!e.controller->undoAction()->isEnabled());
    for (int i = 1; i <= 4; ++i) {
        e.controller->redoAction()->trigger();
        QVERIFY2(e.draft().state() == states[static_cast<std::size_t>(i)], qPrintable(QString::number(i)));
    }
    QVERIFY(!e.controller->redoAction()->isEnabled());
    // Renaming is a command too.
    QVERIFY(e.controller->renameField(QStringLiteral("Great lawn")));
    QCOMPARE(e.draft().name(), std::string("Great lawn"));
    e.controller->undoAction()->trigger();
    QVERIFY(e.draft().state() == s4);
    // Ctrl+Z on the map does the same as the action would (QKeySequence::Undo).
    QCOMPARE(e.controller->undoAction()->shortcut(), QKeySequence(QKeySequence::Undo));
    QCOMPARE(e.controller->redoAction()->shortcuts().front(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
}

void TestFieldEditor::selfIntersectionShowsInThePanelUntilUndone()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    ProblemsPanel panel(e.controller);
    panel.resize(600, 300);
    panel.show();
    e.controller->newField();
    QVERIFY(panel.table()->isVisible()); // a new field's missing boundary is its one row
    QVERIFY(!panel.emptyNote()->isVisible());
    e.click(A);
    e.click(B);
    e.click(C);
    e.dclick(D);
    QVERIFY(e.draft().isValid());
    QCOMPARE(panel.table()->model()->rowCount(), 0);
    QVERIFY(panel.summaryText().contains(QStringLiteral("ready to plan")));
    // No empty grid: a line says there is nothing to list.
    QVERIFY(!panel.table()->isVisible());
    QVERIFY(panel.emptyNote()->isVisible());
    QVERIFY2(panel.emptyNote()->text().startsWith(QStringLiteral("No problems")), qPrintable(panel.emptyNote()->text()));

    // Drag corner B across the opposite edge C-D: the ring crosses itself.
    QSignalSpy problems(e.controller, &FieldEditorController::problemsChanged);
    e.drag(B, Point2{-10, 25});
    QVERIFY(problems.count() >= 1);
    QVERIFY(!e.draft().isValid());
    QVERIFY(!e.controller->validField());
    const models::DraftProblem* p = findProblem(e.draft(), "self-intersection");
    QVERIFY(p);
    QAbstractItemModel* model = panel.table()->model();
    QVERIFY(model->rowCount() >= 1);
    QVERIFY(panel.table()->isVisible());
    QVERIFY(!panel.emptyNote()->isVisible());
    int row = -1;
    for (int r = 0; r < model->rowCount(); ++r)
        if (model->index(r, 0).data(models::ProblemListModel::CodeRole).toString() == QStringLiteral("self-intersection"))
            row = r;
    QVERIFY(row >= 0);
    QCOMPARE(model->index(row, 0).data().toString(), QStringLiteral("Error"));
    QVERIFY(!model->index(row, 0).data(Qt::DecorationRole).value<QIcon>().isNull()); // icon and word
    QVERIFY(model->index(row, 1).data().toString().startsWith(QStringLiteral("Boundary, edge")));
    QVERIFY(panel.summaryText().contains(QStringLiteral("1 error")));
    // Regression (found in an audit): at the dock's default width (300 px) the location, sized to
    // its contents, pushed the Problem column out of view. The problem keeps most of the width.
    panel.resize(300, 300);
    QCoreApplication::processEvents();
    const int messageWidth = panel.table()->columnWidth(2);
    QVERIFY2(messageWidth >= panel.table()->viewport()->width() / 3 &&
                 panel.table()->columnViewportPosition(2) + messageWidth <= panel.table()->viewport()->width() + 1,
             qPrintable(QStringLiteral("message column %1 px at %2 of a %3 px table").arg(messageWidth)
                            .arg(panel.table()->columnViewportPosition(2)).arg(panel.table()->viewport()->width())));
    panel.resize(600, 300);
    QCoreApplication::processEvents();

    // Clicking the row marks it on the map and shows it.
    QSignalSpy shown(e.controller, &FieldEditorController::showSceneRect);
    const QRect cell = panel.table()->visualRect(model->index(row, 2));
    QTest::mouseClick(panel.table()->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(shown.count(), 1);
    const QRectF rect = shown.first().at(0).toRectF();
    QVERIFY(rect.contains(e.controller->layer()->toScene(*p->at_m)));
    QVERIFY(e.controller->layer()->highlight().has_value());
    QVERIFY(e.view.mapToScene(e.view.viewport()->rect()).boundingRect().contains(e.controller->layer()->toScene(*p->at_m)));

    // Undo: the problem is gone from the draft and the panel.
    e.controller->undoAction()->trigger();
    QVERIFY(e.draft().isValid());
    QVERIFY(!findProblem(e.draft(), "self-intersection"));
    QCOMPARE(panel.table()->model()->rowCount(), 0);
    QVERIFY(!e.controller->layer()->highlight().has_value());
}

void TestFieldEditor::deleteVertexKeepsThree()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    e.controller->newField();
    e.click(A);
    e.click(B);
    e.click(C);
    e.dclick(D);
    e.controller->drawObstacle();
    e.click(O1);
    e.click(O2);
    e.dclick(O3);
    // Select corner D with a click, Delete removes it (one command).
    e.click(D);
    QCOMPARE(e.controller->editTool()->selection()->vertex, 3);
    QVERIFY(e.controller->deleteVertexAction()->isEnabled());
    const int before = e.controller->undoStack()->count();
    e.key(Qt::Key_Delete);
    QCOMPARE(e.draft().ring(RingRef::boundary()).size(), std::size_t(3));
    QCOMPARE(e.controller->undoStack()->count(), before + 1);
    // At 3 vertices: refused, with a message.
    QSignalSpy messages(e.controller, &FieldEditorController::statusMessage);
    e.click(O2);
    QVERIFY(e.controller->editTool()->selection()->ring == RingRef::obstacle(0));
    e.key(Qt::Key_Delete);
    QCOMPARE(e.draft().ring(RingRef::obstacle(0)).size(), std::size_t(3));
    QCOMPARE(e.controller->undoStack()->count(), before + 1);
    bool said = false;
    for (const auto& m : messages)
        said = said || m.at(0).toString().contains(QStringLiteral("at least 3")) || m.at(0).toString().contains(QStringLiteral("last 3"));
    QVERIFY(said);
    // A real right-click context menu on a boundary vertex: "Delete vertex" from the popup.
    e.click(A);
    QCOMPARE(e.draft().ring(RingRef::boundary()).size(), std::size_t(3));
    e.controller->undoAction()->trigger(); // D back: 4 vertices
    QCOMPARE(e.draft().ring(RingRef::boundary()).size(), std::size_t(4));
    bool triggered = false;
    QTimer::singleShot(0, [&] {
        if (auto* popup = qobject_cast<QMenu*>(QApplication::activePopupWidget())) {
            if (QAction* a = popup->findChild<QAction*>(QStringLiteral("deleteVertex")); a && a->isEnabled()) {
                a->trigger();
                triggered = true;
            }
            popup->close();
        }
    });
    QContextMenuEvent menuEvent(QContextMenuEvent::Mouse, e.px(B), e.vp()->mapToGlobal(e.px(B)));
    QApplication::sendEvent(e.vp(), &menuEvent);
    QVERIFY(triggered);
    QCOMPARE(e.draft().ring(RingRef::boundary()).size(), std::size_t(3));
    QVERIFY(!ringNear({e.draft().ring(RingRef::boundary())[1]}, {B})); // B was the one removed
    QCOMPARE(e.controller->undoStack()->count(), before + 1); // undo took one back

    // The context menu offers the same, disabled here, and deletes the obstacle.
    std::unique_ptr<QMenu> menu(e.controller->editTool()->contextMenuAt(e.px(O2), &e.view));
    QVERIFY(menu);
    QAction* del = menu->findChild<QAction*>(QStringLiteral("deleteVertex"));
    QVERIFY(del && !del->isEnabled());
    QAction* delObstacle = menu->findChild<QAction*>(QStringLiteral("deleteObstacle"));
    QVERIFY(delObstacle);
    delObstacle->trigger();
    QCOMPARE(e.draft().obstacleCount(), 0);
    e.controller->undoAction()->trigger();
    QCOMPARE(e.draft().obstacleCount(), 1);
}

void TestFieldEditor::centreHandleMovesTheRing()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    e.controller->newField();
    e.click(A);
    e.click(B);
    e.click(C);
    e.dclick(D);
    e.controller->drawObstacle();
    e.click(O1);
    e.click(O2);
    e.dclick(O3);
    const Ring before = e.draft().ring(RingRef::obstacle(0));
    const Box2 box = boundingBox(before);
    const Point2 centre = 0.5 * (box.min + box.max);
    const auto hit = e.controller->editTool()->hitAt(e.px(centre));
    QVERIFY(hit && hit->kind == Handle::Kind::Centre && hit->ring == RingRef::obstacle(0));
    const int count = e.controller->undoStack()->count();
    e.drag(centre, centre + Point2{6, 3});
    QCOMPARE(e.controller->undoStack()->count(), count + 1);
    const Ring after = e.draft().ring(RingRef::obstacle(0));
    for (std::size_t i = 0; i < before.size(); ++i)
        QVERIFY(near(after[i], before[i] + Point2{6, 3}));
    QVERIFY(ringNear(e.draft().ring(RingRef::boundary()), {A, B, C, D})); // the boundary stayed

    // Put the obstacle back in the middle: the boundary's centre handle steps aside, and
    // dragging it moves the boundary alone.
    e.controller->undoAction()->trigger();
    QPointF boundaryCentre;
    for (QGraphicsItem* item : e.view.scene()->items())
        if (auto* h = dynamic_cast<HandlesItem*>(item))
            for (const Handle& handle : h->handles())
                if (handle.kind == Handle::Kind::Centre) {
                    const auto at = e.controller->editTool()->hitAt(e.view.mapFromScene(handle.scene));
                    QVERIFY(at && at->kind == Handle::Kind::Centre);
                    if (at->ring.isBoundary())
                        boundaryCentre = handle.scene;
                }
    QVERIFY(!boundaryCentre.isNull());
    const Point2 grab = e.controller->layer()->toLocal(boundaryCentre);
    e.drag(grab, grab + Point2{-4, 2});
    QVERIFY(ringNear(e.draft().ring(RingRef::boundary()), {A + Point2{-4, 2}, B + Point2{-4, 2}, C + Point2{-4, 2},
                                                           D + Point2{-4, 2}}, 0.15));
    QVERIFY(e.draft().ring(RingRef::obstacle(0)) == before);
}

void TestFieldEditor::typedCoordinatesMoveTheVertex()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    e.controller->newField();
    e.click(A);
    e.click(B);
    e.click(C);
    e.dclick(D);
    // The prompt is the real dialog, filled in by keyboard.
    const GeoPoint target = e.draft().frame().toGeo2(Point2{22.5, -17.25});
    int prompts = 0;
    e.controller->editTool()->setCoordinatePrompt(
        [&](const models::FieldDraft& draft, EditTool::VertexRef v, QWidget*) -> std::optional<Point2> {
            ++prompts;
            VertexCoordinateDialog dialog(draft.frame(), draft.ring(v.ring)[static_cast<std::size_t>(v.vertex)],
                                          QStringLiteral("test"));
            // Shown in lat/lon first; the values are the vertex's own.
            const GeoPoint now = draft.frame().toGeo2(draft.ring(v.ring)[static_cast<std::size_t>(v.vertex)]);
            if (std::abs(dialog.firstBox()->value() - now.lat_deg) > 1e-8)
                return std::nullopt;
            dialog.firstBox()->selectAll();
            QTest::keyClicks(dialog.firstBox(), QString::number(target.lat_deg, 'f', 8));
            dialog.secondBox()->selectAll();
            QTest::keyClicks(dialog.secondBox(), QString::number(target.lon_deg, 'f', 8));
            return dialog.point_m();
        });
    e.click(B);
    e.key(Qt::Key_Return);
    QCOMPARE(prompts, 1);
    QVERIFY(near(e.draft().ring(RingRef::boundary())[1], Point2{22.5, -17.25}, 0.002)); // 1e-8 deg ~ 1 mm
    // In local metres: exact.
    e.controller->editTool()->setCoordinatePrompt(
        [&](const models::FieldDraft& draft, EditTool::VertexRef v, QWidget*) -> std::optional<Point2> {
            VertexCoordinateDialog dialog(draft.frame(), draft.ring(v.ring)[static_cast<std::size_t>(v.vertex)],
                                          QStringLiteral("test"));
            dialog.setMode(VertexCoordinateDialog::Mode::LocalMetres);
            if (std::abs(dialog.firstBox()->value() - 22.5) > 0.002)
                return std::nullopt; // the mode switch converted the position
            dialog.firstBox()->setValue(21.125);
            dialog.secondBox()->setValue(-16.5);
            return dialog.point_m();
        });
    e.controller->typeCoordinatesAction()->trigger();
    QVERIFY(e.draft().ring(RingRef::boundary())[1] == (Point2{21.125, -16.5}));
}

void TestFieldEditor::handlesKeepTheirPixelSize()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    e.controller->newField();
    e.click(A);
    e.click(B);
    e.click(C);
    e.dclick(D);
    // 8 px off a vertex hits it at any zoom; 14 px off does not.
    for (double ppm : {2.0, 10.0, 60.0}) {
        e.view.setPixelsPerMetre(ppm);
        e.view.centerOn(e.controller->layer()->toScene(A));
        const QPoint p = e.px(A);
        const auto hit = e.controller->editTool()->hitAt(p + QPoint(8, 0));
        QVERIFY(hit && hit->kind == Handle::Kind::Vertex && hit->index == 0);
        const auto miss = e.controller->editTool()->hitAt(p + QPoint(-14, 0));
        QVERIFY(!miss || miss->kind != Handle::Kind::Vertex);
    }
    // The handles item draws in device pixels over every layer.
    bool found = false;
    for (QGraphicsItem* item : e.view.scene()->items())
        if (auto* h = dynamic_cast<HandlesItem*>(item)) {
            found = true;
            QCOMPARE(h->zValue(), map::z::kEditor);
            QVERIFY(h->handles().size() >= 4 + 1); // vertices and a centre at least
        }
    QVERIFY(found);
}

void TestFieldEditor::savedFieldCannotBeDraggedOutsideEditMode()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    e.controller->newField();
    e.click(A);
    e.click(B);
    e.click(C);
    e.dclick(D);
    QVERIFY(e.controller->layer()->isEditing());
    QVERIFY(e.controller->save());
    QVERIFY(!e.controller->isEditing());
    QVERIFY(!e.controller->layer()->isEditing());
    QVERIFY(e.view.tool() == nullptr);
    QCOMPARE(e.controller->undoStack()->count(), 0);
    QVERIFY(!e.controller->undoAction()->isEnabled());
    const FieldDraftState saved = e.draft().state();
    const QPointF centreBefore = e.view.mapToScene(e.view.viewport()->rect().center());
    e.drag(C, Point2{30, 25}); // a stray drag on a vertex
    QVERIFY(e.draft().state() == saved);
    // ... pans the map instead.
    QVERIFY(e.view.mapToScene(e.view.viewport()->rect().center()) != centreBefore);
    e.key(Qt::Key_Delete);
    QVERIFY(e.draft().state() == saved);
}

void TestFieldEditor::cancelAsksAndRestores()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    e.controller->newField();
    e.click(A);
    e.click(B);
    e.click(C);
    e.dclick(D);
    e.controller->save();
    const FieldDraftState committed = e.draft().state();
    QSignalSpy dirty(e.controller, &FieldEditorController::dirtyChanged);
    e.controller->beginEditAction()->trigger();
    QVERIFY(e.controller->isEditing());
    QVERIFY(e.controller->cancel()); // no changes yet: no question
    QCOMPARE(e.questions.size(), 0);
    QVERIFY(!e.controller->isEditing());
    QCOMPARE(dirty.count(), 0);
    e.controller->beginEdit();
    e.drag(C, Point2{26, 19});
    QVERIFY(e.controller->hasUnsavedEdits());
    // Dragging a "+" inserts the vertex where it is let go: one command.
    const int count = e.controller->undoStack()->count();
    e.drag(Point2{0, -15}, Point2{2, -22});
    QCOMPARE(e.controller->undoStack()->count(), count + 1);
    QCOMPARE(e.draft().ring(RingRef::boundary()).size(), std::size_t(5));
    QVERIFY(near(e.draft().ring(RingRef::boundary())[1], Point2{2, -22}));
    e.answer = false; // "keep editing"
    // Opening another file asks too, and keeps the edits when told to.
    QVERIFY(!e.controller->openFile(test::sharedData(QStringLiteral("fields/demo-park.geojson"))));
    QCOMPARE(e.questions.size(), 1);
    QVERIFY(e.controller->isEditing());
    QVERIFY(!e.controller->cancel());
    QCOMPARE(e.questions.size(), 2);
    QVERIFY(e.controller->isEditing());
    QVERIFY(!(e.draft().state() == committed));
    e.answer = true;
    QVERIFY(e.controller->cancelEditsAction()->isEnabled());
    e.controller->cancelEditsAction()->trigger();
    QCOMPARE(e.questions.size(), 3);
    QVERIFY(!e.controller->isEditing());
    QVERIFY(e.draft().state() == committed);
}

void TestFieldEditor::saveAndReopenEachWritableFormat()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    e.controller->newField();
    e.click(A);
    e.click(B);
    e.click(C);
    e.dclick(D);
    e.controller->drawObstacle();
    e.click(O1);
    e.click(O2);
    e.dclick(O3);
    e.controller->save();
    const Field field = *e.controller->validField();
    QVERIFY(e.controller->isDirty());
    QTemporaryDir dir;
    QSignalSpy errors(e.controller, &FieldEditorController::errorOccurred);
    for (const auto& [name, format] : {std::pair{"field.geojson", FieldFormat::GeoJson}, std::pair{"field.kml", FieldFormat::Kml},
                                       std::pair{"map.json", FieldFormat::OpenMower}}) {
        const QString path = dir.filePath(QString::fromLatin1(name));
        QVERIFY(e.controller->saveFile(path, format));
        QVERIFY(!e.controller->isDirty());
        QVERIFY(e.controller->openFile(path));
        QCOMPARE(e.controller->filePath(), path);
        QVERIFY(!e.controller->isDirty());
        QVERIFY2(sameField(field, e.draft().state(), 1e-3), name); // 1 mm
        QVERIFY(e.draft().isValid());
    }
    QCOMPARE(errors.count(), 0);
    // An invalid field is not written.
    e.controller->beginEdit();
    e.drag(e.draft().ring(RingRef::boundary())[1], Point2{-10, 25});
    QVERIFY(!e.draft().isValid());
    QVERIFY(!e.controller->saveFile(dir.filePath(QStringLiteral("bad.geojson")), FieldFormat::GeoJson));
    QCOMPARE(errors.count(), 1);
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("bad.geojson"))));
}

void TestFieldEditor::importEachSharedFormat()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    QSignalSpy replaced(e.controller, &FieldEditorController::fieldReplaced);
    const char* files[] = {"fields/demo-park.geojson", "fields/f2c-test1.xml", "fields/openmower-garden-map.json",
                           "fields/paper-trial-field.geojson"};
    for (const char* f : files) {
        const QString path = test::sharedData(QString::fromLatin1(f));
        QVERIFY(e.controller->openFile(path));
        QVERIFY2(e.draft().isValid(), f);
        QVERIFY(!e.controller->isEditing());
        QVERIFY(!e.controller->isDirty());
        // The map came to the field: its extent is in view.
        const QRectF visible = e.view.mapToScene(e.view.viewport()->rect()).boundingRect();
        QVERIFY2(visible.contains(e.controller->fieldSceneRect().center()), f);
    }
    QCOMPARE(replaced.count(), 4);
    // The paper's field: one 3-vertex obstacle in a 44.87 m^2 quadrilateral.
    QCOMPARE(e.draft().obstacleCount(), 1);
    QCOMPARE(e.draft().ring(RingRef::obstacle(0)).size(), std::size_t(3));
    QVERIFY(std::abs(std::abs(signedArea_m2(e.draft().ring(RingRef::boundary()))) - 44.87) < 0.5);
    // A broken file: an error, the field stays.
    const FieldDraftState before = e.draft().state();
    QSignalSpy errors(e.controller, &FieldEditorController::errorOccurred);
    QVERIFY(!e.controller->openFile(QStringLiteral("/nonexistent.kml")));
    QCOMPARE(errors.count(), 1);
    QVERIFY(e.draft().state() == before);
}

void TestFieldEditor::fieldLibraryKeepsVersions()
{
    QTemporaryDir dir;
    records::Database db(dir.filePath(QStringLiteral("station.sqlite")).toStdString());
    records::FieldLibrary library(db);
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    e.controller->newField();
    e.click(A);
    e.click(B);
    e.click(C);
    e.dclick(D);
    e.controller->save();
    const Field v1 = *e.controller->validField();
    FieldLibraryDialog dialog(&library, e.controller);
    // Regression (audit): "&Fields (latest version):" showed its ampersand (a mnemonic label
    // without a buddy).
    for (const QLabel* l : dialog.findChildren<QLabel*>())
        if (l->text().contains(QLatin1Char('&')))
            QVERIFY2(l->buddy(), qPrintable(l->text()));
    dialog.nameEdit()->setText(QStringLiteral("Great lawn"));
    QSignalSpy saved(&dialog, &FieldLibraryDialog::versionSaved);
    QVERIFY(dialog.saveCurrent());
    QCOMPARE(saved.count(), 1);
    QCOMPARE(saved.last().at(1).toInt(), 1);
    QVERIFY(!e.controller->isDirty());
    // Version 2 after an edit.
    e.controller->beginEdit();
    e.drag(C, Point2{24, 20});
    e.controller->save();
    QVERIFY(dialog.saveCurrent());
    QCOMPARE(saved.last().at(1).toInt(), 2);
    QCOMPARE(dialog.fieldList()->topLevelItemCount(), 1);
    QCOMPARE(dialog.fieldList()->topLevelItem(0)->text(1), QStringLiteral("2"));
    QCOMPARE(dialog.versionList()->topLevelItemCount(), 2);
    // Reopen version 1: the geometry of then.
    dialog.versionList()->setCurrentItem(dialog.versionList()->topLevelItem(0));
    QVERIFY(dialog.openSelected());
    QVERIFY(sameField(v1, e.draft().state(), 1e-3));
    QCOMPARE(e.draft().name(), std::string("Great lawn"));
    // An invalid field is refused with a visible reason.
    e.controller->beginEdit();
    e.drag(e.draft().ring(RingRef::boundary())[1], Point2{-10, 25});
    QVERIFY(!e.draft().isValid());
    QVERIFY(!dialog.saveCurrent());
    QVERIFY(dialog.statusText().contains(QStringLiteral("error")));
    QCOMPARE(library.versions(saved.last().at(0).toLongLong()).size(), std::size_t(2));
}

void TestFieldEditor::namePlatesAreWholeAndAboveThePlan()
{
    Editor e;
    QVERIFY(QTest::qWaitForWindowExposed(&e.view));
    QVERIFY(e.controller->openFile(test::sharedData(QStringLiteral("fields/demo-park.geojson"))));
    tools::FieldLayer* layer = e.controller->layer();
    const std::vector<tools::MapLabelItem*> labels = layer->labels();
    QCOMPARE(static_cast<int>(labels.size()), 1 + e.draft().obstacleCount());
    for (int i = 0; i < e.draft().obstacleCount(); ++i) {
        tools::MapLabelItem* l = labels[static_cast<std::size_t>(1 + i)];
        // The obstacle's name, in full.
        QCOMPARE(l->text(), e.draft().ringLabel(RingRef::obstacle(i)));
        QVERIFY(l->text().startsWith(QStringLiteral("Obstacle %1").arg(i + 1)));
        QCOMPARE(l->scene(), layer->scene());
        // Above the plan's path and the live layers, in pixels whatever the zoom.
        QVERIFY(l->zValue() > map::z::kTrail && l->zValue() < map::z::kRobot);
        QVERIFY(l->flags() & QGraphicsItem::ItemIgnoresTransformations);
        QVERIFY(l->boundingRect().width() >= QFontMetricsF(QFont()).horizontalAdvance(l->text()));
        // Beside the obstacle (below its lowest point), so a small one is not covered, and
        // all of it on screen when the obstacle is.
        const QRectF ring = layer->sceneRing(RingRef::obstacle(i)).boundingRect();
        const QRect plate = l->deviceTransform(e.view.viewportTransform()).mapRect(l->boundingRect()).toAlignedRect();
        QVERIFY(plate.top() >= e.view.mapFromScene(ring.bottomLeft()).y());
        QVERIFY2(e.view.viewport()->rect().contains(plate), qPrintable(l->text()));
    }
    // Zoomed out 10 times the plates keep their pixel size.
    const QRect before = labels[1]->deviceTransform(e.view.viewportTransform()).mapRect(labels[1]->boundingRect()).toAlignedRect();
    e.view.setPixelsPerMetre(e.view.pixelsPerMetre() / 10);
    const QRect after = labels[1]->deviceTransform(e.view.viewportTransform()).mapRect(labels[1]->boundingRect()).toAlignedRect();
    QCOMPARE(after.size(), before.size());
    // Hiding the layer (the layer list) hides its names too.
    layer->setVisible(false);
    for (tools::MapLabelItem* l : labels)
        QVERIFY(!l->isVisible());
    layer->setVisible(true);
    QVERIFY(labels[1]->isVisible());
}

QTEST_MAIN(TestFieldEditor)
#include "test_field_editor.moc"
