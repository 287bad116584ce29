#include "onboard_options.hpp"

#include "parkbot/comms/link_url.hpp"
#include "parkbot/core/error.hpp"

#include <QCommandLineParser>
#include <QTextStream>

namespace parkbot::onboard {

std::optional<OnboardOptions> parseOnboardOptions(const QStringList& arguments, QString* error, bool* exitNow)
{
    *exitNow = false;
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Parkbot robot daemon, talking MAVLink 2 to the station over --link.\n"
        "  parkbot-onboard --sim --field FIELD [...]: a simulated robot in a simulated park (DESIGN.md §6).\n"
        "  parkbot-onboard --gnss URL --camera SOURCE --actuator URL --field FIELD [--link URL]: the real robot\n"
        "    (docs/hardware.md), e.g. --gnss serial:///dev/ttyACM0?baud=115200 --camera 0\n"
        "    --actuator serial:///dev/ttyUSB1?baud=115200."));
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")}, QStringLiteral("Show this help."));
    const QCommandLineOption version(QStringLiteral("version"), QStringLiteral("Show the version."));
    const QCommandLineOption sim(QStringLiteral("sim"), QStringLiteral("Run against the simulated world."));
    const QCommandLineOption field(QStringLiteral("field"),
                                   QStringLiteral("Field file: the mission area (and with --sim the simulated park)."),
                                   QStringLiteral("FIELD"));
    const QCommandLineOption gnss(QStringLiteral("gnss"),
                                  QStringLiteral("Real robot: the GNSS receiver (NMEA / UBX), serial:///dev/ttyACM0?baud=115200 "
                                                 "or tcp://HOST:PORT. RTCM relayed by the station is written to it."),
                                  QStringLiteral("URL"));
    const QCommandLineOption camera(QStringLiteral("camera"),
                                    QStringLiteral("Real robot: the camera, a device index (0), a video file or a stream URL "
                                                   "(OpenCV VideoCapture; 300x300 frames at up to 10/s)."),
                                    QStringLiteral("SOURCE"));
    const QCommandLineOption actuator(QStringLiteral("actuator"),
                                      QStringLiteral("Real robot: the actuator bridge (motors, rake, gyro, battery), "
                                                     "serial:///dev/ttyUSB1?baud=115200; protocol in docs/hardware.md."),
                                      QStringLiteral("URL"));
    const QCommandLineOption link(QStringLiteral("link"),
                                  QStringLiteral("Link to the station (default udp://127.0.0.1:14550)."), QStringLiteral("URL"));
    const QCommandLineOption trash(QStringLiteral("trash"), QStringLiteral("Litter items in the world (default 10)."),
                                   QStringLiteral("N"));
    const QCommandLineOption distractors(QStringLiteral("distractors"),
                                         QStringLiteral("Leaves, twigs and flowers in the world (default 10)."),
                                         QStringLiteral("N"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Seed of the world and the sensors (default 1)."),
                                  QStringLiteral("S"));
    const QCommandLineOption speedUp(QStringLiteral("speed-up"),
                                     QStringLiteral("Simulated seconds per wall second; 0 = as fast as possible (default 1)."),
                                     QStringLiteral("K"));
    const QCommandLineOption localizer(QStringLiteral("localizer"),
                                       QStringLiteral("ekf (default) or paper (the paper's two-fix dead reckoning)."),
                                       QStringLiteral("NAME"));
    const QCommandLineOption batteryDrain(QStringLiteral("battery-drain"),
                                          QStringLiteral("Simulated battery drain, percent per hour (default 20: the "
                                                         "robot holds at 15 % after about 4 h)."),
                                          QStringLiteral("PCT"));
    const QCommandLineOption maxTime(QStringLiteral("max-sim-time"),
                                     QStringLiteral("End the mission after this many simulated seconds from its start (default 7200)."),
                                     QStringLiteral("S"));
    const QCommandLineOption corrections(
        QStringLiteral("corrections"),
        QStringLiteral("sim (default: the simulated base station) or link (RTCM relayed by the station; the fix is "
                       "RTK fixed only while it flows, so keep --speed-up near 1)."),
        QStringLiteral("SOURCE"));
    const QCommandLineOption exitDone(QStringLiteral("exit-when-done"),
                                      QStringLiteral("Quit 3 s after the mission is done and the truth is reported."));
    const QCommandLineOption truthRate(
        QStringLiteral("truth-rate"),
        QStringLiteral("Live PARKBOT_SIM_TRUTH samples per second (with the wheel command; also sent at once when the "
                       "wheels stop or start or the mission state changes). Default 0: only the end report."),
        QStringLiteral("HZ"));
    const QCommandLineOption signingKey(
        QStringLiteral("signing-key"),
        QStringLiteral("MAVLink 2 signing key file (64 hex digits, mode 0600; docs/link.md): sign every frame and "
                       "refuse unsigned or badly signed ones."),
        QStringLiteral("FILE"));
    const QCommandLineOption signingAllowUnsigned(
        QStringLiteral("signing-allow-unsigned"),
        QStringLiteral("With --signing-key: still accept unsigned frames (a station without the key may command the robot)."));
    const QCommandLineOption model(
        QStringLiteral("model"),
        QStringLiteral("The trash classifier: an ONNX model file (its .card.json beside it), default (the shipped "
                       "learned model; the default) or colour (the colour classifier)."),
        QStringLiteral("PATH|default|colour"));
    parser.addOptions({help, version, sim, field, gnss, camera, actuator, link, trash, distractors, seed, speedUp, localizer,
                       maxTime, batteryDrain, corrections, exitDone, truthRate, signingKey, signingAllowUnsigned});
    parser.addOption(model);
    const QCommandLineOption cameraRate(QStringLiteral("camera-rate"),
                                        QStringLiteral("Camera frames per second, 1..60; the mission speed follows it "
                                                       "(0.02 m/s per frame/s, at most 0.6 m/s)."),
                                        QStringLiteral("HZ"));
    const QCommandLineOption simLook(QStringLiteral("sim-look"),
                                     QStringLiteral("Simulated lawn: photo (real grass photos), flat (procedural colours) "
                                                    "or auto (flat for --model colour, else photo; default)."),
                                     QStringLiteral("LOOK"));
    const QCommandLineOption capsOnly(QStringLiteral("caps-only"),
                                      QStringLiteral("Simulate only bottle caps as litter (small-item recall)."));
    const QCommandLineOption captureDir(
        QStringLiteral("capture-dir"),
        QStringLiteral("Dataset capture: save camera frames in DIR/trash and DIR/no-trash (index DIR/capture.csv) while "
                       "the station sets a label (parameter CAP_LABEL); without it capture is off on this robot."),
        QStringLiteral("DIR"));
    parser.addOptions({cameraRate, simLook, capsOnly, captureDir});
    if (!parser.parse(arguments)) {
        *error = parser.errorText();
        return std::nullopt;
    }
    if (parser.isSet(help) || parser.isSet(version)) {
        QTextStream(stdout) << (parser.isSet(help) ? parser.helpText()
                                                   : QStringLiteral("parkbot-onboard " PARKBOT_VERSION_STRING "\n"));
        *exitNow = true;
        return std::nullopt;
    }
    OnboardOptions o;
    o.sim = parser.isSet(sim);
    o.fieldPath = parser.value(field);
    if (parser.isSet(link))
        o.link = parser.value(link);
    const auto number = [&](const QCommandLineOption& opt, double lo, double hi, double fallback, bool* ok) {
        if (!parser.isSet(opt))
            return fallback;
        bool good = false;
        const double v = parser.value(opt).toDouble(&good);
        if (!good || !(v >= lo && v <= hi)) { // NaN fails both
            *error = QStringLiteral("--%1 %2: expected a number from %3 to %4")
                         .arg(opt.names().first(), parser.value(opt))
                         .arg(lo)
                         .arg(hi);
            *ok = false;
        }
        return v;
    };
    bool ok = true;
    o.trash = static_cast<int>(number(trash, 0, 10000, 10, &ok));
    o.distractors = static_cast<int>(number(distractors, 0, 10000, 10, &ok));
    o.seed = static_cast<std::uint64_t>(number(seed, 0, 4294967295.0, 1, &ok));
    o.speedUp = number(speedUp, 0, 10000, 1.0, &ok);
    o.maxSimTime_s = number(maxTime, 1, 1e7, 7200, &ok);
    o.batteryDrain_percentPerHour = number(batteryDrain, 0, 1000, 20, &ok);
    o.exitWhenDone = parser.isSet(exitDone);
    o.truthRate_Hz = number(truthRate, 0, 50, 0, &ok);
    if (parser.isSet(localizer)) {
        const QString name = parser.value(localizer);
        if (name != QStringLiteral("ekf") && name != QStringLiteral("paper")) {
            *error = QStringLiteral("--localizer %1: expected ekf or paper").arg(name);
            ok = false;
        }
        o.paperLocalizer = name == QStringLiteral("paper");
    }
    if (parser.isSet(corrections)) {
        const QString source = parser.value(corrections);
        if (source != QStringLiteral("sim") && source != QStringLiteral("link")) {
            *error = QStringLiteral("--corrections %1: expected sim or link").arg(source);
            ok = false;
        }
        o.correctionsFromLink = source == QStringLiteral("link");
    }
    if (parser.isSet(model)) {
        o.model = parser.value(model);
        if (o.model.isEmpty()) {
            *error = QStringLiteral("--model: expected a model file, default or colour");
            ok = false;
        }
    }
    o.cameraRate_hz = number(cameraRate, 1, 60, 0, &ok);
    if (parser.isSet(simLook)) {
        o.simLook = parser.value(simLook);
        if (o.simLook != QStringLiteral("photo") && o.simLook != QStringLiteral("flat") && o.simLook != QStringLiteral("auto")) {
            *error = QStringLiteral("--sim-look %1: expected photo, flat or auto").arg(o.simLook);
            ok = false;
        }
    }
    o.capsOnly = parser.isSet(capsOnly);
    if (parser.isSet(captureDir)) {
        o.captureDir = parser.value(captureDir);
        if (o.captureDir.isEmpty()) {
            *error = QStringLiteral("--capture-dir: expected a folder");
            ok = false;
        }
    }
    o.signingKeyFile = parser.value(signingKey);
    o.signingAllowUnsigned = parser.isSet(signingAllowUnsigned);
    if (o.signingAllowUnsigned && o.signingKeyFile.isEmpty()) {
        *error = QStringLiteral("--signing-allow-unsigned needs --signing-key FILE");
        ok = false;
    }
    if (!ok)
        return std::nullopt;
    if (o.sim) {
        for (const QCommandLineOption* real : {&gnss, &camera, &actuator})
            if (parser.isSet(*real)) {
                *error = QStringLiteral("--%1 is for the real robot; --sim simulates its devices").arg(real->names().first());
                return std::nullopt;
            }
        if (o.fieldPath.isEmpty()) {
            *error = QStringLiteral("--sim needs --field FIELD");
            return std::nullopt;
        }
        return o;
    }
    for (const QCommandLineOption* simOnly : {&trash, &distractors, &seed, &speedUp, &maxTime, &batteryDrain, &corrections, &exitDone, &truthRate, &simLook, &capsOnly})
        if (parser.isSet(*simOnly)) {
            *error = QStringLiteral("--%1 only applies with --sim").arg(simOnly->names().first());
            return std::nullopt;
        }
    QStringList missing;
    for (const QCommandLineOption* needed : {&gnss, &camera, &actuator, &field})
        if (!parser.isSet(*needed) || parser.value(*needed).isEmpty())
            missing << QStringLiteral("--") + needed->names().first();
    if (!missing.isEmpty()) {
        // --field stays required until the station's fence upload is wired (OnboardPlanning).
        *error = QStringLiteral("the real robot needs --gnss URL, --camera SOURCE, --actuator URL and --field FIELD "
                                "(missing: %1; or --sim)")
                     .arg(missing.join(QStringLiteral(", ")));
        return std::nullopt;
    }
    o.gnss = parser.value(gnss);
    o.camera = parser.value(camera);
    o.actuator = parser.value(actuator);
    const auto checkUrl = [error](const QString& option, const QString& text, bool tcpAllowed) {
        try {
            const comms::LinkUrl u = comms::LinkUrl::parse(text.toStdString());
            const bool good = u.scheme == comms::LinkUrl::Scheme::Serial ||
                              (tcpAllowed && u.scheme == comms::LinkUrl::Scheme::Tcp && !u.listens());
            if (!good)
                *error = QStringLiteral("--%1 %2: expected %3").arg(option, text,
                                                                    tcpAllowed ? QStringLiteral("serial:///dev/ttyACM0?baud=115200 or tcp://HOST:PORT")
                                                                               : QStringLiteral("serial:///dev/ttyUSB1?baud=115200"));
            return good;
        } catch (const Error& e) {
            *error = QStringLiteral("--%1 %2: %3").arg(option, text, QString::fromUtf8(e.what()));
            return false;
        }
    };
    if (!checkUrl(QStringLiteral("gnss"), o.gnss, true) || !checkUrl(QStringLiteral("actuator"), o.actuator, false))
        return std::nullopt;
    return o;
}

} // namespace parkbot::onboard
