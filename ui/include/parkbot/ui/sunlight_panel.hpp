#pragma once
// The look of the live panels an operator reads outdoors: black on white in a box, whatever
// the desktop theme (a dark theme's grey on grey is unreadable in the sun).

#include <QFrame>
#include <QPalette>

namespace parkbot::ui {

inline void applySunlightLook(QFrame* panel)
{
    panel->setAutoFillBackground(true);
    QPalette pal = panel->palette();
    pal.setColor(QPalette::Window, Qt::white);
    pal.setColor(QPalette::WindowText, Qt::black);
    panel->setPalette(pal);
    panel->setFrameShape(QFrame::Box);
}

} // namespace parkbot::ui
