#include "parkbot/ui/tools/field_editor_controller.hpp"

#include "parkbot/ui/map/map_tool.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/models/field_files.hpp"
#include "parkbot/ui/tools/draw_ring_tool.hpp"
#include "parkbot/ui/tools/edit_tool.hpp"
#include "parkbot/ui/tools/field_commands.hpp"
#include "parkbot/ui/tools/field_layer.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QAction>
#include <QMessageBox>
#include <QUndoStack>

namespace parkbot::ui::tools {

namespace {
// Further than this from the map's origin, an opened field moves the origin to itself
// (the scene is a tangent plane: keep its distortion and coordinates small).
constexpr double kReoriginDistance_m = 2000.0;
} // namespace

FieldEditorController::FieldEditorController(map::MapView* view, QObject* parent)
    : QObject(parent)
    , view_(view)
{
    draft_ = new models::FieldDraft(view->frame().origin(), this);
    saved_ = draft_->state();
    stack_ = new QUndoStack(this);
    layer_ = new FieldLayer(draft_, view->frame());
    view->addLayer(layer_);
    boundaryTool_ = new DrawRingTool(DrawRingTool::Target::Boundary, layer_, stack_, this);
    obstacleTool_ = new DrawRingTool(DrawRingTool::Target::Obstacle, layer_, stack_, this);
    editTool_ = new EditTool(layer_, stack_, this);

    const auto afterDrawing = [this] {
        drawing_.reset();
        emit statsChanged(draft_->area_m2(), draft_->perimeter_m());
        if (editing_)
            activateTool(editTool_);
    };
    for (DrawRingTool* t : {boundaryTool_, obstacleTool_}) {
        connect(t, &DrawRingTool::ringFinished, this, afterDrawing);
        connect(t, &DrawRingTool::cancelled, this, [this, afterDrawing] {
            if (draft_->hasBoundary())
                afterDrawing();
        });
        connect(t, &DrawRingTool::drawingStats, this, [this](double a, double p, int n) {
            drawing_ = LiveStats{a, p, n};
            emit statsChanged(a, p);
            updateActions(); // undo takes back the last vertex while drawing
        });
    }
    for (map::MapTool* t : {static_cast<map::MapTool*>(boundaryTool_), static_cast<map::MapTool*>(obstacleTool_),
                            static_cast<map::MapTool*>(editTool_)})
        connect(t, &map::MapTool::hintChanged, this, &FieldEditorController::statusMessage);
    connect(editTool_, &EditTool::message, this, &FieldEditorController::statusMessage);
    connect(editTool_, &EditTool::selectionChanged, this, &FieldEditorController::updateActions);

    connect(draft_, &models::FieldDraft::changed, this, [this] {
        updateDirty();
        updateActions();
        emit validFieldChanged(draft_->isValid());
    });
    connect(draft_, &models::FieldDraft::problemsChanged, this, &FieldEditorController::problemsChanged);
    connect(draft_, &models::FieldDraft::statsChanged, this, [this](double a, double p) {
        if (!drawing_)
            emit statsChanged(a, p);
    });

    const auto make = [this](const QString& text, const QString& tip, const char* name) {
        auto* a = new QAction(text, this);
        a->setToolTip(tip);
        a->setStatusTip(tip);
        a->setObjectName(QString::fromLatin1(name));
        return a;
    };
    newField_ = make(tr("&New Field"), tr("Start a new field and draw its boundary on the map"), "fieldNew");
    beginEdit_ = make(tr("&Edit Field"), tr("Enter edit mode: only then can the map change the field"), "fieldEdit");
    beginEdit_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    saveEdits_ = make(tr("&Save Edits"), tr("Keep the changes and leave edit mode"), "fieldSaveEdits");
    saveEdits_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
    cancelEdits_ = make(tr("&Cancel Edits"), tr("Throw the changes away and leave edit mode"), "fieldCancelEdits");
    undo_ = make(tr("&Undo"), tr("Undo the last change of the field"), "editUndo");
    undo_->setShortcut(QKeySequence::Undo);
    redo_ = make(tr("&Redo"), tr("Redo the change undone last"), "editRedo");
    // Ctrl+Shift+Z first (shown in the menu), then the platform's own, each once: the platform's
    // list holds Ctrl+Shift+Z too here, and an action with one sequence twice is an ambiguous
    // shortcut that never fires (the audit's Ctrl+Shift+Z did nothing).
    QList<QKeySequence> redoKeys{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)};
    for (const QKeySequence& k : QKeySequence::keyBindings(QKeySequence::Redo))
        if (!redoKeys.contains(k))
            redoKeys << k;
    redo_->setShortcuts(redoKeys);
    drawBoundary_ = make(tr("Draw &Boundary"), tr("Click the field's corners; double-click or Enter closes it"),
                         "fieldDrawBoundary");
    drawObstacle_ = make(tr("Draw &Obstacle"), tr("Click an obstacle's corners; double-click or Enter closes it"),
                         "fieldDrawObstacle");
    editVertices_ = make(tr("Edit &Vertices"), tr("Drag vertices, \"+\" handles and centre handles"), "fieldEditVertices");
    typeCoordinates_ = make(tr("&Type Coordinates…"), tr("Type the position of the selected vertex"),
                            "fieldTypeCoordinates");
    deleteVertex_ = make(tr("&Delete Vertex"), tr("Remove the selected vertex (a ring keeps at least 3)"),
                         "fieldDeleteVertex");
    for (QAction* a : {drawBoundary_, drawObstacle_, editVertices_}) {
        a->setCheckable(true);
    }

