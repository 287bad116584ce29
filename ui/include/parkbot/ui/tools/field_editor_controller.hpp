#pragma once
// The field editor, wired: one FieldDraft shown by a FieldLayer on a MapView, the drawing
// and editing tools, the undo stack, and an explicit edit mode.
//
// Outside edit mode the map cannot change the field: none of the editor's tools is active,
// so a stray drag pans. beginEdit() enters edit mode; save() keeps the edits and leaves it;
// cancel() restores the field as it was at beginEdit() (asking first when there are
// changes). Each change in edit mode is one undo command; the stack is cleared on leaving.
//
// The main window: puts actions() in its Field / Edit menus and toolbar, a ProblemsPanel in
// a dock, and connects statusMessage() / statsChanged() to the status bar.

#include "parkbot/field/field_io.hpp"
#include "parkbot/ui/map/map_tool.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/models/field_draft.hpp"

#include <QObject>
#include <QPointer>

#include <functional>
#include <optional>

class QAction;
class QUndoStack;

namespace parkbot::ui::tools {

class DrawRingTool;
class EditTool;
class FieldLayer;

class FieldEditorController : public QObject {
    Q_OBJECT
public:
    /// Adds the field layer to view. The draft starts empty at the map's origin.
    explicit FieldEditorController(map::MapView* view, QObject* parent = nullptr);
    ~FieldEditorController() override;

    models::FieldDraft* draft() const { return draft_; }
    QUndoStack* undoStack() const { return stack_; }
    FieldLayer* layer() const { return layer_; }
    map::MapView* view() const { return view_; }
    EditTool* editTool() const { return editTool_; }
    DrawRingTool* boundaryTool() const { return boundaryTool_; }
    DrawRingTool* obstacleTool() const { return obstacleTool_; }

    bool isEditing() const { return editing_; }
    /// The field differs from what was last opened or saved (file or library).
    bool isDirty() const;
    /// In edit mode and the field differs from what it was at beginEdit().
    bool hasUnsavedEdits() const;
    /// The checked field when the draft has no errors (what planning may use).
    std::optional<Field> validField() const;
    /// "Area 1 234.5 m², perimeter 140.2 m" (while drawing: of the ring being drawn).
    QString statsText() const;
    /// The file last opened or saved (empty for a new field).
    QString filePath() const { return filePath_; }
    /// The field is exactly what openFile() read from filePath() (not drawn, edited or saved
    /// here since): its coordinates and frame are the file's own, as `parkbot plan` reads them.
    bool isAsOpened() const { return asOpened_ && !isDirty(); }

    /// Asked before edits or an unsaved field are thrown away; returns true to discard.
    /// Default: a question box. Tests answer it themselves.
    using Confirmation = std::function<bool(const QString& question)>;
    void setDiscardConfirmation(Confirmation confirm) { confirm_ = std::move(confirm); }
    /// True when nothing unsaved would be lost, or the operator agrees to lose it (asked
    /// `question` through the confirmation).
    bool mayDiscard(const QString& question);

    // Actions for menus and the toolbar (enabled as the mode allows), in menu order:
    // new, edit, save edits, cancel edits | undo, redo | draw boundary, draw obstacle,
    // edit vertices, type coordinates, delete vertex.
    QList<QAction*> actions() const;
    QAction* newFieldAction() const { return newField_; }
    QAction* beginEditAction() const { return beginEdit_; }
    QAction* saveEditsAction() const { return saveEdits_; }
    QAction* cancelEditsAction() const { return cancelEdits_; }
    QAction* undoAction() const { return undo_; }
    QAction* redoAction() const { return redo_; }
    QAction* drawBoundaryAction() const { return drawBoundary_; }
    QAction* drawObstacleAction() const { return drawObstacle_; }
    QAction* editVerticesAction() const { return editVertices_; }
    QAction* typeCoordinatesAction() const { return typeCoordinates_; }
    QAction* deleteVertexAction() const { return deleteVertex_; }

    /// The scene rect of the field (to fit the view to it); empty before anything is drawn.
    QRectF fieldSceneRect() const;

public slots:
    /// A new empty field around the map's origin, in edit mode, drawing the boundary.
    bool newField();
    void beginEdit();
    /// Keeps the edits and leaves edit mode. False when not editing.
    bool save();
    /// Restores the field of beginEdit() (asks first if changed) and leaves edit mode.
    /// False when the operator chose to keep editing.
    bool cancel();
    /// Renames the field (one undo command); only in edit mode.
    bool renameField(const QString& name);
    void drawBoundary();
    void drawObstacle();
    void editVertices();

    /// Opens a field file (any supported format). False with errorOccurred() on failure
    /// or when the operator keeps unsaved changes.
    bool openFile(const QString& path);
    /// Writes the valid field. False with errorOccurred() when invalid or unwritable.
    bool saveFile(const QString& path, parkbot::FieldFormat format);
    /// Replaces the field (a library version, a drop); not in edit mode afterwards.
    bool loadState(const parkbot::ui::models::FieldDraftState& state, const QString& source);
    /// The current field was stored (e.g. in the field library): not dirty any more.
    void markSaved();
    /// Marks problem `row` of the draft on the map and shows it (showSceneRect()).
    void showProblem(int row);

signals:
    void editModeChanged(bool editing);
    void dirtyChanged(bool dirty);
    void problemsChanged();
    /// After every change of the draft: whether validField() holds a field now.
    void validFieldChanged(bool hasValidField);
    /// Area (m^2) and perimeter (m) of the field, or of the ring being drawn.
    void statsChanged(double area_m2, double perimeter_m);
    /// For the status bar: hints of the active tool, refused edits, file notes.
    void statusMessage(const QString& text);
    void errorOccurred(const QString& text);
    /// The scene rect that shows a picked problem (the controller fits the view to it).
    void showSceneRect(const QRectF& rect);
    /// A file or library version replaced the field.
    void fieldReplaced();

private:
    void setEditing(bool editing);
    void activateTool(QObject* tool);
    void updateActions();
    void updateDirty();
    bool confirm(const QString& question);
    void adoptState(const models::FieldDraftState& state);

    QPointer<map::MapView> view_;
    models::FieldDraft* draft_ = nullptr;
    QUndoStack* stack_ = nullptr;
    FieldLayer* layer_ = nullptr;
    DrawRingTool* boundaryTool_ = nullptr;
    DrawRingTool* obstacleTool_ = nullptr;
    EditTool* editTool_ = nullptr;
    bool editing_ = false;
    bool dirty_ = false;
    models::FieldDraftState editStart_;
    models::FieldDraftState saved_;
    QString filePath_;
    bool asOpened_ = false;
    Confirmation confirm_;
    struct LiveStats {
        double area_m2 = 0;
        double perimeter_m = 0;
        int vertices = 0;
    };
    std::optional<LiveStats> drawing_;

    QAction* newField_ = nullptr;
    QAction* beginEdit_ = nullptr;
    QAction* saveEdits_ = nullptr;
    QAction* cancelEdits_ = nullptr;
    QAction* undo_ = nullptr;
    QAction* redo_ = nullptr;
    QAction* drawBoundary_ = nullptr;
    QAction* drawObstacle_ = nullptr;
    QAction* editVertices_ = nullptr;
    QAction* typeCoordinates_ = nullptr;
    QAction* deleteVertex_ = nullptr;
};

} // namespace parkbot::ui::tools
