// parkbot trial FIELD [--trash N] [--distractors N] [--seed S] [--speed-up K] [--link URL] [--signing-key FILE]
//                     [--db FILE] [--timeout S] [--paper-localizer] [--json]
// One whole trial (DESIGN.md §4, §8): without --link the simulated robot runs as a child
// process (parkbot-onboard --sim) on a free loopback UDP port; the station side
// (comms/station/TrialSupervisor) sends the planner parameters and the fence, checks the plan
// digest, arms, starts, supervises to the end, and the trial goes into the records database.
#include "cli_support.hpp"
#include "command_registry.hpp"
#include "trial_model.hpp"

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/signing_keys.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/station/onboard_process.hpp"
#include "parkbot/comms/station/trial_supervisor.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/comms/vehicle/field_fence.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"
#include "parkbot/perception/decision_rule.hpp"
#include "parkbot/records/mavlink/link_recorder.hpp"
#include "parkbot/records/trial_thresholds.hpp"
#include "parkbot/records/plan_record.hpp"
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/records/utc_time.hpp"

#include <QDateTime>
#include <QDir>
#include <QEventLoop>
#include <QFileInfo>
#include <QJsonDocument>
#include <QStandardPaths>
#include <QTextStream>
#include <QTimer>

#ifdef Q_OS_UNIX
#include <pwd.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cmath>
#include <memory>
#include <optional>

namespace parkbot::cli {
namespace {

using comms::station::TrialSummary;

std::atomic<int> interruptSignal{0};
extern "C" void onInterrupt(int signal) { interruptSignal = signal; }

constexpr int kExitTrialFailed = 3;       ///< the trial ran but did not finish (see the message)
constexpr double kPaperDuration_s = 1007; ///< the paper's 16 min 47 s

QString defaultDatabase()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation))
        .filePath(QStringLiteral("parkbot/records.db"));
}

QJsonObject summaryJson(const TrialSummary& s, std::optional<std::int64_t> trialId)
{
    const auto ratio = [&s](double v) { return s.hasTruth ? QJsonValue(v) : QJsonValue(QJsonValue::Null); };
    QJsonObject o{{QStringLiteral("trial_id"), trialId ? QJsonValue(qint64(*trialId)) : QJsonValue(QJsonValue::Null)},
                  {QStringLiteral("ok"), s.ok},
                  {QStringLiteral("navigation"), ratio(s.navigation())},
                  {QStringLiteral("detection"), ratio(s.detection())},
                  {QStringLiteral("pickup"), ratio(s.pickup())},
                  {QStringLiteral("total"), ratio(s.total())},
                  {QStringLiteral("duration_s"), ratio(s.duration_s)},
                  {QStringLiteral("position_rms_m"), ratio(s.positionRms_m)},
                  {QStringLiteral("crosstrack_rms_m"), ratio(s.crossTrackRms_m)},
                  {QStringLiteral("crosstrack_max_m"), ratio(s.crossTrackMax_m)},
                  {QStringLiteral("items"), s.items},
                  {QStringLiteral("driven_over"), s.drivenOver},
                  {QStringLiteral("detected"), s.detected},
                  {QStringLiteral("picked_of_detected"), s.pickedOfDetected},
                  {QStringLiteral("picked"), s.picked},
                  {QStringLiteral("removed_outside_chain"), s.removedOutsideChain()},
                  {QStringLiteral("false_detections"), s.falseDetections},
                  {QStringLiteral("distractors_picked"), s.distractorsPicked},
                  {QStringLiteral("detection_events"), s.detections},
                  {QStringLiteral("pickup_reports"), s.pickupReports},
                  {QStringLiteral("pickups_succeeded"), s.pickupsSucceeded},
                  {QStringLiteral("frame_verdicts"), s.frameVerdicts},
                  {QStringLiteral("reported_crosstrack_rms_m"), s.reportedCrossTrackRms_m},
                  {QStringLiteral("plan_digest"), QString::fromStdString(s.planDigest)},
                  {QStringLiteral("waypoints"), qint64(s.waypoints)},
                  {QStringLiteral("has_truth"), s.hasTruth},
                  {QStringLiteral("paper_duration_s"), kPaperDuration_s},
                  {QStringLiteral("wall_s"), s.wall_s}};
    if (!s.ok)
        o.insert(QStringLiteral("error"), s.error);
    return o;
}

