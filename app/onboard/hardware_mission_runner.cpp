#include "hardware_mission_runner.hpp"

#include "command_bridge.hpp"
#include "gnss_fix_conversion.hpp"

#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/perception/colour_classifier.hpp"

#include <QTextStream>

namespace parkbot::onboard {

namespace msg = comms::mavlink::msg;
using mission::MissionState;

namespace {

constexpr int kTickInterval_ms = 20;       ///< 50 Hz control loop
constexpr double kCameraQuietAfter_s = 2.0; ///< no frame for this long: the camera has stopped
constexpr double kGnssQuietAfter_s = 5.0;   ///< no byte / no fix from the receiver for this long

// Severities of STATUSTEXT (MAV_SEVERITY).
constexpr std::uint8_t kCritical = 2, kError = 3, kWarning = 4, kInfo = 6;

} // namespace

HardwareMissionRunner::HardwareMissionRunner(const OnboardOptions& options, const Field& field,
                                             comms::link::MavlinkLink& link, QObject* parent)
    : QObject(parent)
    , options_(options)
    , field_(field)
    , endpoint_(link, robotHeartbeat())
    , planning_(endpoint_, field)
    , bridge_(comms::LinkUrl::parse(options_.actuator.toStdString()), [this] { return now_s(); })
    , gnss_(comms::LinkUrl::parse(options_.gnss.toStdString()))
    , camera_(options_.camera)
    , telemetry_(endpoint_, link, field_)
    , rtcm_(link)
    , manualPickup_(endpoint_, pickupHardware())
    , capture_(endpoint_, options_.captureDir)
{
    clock_.start();
    telemetry_.setModelReports(classifier_.reports());
    buildAutonomy();
    // A new fence or planner parameters from the station only while idle: nothing of a mission
    // is lost by starting afresh, and the estimator finds its pose again from the next fixes.
    planning_.setChangeAllowed([this] { return autonomy_->mission().state() == MissionState::Idle; });
    connect(&planning_, &OnboardPlanning::planChanged, this, &HardwareMissionRunner::adoptPlan);
    installMissionCommands(endpoint_.commands(), [this](mission::Command c) {
        if (auto refused = manualPickup_.blocksMission(c)) {
            report(kWarning, QString::fromStdString(refused->reason));
            return *refused;
        }
        return autonomy_->command(now_s(), c);
    });
    manualPickup_.install();

    connect(&bridge_, &ActuatorBridge::odometry, this,
            [this](const localization::OdometrySample& s) { autonomy_->addOdometry(s); });
    connect(&bridge_, &ActuatorBridge::gyro, this, [this](const localization::GyroSample& s) { autonomy_->addGyro(s); });
    connect(&bridge_, &ActuatorBridge::battery, this,
            [this](double percent, double) { autonomy_->batteryLevel(now_s(), percent); });
    connect(&bridge_, &ActuatorBridge::eStopPressed, this, [this] {
        report(kCritical, QStringLiteral("e-stop button pressed on the robot"));
        autonomy_->command(now_s(), mission::Command::EStop);
    });
    connect(&bridge_, &ActuatorBridge::fault, this, [this](const QString& code, const QString& text) {
        report(kError, QStringLiteral("bridge fault %1: %2").arg(code, text));
    });
    connect(&bridge_, &ActuatorBridge::problem, this, [this](const QString& m) { report(kWarning, m); });

    connect(&gnss_, &gnss::GnssReceiver::fixReceived, this, &HardwareMissionRunner::onFix);
    // Corrections relayed by the station go to the receiver, whole messages only.
    connect(&rtcm_, &comms::vehicle::RtcmReceiver::rtcm, &gnss_, &gnss::GnssReceiver::writeCorrections);
    connect(&rtcm_, &comms::vehicle::RtcmReceiver::rtcm, this, [this] { lastLinkRtcm_s_ = now_s(); });

    connect(&camera_, &CameraSource::frame, this, [this](const cv::Mat& bgr, quint64) { onFrame(bgr); });
    connect(&camera_, &CameraSource::stopped, this, [this](const QString& m) {
        cameraStopped_ = true;
        report(kCritical, m);
        pauseForDevice(QStringLiteral("camera stopped"));
    });

    timer_.setInterval(kTickInterval_ms);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &HardwareMissionRunner::tick);
}

