// parkbot-station: the ground station GUI. Parses the command line (DESIGN.md §8) and runs a
// Station (station.hpp), which wires the windows, the records and the links together.
#include "station.hpp"
#include "parkbot/ui/main_window.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QIcon>
#include <QLibraryInfo>
#include <QLocale>
#include <QTextStream>
#include <QTimer>
#include <QTranslator>

#include <atomic>
#include <csignal>
#include <cstring>

namespace {
// SIGTERM / SIGINT (a service manager, Ctrl-C, `kill`): the handler only sets a flag; the event
// loop then closes the station as the window's close would (the demo's robot stopped, the trial
// and the records closed) and the process exits 0: a requested stop is not a failure.
std::atomic<int> stopSignal{0};
extern "C" void onStopSignal(int signal) { stopSignal = signal; }

void setIdentity()
{
    QCoreApplication::setApplicationName(QStringLiteral("parkbot-station"));
    QCoreApplication::setOrganizationName(QStringLiteral("Parkbot"));
    QCoreApplication::setApplicationVersion(QStringLiteral(PARKBOT_VERSION_STRING));
}

struct CommandLine {
    parkbot::station::StationOptions options;
    QString language; ///< empty: the system's
};

/// Parses and checks the command line (help and version printed here): -1 to go on, otherwise
/// the exit code. Needs only a QCoreApplication, so it answers without a display.
int parseCommandLine(const QCoreApplication& app, CommandLine& out)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Parkbot ground station: draw, check and plan fields on a map, supervise the robot over MAVLink,\n"
        "relay RTK corrections and record every trial.\n"
        "  parkbot-station [FIELD] [--db FILE] [--link URL] [--background MBTILES|IMAGE|URL-TEMPLATE]\n"
        "  parkbot-station --demo [--field FIELD] [--speed-up K] [--db FILE]"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("FIELD"), QStringLiteral("A field file to open and plan (GeoJSON, KML, GML, OpenMower map.json)."), QStringLiteral("[FIELD]"));
    const QCommandLineOption db(QStringLiteral("db"), QStringLiteral("The records database (default: %1).").arg(parkbot::station::defaultDatabasePath()), QStringLiteral("FILE"));
    const QCommandLineOption link(QStringLiteral("link"), QStringLiteral("Connect to a robot at start: udp://:14550 (listen), udp://HOST:PORT (send), tcp://HOST:PORT, serial:///dev/ttyUSB0?baud=57600 (docs/link.md)."), QStringLiteral("URL"));
    const QCommandLineOption background(QStringLiteral("background"), QStringLiteral("The map background: an MBTiles file, a georeferenced image with its world file beside it, or an XYZ URL template such as https://tile.example.org/{z}/{x}/{y}.png (remembered)."), QStringLiteral("SPEC"));
    const QCommandLineOption signingKey(QStringLiteral("signing-key"), QStringLiteral("Sign the link with this 32-byte MAVLink 2 key file and require signed frames."), QStringLiteral("FILE"));
    const QCommandLineOption demo(QStringLiteral("demo"), QStringLiteral("Start the simulated robot (parkbot-onboard --sim) on loopback UDP, plan, upload and run the field by itself, record the trial, then leave the operator in control."));
    const QCommandLineOption demoField(QStringLiteral("field"), QStringLiteral("The demo's field (default: the paper's trial field)."), QStringLiteral("FIELD"));
    const QCommandLineOption speedUp(QStringLiteral("speed-up"), QStringLiteral("The demo robot's clock against real time (default: the paper field in about two minutes)."), QStringLiteral("K"));
    const QCommandLineOption review(QStringLiteral("review"), QStringLiteral("Open the review of the recorded trials (File > Review trials...) at start, on the latest trial."));
    const QCommandLineOption language(QStringLiteral("language"), QStringLiteral("The interface language: en, de or es (default: the system's)."), QStringLiteral("LANG"));
    for (const auto& o : {db, link, background, signingKey, demo, demoField, speedUp, review, language})
        parser.addOption(o);
    parser.process(app);

    QTextStream err(stderr);
    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1) {
        err << "parkbot-station: one FIELD at most, got " << positional.size() << ": " << positional.join(QLatin1Char(' ')) << '\n';
        return 2;
    }
    if (!parser.isSet(demo) && (parser.isSet(demoField) || parser.isSet(speedUp))) {
        err << "parkbot-station: --field and --speed-up belong to --demo\n";
        return 2;
    }
    // Reviewing a file that is not there is a typing mistake, not a wish for an empty database
    // (it created one, with -wal and -shm, and showed an empty table).
    if (parser.isSet(review) && parser.isSet(db) && !QFileInfo::exists(parser.value(db))) {
        err << "parkbot-station: --review --db " << parser.value(db) << ": no such file (trials recorded by the station or by parkbot trial --db create it)\n";
        return 2;
    }
    parkbot::station::StationOptions& options = out.options;
    options.fieldPath = parser.isSet(demoField) ? parser.value(demoField) : positional.value(0);
    options.databasePath = parser.value(db);
    options.linkUrl = parser.value(link);
    options.background = parser.value(background);
    options.signingKeyPath = parser.value(signingKey);
    options.demo = parser.isSet(demo);
    options.openReview = parser.isSet(review);
    if (parser.isSet(speedUp)) {
        bool ok = false;
        options.demoSpeedUp = parser.value(speedUp).toDouble(&ok);
        if (!ok || !(options.demoSpeedUp > 0 && options.demoSpeedUp <= 1000)) { // NaN fails
            err << "parkbot-station: --speed-up: '" << parser.value(speedUp) << "' is not a number in (0, 1000]\n";
            return 2;
        }
    }
    if (parser.isSet(language))
        out.language = parser.value(language);
    return -1;
}

