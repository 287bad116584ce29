#include "parkbot/ui/status_message.hpp"

#include <QChildEvent>
#include <QEvent>
#include <QStatusBar>
#include <QTimer>
#include <QWidget>

#include <algorithm>

namespace parkbot::ui {

StatusMessage::StatusMessage(QStatusBar* bar)
    : QObject(bar)
    , bar_(bar)
{
    bar_->installEventFilter(this);
    for (QWidget* w : bar_->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
        w->installEventFilter(this);
    // The bar's own timeout, or a message someone else put there, ends ours.
    connect(bar_, &QStatusBar::messageChanged, this, [this](const QString& shown) {
        if (!fitting_ && shown.isEmpty())
            text_.clear();
    });
}

void StatusMessage::show(const QString& text, int timeout_ms)
{
    text_ = text;
    timeout_ms_ = std::max(0, timeout_ms);
    since_.start();
    fit();
}

int StatusMessage::room() const
{
    if (!bar_->isVisible())
        return bar_->window()->width(); // not laid out yet: it will have the window's width
    int room = bar_->width();
    for (const QWidget* w : bar_->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
        if (w->isVisible() && w->x() > 0)
            room = std::min(room, w->x());
    return room - 12; // the bar's margins
}

void StatusMessage::fit()
{
    fitDue_ = false;
    if (text_.isEmpty())
        return;
    int left_ms = 0;
    if (timeout_ms_ > 0) {
        left_ms = timeout_ms_ - int(since_.elapsed());
        if (left_ms <= 0) {
            text_.clear();
            return;
        }
    }
    fitting_ = true;
    const int room = this->room();
    if (room < kMinimumRoom_px)
        bar_->clearMessage();
    else
        bar_->showMessage(bar_->fontMetrics().elidedText(text_, Qt::ElideRight, room), left_ms);
    fitting_ = false;
}

void StatusMessage::fitSoon()
{
    // After the bar has laid its widgets out again (their places are what leaves the room).
    if (fitDue_ || text_.isEmpty())
        return;
    fitDue_ = true;
    QTimer::singleShot(0, this, &StatusMessage::fit);
}

bool StatusMessage::eventFilter(QObject* watched, QEvent* event)
{
    switch (event->type()) {
    case QEvent::ChildAdded:
        if (watched == bar_)
            if (auto* w = qobject_cast<QWidget*>(static_cast<QChildEvent*>(event)->child()))
                w->installEventFilter(this);
        break;
    case QEvent::Resize:
    case QEvent::Move:
    case QEvent::Show:
    case QEvent::Hide:
        fitSoon();
        break;
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace parkbot::ui
