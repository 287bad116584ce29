#include "parkbot/ui/tools/field_commands.hpp"

#include <QCoreApplication>

namespace parkbot::ui::tools {

/// The translation context of these texts (FieldCommands::tr, which lupdate reads; a helper taking
/// a variable would hide the strings from it).
class FieldCommands {
    Q_DECLARE_TR_FUNCTIONS(parkbot::ui::tools::FieldCommands)
};

SetRingCommand::SetRingCommand(FieldDraft* draft, RingRef ring, Ring after, const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent)
    , draft_(draft)
    , ring_(ring)
    , before_(draft->ring(ring))
    , after_(std::move(after))
{
}

void SetRingCommand::redo()
{
    if (draft_)
        draft_->setRing(ring_, after_);
}

void SetRingCommand::undo()
{
    if (draft_)
        draft_->setRing(ring_, before_);
}

AddObstacleCommand::AddObstacleCommand(FieldDraft* draft, Obstacle obstacle, int index)
    : QUndoCommand(FieldCommands::tr("Draw obstacle"))
    , draft_(draft)
    , obstacle_(std::move(obstacle))
    , index_(index < 0 || index > draft->obstacleCount() ? draft->obstacleCount() : index)
{
}

void AddObstacleCommand::redo()
{
    if (draft_)
        draft_->insertObstacle(index_, obstacle_);
}

void AddObstacleCommand::undo()
{
    if (draft_)
        draft_->removeObstacle(index_);
}

RemoveObstacleCommand::RemoveObstacleCommand(FieldDraft* draft, int index)
    : QUndoCommand(FieldCommands::tr("Delete obstacle"))
    , draft_(draft)
    , obstacle_(draft->state().obstacles.at(static_cast<std::size_t>(index)))
    , index_(index)
{
}

void RemoveObstacleCommand::redo()
{
    if (draft_)
        draft_->removeObstacle(index_);
}

void RemoveObstacleCommand::undo()
{
    if (draft_)
        draft_->insertObstacle(index_, obstacle_);
}

RenameFieldCommand::RenameFieldCommand(FieldDraft* draft, std::string name)
    : QUndoCommand(FieldCommands::tr("Rename field"))
    , draft_(draft)
    , before_(draft->name())
    , after_(std::move(name))
{
}

void RenameFieldCommand::redo()
{
    if (draft_)
        draft_->setName(after_);
}

void RenameFieldCommand::undo()
{
    if (draft_)
        draft_->setName(before_);
}

QUndoCommand* moveVertexCommand(FieldDraft* draft, RingRef ring, int vertex, Point2 p)
{
    Ring r = draft->ring(ring);
    if (vertex < 0 || vertex >= static_cast<int>(r.size()))
        return nullptr;
    r[static_cast<std::size_t>(vertex)] = p;
    return new SetRingCommand(draft, ring, std::move(r), FieldCommands::tr("Move vertex"));
}

QUndoCommand* insertVertexCommand(FieldDraft* draft, RingRef ring, int before, Point2 p)
{
    Ring r = draft->ring(ring);
    if (!draft->contains(ring) || before < 0 || before > static_cast<int>(r.size()))
        return nullptr;
    r.insert(r.begin() + before, p);
    return new SetRingCommand(draft, ring, std::move(r), FieldCommands::tr("Insert vertex"));
}

QUndoCommand* removeVertexCommand(FieldDraft* draft, RingRef ring, int vertex)
{
    Ring r = draft->ring(ring);
    if (r.size() <= 3 || vertex < 0 || vertex >= static_cast<int>(r.size()))
        return nullptr;
    r.erase(r.begin() + vertex);
    return new SetRingCommand(draft, ring, std::move(r), FieldCommands::tr("Delete vertex"));
}

QUndoCommand* translateRingCommand(FieldDraft* draft, RingRef ring, Point2 delta_m)
{
    if (!draft->contains(ring))
        return nullptr;
    Ring r = draft->ring(ring);
    for (Point2& p : r)
        p = p + delta_m;
    return new SetRingCommand(draft, ring, std::move(r), ring.isBoundary() ? FieldCommands::tr("Move boundary") : FieldCommands::tr("Move obstacle"));
}

QUndoCommand* drawBoundaryCommand(FieldDraft* draft, Ring ring)
{
    if (ring.size() < 3)
        return nullptr;
    return new SetRingCommand(draft, RingRef::boundary(), std::move(ring), FieldCommands::tr("Draw boundary"));
}

} // namespace parkbot::ui::tools