/// False when Qt could not open a window: no QT_QPA_PLATFORM, no -platform argument and no X
/// or Wayland display (QApplication would abort with a page on platform plugins).
bool displayAvailable(int argc, char* argv[])
{
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "-platform") == 0 || std::strcmp(argv[i], "--platform") == 0)
            return true;
    return !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") || !qEnvironmentVariableIsEmpty("DISPLAY") ||
           !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

/// Only help and version are answered without the window system (and everything is, when there
/// is no display): one application object per process, of the type argv asks for, as Qt's
/// documentation has it; Qt's own GUI options (-style, -session...) are QApplication's to take.
bool answeredWithoutWindows(int argc, char* argv[])
{
    for (int i = 1; i < argc; ++i)
        for (const char* o : {"-h", "--help", "--help-all", "-v", "--version", "-?"})
            if (std::strcmp(argv[i], o) == 0)
                return true;
    return !displayAvailable(argc, argv);
}

} // namespace

int main(int argc, char* argv[])
{
    CommandLine commandLine;
    if (answeredWithoutWindows(argc, argv)) {
        QCoreApplication cli(argc, argv);
        setIdentity();
        if (const int code = parseCommandLine(cli, commandLine); code >= 0)
            return code;
        QTextStream(stderr) << "parkbot-station: no display (DISPLAY is not set): run it on a desktop, under xvfb-run, "
                               "or with QT_QPA_PLATFORM=offscreen; parkbot trial runs a trial without one\n";
        return 1;
    }
    QApplication app(argc, argv);
    setIdentity();
    if (const int code = parseCommandLine(app, commandLine); code >= 0)
        return code;
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/parkbot.svg")));
    const parkbot::station::StationOptions& options = commandLine.options;
    QTextStream err(stderr);

    QTranslator translator;
    const QLocale locale = !commandLine.language.isEmpty() ? QLocale(commandLine.language) : QLocale();
    if (!commandLine.language.isEmpty())
        QLocale::setDefault(locale); // numbers as the words: "0,50 m/s" with --language de
    if (translator.load(locale, QStringLiteral("parkbot"), QStringLiteral("_"), QStringLiteral(":/i18n")))
        QApplication::installTranslator(&translator);
    QTranslator qtTranslator;
    if (qtTranslator.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QApplication::installTranslator(&qtTranslator);

    parkbot::station::Station station(options);
    QString error;
    if (!station.start(&error) && !error.isEmpty()) {
        err << "parkbot-station: " << error << '\n';
        return 1;
    }
    if (!error.isEmpty())
        err << "parkbot-station: " << error << '\n';
    std::signal(SIGTERM, onStopSignal);
    std::signal(SIGINT, onStopSignal);
    QTimer stopWatch;
    QObject::connect(&stopWatch, &QTimer::timeout, &app, [&err, &station] {
        if (const int sig = stopSignal.exchange(0)) {
            err << "parkbot-station: " << (sig == SIGINT ? "SIGINT" : "SIGTERM") << ", closing\n";
            err.flush();
            station.window()->closeWithoutQuestions(); // a signal does not wait for an answer
            QApplication::closeAllWindows();
            QApplication::quit();
        }
    });
    stopWatch.start(100);
    const int code = QApplication::exec();
    return code;
}
