#include "parkbot/ui/live/manual_drive_controller.hpp"

#include "parkbot/comms/vehicle/manual_control.hpp"

#include <QKeyEvent>
#include <QWidget>

namespace parkbot::ui::live {

ManualDriveController::ManualDriveController(QWidget* target, QObject* parent)
    : QObject(parent)
    , target_(target)
{
    if (target_)
        target_->installEventFilter(this);
}

ManualDriveController::~ManualDriveController() { release(); }

void ManualDriveController::setVehicle(comms::link::MavlinkLink* link, int sysid)
{
    release();
    sender_.reset();
    if (link && sysid > 0 && sysid < 256)
        sender_ = std::make_unique<comms::vehicle::ManualControlSender>(*link, static_cast<std::uint8_t>(sysid));
}

void ManualDriveController::setEnabled(bool enabled)
{
    enabled_ = enabled;
    if (!enabled)
        release();
}

void ManualDriveController::release()
{
    held_.clear();
    apply();
}

void ManualDriveController::apply()
{
    const double f = (held_.count(Qt::Key_Up) ? 1.0 : 0.0) - (held_.count(Qt::Key_Down) ? 1.0 : 0.0);
    const double t = (held_.count(Qt::Key_Right) ? 1.0 : 0.0) - (held_.count(Qt::Key_Left) ? 1.0 : 0.0);
    const bool changed = f != forward_ || t != turn_;
    forward_ = f;
    turn_ = t;
    if (sender_)
        sender_->setAxes(f, t);
    if (changed)
        emit axesChanged(f, t);
}

bool ManualDriveController::eventFilter(QObject* watched, QEvent* event)
{
    switch (event->type()) {
    case QEvent::KeyPress:
    case QEvent::KeyRelease: {
        if (!enabled_)
            break;
        auto* k = static_cast<QKeyEvent*>(event);
        const int key = k->key();
        if (key != Qt::Key_Up && key != Qt::Key_Down && key != Qt::Key_Left && key != Qt::Key_Right)
            break;
        if (!k->isAutoRepeat()) {
            if (event->type() == QEvent::KeyPress)
                held_.insert(key);
            else
                held_.erase(key);
            apply();
        }
        return true; // the arrows drive; they do not move the focus while manual drive is on
    }
    case QEvent::FocusOut:
    case QEvent::WindowDeactivate:
    case QEvent::Hide:
        release();
        break;
    default: break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace parkbot::ui::live
