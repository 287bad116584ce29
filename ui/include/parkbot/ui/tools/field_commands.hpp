#pragma once
// The field editor's changes as undo commands: each user action (one drag, one click on
// "+", one ring drawn) is exactly one command on the QUndoStack. Commands hold the ring
// before and after, so undo restores it exactly.

#include "parkbot/ui/models/field_draft.hpp"

#include <QPointer>
#include <QUndoCommand>

namespace parkbot::ui::tools {

using models::FieldDraft;
using models::RingRef;

/// Replaces one ring's vertices (the shared mechanism of every vertex edit).
class SetRingCommand : public QUndoCommand {
public:
    SetRingCommand(FieldDraft* draft, RingRef ring, Ring after, const QString& text, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    QPointer<FieldDraft> draft_;
    RingRef ring_;
    Ring before_;
    Ring after_;
};

/// Adds an obstacle at index (the end by default).
class AddObstacleCommand : public QUndoCommand {
public:
    AddObstacleCommand(FieldDraft* draft, Obstacle obstacle, int index = -1);
    void redo() override;
    void undo() override;
    int index() const { return index_; }

private:
    QPointer<FieldDraft> draft_;
    Obstacle obstacle_;
    int index_;
};

/// Removes an obstacle.
class RemoveObstacleCommand : public QUndoCommand {
public:
    RemoveObstacleCommand(FieldDraft* draft, int index);
    void redo() override;
    void undo() override;

private:
    QPointer<FieldDraft> draft_;
    Obstacle obstacle_;
    int index_;
};

/// Renames the field.
class RenameFieldCommand : public QUndoCommand {
public:
    RenameFieldCommand(FieldDraft* draft, std::string name);
    void redo() override;
    void undo() override;

private:
    QPointer<FieldDraft> draft_;
    std::string before_;
    std::string after_;
};

// The edits, as commands (nullptr when the edit is not allowed, e.g. below 3 vertices).
/// Moves vertex `vertex` of ring to p (ENU metres of the draft).
QUndoCommand* moveVertexCommand(FieldDraft* draft, RingRef ring, int vertex, Point2 p);
/// Inserts p before vertex `before` (before == size appends).
QUndoCommand* insertVertexCommand(FieldDraft* draft, RingRef ring, int before, Point2 p);
/// Removes a vertex; nullptr when the ring has 3 vertices or fewer.
QUndoCommand* removeVertexCommand(FieldDraft* draft, RingRef ring, int vertex);
/// Moves the whole ring by delta (metres).
QUndoCommand* translateRingCommand(FieldDraft* draft, RingRef ring, Point2 delta_m);
/// Sets the boundary to a newly drawn ring (replacing any boundary before).
QUndoCommand* drawBoundaryCommand(FieldDraft* draft, Ring ring);

} // namespace parkbot::ui::tools
