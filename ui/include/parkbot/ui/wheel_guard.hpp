#pragma once
// Spin boxes and combo boxes change their value under a turning mouse wheel, even when the wheel
// was meant to scroll the panel they sit in: scrolling the Planning dock set the speed from
// 0.50 to 0.05 m/s without anyone meaning it. WheelGuard, installed on the application, hands
// such a wheel event to the parent (the scroll area) unless the box has the keyboard focus (click
// into a box, or Tab to it, to change it with the wheel), and keeps the wheel from giving focus.

#include <QObject>

namespace parkbot::ui {

class WheelGuard : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    /// Installs one guard on the application (once; later calls do nothing).
    static void install();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace parkbot::ui
