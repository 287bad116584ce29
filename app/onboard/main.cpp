// parkbot-onboard: the robot daemon (wiring only). With --sim: the simulated robot and its
// autonomy (sim_mission_runner.hpp); without: the real devices (hardware_mission_runner.hpp,
// docs/hardware.md). Either way MAVLink 2 to the station over --link.
#include "hardware_mission_runner.hpp"
#include "onboard_options.hpp"
#include "sim_mission_runner.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/signing_keys.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"

#include <QCoreApplication>
#include <QTextStream>

#include <memory>

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("parkbot-onboard"));
    QCoreApplication::setApplicationVersion(QStringLiteral(PARKBOT_VERSION_STRING));
    QTextStream err(stderr);

    QString error;
    bool exitNow = false;
    const auto options = parkbot::onboard::parseOnboardOptions(app.arguments(), &error, &exitNow);
    if (exitNow)
        return 0;
    if (!options) {
        err << "parkbot-onboard: " << error << " (see --help)\n";
        return 2;
    }
    try {
        const auto loaded = parkbot::loadFieldFile(options->fieldPath.toStdString());
        if (!loaded.ok()) {
            for (const auto& p : loaded.problems)
                if (p.severity == parkbot::Severity::Error)
                    err << "parkbot-onboard: " << options->fieldPath << ": " << QString::fromStdString(parkbot::describe(p))
                        << '\n';
            return 1;
        }
        using namespace parkbot::comms;
        link::MavlinkLink link(options->link, vehicle::kRobotSysid, vehicle::kRobotCompid);
        QObject::connect(&link, &link::MavlinkLink::problem,
                         [&err](const QString& message) { err << "parkbot-onboard: link: " << message << '\n' << Qt::flush; });
        if (!options->signingKeyFile.isEmpty()) {
            link::applySigning(link, {link::loadSigningKeyFile(options->signingKeyFile), !options->signingAllowUnsigned},
                               link::kRobotSigningLinkId);
            err << "parkbot-onboard: MAVLink signing on (key file " << options->signingKeyFile << ", unsigned frames "
                << (options->signingAllowUnsigned ? "accepted" : "refused") << ")\n"
                << Qt::flush;
        }
        if (!options->sim) {
            parkbot::onboard::HardwareMissionRunner robot(*options, loaded.fields.front(), link);
            link.start();
            robot.start(); // throws when a device cannot be opened
            err << "parkbot-onboard: running " << QString::fromStdString(loaded.fields.front().name()) << " with GNSS "
                << options->gnss << ", camera " << options->camera << ", actuator bridge " << options->actuator << " on "
                << link.describe() << '\n'
                << Qt::flush;
            return app.exec();
        }
        parkbot::onboard::SimMissionRunner runner(*options, loaded.fields.front(), link);
        QObject::connect(&runner, &parkbot::onboard::SimMissionRunner::finished, &app, &QCoreApplication::exit);
        link.start();
        runner.start();
        err << "parkbot-onboard: simulating " << QString::fromStdString(loaded.fields.front().name()) << " on "
            << link.describe() << '\n'
            << Qt::flush;
        return app.exec();
    } catch (const parkbot::Error& e) {
        err << "parkbot-onboard: " << e.what() << '\n';
        return 1;
    }
}
