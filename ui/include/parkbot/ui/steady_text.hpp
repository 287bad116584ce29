#pragma once
// Text that changes several times a second in a word-wrapped label, without moving the panel
// around it: the label keeps the height of the tallest text it has shown at its width and
// never shrinks back. A value flipping between one and two lines otherwise relays out its panel
// at every flip and can resize what shares the panel (the camera's chart); station_gui_gap_bench
// under X11 saw 13-24 ms layouts of the camera dock and the window before this, none after.

#include <QLabel>
#include <QString>

namespace parkbot::ui {

inline void setSteadyText(QLabel* label, const QString& text)
{
    if (label->text() == text)
        return;
    label->setText(text);
    if (!label->wordWrap() || label->width() <= 0)
        return;
    const int h = label->heightForWidth(label->width());
    if (h > label->minimumHeight())
        label->setMinimumHeight(h);
}

/// Lets the label shrink to its text again: for a rare change of what it says (a lost link
/// heard again), where one relayout is worth the room given back.
inline void releaseSteadyHeight(QLabel* label)
{
    label->setMinimumHeight(0);
}

} // namespace parkbot::ui