    connect(newField_, &QAction::triggered, this, &FieldEditorController::newField);
    connect(beginEdit_, &QAction::triggered, this, &FieldEditorController::beginEdit);
    connect(saveEdits_, &QAction::triggered, this, &FieldEditorController::save);
    connect(cancelEdits_, &QAction::triggered, this, &FieldEditorController::cancel);
    connect(undo_, &QAction::triggered, this, [this] {
        // While a ring is being drawn, undo takes back its last vertex first.
        auto* drawing = view_ ? qobject_cast<DrawRingTool*>(view_->tool()) : nullptr;
        if (drawing && !drawing->vertices().empty())
            drawing->removeLastVertex();
        else if (editing_)
            stack_->undo();
    });
    connect(redo_, &QAction::triggered, this, [this] {
        if (editing_)
            stack_->redo();
    });
    connect(drawBoundary_, &QAction::triggered, this, &FieldEditorController::drawBoundary);
    connect(drawObstacle_, &QAction::triggered, this, &FieldEditorController::drawObstacle);
    connect(editVertices_, &QAction::triggered, this, &FieldEditorController::editVertices);
    connect(typeCoordinates_, &QAction::triggered, editTool_, &EditTool::typeCoordinatesOfSelected);
    connect(deleteVertex_, &QAction::triggered, editTool_, &EditTool::deleteSelectedVertex);
    connect(stack_, &QUndoStack::indexChanged, this, &FieldEditorController::updateActions);
    connect(view, &map::MapView::toolChanged, this, &FieldEditorController::updateActions);
    updateActions();
}

// The tools are children: the view's QPointer to its tool clears itself, and their items
// leave the scene with them. (No view call here: the view may be mid-destruction.)
FieldEditorController::~FieldEditorController() = default;

QList<QAction*> FieldEditorController::actions() const
{
    return {newField_, beginEdit_, saveEdits_, cancelEdits_, undo_, redo_, drawBoundary_, drawObstacle_,
            editVertices_, typeCoordinates_, deleteVertex_};
}

bool FieldEditorController::isDirty() const
{
    return !(draft_->state() == saved_);
}

bool FieldEditorController::hasUnsavedEdits() const
{
    return editing_ && !(draft_->state() == editStart_);
}

std::optional<Field> FieldEditorController::validField() const
{
    return draft_->toField();
}

QString FieldEditorController::statsText() const
{
    if (drawing_)
        return tr("Drawing: %n vertices, area %1 m², perimeter %2 m", nullptr, drawing_->vertices)
            .arg(decimal(drawing_->area_m2, 1))
            .arg(decimal(drawing_->perimeter_m, 1));
    if (!draft_->hasBoundary())
        return tr("No boundary yet");
    if (!draft_->areaDefined())
        return tr("Area undefined (a ring crosses itself), perimeter %1 m").arg(decimal(draft_->perimeter_m(), 1));
    return tr("Area %1 m², perimeter %2 m").arg(decimal(draft_->area_m2(), 1)).arg(decimal(draft_->perimeter_m(), 1));
}

