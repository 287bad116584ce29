// parkbot-onboard: the robot daemon (wiring only). This build checks its command line
// and its field; the autonomy loop and the simulator arrive with the onboard issue, and
// until then it says so and exits non-zero rather than pretending to drive.
#include "parkbot/comms/link_url.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTextStream>

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("parkbot-onboard"));
    QCoreApplication::setApplicationVersion(QStringLiteral(PARKBOT_VERSION_STRING));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Parkbot robot daemon"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption sim(QStringLiteral("sim"), QStringLiteral("Run against the simulated world."));
    const QCommandLineOption field(QStringLiteral("field"), QStringLiteral("Field file (simulation world)."),
                                   QStringLiteral("FIELD"));
    const QCommandLineOption link(QStringLiteral("link"), QStringLiteral("Link to the station, e.g. udp://127.0.0.1:14550."),
                                  QStringLiteral("URL"));
    parser.addOptions({sim, field, link});
    parser.process(app);

    QTextStream err(stderr);
    try {
        if (parser.isSet(link))
            parkbot::comms::LinkUrl::parse(parser.value(link).toStdString());
        if (parser.isSet(field)) {
            const auto result = parkbot::loadFieldFile(parser.value(field).toStdString());
            if (!result.ok()) {
                for (const auto& p : result.problems)
                    if (p.severity == parkbot::Severity::Error)
                        err << "parkbot-onboard: " << parser.value(field) << ": "
                            << QString::fromStdString(parkbot::describe(p)) << '\n';
                return 1;
            }
        }
    } catch (const parkbot::Error& e) {
        err << "parkbot-onboard: " << e.what() << '\n';
        return 1;
    }
    err << "parkbot-onboard: the autonomy loop is not built yet; nothing to run\n";
    return 2;
}
