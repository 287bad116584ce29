// parkbot: the command line (DESIGN.md §8). Wiring only: finds the subcommand and
// runs it; every subcommand lives in its own cmd_*.cpp.
#include "cli_support.hpp"
#include "command_registry.hpp"

#include <QCoreApplication>
#include <QTextStream>

namespace {

struct CatalogueEntry {
    const char* name;
    const char* synopsis;
};

// Every subcommand of the contract, present and planned; --help marks the ones this
// build does not have yet.
constexpr CatalogueEntry kCatalogue[] = {
    {"field", "field check FIELD [--local-origin LAT,LON] [--json]    check and summarise a field file"},
    {"plan", "plan FIELD [--cell M] [--pattern scan|spiral] [--angle DEG|auto] ... [--json]   coverage path"},
    {"trial", "trial FIELD [--trash N] [--seed S] [--speed-up K] [--link URL] [--db FILE] [--json]   run a trial"},
    {"sim", "sim world-image FIELD [--seed S] [--resolution M] --out FILE.png   the simulated park as a map image"},
    {"gnss", "gnss decode FILE                         decode a receiver log (NMEA, UBX) to JSON lines"},
    {"rtcm", "rtcm stats FILE                          count RTCM3 messages and CRC errors"},
    {"ntrip", "ntrip URL [--user U] [--password P] [--gga LAT,LON] [--seconds N] [--out FILE]"},
    {"mavlink", "mavlink decode FILE [--tlog] [--json] [--frames]   count (and decode) MAVLink frames by id"},
    {"trials", "trials list|show ID|export ID --format tlog|csv|geojson|mcap|import FILE.tlog|delete ID|note ID TEXT"},
    {"classify", "classify --model M IMAGE...             trash / no-trash for images"},
    {"evaluate", "evaluate --model M DATASET [--json]     accuracy of a classifier on a dataset"},
    {"dataset", "dataset ...                              build training datasets"},
    {"train", "train ...                                train a classifier"},
};

void printHelp(QTextStream& out)
{
    out << "Usage: parkbot COMMAND [OPTIONS]\n\n"
           "Parkbot's station logic without widgets: plan fields, run simulated trials,\n"
           "inspect logs, train and evaluate classifiers. With --json a command prints one\n"
           "JSON object on stdout; progress goes to stderr; bad input exits non-zero with a\n"
           "one-line message.\n\nCommands ('parkbot COMMAND --help' for each):\n";
    for (const CatalogueEntry& e : kCatalogue) {
        const bool present = static_cast<bool>(parkbot::cli::findCommand(QString::fromLatin1(e.name)));
        out << "  " << e.synopsis << (present ? "" : "   [planned]") << '\n';
    }
    out << "\n  --version   print the version\n  --help      this help\n";
}

} // namespace

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("parkbot"));
    QCoreApplication::setApplicationVersion(QStringLiteral(PARKBOT_VERSION_STRING));
    QStringList args = QCoreApplication::arguments().mid(1);
    QTextStream out(stdout);
    if (args.isEmpty() || args[0] == QLatin1String("--help") || args[0] == QLatin1String("-h")
        || args[0] == QLatin1String("help")) {
        printHelp(out);
        return args.isEmpty() ? parkbot::cli::kExitUsage : parkbot::cli::kExitOk;
    }
    if (args[0] == QLatin1String("--version")) {
        out << "parkbot " << PARKBOT_VERSION_STRING << '\n';
        return 0;
    }
    const QString name = args.takeFirst();
    const auto handler = parkbot::cli::findCommand(name);
    if (!handler) {
        for (const auto& e : kCatalogue)
            if (name == QLatin1String(e.name))
                return parkbot::cli::fail(name, QStringLiteral("not available in this build yet (planned)"),
                                          parkbot::cli::kExitUsage);
        return parkbot::cli::fail(name, QStringLiteral("unknown command (see parkbot --help)"),
                                  parkbot::cli::kExitUsage);
    }
    return handler(args);
}
