#pragma once
// The height a panel needs in a scroll area, not the height it would like. A QScrollArea gives a
// widget whose layout has word-wrapped labels its preferred height for the width, so a dock with
// room for every part at its minimum scrolled anyway (the camera's detections at 1080 px, the
// newest messages at 768 px). Override heightForWidth with this.

#include <QBoxLayout>
#include <QWidget>

#include <algorithm>

namespace parkbot::ui {

/// What QBoxLayout::setGeometry takes as each part's minimum at this width, summed: a part whose
/// height follows its width needs that height, the others their minimum. -1 for no box layout.
/// A horizontal box needs its tallest part.
inline int neededHeightForWidth(const QLayout* layout, int width)
{
    const auto* box = qobject_cast<const QBoxLayout*>(layout);
    if (!box)
        return -1;
    const QMargins margins = box->contentsMargins();
    const int inner = width - margins.left() - margins.right();
    const bool vertical = box->direction() == QBoxLayout::TopToBottom || box->direction() == QBoxLayout::BottomToTop;
    int needed = 0, parts = 0;
    for (int i = 0; i < box->count(); ++i) {
        QLayoutItem* item = box->itemAt(i);
        if (item->isEmpty())
            continue;
        // Beside one another each part has less than the whole width: its own, as laid out.
        const int available = vertical || item->geometry().width() <= 0 ? inner : item->geometry().width();
        const int w = std::clamp(available, item->minimumSize().width(), std::max(item->minimumSize().width(), item->maximumSize().width()));
        const int h = item->hasHeightForWidth() ? item->heightForWidth(w) : item->minimumSize().height();
        needed = vertical ? needed + h : std::max(needed, h);
        ++parts;
    }
    if (vertical)
        needed += std::max(0, parts - 1) * std::max(0, box->spacing()); // -1: the style's, per control
    return needed + margins.top() + margins.bottom();
}

} // namespace parkbot::ui
