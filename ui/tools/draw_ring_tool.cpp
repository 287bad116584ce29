#include "parkbot/ui/tools/draw_ring_tool.hpp"

#include "parkbot/ui/map/map_tool.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/tools/field_commands.hpp"
#include "parkbot/ui/tools/field_layer.hpp"
#include "parkbot/ui/tools/handles_item.hpp"

#include <QGraphicsScene>
#include <QKeyEvent>
#include <QUndoStack>

#include <cmath>

namespace parkbot::ui::tools {

namespace {
// A click this close (px) to the last vertex is the same click again (a double-click's
// second press), not a new vertex.
constexpr double kSameClickPx = 4.0;
} // namespace

DrawRingTool::DrawRingTool(Target target, FieldLayer* layer, QUndoStack* stack, QObject* parent)
    : MapTool(parent)
    , target_(target)
    , layer_(layer)
    , stack_(stack)
{
}

DrawRingTool::~DrawRingTool()
{
    delete handles_.data(); // leaves the scene, if still in one
}

void DrawRingTool::activate(map::MapView* view)
{
    MapTool::activate(view);
    vertices_.clear();
    cursor_m_.reset();
    if (!handles_)
        handles_ = new HandlesItem;
    view->scene()->addItem(handles_);
    refresh();
    emit hintChanged(hint());
}

void DrawRingTool::deactivate()
{
    vertices_.clear();
    cursor_m_.reset();
    if (handles_ && handles_->scene())
        handles_->scene()->removeItem(handles_);
    MapTool::deactivate();
}

bool DrawRingTool::mousePress(const map::MapMouseEvent& e)
{
    if (e.button != Qt::LeftButton || !layer_ || !view())
        return false;
    if (!vertices_.empty()) {
        const QPointF last = view()->mapFromScene(layer_->toScene(vertices_.back()));
        if (std::hypot(last.x() - e.viewPos.x(), last.y() - e.viewPos.y()) <= kSameClickPx)
            return true;
    }
    vertices_.push_back(layer_->toLocal(e.scenePos));
    refresh();
    emit hintChanged(hint());
    return true;
}

bool DrawRingTool::mouseMove(const map::MapMouseEvent& e)
{
    if (!layer_)
        return false;
    cursor_m_ = layer_->toLocal(e.scenePos);
    refresh();
    return !vertices_.empty();
}

bool DrawRingTool::mouseRelease(const map::MapMouseEvent& e)
{
    return e.button == Qt::LeftButton;
}

bool DrawRingTool::mouseDoubleClick(const map::MapMouseEvent& e)
{
    if (e.button != Qt::LeftButton || !layer_ || !view())
        return false;
    // The double-click places the last vertex, unless a press of the same double-click
    // already did (platforms differ in sending one).
    const bool placed = !vertices_.empty() && [&] {
        const QPointF last = view()->mapFromScene(layer_->toScene(vertices_.back()));
        return std::hypot(last.x() - e.viewPos.x(), last.y() - e.viewPos.y()) <= kSameClickPx;
    }();
    if (!placed)
        vertices_.push_back(layer_->toLocal(e.scenePos));
    finish();
    return true;
}

bool DrawRingTool::keyPress(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter: finish(); return true;
    case Qt::Key_Escape: cancel(); return true;
    case Qt::Key_Backspace: removeLastVertex(); return true;
    default: return false;
    }
}

QString DrawRingTool::hint() const
{
    const QString what = target_ == Target::Boundary ? tr("boundary") : tr("obstacle");
    if (vertices_.size() < 3)
        return tr("Drawing the %1: click to place vertex %2 (at least 3); Backspace removes the last, Esc cancels.")
            .arg(what)
            .arg(vertices_.size() + 1);
    return tr("Drawing the %1: %2 vertices. Click for more; double-click or Enter closes it; Backspace removes the "
              "last, Esc cancels.")
        .arg(what)
        .arg(vertices_.size());
}

bool DrawRingTool::finish()
{
    if (!layer_ || !layer_->draft() || !stack_)
        return false;
    if (vertices_.size() < 3) {
        emit hintChanged(tr("A ring needs at least 3 vertices (%1 placed).").arg(vertices_.size()));
        return false;
    }
    models::FieldDraft* draft = layer_->draft();
    if (target_ == Target::Boundary) {
        stack_->push(drawBoundaryCommand(draft, vertices_));
    } else {
        Obstacle o{tr("Obstacle %1").arg(draft->obstacleCount() + 1).toStdString(), vertices_};
        stack_->push(new AddObstacleCommand(draft, std::move(o)));
    }
    vertices_.clear();
    refresh();
    emit ringFinished();
    return true;
}

void DrawRingTool::cancel()
{
    vertices_.clear();
    refresh();
    emit cancelled();
    emit hintChanged(hint());
}

void DrawRingTool::removeLastVertex()
{
    if (vertices_.empty())
        return;
    vertices_.pop_back();
    refresh();
    emit hintChanged(hint());
}

void DrawRingTool::refresh()
{
    if (!handles_ || !layer_)
        return;
    std::vector<Handle> handles;
    QPolygonF band;
    for (const Point2& p : vertices_) {
        const QPointF s = layer_->toScene(p);
        handles.push_back({s, Handle::Kind::Drawn, false});
        band << s;
    }
    Ring live = vertices_;
    if (!vertices_.empty() && cursor_m_) {
        band << layer_->toScene(*cursor_m_);
        live.push_back(*cursor_m_);
    }
    handles_->setHandles(std::move(handles));
    handles_->setRubberBand(band, band.size() >= 3);
    const double area = live.size() >= 3 ? std::abs(signedArea_m2(live)) : 0.0;
    const double perimeter = live.size() >= 2 ? perimeter_m(live) : 0.0;
    emit drawingStats(area, perimeter, static_cast<int>(vertices_.size()));
}

} // namespace parkbot::ui::tools
