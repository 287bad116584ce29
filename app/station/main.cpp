// parkbot-station: wiring only. Builds the main window; the map, links and records
// are connected here as they arrive.
#include "parkbot/ui/main_window.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

int main(int argc, char* argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("parkbot-station"));
    QApplication::setOrganizationName(QStringLiteral("Parkbot"));
    QApplication::setApplicationVersion(QStringLiteral(PARKBOT_VERSION_STRING));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/parkbot.svg")));

    QTranslator translator;
    if (translator.load(QLocale(), QStringLiteral("parkbot"), QStringLiteral("_"), QStringLiteral(":/i18n")))
        QApplication::installTranslator(&translator);

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Parkbot ground station"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.process(app);

    parkbot::ui::MainWindow window;
    window.show();
    return QApplication::exec();
}
