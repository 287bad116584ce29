#include "parkbot/ui/tools/edit_tool.hpp"

#include "parkbot/ui/map/map_tool.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/tools/field_commands.hpp"
#include "parkbot/ui/tools/field_layer.hpp"
#include "parkbot/ui/tools/vertex_coordinate_dialog.hpp"

#include <QContextMenuEvent>
#include <QGraphicsScene>
#include <QKeyEvent>
#include <QMenu>
#include <QUndoStack>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::tools {

using models::RingRef;

namespace {
constexpr double kDragStartPx = 3.0;

double pixelDistance(QPointF a, QPoint b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

Point2 midpoint(const Ring& r, int edge)
{
    const Point2 a = r[static_cast<std::size_t>(edge)];
    const Point2 b = r[static_cast<std::size_t>((edge + 1) % static_cast<int>(r.size()))];
    return 0.5 * (a + b);
}

Point2 centre(const Ring& r)
{
    const Box2 box = boundingBox(r);
    return 0.5 * (box.min + box.max);
}
} // namespace

EditTool::EditTool(FieldLayer* layer, QUndoStack* stack, QObject* parent)
    : MapTool(parent)
    , layer_(layer)
    , stack_(stack)
{
    prompt_ = [](const models::FieldDraft& draft, VertexRef v, QWidget* parentWidget) -> std::optional<Point2> {
        VertexCoordinateDialog dialog(draft.frame(), draft.ring(v.ring)[static_cast<std::size_t>(v.vertex)],
                                      tr("vertex %1 of %2").arg(v.vertex).arg(draft.ringLabel(v.ring)), parentWidget);
        if (dialog.exec() != QDialog::Accepted)
            return std::nullopt;
        return dialog.point_m();
    };
    connect(layer->draft(), &models::FieldDraft::changed, this, [this] {
        // A selection on a vertex that no longer exists is dropped.
        if (selection_ && layer_ && layer_->draft()) {
            const Ring& r = layer_->draft()->ring(selection_->ring);
            if (selection_->vertex >= static_cast<int>(r.size()))
                select(std::nullopt);
        }
        refresh();
    });
}

EditTool::~EditTool()
{
    delete handles_.data();
}

void EditTool::activate(map::MapView* view)
{
    MapTool::activate(view);
    if (!handles_)
        handles_ = new HandlesItem;
    view->scene()->addItem(handles_);
    view->viewport()->installEventFilter(this);
    // Midpoint handles depend on the zoom (hidden on edges too short to hold them).
    viewConnection_ = connect(view, &map::MapView::viewChanged, this, &EditTool::refresh);
    refresh();
    emit hintChanged(hint());
}

void EditTool::deactivate()
{
    if (drag_ && layer_)
        layer_->clearPreview();
    drag_.reset();
    if (view())
        view()->viewport()->removeEventFilter(this);
    disconnect(viewConnection_);
    if (handles_ && handles_->scene())
        handles_->scene()->removeItem(handles_);
    MapTool::deactivate();
}

void EditTool::select(std::optional<VertexRef> vertex)
{
    if (selection_ == vertex)
        return;
    selection_ = vertex;
    refresh();
    emit selectionChanged();
    emit hintChanged(hint());
}

std::optional<EditTool::Hit> EditTool::hitAt(QPoint viewPos) const
{
    if (!view() || !layer_ || !layer_->draft())
        return std::nullopt;
    const models::FieldDraft& draft = *layer_->draft();
    std::optional<Hit> best;
    double bestPx = HandlesItem::kHitRadiusPx;
    int bestRank = 99;
    // Vertices before "+" before centres, then the nearest; on a tie the later ring (an
    // obstacle drawn over the boundary) wins.
    const auto consider = [&](Handle::Kind kind, int rank, RingRef ring, int index, QPointF scene) {
        const double d = pixelDistance(view()->mapFromScene(scene), viewPos);
        if (d <= HandlesItem::kHitRadiusPx && (rank < bestRank || (rank == bestRank && d <= bestPx))) {
            best = Hit{kind, ring, index};
            bestPx = d;
            bestRank = rank;
        }
    };
    for (RingRef ring : draft.rings()) {
        const Ring& r = draft.ring(ring);
        const int n = static_cast<int>(r.size());
        for (int i = 0; i < n; ++i)
            consider(Handle::Kind::Vertex, 0, ring, i, layer_->toScene(r[static_cast<std::size_t>(i)]));
        for (int i = 0; i < n; ++i) {
            const QPointF a = view()->mapFromScene(layer_->toScene(r[static_cast<std::size_t>(i)]));
            const QPointF b = view()->mapFromScene(layer_->toScene(r[static_cast<std::size_t>((i + 1) % n)]));
            if (std::hypot(a.x() - b.x(), a.y() - b.y()) >= 4 * HandlesItem::kHitRadiusPx) // shown (refresh())
                consider(Handle::Kind::Midpoint, 1, ring, i, layer_->toScene(midpoint(r, i)));
        }
        if (n >= 3)
            consider(Handle::Kind::Centre, 2, ring, 0, centreHandleScene(ring, r));
    }
    return best;
}

QPointF EditTool::centreHandleScene(RingRef ring, const Ring& r) const
{
    const QPointF c = layer_->toScene(centre(r));
    if (!ring.isBoundary() || !view())
        return c;
    // The boundary's handle steps aside from the obstacles' handles (a tree in the middle
    // of a lawn has its centre where the lawn has), so every handle stays reachable.
    const models::FieldDraft& draft = *layer_->draft();
    std::vector<QPointF> taken; // obstacle vertices, midpoints and centres, px
    for (int i = 0; i < draft.obstacleCount(); ++i) {
        const Ring& o = draft.ring(RingRef::obstacle(i));
        for (std::size_t k = 0; k < o.size(); ++k) {
            taken.push_back(view()->mapFromScene(layer_->toScene(o[k])));
            taken.push_back(view()->mapFromScene(layer_->toScene(midpoint(o, static_cast<int>(k)))));
        }
        if (o.size() >= 3)
            taken.push_back(view()->mapFromScene(layer_->toScene(centre(o))));
    }
    const QPointF cPx = view()->mapFromScene(c);
    const double step = 3 * HandlesItem::kCentreSizePx;
    const QPointF offsets[] = {{0, 0}, {0, -step}, {0, step}, {-step, 0}, {step, 0}, {0, -2 * step}, {0, 2 * step}};
    for (QPointF off : offsets) {
        const QPointF at = cPx + off;
        const bool clear = std::none_of(taken.begin(), taken.end(), [&](QPointF t) {
            return std::hypot(t.x() - at.x(), t.y() - at.y()) < 2.5 * HandlesItem::kHitRadiusPx;
        });
        if (clear)
            return off.isNull() ? c : view()->mapToScene(at.toPoint());
    }
    return c;
}

Ring EditTool::previewFor(const Drag& d, Point2 delta_m) const
{
    Ring r = d.original;
    switch (d.hit.kind) {
    case Handle::Kind::Vertex:
    case Handle::Kind::Drawn: r[static_cast<std::size_t>(d.hit.index)] = r[static_cast<std::size_t>(d.hit.index)] + delta_m; break;
    case Handle::Kind::Midpoint: r.insert(r.begin() + d.hit.index + 1, midpoint(d.original, d.hit.index) + delta_m); break;
    case Handle::Kind::Centre:
        for (Point2& p : r)
            p = p + delta_m;
        break;
    }
    return r;
}

bool EditTool::mousePress(const map::MapMouseEvent& e)
{
    if (e.button != Qt::LeftButton || !layer_ || !layer_->draft())
        return false;
    const std::optional<Hit> hit = hitAt(e.viewPos);
    if (!hit) {
        select(std::nullopt);
        return false; // the view pans
    }
    Drag d;
    d.hit = *hit;
    d.pressPx = e.viewPos;
    d.press_m = layer_->toLocal(e.scenePos);
    d.original = layer_->draft()->ring(hit->ring);
    d.preview = d.original;
    drag_ = std::move(d);
    if (hit->kind == Handle::Kind::Vertex)
        select(VertexRef{hit->ring, hit->index});
    return true;
}

bool EditTool::mouseMove(const map::MapMouseEvent& e)
{
    if (!drag_ || !layer_)
        return false;
    if (!drag_->moved && pixelDistance(QPointF(drag_->pressPx), e.viewPos) < kDragStartPx)
        return true;
    drag_->moved = true;
    const Point2 delta = layer_->toLocal(e.scenePos) - drag_->press_m;
    drag_->preview = previewFor(*drag_, delta);
    layer_->setPreview(drag_->hit.ring, drag_->preview);
    refresh();
    return true;
}

bool EditTool::mouseRelease(const map::MapMouseEvent& e)
{
    if (!drag_ || e.button != Qt::LeftButton)
        return false;
    const Drag d = std::move(*drag_);
    drag_.reset();
    if (layer_)
        layer_->clearPreview();
    models::FieldDraft* draft = layer_ ? layer_->draft() : nullptr;
    if (!draft || !stack_)
        return true;
    QUndoCommand* command = nullptr;
    switch (d.hit.kind) {
    case Handle::Kind::Vertex:
    case Handle::Kind::Drawn:
        if (d.moved)
            command = moveVertexCommand(draft, d.hit.ring, d.hit.index, d.preview[static_cast<std::size_t>(d.hit.index)]);
        break;
    case Handle::Kind::Midpoint: {
        // A click on "+" inserts at the midpoint; a drag inserts where it is let go.
        const Ring r = d.moved ? d.preview : previewFor(d, Point2{});
        command = insertVertexCommand(draft, d.hit.ring, d.hit.index + 1, r[static_cast<std::size_t>(d.hit.index + 1)]);
        break;
    }
    case Handle::Kind::Centre:
        if (d.moved)
            command = translateRingCommand(draft, d.hit.ring, d.preview.front() - d.original.front());
        break;
    }
    if (command)
        stack_->push(command);
    if (d.hit.kind == Handle::Kind::Midpoint && command)
        select(VertexRef{d.hit.ring, d.hit.index + 1});
    refresh();
    return true;
}

bool EditTool::mouseDoubleClick(const map::MapMouseEvent& e)
{
    // A double-click on a vertex types its coordinates.
    const std::optional<Hit> hit = hitAt(e.viewPos);
    if (!hit || hit->kind != Handle::Kind::Vertex)
        return false;
    select(VertexRef{hit->ring, hit->index});
    typeCoordinatesOfSelected();
    return true;
}

bool EditTool::keyPress(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        if (!selection_)
            return false;
        deleteSelectedVertex();
        return true;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        if (!selection_)
            return false;
        typeCoordinatesOfSelected();
        return true;
    case Qt::Key_Escape:
        if (drag_) {
            drag_.reset();
            if (layer_)
                layer_->clearPreview();
            refresh();
            return true;
        }
        if (selection_) {
            select(std::nullopt);
            return true;
        }
        return false;
    default: return false;
    }
}

