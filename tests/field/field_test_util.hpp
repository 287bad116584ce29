#pragma once
// Building small field documents in tests.

#include <QString>
#include <QStringList>

#include <string>
#include <utility>
#include <vector>

namespace parkbot::test {

using Coords = std::vector<std::pair<double, double>>;

/// "[[x,y],[x,y],...]" closing the ring (repeating the first vertex) when close is true.
inline QString ringJson(const Coords& c, bool close = true)
{
    QStringList parts;
    for (const auto& [x, y] : c)
        parts << QStringLiteral("[%1,%2]").arg(x, 0, 'g', 17).arg(y, 0, 'g', 17);
    if (close && !c.empty())
        parts << QStringLiteral("[%1,%2]").arg(c.front().first, 0, 'g', 17).arg(c.front().second, 0, 'g', 17);
    return QStringLiteral("[") + parts.join(QLatin1Char(',')) + QStringLiteral("]");
}

inline QString featureJson(const QString& role, const QString& name, const QString& rings)
{
    return QStringLiteral(R"({"type":"Feature","properties":{"role":"%1","name":"%2"},)"
                          R"("geometry":{"type":"Polygon","coordinates":[%3]}})")
        .arg(role, name, rings);
}

inline std::string collectionJson(const QStringList& features)
{
    return (QStringLiteral(R"({"type":"FeatureCollection","features":[)") + features.join(QLatin1Char(','))
            + QStringLiteral("]}"))
        .toStdString();
}

} // namespace parkbot::test
