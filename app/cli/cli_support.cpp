#include "cli_support.hpp"

#include "parkbot/geo/local_frame.hpp"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QTextStream>

#include <cmath>
#include <cstdio>
#include <vector>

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
        const double lat = toFiniteDouble(parts[0].trimmed(), &okLat);
        const double lon = toFiniteDouble(parts[1].trimmed(), &okLon);
        if (okLat && okLon && isValidLatLon(lat, lon))
            return GeoPoint{lat, lon, 0.0};
    }
    *error = QStringLiteral("'%1' is not LAT,LON in degrees (latitude -90..90, longitude -180..180)").arg(text);
    return std::nullopt;
}

namespace {
/// A path's identity: the file it resolves to once links are followed (the absolute, cleaned
/// path for one that does not exist yet).
QString fileIdentity(const QString& path)
{
    const QFileInfo info(path);
    const QString canonical = info.canonicalFilePath();
    return canonical.isEmpty() ? QDir::cleanPath(info.absoluteFilePath()) : canonical;
}
} // namespace

double toFiniteDouble(const QString& text, bool* ok)
{
    const double v = text.toDouble(ok);
    if (!std::isfinite(v))
        *ok = false;
    return v;
}

QString clashingOutput(const QString& input, std::initializer_list<std::pair<QString, QString>> outputs)
{
    std::vector<std::pair<QString, QString>> seen{{QStringLiteral("the input"), fileIdentity(input)}};
    for (const auto& [option, path] : outputs) {
        if (path.isEmpty())
            continue;
        const QString id = fileIdentity(path);
        for (const auto& [what, other] : seen)
            if (id == other)
                return QStringLiteral("%1 '%2' is %3 (%4): refusing to write over it").arg(option, path, what, other);
        seen.emplace_back(option, id);
    }
    return {};
}

} // namespace parkbot::cli