void HardwareMissionRunner::buildAutonomy()
{
    autonomy::AutonomyConfig config;
    // The model runs at the operating point it was calibrated and measured at (its card's
    // threshold); the paper's 0.5 was applied to every model before (regression: the shipped
    // model's 2 of 48 shadowed-grass false alarms were 5 of 48 at 0.5).
    config.decision = classifier_.decision();
    config.localizer = options_.paperLocalizer ? autonomy::Localizer::PaperTwoFix : autonomy::Localizer::Ekf;
    // --camera-rate states the real camera's frame rate: the mission speed follows it.
    config.follower = autonomy::defaultMissionFollower(options_.cameraRate_hz > 0 ? options_.cameraRate_hz
                                                                                  : autonomy::kDefaultCameraRate_hz);
    autonomy_ = std::make_unique<autonomy::Autonomy>(field_, planning_.plan().waypoints_local, config,
                                                     classifier_.make(), missionRake_);
}

ManualPickup::Hardware HardwareMissionRunner::pickupHardware()
{
    ManualPickup::Hardware h;
    h.now_s = [this] { return now_s(); };
    h.missionState = [this] { return autonomy_->mission().state(); };
    h.drivenByHand = [] { return false; }; // this runner does not obey MANUAL_CONTROL (docs/hardware.md)
    h.rakeBusy = [this] { return missionRake_.busy(); };
    h.unavailable = [this] {
        return bridge_.silent() ? QStringLiteral("actuator bridge silent") : QString(); // STATUSTEXT: 50 bytes
    };
    h.startRake = [this](double t_s) { bridge_.start(t_s, {}); }; // the rake works the patch under the camera
    h.pollRake = [this](double t_s) { return bridge_.poll(t_s); };
    h.setBrush = [this](bool on) { bridge_.setBrush(on); };
    h.cycle_s = 6.0; // what the bow-rake takes (docs/simulation.md); only for the progress shown
    return h;
}

void HardwareMissionRunner::adoptPlan()
{
    field_ = planning_.field();
    buildAutonomy();
}

HardwareMissionRunner::~HardwareMissionRunner()
{
    camera_.stop();
    gnss_.stop();
}

void HardwareMissionRunner::start()
{
    // The GNSS receiver says at once (synchronously) whether its serial port opened.
    QString gnssProblem;
    bool gnssOpened = false;
    const auto onProblem = connect(&gnss_, &gnss::GnssReceiver::problem, this, [&](const QString& m) { gnssProblem = m; });
    const auto onOpened = connect(&gnss_, &gnss::GnssReceiver::opened, this, [&](const QString&) { gnssOpened = true; });
    gnss_.start();
    disconnect(onProblem);
    disconnect(onOpened);
    if (!gnssOpened)
        throw Error("GNSS " + (gnssProblem.isEmpty() ? options_.gnss + QStringLiteral(": cannot open") : gnssProblem).toStdString());
    connect(&gnss_, &gnss::GnssReceiver::problem, this, [this](const QString& m) { report(kWarning, QStringLiteral("GNSS ") + m); });
    bridge_.open();
    camera_.open();

    const double t = now_s();
    lastFrame_s_ = lastFix_s_ = lastGnssBytes_s_ = t;
    endpoint_.start();
    camera_.start();
    timer_.start();
    endpoint_.statusText(kInfo, QStringLiteral("parkbot-onboard: %1, %2 waypoints, plan %3")
                                    .arg(QString::fromStdString(field_.name()))
                                    .arg(planning_.plan().waypoints_local.size())
                                    .arg(QString::fromStdString(planning_.plan().report.digest)));
    for (const QString& text : classifier_.reports())
        endpoint_.statusText(kInfo, text);
}

void HardwareMissionRunner::onFix(const gnss::GnssFix& fix)
{
    const double t = now_s();
    satellites_ = fix.satellites;
    correctionAge_s_ = fix.correction_age_s;
    if (const auto local = toLocalizationFix(fix, field_.frame(), t)) {
        lastFix_s_ = t;
        autonomy_->addGnss(*local);
    }
}

void HardwareMissionRunner::onFrame(const cv::Mat& bgr)
{
    lastFrame_s_ = now_s();
    if (autonomy_->wantsFrames())
        autonomy_->addFrame(lastFrame_s_, bgr);
    if (capture_.takesFrame()) {
        const dataset::CaptureRow where = captureContext(lastFrame_s_, *autonomy_, field_);
        if (capture_.worthSaving(where))
            capture_.save(bgr, where);
    }
}

