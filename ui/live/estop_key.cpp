#include "parkbot/ui/live/estop_key.hpp"

#include <QCoreApplication>
#include <QKeyEvent>

namespace parkbot::ui::live {

EStopKey::EStopKey(QObject* parent)
    : QObject(parent)
{
    if (QCoreApplication* app = QCoreApplication::instance())
        app->installEventFilter(this);
}

EStopKey::~EStopKey()
{
    if (QCoreApplication* app = QCoreApplication::instance())
        app->removeEventFilter(this);
}

bool EStopKey::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::ShortcutOverride || event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_F1) {
            // Taken on the key press only (one e-stop per press; the override comes first and
            // would make it two), and no widget or shortcut gets F1 after us.
            if (event->type() == QEvent::KeyPress && !key->isAutoRepeat())
                emit pressed();
            event->accept();
            return true;
        }
    }
    return QObject::eventFilter(watched, event);
}

} // namespace parkbot::ui::live
