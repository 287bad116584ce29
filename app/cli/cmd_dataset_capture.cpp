// parkbot dataset capture --link URL --label trash|no-trash|off [--every N] [--still S] [--seconds S]
//                         [--keep] [--robot-wait S] [--signing-key FILE] [--json]
// Sets the label a running robot saves its camera frames under (the same CAP_LABEL / CAP_EVERY /
// CAP_STILL_S parameters the station's capture panel sets), follows its PARKBOT_CAPTURE_STATUS for S seconds
// printing the counts, then turns capture off again (unless --keep). The frames stay on the
// robot, in the folder its --capture-dir names (docs/perception.md "Capturing frames").
#include "cmd_dataset_capture.hpp"

#include "cli_support.hpp"

#include "capture_split.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/signing_keys.hpp"
#include "parkbot/comms/station/capture_controller.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/comms/vehicle/vehicle_directory.hpp"
#include "parkbot/core/error.hpp"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <functional>

namespace parkbot::cli {

namespace {

using comms::station::CaptureStatus;

/// Runs the event loop until done() or timeout_ms; true when done() became true.
bool waitFor(const std::function<bool()>& done, int timeout_ms)
{
    QElapsedTimer clock;
    clock.start();
    QEventLoop loop;
    QTimer poll;
    poll.setInterval(20);
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (done() || clock.elapsed() >= timeout_ms)
            loop.quit();
    });
    poll.start();
    if (!done())
        loop.exec();
    return done();
}

QString countsLine(const CaptureStatus& s)
{
    return QStringLiteral("trash %1 frames, no-trash %2 frames, dropped %3, %4")
        .arg(s.trash)
        .arg(s.noTrash)
        .arg(s.dropped)
        .arg(s.free_mb < 0 ? QStringLiteral("free space unknown") : QStringLiteral("%1 MiB free").arg(s.free_mb));
}

QString stateName(int state)
{
    switch (state) {
    case CaptureStatus::NotEnabled:
        return QStringLiteral("not-enabled");
    case CaptureStatus::Ready:
        return QStringLiteral("ready");
    case CaptureStatus::Capturing:
        return QStringLiteral("capturing");
    case CaptureStatus::Failed:
        return QStringLiteral("failed");
    default:
        return QStringLiteral("unknown");
    }
}

} // namespace

