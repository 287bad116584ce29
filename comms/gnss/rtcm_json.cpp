#include "parkbot/comms/gnss/rtcm_json.hpp"

#include <QJsonArray>

namespace parkbot::gnss {

QJsonObject rtcmCountsJson(const Rtcm3Counts& c)
{
    QJsonObject messages;
    for (const auto& [type, n] : c.messages)
        messages.insert(QString::number(type), static_cast<qint64>(n));
    return {{QStringLiteral("messages"), messages},
            {QStringLiteral("crc_errors"), static_cast<qint64>(c.crc_errors)},
            {QStringLiteral("bytes"), static_cast<qint64>(c.bytes)}};
}

QJsonObject rtcmDiagnosticsJson(const RtcmDiagnostics& d, double now_s)
{
    QJsonObject o = rtcmCountsJson(d.counts());
    QJsonObject types;
    for (const auto& [type, s] : d.types()) {
        QJsonObject t{{QStringLiteral("count"), static_cast<qint64>(s.count)},
                      {QStringLiteral("rate_hz"), d.rate_hz(type, now_s)},
                      {QStringLiteral("age_s"), d.age_s(type, now_s).value_or(-1.0)}};
        if (s.station_id)
            t.insert(QStringLiteral("station_id"), *s.station_id);
        types.insert(QString::number(type), t);
    }
    o.insert(QStringLiteral("types"), types);
    o.insert(QStringLiteral("bytes_per_s"), d.bytesPerSecond(now_s));
    if (const auto g = d.baseGeodetic()) {
        o.insert(QStringLiteral("base"), QJsonObject{{QStringLiteral("station_id"), d.basePosition()->station_id},
                                                     {QStringLiteral("lat"), g->lat_deg},
                                                     {QStringLiteral("lon"), g->lon_deg},
                                                     {QStringLiteral("height_m"), g->height_m}});
    }
    if (const auto b = d.baselineM())
        o.insert(QStringLiteral("baseline_m"), *b);
    const std::string w = d.warning(now_s);
    if (!w.empty())
        o.insert(QStringLiteral("warning"), QString::fromStdString(w));
    if (!d.lastError().empty())
        o.insert(QStringLiteral("last_error"), QString::fromStdString(d.lastError()));
    return o;
}

} // namespace parkbot::gnss