QString EditTool::hint() const
{
    if (selection_ && layer_ && layer_->draft())
        return tr("Vertex %1 of %2 selected: drag to move, Delete removes it, Enter types its coordinates.")
            .arg(selection_->vertex)
            .arg(layer_->draft()->ringLabel(selection_->ring));
    return tr("Drag a square to move a vertex, a \"+\" to add one, the centre handle to move a ring; "
              "right-click a vertex for more.");
}

bool EditTool::deleteSelectedVertex()
{
    if (!selection_ || !layer_ || !layer_->draft() || !stack_)
        return false;
    QUndoCommand* command = removeVertexCommand(layer_->draft(), selection_->ring, selection_->vertex);
    if (!command) {
        emit message(tr("%1 keeps its last 3 vertices: a ring cannot have fewer.")
                         .arg(layer_->draft()->ringLabel(selection_->ring)));
        return false;
    }
    const VertexRef removed = *selection_;
    stack_->push(command);
    const int n = static_cast<int>(layer_->draft()->ring(removed.ring).size());
    select(n > 0 ? std::optional<VertexRef>(VertexRef{removed.ring, std::min(removed.vertex, n - 1)}) : std::nullopt);
    return true;
}

bool EditTool::deleteSelectedObstacle()
{
    if (!selection_ || selection_->ring.isBoundary() || !layer_ || !layer_->draft() || !stack_)
        return false;
    const int index = selection_->ring.index;
    select(std::nullopt);
    stack_->push(new RemoveObstacleCommand(layer_->draft(), index));
    return true;
}