void HardwareMissionRunner::tick()
{
    const double t = now_s();
    if (endpoint_.stationAlive())
        autonomy_->stationHeartbeat(t);
    const autonomy::DriveCommand command = autonomy_->step(t);
    // A pickup ended from outside (abort, e-stop) leaves its rake cycle to the bridge; its
    // result is collected so the rake is free again.
    if (missionRake_.busy() && autonomy_->mission().state() != MissionState::Picking)
        if (const auto left = missionRake_.poll(t))
            report(kInfo, QStringLiteral("the interrupted pickup's rake cycle ended: %1").arg(QString::fromStdString(left->detail)));
    manualPickup_.poll();
    followEStop();
    bridge_.setDrive(command);
    telemetry_.publishEvents(autonomy_->takeEvents());
    const autonomy::AutonomyStatus status = autonomy_->status();
    telemetry_.updateHeartbeat(status);
    // Corrections relayed over the link in the last 10 s: the station's; otherwise unknown (the
    // receiver may have a radio of its own).
    telemetry_.setReceiverStatus(satellites_, correctionAge_s_, t - lastLinkRtcm_s_ < 10.0 ? 1 : 0);
    telemetry_.publishStatus(status);
    capture_.poll(t);
    checkDevices(t);
    if (t - lastPlanReport_s_ >= 2.0) {
        if (qEnvironmentVariableIsSet("PARKBOT_ONBOARD_DEBUG")) // a status line every 2 s on stderr
            qWarning("t %.1f state %s failsafes %s station %d bridge %s", t,
                     mission::missionStateName(status.state).c_str(), mission::failsafeNames(status.failsafes).c_str(),
                     int(endpoint_.stationAlive()), bridge_.silent() ? "silent" : "ok");
        planning_.reportDigest();
        lastPlanReport_s_ = t;
    }
}

void HardwareMissionRunner::followEStop()
{
    // The e-stop (operator, robot button or any other source) goes to the bridge as ESTP, which
    // latches the motors off there too; a reset releases it.
    const bool eStopped = autonomy_->mission().state() == MissionState::EStopped;
    if (eStopped != eStopSent_) {
        eStopSent_ = eStopped;
        bridge_.setEStop(eStopped);
    }
}

void HardwareMissionRunner::checkDevices(double t)
{
    if (!cameraStopped_) {
        const bool quiet = t - lastFrame_s_ > kCameraQuietAfter_s;
        if (quiet && !cameraQuiet_) {
            report(kCritical, camera_.describe() + QStringLiteral(": no frame for %1 s").arg(kCameraQuietAfter_s));
            pauseForDevice(QStringLiteral("no camera frames"));
        } else if (!quiet && cameraQuiet_) {
            report(kInfo, camera_.describe() + QStringLiteral(": frames again"));
        }
        cameraQuiet_ = quiet;
    }
    const std::uint64_t bytes = gnss_.stats().bytes_in;
    if (bytes != gnssBytesSeen_) {
        gnssBytesSeen_ = bytes;
        lastGnssBytes_s_ = t;
    }
    const bool quiet = t - lastGnssBytes_s_ > kGnssQuietAfter_s;
    if (quiet != gnssQuiet_) {
        gnssQuiet_ = quiet;
        if (!quiet)
            lastFix_s_ = t; // the receiver is back: give it time for a fix before calling it fixless
        report(quiet ? kCritical : kInfo,
               QStringLiteral("GNSS %1: ").arg(options_.gnss) +
                   (quiet ? QStringLiteral("no data for %1 s (receiver off, wrong port or baud rate?)").arg(kGnssQuietAfter_s)
                          : QStringLiteral("data again")));
    }
    const bool noFix = !quiet && t - lastFix_s_ > kGnssQuietAfter_s;
    if (noFix != gnssNoFix_) {
        gnssNoFix_ = noFix;
        report(noFix ? kWarning : kInfo, QStringLiteral("GNSS %1: ").arg(options_.gnss) +
                                             (noFix ? QStringLiteral("data but no position fix for %1 s").arg(kGnssQuietAfter_s)
                                                    : QStringLiteral("position fixes again")));
    }
    if (bridge_.silent())
        pauseForDevice(QStringLiteral("actuator bridge silent"));
}

void HardwareMissionRunner::pauseForDevice(const QString& why)
{
    // Without its eyes or its wheels' feedback the robot must not carry on: the operator decides.
    if (autonomy_->mission().state() != MissionState::Running)
        return;
    const mission::Transition tr = autonomy_->command(now_s(), mission::Command::Pause);
    if (tr.accepted)
        report(kCritical, why + QStringLiteral(": mission paused"));
}

void HardwareMissionRunner::report(std::uint8_t severity, const QString& message)
{
    const double t = now_s();
    const auto it = lastReported_s_.constFind(message);
    if (it != lastReported_s_.constEnd() && t - *it < 5.0)
        return;
    if (lastReported_s_.size() > 256) // messages quoting refused lines are all different: forget old ones
        lastReported_s_.removeIf([t](QHash<QString, double>::iterator old) { return t - old.value() >= 5.0; });
    lastReported_s_.insert(message, t);
    QTextStream(stderr) << "parkbot-onboard: " << message << Qt::endl;
    endpoint_.statusText(severity, message);
}

} // namespace parkbot::onboard
