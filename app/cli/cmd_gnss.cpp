// parkbot gnss decode FILE : one JSON line per navigation epoch
//   {"t","lat","lon","fix","hacc_m", ...} (fix: none|single|dgps|rtk-float|rtk-fixed)
#include "cli_support.hpp"
#include "command_registry.hpp"

#include "parkbot/comms/gnss/epoch_assembler.hpp"

#include <QFile>
#include <QJsonObject>
#include <QTextStream>

namespace parkbot::cli {
namespace {

QJsonValue opt(const std::optional<double>& v)
{
    return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
}

QJsonObject fixJson(const gnss::GnssFix& f)
{
    QJsonObject o{{QStringLiteral("t"), QString::fromStdString(gnss::isoTime(f))},
                  {QStringLiteral("lat"), opt(f.lat_deg)},
                  {QStringLiteral("lon"), opt(f.lon_deg)},
                  {QStringLiteral("fix"), QString::fromLatin1(gnss::fixClassName(f.fix).data())},
                  {QStringLiteral("hacc_m"), opt(f.hacc_m)}};
    if (f.height_msl_m)
        o.insert(QStringLiteral("height_msl_m"), *f.height_msl_m);
    if (f.speed_mps)
        o.insert(QStringLiteral("speed_mps"), *f.speed_mps);
    if (f.course_deg)
        o.insert(QStringLiteral("course_deg"), *f.course_deg);
    if (f.satellites)
        o.insert(QStringLiteral("satellites"), *f.satellites);
    if (f.correction_age_s)
        o.insert(QStringLiteral("correction_age_s"), *f.correction_age_s);
    QString source = f.from_nmea && f.from_ubx ? QStringLiteral("nmea+ubx")
                                               : (f.from_ubx ? QStringLiteral("ubx") : QStringLiteral("nmea"));
    o.insert(QStringLiteral("source"), source);
    return o;
}

int decode(const QStringList& args)
{
    const QString command = QStringLiteral("gnss decode");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Decodes a receiver log (NMEA 0183, u-blox UBX and RTCM 3 interleaved; gpsd '#' comment lines "
        "skipped) and prints one JSON line per navigation epoch: {\"t\",\"lat\",\"lon\",\"fix\",\"hacc_m\",...}; "
        "fix is none, single, dgps, rtk-float or rtk-fixed. A summary goes to stderr."));
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Receiver log."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one FILE (see --help)"), kExitUsage);
    const QString path = parser.positionalArguments()[0];
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(command, path + QStringLiteral(": cannot open (") + file.errorString() + QLatin1Char(')'));
    const QByteArray bytes = file.readAll();
    gnss::SplitterStats stats;
    const auto fixes = gnss::decodeGnssStream({bytes.constData(), static_cast<std::size_t>(bytes.size())}, &stats);
    for (const gnss::GnssFix& f : fixes)
        printJson(fixJson(f));
    progress(QStringLiteral("%1: %2 epochs, %3 frames, %4 garbage bytes, %5 NMEA / %6 UBX / %7 RTCM3 checksum errors")
                 .arg(path)
                 .arg(fixes.size())
                 .arg(stats.frames)
                 .arg(stats.garbage_bytes)
                 .arg(stats.nmea_errors)
                 .arg(stats.ubx_errors)
                 .arg(stats.rtcm3_crc_errors));
    if (stats.frames == 0 && !bytes.isEmpty())
        return fail(command, path + QStringLiteral(": no NMEA, UBX or RTCM 3 frame found"));
    return kExitOk;
}

int gnssCommand(const QStringList& args)
{
    return dispatchSubcommand(QStringLiteral("gnss"), args,
                              {{"decode", "parkbot gnss decode FILE   (JSON lines, one per epoch)", decode}});
}

const CommandRegistration registration("gnss", gnssCommand);

} // namespace
} // namespace parkbot::cli
