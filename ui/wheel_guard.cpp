#include "parkbot/ui/wheel_guard.hpp"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QPointer>

namespace parkbot::ui {

void WheelGuard::install()
{
    static QPointer<WheelGuard> guard;
    if (guard || !qApp)
        return;
    guard = new WheelGuard(qApp);
    qApp->installEventFilter(guard);
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::Wheel && event->type() != QEvent::Polish)
        return false;
    auto* box = qobject_cast<QWidget*>(watched);
    if (!box || !(qobject_cast<QAbstractSpinBox*>(box) || qobject_cast<QComboBox*>(box)))
        return false;
    if (event->type() == QEvent::Polish) {
        // Their default, WheelFocus, hands them the focus at the first wheel turn over them.
        if (box->focusPolicy() == Qt::WheelFocus)
            box->setFocusPolicy(Qt::StrongFocus);
        return false;
    }
    if (box->hasFocus())
        return false;
    // Ignored but filtered: QApplication then offers the event to the parent widgets in turn,
    // so the scroll area around the box scrolls instead.
    event->ignore();
    return true;
}

} // namespace parkbot::ui