bool EditTool::typeCoordinatesOfSelected()
{
    if (!selection_ || !layer_ || !layer_->draft() || !stack_ || !prompt_)
        return false;
    const VertexRef v = *selection_;
    const std::optional<Point2> p = prompt_(*layer_->draft(), v, view());
    if (!p)
        return false;
    if (QUndoCommand* command = moveVertexCommand(layer_->draft(), v.ring, v.vertex, *p)) {
        stack_->push(command);
        return true;
    }
    return false;
}

QMenu* EditTool::contextMenuAt(QPoint viewPos, QWidget* parent)
{
    const std::optional<Hit> hit = hitAt(viewPos);
    if (!hit || !layer_ || !layer_->draft())
        return nullptr;
    const models::FieldDraft& draft = *layer_->draft();
    auto* menu = new QMenu(parent);
    if (hit->kind == Handle::Kind::Vertex) {
        select(VertexRef{hit->ring, hit->index});
        QAction* del = menu->addAction(tr("&Delete vertex"), this, [this] { deleteSelectedVertex(); });
        del->setObjectName(QStringLiteral("deleteVertex"));
        del->setEnabled(draft.ring(hit->ring).size() > 3);
        if (!del->isEnabled())
            del->setToolTip(tr("A ring keeps at least 3 vertices"));
        QAction* type = menu->addAction(tr("&Type coordinates…"), this, [this] { typeCoordinatesOfSelected(); });
        type->setObjectName(QStringLiteral("typeCoordinates"));
    } else {
        select(VertexRef{hit->ring, 0});
    }
    if (!hit->ring.isBoundary()) {
        QAction* delObstacle = menu->addAction(tr("Delete &obstacle"), this, [this] { deleteSelectedObstacle(); });
        delObstacle->setObjectName(QStringLiteral("deleteObstacle"));
    }
    return menu;
}

