#pragma once
// How the station writes positions and lengths for people, in the units the operator chose
// (persisted in the settings by the main window).

#include "parkbot/geo/point.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QCoreApplication>
#include <QString>

namespace parkbot::ui {

enum class CoordinateFormat { DecimalDegrees, DegreesMinutesSeconds };
enum class LengthUnits { Metric, Imperial };

class Units {
    Q_DECLARE_TR_FUNCTIONS(parkbot::ui::Units)
public:
    CoordinateFormat coordinates = CoordinateFormat::DecimalDegrees;
    LengthUnits lengths = LengthUnits::Metric;

    /// "48.1370012° N, 11.5750034° E" or "48° 8′ 13.20″ N, 11° 34′ 30.01″ E", with decimal points
    /// in every language (pasted into maps and other tools).
    QString latLon(GeoPoint p) const;
    /// A length in metres: "0.27 m", "1.25 km" (or feet/miles).
    QString length(double metres) const;
    /// An area in square metres: "44.9 m²", "2.50 ha" (or ft²/acres).
    QString area(double squareMetres) const;

    static QString settingValue(CoordinateFormat f);
    static QString settingValue(LengthUnits u);
    static CoordinateFormat coordinateFormatFrom(const QString& s);
    static LengthUnits lengthUnitsFrom(const QString& s);
};

} // namespace parkbot::ui