/// The trial's end for the records: its outcome and the Table IV figures (nested).
records::TrialEnd trialEnd(const TrialSummary& s, const std::string& summaryJson)
{
    records::TrialEnd e;
    e.endedUtc = records::nowIsoUtc();
    e.outcome = s.ok ? "completed"
                : s.error.contains(QLatin1String("e-stopped")) ? "e-stopped"
                : s.error.contains(QLatin1String("interrupted (SIG")) ? "aborted"
                                                                       : "failed";
    e.error = s.error.toStdString();
    e.summaryJson = summaryJson;
    if (s.hasTruth) {
        records::TableIv f;
        f.items = s.items;
        f.drivenOver = s.drivenOver;
        f.detected = s.detected;
        f.pickedOfDetected = s.pickedOfDetected;
        f.removedOutsideChain = s.removedOutsideChain();
        f.falseDetections = s.falseDetections;
        f.distractorsPicked = s.distractorsPicked;
        f.navigation = s.navigation();
        f.detection = s.detection();
        f.pickup = s.pickup();
        f.total = s.total();
        e.figures = f;
        e.duration_s = s.duration_s;
    }
    return e;
}

void printTable(const TrialSummary& s, std::optional<std::int64_t> trialId, const QString& fieldName)
{
    QTextStream out(stdout);
    const auto pct = [](double v) { return QString::number(100.0 * v, 'f', 0) + QStringLiteral(" %"); };
    out << "trial " << (trialId ? QString::number(*trialId) : QStringLiteral("(not recorded)")) << " on " << fieldName
        << ": " << (s.ok ? "finished" : "FAILED") << " in " << QString::number(s.wall_s, 'f', 1) << " s wall time\n";
    if (!s.ok)
        out << "  " << s.error << '\n';
    if (s.hasTruth) {
        out << "  robot time " << QString::number(s.duration_s, 'f', 0) << " s (paper: 16 min 47 s = 1007 s)\n"
            << "  navigation " << s.drivenOver << '/' << s.items << " = " << pct(s.navigation()) << "   (paper 100 %)\n"
            << "  detection  " << s.detected << '/' << s.drivenOver << " = " << pct(s.detection()) << "   (paper 90 %)\n"
            << "  pickup     " << s.pickedOfDetected << '/' << s.detected << " = " << pct(s.pickup()) << "   (paper 89 %)\n"
            << "  total      " << s.pickedOfDetected << '/' << s.items << " = " << pct(s.total()) << "   (paper 80 %)\n"
            << "  removed outside the chain (not driven over and detected): " << s.removedOutsideChain() << '\n'
            << "  position RMS " << QString::number(s.positionRms_m, 'f', 3) << " m, cross-track RMS "
            << QString::number(s.crossTrackRms_m, 'f', 3) << " m (max " << QString::number(s.crossTrackMax_m, 'f', 3)
            << " m); false detections " << s.falseDetections << ", distractors picked " << s.distractorsPicked << '\n';
    }
    out << "  " << s.detections << " detections, " << s.pickupReports << " pickup reports (" << s.pickupsSucceeded
        << " picked), " << s.frameVerdicts << " frame verdicts; plan " << QString::fromStdString(s.planDigest) << '\n';
}

