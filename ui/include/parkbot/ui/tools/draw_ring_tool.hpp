#pragma once
// Drawing a ring on the map: the boundary or a new obstacle. A left click places a vertex,
// a rubber band follows the cursor, double-click or Enter closes the ring (at least 3
// vertices), Backspace removes the last vertex, Esc cancels. The closed ring becomes one
// undo command (drawing it vertex by vertex is not a change of the field yet).

#include "parkbot/geo/polygon.hpp"
#include "parkbot/ui/map/map_tool.hpp"
#include "parkbot/ui/tools/handles_item.hpp"

#include <QPointer>

#include <optional>

class QUndoStack;

namespace parkbot::ui::tools {

class FieldLayer;

class DrawRingTool : public map::MapTool {
    Q_OBJECT
public:
    enum class Target { Boundary, Obstacle };

    DrawRingTool(Target target, FieldLayer* layer, QUndoStack* stack, QObject* parent = nullptr);
    ~DrawRingTool() override;

    Target target() const { return target_; }
    /// Vertices placed so far, ENU metres of the draft's frame.
    const Ring& vertices() const { return vertices_; }

    /// Closes the ring (pushes the command). False, with a hint, below 3 vertices.
    bool finish();
    /// Drops the vertices placed so far.
    void cancel();
    void removeLastVertex();

    void activate(map::MapView* view) override;
    void deactivate() override;
    bool mousePress(const map::MapMouseEvent& e) override;
    bool mouseMove(const map::MapMouseEvent& e) override;
    bool mouseRelease(const map::MapMouseEvent& e) override;
    bool mouseDoubleClick(const map::MapMouseEvent& e) override;
    bool keyPress(QKeyEvent* event) override;
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }

signals:
    void ringFinished();
    void cancelled();
    /// As the ring grows (with the cursor as its next vertex): area m^2, perimeter m.
    void drawingStats(double area_m2, double perimeter_m, int vertices);

private:
    void refresh();

    Target target_;
    QPointer<FieldLayer> layer_;
    QPointer<QUndoStack> stack_;
    QPointer<HandlesItem> handles_; // the scene may delete it first
    Ring vertices_;
    std::optional<Point2> cursor_m_;
};

} // namespace parkbot::ui::tools
