#pragma once
// One font rule for the panels read from a distance: the widget's font scaled by a factor
// (point sizes only: a pixel-sized font is kept as it is), optionally bold.

#include <QFont>

namespace parkbot::ui {

inline QFont scaledFont(const QFont& base, double factor, bool bold)
{
    QFont f = base;
    if (f.pointSizeF() > 0)
        f.setPointSizeF(f.pointSizeF() * factor);
    f.setBold(bold);
    return f;
}

} // namespace parkbot::ui