int trialCommand(const QStringList& args)
{
    const QString command = QStringLiteral("trial");
    QCommandLineParser parser;
    const QCommandLineOption trash(QStringLiteral("trash"), QStringLiteral("Litter items in the simulated world (default 10)."),
                                   QStringLiteral("N"), QStringLiteral("10"));
    const QCommandLineOption distractors(QStringLiteral("distractors"),
                                         QStringLiteral("Leaves, twigs, flowers in the simulated world (default 10)."),
                                         QStringLiteral("N"), QStringLiteral("10"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Seed of the simulated world (default 1)."),
                                  QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption speedUp(QStringLiteral("speed-up"),
                                     QStringLiteral("Simulated seconds per wall second; 0 as fast as possible (default 0)."),
                                     QStringLiteral("K"), QStringLiteral("0"));
    const QCommandLineOption link(QStringLiteral("link"),
                                  QStringLiteral("Use a robot that is already running, e.g. udp://:14550 (listen on "
                                                 "port 14550); without it a simulated robot is started."),
                                  QStringLiteral("URL"));
    const QCommandLineOption db(QStringLiteral("db"),
                                QStringLiteral("Records database (default %1).").arg(defaultDatabase()),
                                QStringLiteral("FILE"));
    const QCommandLineOption timeout(QStringLiteral("timeout"),
                                     QStringLiteral("Give up after this many wall seconds (default 3600)."),
                                     QStringLiteral("S"), QStringLiteral("3600"));
    const QCommandLineOption robotWait(QStringLiteral("robot-wait"),
                                       QStringLiteral("Seconds to wait for the robot's first heartbeat (default 30)."),
                                       QStringLiteral("S"), QStringLiteral("30"));
    const QCommandLineOption batteryDrain(QStringLiteral("battery-drain"),
                                          QStringLiteral("Simulated robot: battery drain, percent per hour (default 20; "
                                                         "a long field needs less or the robot holds at 15 %)."),
                                          QStringLiteral("PCT"));
    const QCommandLineOption paperLocalizer(QStringLiteral("paper-localizer"),
                                            QStringLiteral("Simulated robot: localise with the paper's two-fix method."));
    const QCommandLineOption signingKey(
        QStringLiteral("signing-key"),
        QStringLiteral("MAVLink 2 signing key file (64 hex digits, mode 0600; docs/link.md): sign every frame and refuse "
                       "unsigned ones; a simulated robot gets the same key."),
        QStringLiteral("FILE"));
    const QCommandLineOption signingAllowUnsigned(QStringLiteral("signing-allow-unsigned"),
                                                  QStringLiteral("With --signing-key: still accept unsigned frames."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({trash, distractors, seed, speedUp, link, db, timeout, robotWait, batteryDrain, paperLocalizer,
                       signingKey, signingAllowUnsigned, json});
    // The simulated camera (docs/benchmarks.md "Simulated camera and camera rate"), passed on to parkbot-onboard --sim.
    const QCommandLineOption cameraRate(QStringLiteral("camera-rate"),
                                        QStringLiteral("Simulated camera frames per second, 1..60 (the mission speed follows it)."),
                                        QStringLiteral("HZ"));
    const QCommandLineOption simLook(QStringLiteral("sim-look"),
                                     QStringLiteral("Simulated lawn: photo, flat or auto (parkbot-onboard --help)."),
                                     QStringLiteral("LOOK"));
    const QCommandLineOption capsOnly(QStringLiteral("caps-only"), QStringLiteral("Simulate only bottle caps as litter."));
    parser.addOptions({cameraRate, simLook, capsOnly});
    const QCommandLineOption model = trialModelOption(); // trial_model.hpp
    parser.addOption(model);
    parser.addPositionalArgument(QStringLiteral("FIELD"), QStringLiteral("Field file (GeoJSON, KML, GML, OpenMower)."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one FIELD file (see --help)"), kExitUsage);
    const QString file = parser.positionalArguments()[0];

    comms::station::OnboardSimOptions sim;
    sim.fieldPath = QFileInfo(file).absoluteFilePath();
    bool ok = false;
    sim.trash = parser.value(trash).toInt(&ok);
    if (!ok || sim.trash < 0 || sim.trash > 10000)
        return fail(command, QStringLiteral("--trash: '%1' is not a count from 0 to 10000").arg(parser.value(trash)), kExitUsage);
    sim.distractors = parser.value(distractors).toInt(&ok);
    if (!ok || sim.distractors < 0 || sim.distractors > 10000)
        return fail(command, QStringLiteral("--distractors: '%1' is not a count from 0 to 10000").arg(parser.value(distractors)),
                    kExitUsage);
    sim.seed = parser.value(seed).toULongLong(&ok);
    if (!ok)
        return fail(command, QStringLiteral("--seed: '%1' is not a non-negative integer").arg(parser.value(seed)), kExitUsage);
    sim.speedUp = toFiniteDouble(parser.value(speedUp), &ok);
    if (!ok || sim.speedUp < 0)
        return fail(command, QStringLiteral("--speed-up: '%1' is not a factor >= 0").arg(parser.value(speedUp)), kExitUsage);
    const double timeout_s = toFiniteDouble(parser.value(timeout), &ok);
    if (!ok || timeout_s <= 0)
        return fail(command, QStringLiteral("--timeout: '%1' is not a positive number of seconds").arg(parser.value(timeout)),
                    kExitUsage);
    const double robotWait_s = toFiniteDouble(parser.value(robotWait), &ok);
    if (!ok || robotWait_s <= 0)
        return fail(command, QStringLiteral("--robot-wait: '%1' is not a positive number of seconds").arg(parser.value(robotWait)),
                    kExitUsage);
    if (parser.isSet(batteryDrain)) {
        const double drain = toFiniteDouble(parser.value(batteryDrain), &ok);
        if (!ok || drain < 0 || drain > 1000)
            return fail(command, QStringLiteral("--battery-drain: '%1' is not a percentage per hour from 0 to 1000")
                                     .arg(parser.value(batteryDrain)),
                        kExitUsage);
        sim.extraArguments << QStringLiteral("--battery-drain") << QString::number(drain);
    }
    if (parser.isSet(paperLocalizer))
        sim.extraArguments << QStringLiteral("--localizer") << QStringLiteral("paper");
    if (parser.isSet(cameraRate)) {
        const double hz = toFiniteDouble(parser.value(cameraRate), &ok);
        if (!ok || hz < 1 || hz > 60)
            return fail(command, QStringLiteral("--camera-rate: '%1' is not a frame rate from 1 to 60").arg(parser.value(cameraRate)),
                        kExitUsage);
        sim.extraArguments << QStringLiteral("--camera-rate") << QString::number(hz);
    }
    if (parser.isSet(simLook)) {
        const QString look = parser.value(simLook);
        if (look != QStringLiteral("photo") && look != QStringLiteral("flat") && look != QStringLiteral("auto"))
            return fail(command, QStringLiteral("--sim-look: '%1' is not photo, flat or auto").arg(look), kExitUsage);
        sim.extraArguments << QStringLiteral("--sim-look") << look;
    }
    if (parser.isSet(capsOnly))
        sim.extraArguments << QStringLiteral("--caps-only");
    QString modelError;
    perception::DecisionParameters rule; // the paper's rule at the model's threshold (a robot on a link: the defaults)
    const auto expectedModel =
        applyTrialModel(parser, model, !parser.isSet(link), &sim.extraArguments, &modelError, &rule.frameThreshold);
    if (!modelError.isEmpty())
        return fail(command, modelError, kExitUsage);
    if (parser.isSet(signingAllowUnsigned) && !parser.isSet(signingKey))
        return fail(command, QStringLiteral("--signing-allow-unsigned needs --signing-key FILE"), kExitUsage);
    comms::link::SigningOptions signing;
    signing.requireSigned = !parser.isSet(signingAllowUnsigned);
    if (parser.isSet(signingKey)) {
        try {
            signing.key = comms::link::loadSigningKeyFile(parser.value(signingKey));
        } catch (const Error& e) {
            return fail(command, QString::fromUtf8(e.what()), kExitUsage);
        }
        sim.extraArguments << QStringLiteral("--signing-key") << QFileInfo(parser.value(signingKey)).absoluteFilePath();
        if (!signing.requireSigned)
            sim.extraArguments << QStringLiteral("--signing-allow-unsigned");
    }

    try {
        const FieldBuildResult loaded = loadFieldFile(file.toStdString());
        if (!loaded.ok()) {
            for (const Problem& p : loaded.problems)
                if (p.severity == Severity::Error)
                    return fail(command, file + QStringLiteral(": ") + QString::fromStdString(describe(p)));
            return fail(command, file + QStringLiteral(": no field"));
        }
        const Field& field = loaded.fields.front();

        const QString dbPath = parser.isSet(db) ? parser.value(db) : defaultDatabase();
        QDir().mkpath(QFileInfo(dbPath).absolutePath());
        // The trial is recorded through the same TrialRecorder as the station's (docs/records.md).
        // A database that cannot be opened is refused before anything starts; a failure later
        // (disk full) is reported and the trial goes on unrecorded.
        records::TrialRecorder recorder;
        QString recordingError;
        QObject::connect(&recorder, &records::TrialRecorder::recordingFailed, [&recordingError](const QString& m) {
            recordingError = m;
            progress(QStringLiteral("records: ") + m);
        });
        if (!recorder.open(dbPath))
            return fail(command, recordingError);
        for (const records::TrialId old : recorder.recoveredTrials())
            progress(QStringLiteral("records: trial %1 had ended abruptly; it is listed as interrupted").arg(old));

        const bool simulated = !parser.isSet(link);
        const quint16 port = simulated ? comms::link::UdpTransport::freeLoopbackPort() : 0;
        const QString url = simulated ? QStringLiteral("udp://:%1").arg(port) : parser.value(link);
        comms::link::MavlinkLink mavlink(url, comms::vehicle::kStationSysid, comms::vehicle::kStationCompid);
        QObject::connect(&mavlink, &comms::link::MavlinkLink::problem,
                         [](const QString& m) { progress(QStringLiteral("link: ") + m); });
        comms::link::applySigning(mavlink, signing, comms::link::kStationSigningLinkId);

        // Before the supervisor's vehicle directory: frames are committed before others see them.
        records::mavlink_rows::LinkRecorder::Options recordOptions;
        recordOptions.ownImageReceiver = true; // detection thumbnails
        records::mavlink_rows::LinkRecorder linkRecorder(mavlink, recorder, recordOptions);

        comms::station::TrialRequest request{field, autonomy::defaultMissionPlanner()};
        request.maxWall_s = timeout_s;
        request.robotWait_s = robotWait_s;
        comms::station::TrialSupervisor supervisor(mavlink, request);
        QObject::connect(&supervisor, &comms::station::TrialSupervisor::progress,
                         [](const QString& line) { progress(line); });

        records::TrialHeader header;
        header.startedUtc = records::nowIsoUtc();
        header.fieldName = field.name();
        header.fieldGeoJson = writeFieldDocument(FieldFormat::GeoJson, {field});
        header.softwareVersion = PARKBOT_VERSION_STRING;
        header.robotName = simulated ? "simulated robot" : "robot on " + url.toStdString();
        header.modelVersion = expectedModel ? expectedModel->describe() : std::string(); // a robot on a link: in the summary
        header.operatorName = qEnvironmentVariable("USER", qEnvironmentVariable("USERNAME")).toStdString();
#ifdef Q_OS_UNIX
        if (header.operatorName.empty()) // a service or container without USER
            if (const passwd* pw = ::getpwuid(::geteuid()))
                header.operatorName = pw->pw_name;
#endif
        { // the rule the simulated robot runs (its model's threshold); a robot on a link reports its
          // own ("rule ..." STATUSTEXT), which goes into the summary's "rule" at the end
            header.thresholdsJson = QJsonDocument(records::thresholdsObject(rule)).toJson(QJsonDocument::Compact).toStdString();
        }
        if (recorder.writer())
            recorder.writer()->withStore([&](records::TrialStore& s) {
                header.fieldVersionId = s.fieldVersionFor(header.fieldName, header.fieldGeoJson, field.area_m2());
                // The plan the robot runs: the supervisor's, on the field and parameters as sent.
                header.planId = s.planFor(records::planRecordFor(comms::vehicle::fieldAsTheRobotSeesIt(field), supervisor.stationPlan(),
                                                                 comms::vehicle::asSentOverMavlink(request.params),
                                                                 header.fieldVersionId));
            });
        const std::int64_t trialId = recorder.beginTrial(header);
        if (trialId == 0)
            return fail(command, recordingError);
        progress(QStringLiteral("trial %1 recorded in %2").arg(trialId).arg(dbPath));
        QObject::connect(&supervisor, &comms::station::TrialSupervisor::progress, &recorder, [&recorder](const QString& line) {
            recorder.recordEvent({records::nowUtcMicros(), "stage", 6, line.toStdString()});
        });

        QEventLoop loop;
        std::optional<TrialSummary> summary;
        QString robotEnd;
        QObject::connect(&supervisor, &comms::station::TrialSupervisor::finished, &loop,
                         [&](const TrialSummary& s) {
                             summary = s;
                             loop.quit();
                         });
        std::unique_ptr<comms::station::OnboardProcess> robot;
        if (simulated) {
            // The simulation's own time limit, from the plan: three times the path at the
            // mission speed (0.2 m/s) plus ten minutes for pickups and holds.
            const double limit_s = 3.0 * supervisor.stationPlan().report.length_m / 0.2 + 600.0;
            sim.extraArguments << QStringLiteral("--max-sim-time") << QString::number(std::ceil(std::max(limit_s, 7200.0)));
            robot = std::make_unique<comms::station::OnboardProcess>(sim);
            QObject::connect(robot.get(), &comms::station::OnboardProcess::stderrLine,
                             [](const QString& line) { progress(QStringLiteral("onboard| ") + line); });
            QObject::connect(robot.get(), &comms::station::OnboardProcess::exited, &loop,
                             [&](int, const QString& why) {
                                 robotEnd = why;
                                 if (!summary) // give the last datagrams a moment, then stop waiting
                                     QTimer::singleShot(500, &loop, &QEventLoop::quit);
                             });
        }
        // Ctrl-C or a kill: the trial ends as a failed one, the robot told to abort, the record
        // completed (the handler only sets a flag; the event loop acts on it).
        interruptSignal = 0;
        std::signal(SIGINT, onInterrupt);
        std::signal(SIGTERM, onInterrupt);
        QTimer interruptWatch;
        QObject::connect(&interruptWatch, &QTimer::timeout, &supervisor, [&supervisor] {
            if (const int sig = interruptSignal.exchange(0))
                supervisor.abort(QStringLiteral("interrupted (%1)").arg(sig == SIGINT ? "SIGINT" : "SIGTERM"));
        });
        interruptWatch.start(100);
        mavlink.start();
        supervisor.start();
        if (robot) {
            robot->start(port);
            progress(QStringLiteral("started ") + robot->commandLine());
        }
        loop.exec();
        interruptWatch.stop();
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
        if (!summary) {
            TrialSummary failed = {};
            failed.error = QStringLiteral("the simulated robot ended before the trial did: ") + robotEnd;
            summary = failed;
        }
        {
            // A finished simulated robot leaves by itself a few seconds after its truth; after a
            // failure the abort command gets a moment on the link before the robot is stopped.
            QEventLoop grace;
            if (robot && robot->running())
                QObject::connect(robot.get(), &comms::station::OnboardProcess::exited, &grace, &QEventLoop::quit);
            QTimer::singleShot(summary->ok && robot && robot->running() ? 6000 : 1000, &grace, &QEventLoop::quit);
            grace.exec();
            if (robot)
                robot->stop();
        }
        if (!summary->ok) {
            // A link that does not talk because of signing says so, not just "no heartbeat".
            const QString why = comms::link::describeSigningTrouble(mavlink.statistics(), mavlink.isSigned());
            if (!why.isEmpty())
                summary->error += QStringLiteral(" (signing: ") + why + QLatin1Char(')');
        }
        QJsonObject result = summaryJson(*summary, trialId);
        QString modelWarning;
        result.insert(QStringLiteral("model"), trialModelJson(summary->statusTexts, expectedModel, &modelWarning));
        if (!modelWarning.isEmpty())
            progress(modelWarning);
        // The rule the robot says it ran (its "rule ..." STATUSTEXT), else the one it was started with.
        std::optional<perception::DecisionParameters> heardRule;
        for (const QString& text : summary->statusTexts)
            if (const auto r = perception::parseRuleStatusText(text.toStdString()))
                heardRule = r;
        QJsonObject ranJson = records::thresholdsObject(heardRule.value_or(rule));
        ranJson.insert(QStringLiteral("reported"), heardRule.has_value());
        result.insert(QStringLiteral("rule"), ranJson);
        recorder.endTrial(trialEnd(*summary, QJsonDocument(result).toJson(QJsonDocument::Compact).toStdString()));
        if (parser.isSet(json))
            printJson(result);
        else
            printTable(*summary, trialId, QString::fromStdString(field.name()));
        if (!summary->ok)
            return fail(command, summary->error, kExitTrialFailed);
        return kExitOk;
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()));
    }
}

const CommandRegistration registration("trial", trialCommand);

} // namespace
} // namespace parkbot::cli
