// parkbot rtcm stats FILE [--json] : {"messages":{"1005":n,...},"crc_errors","bytes"}
#include "cli_support.hpp"
#include "command_registry.hpp"

#include "parkbot/comms/gnss/rtcm_json.hpp"

#include <QFile>
#include <QTextStream>

namespace parkbot::cli {
namespace {

int stats(const QStringList& args)
{
    const QString command = QStringLiteral("rtcm stats");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Counts the CRC-clean RTCM 3 messages of a file by type (other data in it, e.g. NMEA or UBX, is "
        "skipped) and the frames whose CRC-24Q failed."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOption(json);
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("RTCM 3 stream or mixed receiver log."));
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
    const gnss::Rtcm3Counts c = gnss::countRtcm3({bytes.constData(), static_cast<std::size_t>(bytes.size())});
    if (parser.isSet(json)) {
        printJson(gnss::rtcmCountsJson(c));
    } else {
        QTextStream out(stdout);
        for (const auto& [type, n] : c.messages)
            out << type << ": " << n << '\n';
        out << "crc errors: " << c.crc_errors << ", bytes: " << c.bytes << '\n';
    }
    if (c.messages.empty() && !bytes.isEmpty())
        return fail(command, path + QStringLiteral(": no RTCM 3 message found"));
    return kExitOk;
}

int rtcmCommand(const QStringList& args)
{
    return dispatchSubcommand(QStringLiteral("rtcm"), args, {{"stats", "parkbot rtcm stats FILE [--json]", stats}});
}

const CommandRegistration registration("rtcm", rtcmCommand);

} // namespace
} // namespace parkbot::cli