int datasetCapture(const QStringList& args)
{
    const QString command = QStringLiteral("dataset capture");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Sets the label a running robot saves its camera frames under (parkbot-onboard --capture-dir DIR: frames in "
        "DIR/trash and DIR/no-trash, index DIR/capture.csv, never over the radio), follows its capture status for "
        "--seconds, then turns capture off unless --keep. Drive the robot (station or manual drive) over an area "
        "that holds only what the label says."));
    const QCommandLineOption link(QStringLiteral("link"), QStringLiteral("The robot's link, e.g. udp://:14550."),
                                  QStringLiteral("URL"));
    const QCommandLineOption label(QStringLiteral("label"), QStringLiteral("trash, no-trash or off."),
                                   QStringLiteral("LABEL"));
    const QCommandLineOption every(QStringLiteral("every"),
                                   QStringLiteral("Save one camera frame in N, 1..100 (default: as the robot has it, 4)."),
                                   QStringLiteral("N"));
    const QCommandLineOption still(QStringLiteral("still"),
                                   QStringLiteral("While the robot stands still, keep one frame in S seconds, 0..600; 0: every "
                                                  "frame (default: as the robot has it, 2)."),
                                   QStringLiteral("S"));
    const QCommandLineOption seconds(QStringLiteral("seconds"),
                                     QStringLiteral("Seconds to capture before turning it off (default 10; 0: set and leave)."),
                                     QStringLiteral("S"), QStringLiteral("10"));
    const QCommandLineOption keep(QStringLiteral("keep"), QStringLiteral("Leave capture on at the end."));
    const QCommandLineOption robotWait(QStringLiteral("robot-wait"),
                                       QStringLiteral("Seconds to wait for the robot's heartbeat (default 10)."),
                                       QStringLiteral("S"), QStringLiteral("10"));
    const QCommandLineOption signingKey(QStringLiteral("signing-key"),
                                        QStringLiteral("MAVLink 2 signing key file (docs/link.md), as the robot's."),
                                        QStringLiteral("FILE"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object with the final counts."));
    parser.addOptions({link, label, every, still, seconds, keep, robotWait, signingKey, json});
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (!parser.isSet(link) || !parser.isSet(label))
        return fail(command, QStringLiteral("expected --link URL and --label trash|no-trash|off (see --help)"), kExitUsage);
    const QString labelText = parser.value(label);
    const int wanted = labelText == QLatin1String("trash") ? 1 : labelText == QLatin1String("no-trash") ? 2
                       : labelText == QLatin1String("off")   ? 0
                                                             : -1;
    if (wanted < 0)
        return fail(command, QStringLiteral("--label '%1': expected trash, no-trash or off").arg(labelText), kExitUsage);
    bool ok = false;
    int everyN = 0;
    if (parser.isSet(every)) {
        everyN = parser.value(every).toInt(&ok);
        if (!ok || everyN < 1 || everyN > 100)
            return fail(command, QStringLiteral("--every '%1': expected an integer in 1..100").arg(parser.value(every)), kExitUsage);
    }
    double still_s = -1;
    if (parser.isSet(still)) {
        still_s = toFiniteDouble(parser.value(still), &ok);
        if (!ok || still_s < 0 || still_s > 600)
            return fail(command, QStringLiteral("--still '%1': expected a number of seconds in 0..600").arg(parser.value(still)), kExitUsage);
    }
    const double seconds_s = toFiniteDouble(parser.value(seconds), &ok);
    if (!ok || seconds_s < 0 || seconds_s > 86400)
        return fail(command, QStringLiteral("--seconds '%1': expected 0..86400").arg(parser.value(seconds)), kExitUsage);
    const double wait_s = toFiniteDouble(parser.value(robotWait), &ok);
    if (!ok || wait_s <= 0 || wait_s > 3600)
        return fail(command, QStringLiteral("--robot-wait '%1': expected a number of seconds above 0").arg(parser.value(robotWait)),
                    kExitUsage);
    comms::link::SigningOptions signing;
    if (parser.isSet(signingKey)) {
        try {
            signing.key = comms::link::loadSigningKeyFile(parser.value(signingKey));
        } catch (const Error& e) {
            return fail(command, QString::fromUtf8(e.what()), kExitUsage);
        }
    }

    const QString url = parser.value(link);
    comms::link::MavlinkLink mavlink(url, comms::vehicle::kStationSysid, comms::vehicle::kStationCompid);
    QString linkProblem;
    QObject::connect(&mavlink, &comms::link::MavlinkLink::problem, [&linkProblem](const QString& m) {
        linkProblem = m;
        progress(QStringLiteral("link: ") + m);
    });
    comms::link::applySigning(mavlink, signing, comms::link::kStationSigningLinkId);
    comms::vehicle::VehicleDirectory directory(mavlink);
    comms::station::CaptureController capture;
    comms::vehicle::VehicleSession* robot = nullptr;
    QObject::connect(&directory, &comms::vehicle::VehicleDirectory::vehicleAppeared, [&](comms::vehicle::VehicleSession* v) {
        if (!robot) {
            robot = v;
            capture.setVehicle(&mavlink, v);
        }
    });
    mavlink.start();
    directory.start();
    if (!waitFor([&] { return robot != nullptr; }, int(wait_s * 1000)))
        return fail(command, QStringLiteral("no robot heartbeat on %1 within %2 s%3")
                                 .arg(url)
                                 .arg(wait_s)
                                 .arg(linkProblem.isEmpty() ? QString() : QStringLiteral(" (") + linkProblem + QLatin1Char(')')));
    progress(QStringLiteral("robot %1 on %2").arg(robot->sysid()).arg(url));
    if (!waitFor([&] { return capture.status().state != CaptureStatus::Unknown; }, 3000))
        return fail(command, QStringLiteral("robot %1 sends no capture status (PARKBOT_CAPTURE_STATUS) within 3 s").arg(robot->sysid()));
    if (capture.status().state == CaptureStatus::NotEnabled && wanted != 0)
        return fail(command, QStringLiteral("capture is not enabled on robot %1 (start parkbot-onboard with --capture-dir DIR)")
                                 .arg(robot->sysid()));

    // One parameter at a time, each checked against the value the robot kept.
    const auto setAndWait = [&](const std::function<void()>& request, QString* error) {
        bool finished = false, good = false;
        QString message;
        const auto c = QObject::connect(&capture, &comms::station::CaptureController::requestFinished, [&](bool okay, const QString& m) {
            finished = true;
            good = okay;
            message = m;
        });
        request();
        waitFor([&] { return finished; }, 10000);
        QObject::disconnect(c);
        if (!finished)
            message = QStringLiteral("no answer from the robot");
        if (!good)
            *error = message;
        return good;
    };
    QString error;
    const CaptureStatus before = capture.status();
    if (everyN > 0 && !setAndWait([&] { capture.setEvery(everyN); }, &error))
        return fail(command, QStringLiteral("CAP_EVERY %1: %2").arg(everyN).arg(error));
    if (still_s >= 0 && !setAndWait([&] { capture.setStillInterval(still_s); }, &error))
        return fail(command, QStringLiteral("CAP_STILL_S %1: %2").arg(still_s).arg(error));
    if (!setAndWait([&] { capture.setLabel(wanted); }, &error))
        return fail(command, QStringLiteral("CAP_LABEL %1: %2").arg(labelText, error));
    // The parameter took; the robot's next 1 Hz report shows it working (or why not).
    const auto reportsLabel = [&](int l) {
        const CaptureStatus& now = capture.status();
        return now.state == CaptureStatus::Failed || now.state == CaptureStatus::Unknown ||
               (l == 0 ? now.state != CaptureStatus::Capturing : now.state == CaptureStatus::Capturing && now.label == l);
    };
    if (!waitFor([&] { return reportsLabel(wanted); }, 2500))
        return fail(command, QStringLiteral("the robot took CAP_LABEL %1 but its capture status does not show it").arg(labelText));
    progress(QStringLiteral("capture %1 on robot %2").arg(labelText).arg(robot->sysid()));

    if (wanted != 0 && seconds_s > 0) {
        QElapsedTimer clock;
        clock.start();
        qint64 nextLine_ms = 1000;
        waitFor([&] {
            if (clock.elapsed() >= nextLine_ms) {
                progress(QStringLiteral("%1 s: %2").arg(nextLine_ms / 1000).arg(countsLine(capture.status())));
                nextLine_ms += 1000;
            }
            return capture.status().state == CaptureStatus::Failed || capture.status().state == CaptureStatus::Ready ||
                   capture.status().state == CaptureStatus::Unknown || clock.elapsed() >= seconds_s * 1000;
        }, int(seconds_s * 1000) + 1000);
        if (capture.status().state == CaptureStatus::Unknown)
            return fail(command, QStringLiteral("the robot stopped reporting its capture (link lost?)"));
        if (!parser.isSet(keep) && capture.status().state == CaptureStatus::Capturing &&
            !setAndWait([&] { capture.setLabel(0); }, &error))
            return fail(command, QStringLiteral("turning capture off: %1 (the robot may still be capturing)").arg(error));
        // The writer finishes its queue; the report after the stop carries the final counts.
        if (!parser.isSet(keep))
            waitFor([&] { return reportsLabel(0); }, 2500);
    }
    const CaptureStatus s = capture.status();
    const qint64 saved = qint64(s.trash + s.noTrash) - qint64(before.trash + before.noTrash);
    if (parser.isSet(json))
        printJson({{QStringLiteral("robot"), robot->sysid()},
                   {QStringLiteral("label"), comms::station::captureLabelName(s.label)},
                   {QStringLiteral("state"), stateName(s.state)},
                   {QStringLiteral("trash"), qint64(s.trash)},
                   {QStringLiteral("no_trash"), qint64(s.noTrash)},
                   {QStringLiteral("dropped"), qint64(s.dropped)},
                   {QStringLiteral("saved"), saved},
                   {QStringLiteral("every"), s.every},
                   {QStringLiteral("free_mb"), s.free_mb}});
    else
        QTextStream(stdout) << "capture " << stateName(s.state) << " (label " << comms::station::captureLabelName(s.label)
                            << "): " << countsLine(s) << "; " << saved << " saved now\n";
    if (s.state == CaptureStatus::Failed)
        return fail(command, QStringLiteral("the robot stopped the capture by an error (its STATUSTEXT and log say which)"));
    return kExitOk;
}

int datasetSplit(const QStringList& args)
{
    const QString command = QStringLiteral("dataset split");
    const dataset::CaptureSplitOptions defaults;
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Makes a robot's capture folder (parkbot-onboard --capture-dir) a dataset in the paper's layout "
        "(OUT/train|val|test/trash|no-trash, OUT/split.csv, OUT/manifest.csv) for parkbot train and evaluate. "
        "Split by time block, never by frame (consecutive frames overlap); frames near a block's edge are left out."));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Seed of the draw (default 1)."), QStringLiteral("S"),
                                  QStringLiteral("1"));
    const QCommandLineOption block(QStringLiteral("block-s"), QStringLiteral("Seconds per time block (default %1).").arg(defaults.block_s),
                                   QStringLiteral("S"), QString::number(defaults.block_s));
    const QCommandLineOption guard(QStringLiteral("guard-s"),
                                   QStringLiteral("Frames this close to a block's edge are left out (default %1 s).").arg(defaults.guard_s),
                                   QStringLiteral("S"), QString::number(defaults.guard_s));
    const QCommandLineOption valShare(QStringLiteral("val-share"), QStringLiteral("Share of blocks for val (default 0.15)."),
                                      QStringLiteral("F"), QStringLiteral("0.15"));
    const QCommandLineOption testShare(QStringLiteral("test-share"), QStringLiteral("Share of blocks for test (default 0.15)."),
                                       QStringLiteral("F"), QStringLiteral("0.15"));
    const QCommandLineOption replace(QStringLiteral("replace"), QStringLiteral("Replace OUT when it holds a dataset made before."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object with the counts."));
    parser.addOptions({seed, block, guard, valShare, testShare, replace, json});
    parser.addPositionalArgument(QStringLiteral("CAPTURE"), QStringLiteral("The capture folder (with capture.csv)."));
    parser.addPositionalArgument(QStringLiteral("OUT"), QStringLiteral("Folder to create (must be empty or absent)."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 2)
        return fail(command, QStringLiteral("expected CAPTURE and OUT (see --help)"), kExitUsage);
    dataset::CaptureSplitOptions o;
    bool ok = false, ok2 = false, ok3 = false;
    o.seed = parser.value(seed).toULongLong(&ok);
    if (!ok)
        return fail(command, QStringLiteral("--seed: '%1' is not a non-negative integer").arg(parser.value(seed)), kExitUsage);
    o.block_s = toFiniteDouble(parser.value(block), &ok);
    o.guard_s = toFiniteDouble(parser.value(guard), &ok2);
    if (!ok || !ok2 || !(o.block_s > 0) || !(o.guard_s >= 0) || 2 * o.guard_s >= o.block_s)
        return fail(command, QStringLiteral("--block-s must be above 0 and more than twice --guard-s"), kExitUsage);
    const double val = toFiniteDouble(parser.value(valShare), &ok), test = toFiniteDouble(parser.value(testShare), &ok3);
    if (!ok || !ok3 || val <= 0 || test <= 0 || val + test >= 1)
        return fail(command, QStringLiteral("--val-share and --test-share must be numbers above 0 with a sum below 1"), kExitUsage);
    o.fractions.val = val;
    o.fractions.train = 1 - val - test;
    o.replace = parser.isSet(replace);
    try {
        const dataset::CaptureSplitSummary s =
            dataset::splitCapture(parser.positionalArguments()[0].toStdString(), parser.positionalArguments()[1].toStdString(), o);
        QJsonObject crops, blocks;
        QStringList line;
        for (const auto& [k, v] : s.crops) {
            crops.insert(QString::fromStdString(k), v);
            line << QStringLiteral("%1=%2").arg(QString::fromStdString(k)).arg(v);
        }
        for (const auto& [k, v] : s.blocks)
            blocks.insert(QString::fromStdString(k), v);
        progress(QStringLiteral("dataset: %1 frames, %2 left out at block edges; %3 (shadowed %4)")
                     .arg(s.frames)
                     .arg(s.leftOut)
                     .arg(line.join(QLatin1Char(' ')))
                     .arg(s.shadowed));
        if (parser.isSet(json))
            printJson({{QStringLiteral("frames"), s.frames},
                       {QStringLiteral("left_out"), s.leftOut},
                       {QStringLiteral("blocks"), blocks},
                       {QStringLiteral("crops"), crops},
                       {QStringLiteral("shadowed"), s.shadowed}});
    } catch (const Error& e) {
        return fail(command, QString::fromStdString(e.what()));
    } catch (const std::exception& e) { // the file system: still one line
        return fail(command, QString::fromStdString(e.what()));
    }
    return kExitOk;
}

} // namespace parkbot::cli
