#include "parkbot/ui/planning/pick_start_tool.hpp"

#include <QKeyEvent>

namespace parkbot::ui::planning {

PickStartTool::PickStartTool(QObject* parent)
    : MapTool(parent)
{
    setObjectName(QStringLiteral("pickStartTool"));
}

bool PickStartTool::mousePress(const map::MapMouseEvent& e)
{
    if (e.button == Qt::LeftButton) {
        emit startPicked(e.geo, e.scenePos);
        return true;
    }
    if (e.button == Qt::RightButton) {
        emit pickCancelled();
        return true;
    }
    return false;
}

bool PickStartTool::keyPress(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Escape) {
        emit pickCancelled();
        return true;
    }
    return false;
}

QString PickStartTool::hint() const
{
    return tr("Click the robot's start position on the map (Esc cancels)");
}

} // namespace parkbot::ui::planning
