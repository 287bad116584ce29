#pragma once
// Editing the rings of a draft on the map. Every ring shows a square handle per vertex,
// a "+" handle at each edge's midpoint and a centre handle:
//  - drag a vertex to move it; drag (or click) a "+" to insert a vertex there;
//  - drag the centre handle to move the whole ring;
//  - a click selects a vertex; Delete (or Backspace) or the context menu removes it (never
//    below 3 vertices); Enter or the context menu types its coordinates.
// A drag is previewed on the layer and becomes ONE undo command at release.

#include "parkbot/ui/map/map_tool.hpp"
#include "parkbot/ui/models/field_draft.hpp"
#include "parkbot/ui/tools/handles_item.hpp"

#include <QPointer>

#include <functional>
#include <optional>

class QMenu;
class QUndoStack;
class QWidget;

namespace parkbot::ui::tools {

class FieldLayer;

class EditTool : public map::MapTool {
    Q_OBJECT
public:
    struct VertexRef {
        models::RingRef ring;
        int vertex = 0;
        friend bool operator==(VertexRef a, VertexRef b) { return a.ring == b.ring && a.vertex == b.vertex; }
    };
    /// Asks for a vertex's new position (ENU metres of the draft's frame); nullopt = cancelled.
    using CoordinatePrompt =
        std::function<std::optional<Point2>(const models::FieldDraft& draft, VertexRef vertex, QWidget* parent)>;

    EditTool(FieldLayer* layer, QUndoStack* stack, QObject* parent = nullptr);
    ~EditTool() override;

    std::optional<VertexRef> selection() const { return selection_; }
    void select(std::optional<VertexRef> vertex);

    /// Removes the selected vertex (one command). False, with a message, at 3 vertices.
    bool deleteSelectedVertex();
    /// Removes the obstacle the selection is on.
    bool deleteSelectedObstacle();
    /// Opens the prompt for the selected vertex and moves it (one command).
    bool typeCoordinatesOfSelected();
    /// Default: VertexCoordinateDialog, modal.
    void setCoordinatePrompt(CoordinatePrompt prompt) { prompt_ = std::move(prompt); }
    /// The context menu for a viewport position (selects the vertex there). The caller
    /// owns the menu; nullptr when nothing editable is under the cursor.
    QMenu* contextMenuAt(QPoint viewPos, QWidget* parent);

    /// What is under a viewport pixel.
    struct Hit {
        Handle::Kind kind = Handle::Kind::Vertex;
        models::RingRef ring;
        int index = 0; ///< vertex, or edge (from vertex index) for a midpoint
    };
    std::optional<Hit> hitAt(QPoint viewPos) const;

    void activate(map::MapView* view) override;
    void deactivate() override;
    bool mousePress(const map::MapMouseEvent& e) override;
    bool mouseMove(const map::MapMouseEvent& e) override;
    bool mouseRelease(const map::MapMouseEvent& e) override;
    bool mouseDoubleClick(const map::MapMouseEvent& e) override;
    bool keyPress(QKeyEvent* event) override;
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::PointingHandCursor; }

signals:
    void selectionChanged();
    /// Something the operator should read (refused edits), for the status bar.
    void message(const QString& text);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Drag {
        Hit hit;
        QPoint pressPx;
        Point2 press_m;
        Ring original;
        Ring preview;
        bool moved = false;
    };
    void refresh();
    Ring previewFor(const Drag& d, Point2 delta_m) const;
    QPointF centreHandleScene(models::RingRef ring, const Ring& r) const;

    QPointer<FieldLayer> layer_;
    QPointer<QUndoStack> stack_;
    QPointer<HandlesItem> handles_;
    std::optional<VertexRef> selection_;
    std::optional<Drag> drag_;
    CoordinatePrompt prompt_;
    QMetaObject::Connection viewConnection_;
};

} // namespace parkbot::ui::tools
