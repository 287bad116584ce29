#pragma once
// Map tool: the next left click on the map sets the robot's start position for planning
// (startPicked); Esc or a right click gives up (pickCancelled). The view's left drag still
// pans when the press is not a click on the map (the tool takes presses only).

#include "parkbot/ui/map/map_tool.hpp"

namespace parkbot::ui::planning {

class PickStartTool : public map::MapTool {
    Q_OBJECT
public:
    explicit PickStartTool(QObject* parent = nullptr);

    bool mousePress(const map::MapMouseEvent& e) override;
    bool keyPress(QKeyEvent* event) override;
    QString hint() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }

signals:
    void startPicked(const parkbot::GeoPoint& geo, QPointF scenePos);
    void pickCancelled();
};

} // namespace parkbot::ui::planning
