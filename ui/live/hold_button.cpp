#include "parkbot/ui/live/hold_button.hpp"

#include <QPainter>

namespace parkbot::ui::live {

HoldButton::HoldButton(const QString& text, QWidget* parent)
    : QPushButton(text, parent)
{
    timer_.setInterval(20);
    connect(&timer_, &QTimer::timeout, this, &HoldButton::tick);
    connect(this, &QPushButton::pressed, this, &HoldButton::begin);
    connect(this, &QPushButton::released, this, &HoldButton::end);
    setToolTip(tr("Press and hold for %1 s to confirm").arg(hold_ms_ / 1000.0));
}

void HoldButton::begin()
{
    holding_ = true;
    fired_ = false;
    progress_ = 0;
    since_.start();
    timer_.start();
    update();
}

void HoldButton::tick()
{
    if (!holding_)
        return;
    progress_ = std::min(1.0, double(since_.elapsed()) / hold_ms_);
    if (progress_ >= 1.0 && !fired_) {
        fired_ = true;
        timer_.stop();
        emit confirmed();
    }
    update();
}

void HoldButton::end()
{
    if (!holding_)
        return;
    tick(); // a release at or after the hold time still counts
    holding_ = false;
    timer_.stop();
    if (!fired_)
        emit cancelled();
    progress_ = 0;
    update();
}

void HoldButton::focusOutEvent(QFocusEvent* e)
{
    if (holding_ && !fired_) {
        holding_ = false;
        timer_.stop();
        progress_ = 0;
        setDown(false);
        emit cancelled();
        update();
    }
    QPushButton::focusOutEvent(e);
}

void HoldButton::paintEvent(QPaintEvent* e)
{
    QPushButton::paintEvent(e);
    if (progress_ <= 0)
        return;
    QPainter p(this);
    const QRect r = rect().adjusted(3, height() - 9, -3, -3);
    p.fillRect(r, Qt::black);
    p.fillRect(QRect(r.topLeft(), QSize(int(r.width() * progress_), r.height())), QColor(0, 90, 255));
}

} // namespace parkbot::ui::live