QRectF FieldEditorController::fieldSceneRect() const
{
    return layer_->sceneExtent();
}

bool FieldEditorController::mayDiscard(const QString& question)
{
    return !(isDirty() || hasUnsavedEdits()) || confirm(question);
}

bool FieldEditorController::confirm(const QString& question)
{
    if (confirm_)
        return confirm_(question);
    QWidget* parent = view_ ? view_->window() : nullptr;
    return QMessageBox::question(parent, tr("Unsaved changes"), question, QMessageBox::Discard | QMessageBox::Cancel,
                                 QMessageBox::Cancel)
        == QMessageBox::Discard;
}

void FieldEditorController::activateTool(QObject* tool)
{
    if (!view_)
        return;
    view_->setTool(static_cast<map::MapTool*>(tool));
    if (auto* t = qobject_cast<map::MapTool*>(tool))
        emit statusMessage(t->hint());
}

void FieldEditorController::setEditing(bool editing)
{
    if (editing_ == editing)
        return;
    editing_ = editing;
    layer_->setEditing(editing);
    stack_->clear();
    drawing_.reset();
    if (editing) {
        editStart_ = draft_->state();
    } else if (view_ && (view_->tool() == boundaryTool_ || view_->tool() == obstacleTool_ || view_->tool() == editTool_)) {
        view_->setTool(nullptr);
    }
    editTool_->select(std::nullopt);
    updateActions();
    emit editModeChanged(editing);
}

void FieldEditorController::beginEdit()
{
    if (editing_)
        return;
    setEditing(true);
    activateTool(draft_->hasBoundary() ? static_cast<QObject*>(editTool_) : boundaryTool_);
}

bool FieldEditorController::save()
{
    if (!editing_)
        return false;
    setEditing(false);
    if (!draft_->isValid())
        emit statusMessage(tr("Edits kept. The field still has %n error(s): it cannot be planned until they are fixed.",
                              nullptr, draft_->errorCount()));
    else
        emit statusMessage(tr("Edits kept."));
    return true;
}

bool FieldEditorController::cancel()
{
    if (!editing_)
        return true;
    if (hasUnsavedEdits() && !confirm(tr("Throw away the changes made to the field since editing began?")))
        return false;
    const models::FieldDraftState start = editStart_;
    setEditing(false);
    draft_->setState(start);
    emit statusMessage(tr("Edits cancelled."));
    return true;
}

bool FieldEditorController::newField()
{
    if ((isDirty() || hasUnsavedEdits()) && !confirm(tr("Throw away the unsaved changes of the current field?")))
        return false;
    setEditing(false);
    models::FieldDraftState state;
    state.name = tr("New field").toStdString();
    // The map's own origin: the draft's metres are then the scene's (no reprojection).
    state.origin = view_ ? view_->frame().origin() : draft_->state().origin;
    draft_->setState(state);
    saved_ = state;
    filePath_.clear();
    asOpened_ = false;
    updateDirty();
    setEditing(true);
    activateTool(boundaryTool_);
    return true;
}

bool FieldEditorController::renameField(const QString& name)
{
    const std::string n = name.trimmed().toStdString();
    if (!editing_ || n.empty() || n == draft_->name())
        return false;
    stack_->push(new RenameFieldCommand(draft_, n));
    return true;
}

void FieldEditorController::drawBoundary()
{
    if (!editing_)
        beginEdit();
    activateTool(boundaryTool_);
}

void FieldEditorController::drawObstacle()
{
    if (!editing_)
        beginEdit();
    activateTool(obstacleTool_);
}

void FieldEditorController::editVertices()
{
    if (!editing_)
        beginEdit();
    activateTool(editTool_);
}

void FieldEditorController::adoptState(const models::FieldDraftState& state)
{
    setEditing(false);
    if (view_ && geodesicDistance_m(view_->frame().origin(), state.origin) > kReoriginDistance_m)
        view_->setOrigin(state.origin);
    draft_->setState(state);
    saved_ = state;
    updateDirty();
    layer_->setHighlight(std::nullopt);
    if (view_ && !fieldSceneRect().isEmpty())
        view_->fitSceneRect(fieldSceneRect());
    emit fieldReplaced();
}

