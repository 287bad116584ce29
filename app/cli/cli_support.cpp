#include "cli_support.hpp"

#include "parkbot/geo/local_frame.hpp"

#include <QJsonDocument>
#include <QTextStream>

#include <cstdio>

namespace parkbot::cli {

void printJson(const QJsonObject& object)
{
    const QByteArray text = QJsonDocument(object).toJson(QJsonDocument::Compact);
    std::fwrite(text.constData(), 1, static_cast<std::size_t>(text.size()), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}

int fail(const QString& command, const QString& message, int code)
{
    QTextStream(stderr) << "parkbot " << command << ": " << message << '\n';
    return code;
}

void progress(const QString& line) { QTextStream(stderr) << line << '\n'; }

bool parseArgs(QCommandLineParser& parser, const QString& command, const QStringList& args, int* exitCode)
{
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")}, QStringLiteral("Show this help."));
    parser.addOption(help);
    QStringList argv = args;
    argv.prepend(QStringLiteral("parkbot ") + command);
    if (!parser.parse(argv)) {
        *exitCode = fail(command, parser.errorText() + QStringLiteral(" (see parkbot ") + command
                                      + QStringLiteral(" --help)"),
                         kExitUsage);
        return false;
    }
    if (parser.isSet(help)) {
        // Qt names the program by its path in the usage line; name the subcommand instead.
        QString text = parser.helpText();
        const QString usage = QStringLiteral("Usage: ");
        if (text.startsWith(usage)) {
            qsizetype end = usage.size();
            while (end < text.size() && text[end] != QLatin1Char(' ') && text[end] != QLatin1Char('\n'))
                ++end;
            text.replace(usage.size(), end - usage.size(), QStringLiteral("parkbot ") + command);
        }
        QTextStream(stdout) << text;
        *exitCode = kExitOk;
        return false;
    }
    return true;
}

int dispatchSubcommand(const QString& group, const QStringList& args, std::initializer_list<Subcommand> subcommands)
{
    const QString sub = args.value(0);
    for (const Subcommand& s : subcommands)
        if (sub == QLatin1String(s.name))
            return s.run(args.mid(1));
    if (sub.isEmpty() || sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        QTextStream out(stdout);
        bool first = true;
        for (const Subcommand& s : subcommands) {
            out << (first ? "Usage: " : "       ") << s.usage << '\n';
            first = false;
        }
        return sub.isEmpty() ? kExitUsage : kExitOk;
    }
    QStringList names;
    for (const Subcommand& s : subcommands)
        names << QLatin1String(s.name);
    return fail(group, QStringLiteral("unknown subcommand '%1' (%2)").arg(sub, names.join(QStringLiteral(", "))), kExitUsage);
}

std::optional<GeoPoint> parseLatLon(const QString& text, QString* error)
{
    const QStringList parts = text.split(QLatin1Char(','));
    bool okLat = false;
    bool okLon = false;
    if (parts.size() == 2) {
        const double lat = parts[0].trimmed().toDouble(&okLat);
        const double lon = parts[1].trimmed().toDouble(&okLon);
        if (okLat && okLon && isValidLatLon(lat, lon))
            return GeoPoint{lat, lon, 0.0};
    }
    *error = QStringLiteral("'%1' is not LAT,LON in degrees (latitude -90..90, longitude -180..180)").arg(text);
    return std::nullopt;
}

} // namespace parkbot::cli