bool EditTool::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::ContextMenu && view() && watched == view()->viewport()) {
        auto* e = static_cast<QContextMenuEvent*>(event);
        if (QMenu* menu = contextMenuAt(e->pos(), view())) {
            menu->exec(e->globalPos());
            delete menu;
            return true;
        }
    }
    return MapTool::eventFilter(watched, event);
}

void EditTool::refresh()
{
    if (!handles_ || !layer_ || !layer_->draft() || !view())
        return;
    const models::FieldDraft& draft = *layer_->draft();
    std::vector<Handle> handles;
    for (RingRef ring : draft.rings()) {
        const bool dragged = drag_ && drag_->moved && drag_->hit.ring == ring;
        const Ring& r = dragged ? drag_->preview : draft.ring(ring);
        const int n = static_cast<int>(r.size());
        if (n == 0)
            continue;
        for (int i = 0; i < n; ++i) {
            // "+" only where the edge is long enough on screen to hold it between the squares.
            const QPointF a = view()->mapFromScene(layer_->toScene(r[static_cast<std::size_t>(i)]));
            const QPointF b = view()->mapFromScene(layer_->toScene(r[static_cast<std::size_t>((i + 1) % n)]));
            if (!dragged && std::hypot(a.x() - b.x(), a.y() - b.y()) >= 4 * HandlesItem::kHitRadiusPx)
                handles.push_back({layer_->toScene(midpoint(r, i)), Handle::Kind::Midpoint, false});
        }
        if (n >= 3)
            handles.push_back({centreHandleScene(ring, r), Handle::Kind::Centre, false});
        for (int i = 0; i < n; ++i)
            handles.push_back({layer_->toScene(r[static_cast<std::size_t>(i)]), Handle::Kind::Vertex,
                               selection_ && selection_->ring == ring && selection_->vertex == i});
    }
    handles_->setHandles(std::move(handles));
}

} // namespace parkbot::ui::tools