bool FieldEditorController::openFile(const QString& path)
{
    if ((isDirty() || hasUnsavedEdits()) && !confirm(tr("Throw away the unsaved changes of the current field?")))
        return false;
    const models::OpenedField opened = models::FieldFiles::open(path, view_ ? view_->frame().origin() : GeoPoint{});
    if (!opened.ok) {
        emit errorOccurred(opened.error);
        return false;
    }
    adoptState(opened.state);
    filePath_ = path;
    asOpened_ = true;
    for (const QString& note : opened.notes)
        emit statusMessage(note);
    return true;
}

bool FieldEditorController::saveFile(const QString& path, FieldFormat format)
{
    const std::optional<Field> field = draft_->toField();
    if (!field) {
        emit errorOccurred(tr("The field has %n error(s) and cannot be saved to a file until they are fixed.", nullptr,
                              draft_->errorCount()));
        return false;
    }
    const QString error = models::FieldFiles::save(path, format, *field);
    if (!error.isEmpty()) {
        emit errorOccurred(error);
        return false;
    }
    filePath_ = path;
    asOpened_ = false;
    markSaved();
    emit statusMessage(tr("Field saved to %1.").arg(path));
    return true;
}

bool FieldEditorController::loadState(const models::FieldDraftState& state, const QString& source)
{
    if ((isDirty() || hasUnsavedEdits()) && !confirm(tr("Throw away the unsaved changes of the current field?")))
        return false;
    try {
        adoptState(state);
    } catch (const std::exception& e) {
        emit errorOccurred(tr("%1: %2").arg(source, QString::fromUtf8(e.what())));
        return false;
    }
    filePath_.clear();
    asOpened_ = false;
    emit statusMessage(tr("Opened %1.").arg(source));
    return true;
}

void FieldEditorController::markSaved()
{
    saved_ = draft_->state();
    if (editing_)
        editStart_ = saved_;
    updateDirty();
}

void FieldEditorController::showProblem(int row)
{
    const auto& problems = draft_->problems();
    if (row < 0 || row >= static_cast<int>(problems.size()))
        return;
    const QRectF rect = layer_->setHighlight(problems[static_cast<std::size_t>(row)]);
    if (rect.isEmpty() && rect.isNull())
        return;
    if (view_) {
        // Show the spot with its surroundings: at most the zoom that fits it with margin.
        QRectF show = rect;
        if (show.width() < 10 || show.height() < 10)
            show = QRectF(show.center() - QPointF(10, 10), QSizeF(20, 20));
        view_->fitSceneRect(show, 60);
    }
    emit showSceneRect(rect);
}

void FieldEditorController::updateDirty()
{
    const bool d = isDirty();
    if (d != dirty_) {
        dirty_ = d;
        emit dirtyChanged(d);
    }
}

void FieldEditorController::updateActions()
{
    if (!undo_)
        return;
    QObject* tool = view_ ? static_cast<QObject*>(view_->tool()) : nullptr;
    beginEdit_->setEnabled(!editing_);
    saveEdits_->setEnabled(editing_);
    cancelEdits_->setEnabled(editing_);
    auto* drawing = qobject_cast<DrawRingTool*>(tool);
    undo_->setEnabled(editing_ && (stack_->canUndo() || (drawing && !drawing->vertices().empty())));
    redo_->setEnabled(editing_ && stack_->canRedo());
    undo_->setText(stack_->canUndo() ? tr("&Undo %1").arg(stack_->undoText()) : tr("&Undo"));
    redo_->setText(stack_->canRedo() ? tr("&Redo %1").arg(stack_->redoText()) : tr("&Redo"));
    drawBoundary_->setChecked(editing_ && tool == boundaryTool_);
    drawObstacle_->setChecked(editing_ && tool == obstacleTool_);
    editVertices_->setChecked(editing_ && tool == editTool_);
    drawObstacle_->setEnabled(draft_->hasBoundary());
    editVertices_->setEnabled(draft_->hasBoundary());
    const bool vertexSelected = editing_ && tool == editTool_ && editTool_->selection().has_value();
    typeCoordinates_->setEnabled(vertexSelected);
    deleteVertex_->setEnabled(vertexSelected);
}

} // namespace parkbot::ui::tools
