#pragma once
// Numbers for people in the interface's locale, so a label agrees with the spin box beside it:
// with a German locale the spin boxes showed "0,50 m/s" and the status panel "0.50 m/s".

#include <QLocale>
#include <QString>

namespace parkbot::ui {

/// `value` with `decimals` places in QLocale()'s decimal mark ("0,50" and "1234,5" in German,
/// "0.50" and "1234.5" in English), never grouped. Not for coordinates (they keep decimal
/// points, to be pasted into other tools) nor for anything a program reads back.
inline QString decimal(double value, int decimals)
{
    // No thousands separators: "acknowledged in 2,014 ms" read as two milliseconds.
    QLocale locale;
    locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
    return locale.toString(value, 'f', decimals);
}

} // namespace parkbot::ui
