#include "parkbot/ui/units.hpp"

#include <cmath>

namespace parkbot::ui {

namespace {

QString dms(double deg, QChar pos, QChar neg)
{
    const QChar hemi = deg >= 0 ? pos : neg;
    double a = std::abs(deg);
    int d = static_cast<int>(a);
    double mf = (a - d) * 60.0;
    int m = static_cast<int>(mf);
    double s = (mf - m) * 60.0;
    if (s >= 59.995) { // rounding would print 60.00″
        s = 0;
        if (++m == 60) {
            m = 0;
            ++d;
        }
    }
    return QStringLiteral("%1° %2′ %3″ %4").arg(d).arg(m).arg(s, 0, 'f', 2).arg(hemi);
}

} // namespace

QString Units::latLon(GeoPoint p) const
{
    const QChar n = tr("N").at(0), s = tr("S").at(0), e = tr("E").at(0), w = tr("W").at(0);
    if (coordinates == CoordinateFormat::DegreesMinutesSeconds)
        return dms(p.lat_deg, n, s) + QStringLiteral(", ") + dms(p.lon_deg, e, w);
    return QStringLiteral("%1° %2, %3° %4")
        .arg(std::abs(p.lat_deg), 0, 'f', 7)
        .arg(p.lat_deg >= 0 ? n : s)
        .arg(std::abs(p.lon_deg), 0, 'f', 7)
        .arg(p.lon_deg >= 0 ? e : w);
}

QString Units::length(double metres) const
{
    if (lengths == LengthUnits::Imperial) {
        const double ft = metres / 0.3048;
        if (std::abs(ft) >= 5280.0)
            return tr("%1 mi").arg(decimal(ft / 5280.0, 2));
        return tr("%1 ft").arg(decimal(ft, std::abs(ft) < 10 ? 2 : 1));
    }
    if (std::abs(metres) >= 1000.0)
        return tr("%1 km").arg(decimal(metres / 1000.0, 2));
    return tr("%1 m").arg(decimal(metres, std::abs(metres) < 10 ? 2 : 1));
}

QString Units::area(double squareMetres) const
{
    if (lengths == LengthUnits::Imperial) {
        const double ft2 = squareMetres / (0.3048 * 0.3048);
        if (ft2 >= 43560.0)
            return tr("%1 acres").arg(decimal(ft2 / 43560.0, 2));
        return tr("%1 ft²").arg(decimal(ft2, 0));
    }
    if (squareMetres >= 10000.0)
        return tr("%1 ha").arg(decimal(squareMetres / 10000.0, 2));
    return tr("%1 m²").arg(decimal(squareMetres, 1));
}

QString Units::settingValue(CoordinateFormat f)
{
    return f == CoordinateFormat::DegreesMinutesSeconds ? QStringLiteral("dms") : QStringLiteral("decimal");
}

QString Units::settingValue(LengthUnits u)
{
    return u == LengthUnits::Imperial ? QStringLiteral("imperial") : QStringLiteral("metric");
}

CoordinateFormat Units::coordinateFormatFrom(const QString& s)
{
    return s == QLatin1String("dms") ? CoordinateFormat::DegreesMinutesSeconds : CoordinateFormat::DecimalDegrees;
}

LengthUnits Units::lengthUnitsFrom(const QString& s)
{
    return s == QLatin1String("imperial") ? LengthUnits::Imperial : LengthUnits::Metric;
}

} // namespace parkbot::ui
