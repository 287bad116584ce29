#pragma once
// Numbers for people in the interface's locale, so a label agrees with the spin box beside it:
// with a German locale the spin boxes showed "0,50 m/s" and the status panel "0.50 m/s".

#include <QLocale>
#include <QString>

namespace parkbot::ui {

/// `value` with `decimals` places in QLocale() ("0,50" and "1.234,5" in German, "0.50" and
/// "1,234.5" in English; the C locale groups nothing). Not for coordinates (they keep decimal
/// points, to be pasted into other tools) nor for anything a program reads back.
inline QString decimal(double value, int decimals)
{
    return QLocale().toString(value, 'f', decimals);
}

} // namespace parkbot::ui
