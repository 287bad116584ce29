#include "station_live.hpp"

#include "mission_under_way.hpp"

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/comms/gnss/rtk_corrections_session.hpp"
#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/signing_keys.hpp"
#include "parkbot/comms/station/boundary_recorder.hpp"
#include "parkbot/comms/station/connection_manager.hpp"
#include "parkbot/comms/station/demo_controller.hpp"
#include "parkbot/comms/station/live_station.hpp"
#include "parkbot/comms/station/readiness.hpp"
#include "parkbot/comms/station/robot_monitor.hpp"
#include "parkbot/comms/station/run_controller.hpp"
#include "parkbot/comms/vehicle/planner_parameters.hpp"
#include "parkbot/comms/vehicle/rtcm_relay.hpp"
#include "parkbot/comms/vehicle/vehicle_session.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/mission/mission_state_machine.hpp"
#include "parkbot/perception/model_identity.hpp"
#include "parkbot/records/mavlink/link_recorder.hpp"
#include "parkbot/records/record_writer.hpp"
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/records/trial_store.hpp"
#include "parkbot/records/utc_time.hpp"
#include "parkbot/ui/live/capture_panel.hpp"
#include "parkbot/ui/live/command_panel.hpp"
#include "parkbot/ui/live/estop_key.hpp"
#include "parkbot/ui/live/connection_widget.hpp"
#include "parkbot/ui/live/manual_drive_controller.hpp"
#include "parkbot/ui/live/readiness_bar.hpp"
#include "parkbot/ui/live/status_panel.hpp"
#include "parkbot/ui/live/trial_recording.hpp"
#include "parkbot/ui/livemap/camera_panel.hpp"
#include "parkbot/ui/livemap/coverage_layer.hpp"
#include "parkbot/ui/livemap/detection_layer.hpp"
#include "parkbot/ui/livemap/detection_outcome.hpp"
#include "parkbot/ui/livemap/messages_panel.hpp"
#include "parkbot/ui/livemap/robot_layer.hpp"
#include "parkbot/ui/livemap/trail_layer.hpp"
#include "parkbot/ui/main_window.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/rtk/boundary_recorder_widget.hpp"
#include "parkbot/ui/rtk/rtk_panel.hpp"
#include "parkbot/ui/security/signing_dialog.hpp"
#include "parkbot/ui/security/signing_status_indicator.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QAction>
#include <QDockWidget>
#include <QJsonDocument>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QShortcut>
#include <QStatusBar>
#include <QTextStream>
#include <QToolBar>

namespace parkbot::station {

namespace {
constexpr int kError = 3;
constexpr int kWarning = 4;
constexpr int kInfo = 6;
const char* kSettingsSigning = "connection/signing";

} // namespace

StationLive::StationLive(ui::MainWindow& window, ui::livemap::MessagesPanel& messages, QObject* parent)
    : QObject(parent)
    , window_(window)
    , messages_(messages)
    , live_(std::make_unique<comms::station::LiveStation>(new QSettings(this), this))
    , recorder_(std::make_unique<records::TrialRecorder>())
    , rtk_(std::make_unique<gnss::RtkCorrectionsSession>())
    , boundary_(std::make_unique<comms::station::BoundaryRecorder>())
{
    signingSetting_ = QSettings().value(QLatin1String(kSettingsSigning)).toString();
    buildPanels();
    buildMenus();
    connect(&live_->connection(), &comms::station::ConnectionManager::linkCreated, this, &StationLive::onLinkCreated,
            Qt::DirectConnection);
    connect(live_.get(), &comms::station::LiveStation::monitorChanged, this, &StationLive::onMonitor);
    connect(&live_->connection(), &comms::station::ConnectionManager::problem, this, [this](const QString& m) { report(kError, m); });
    connect(&live_->connection(), &comms::station::ConnectionManager::opened, this, [this](const QString& url) {
        report(kInfo, tr("Link open: %1").arg(url));
    });
    connect(&live_->connection(), &comms::station::ConnectionManager::activeVehicleChanged, this,
            [this](comms::vehicle::VehicleSession* v) {
                drive_->setVehicle(live_->connection().link(), v ? v->sysid() : 0);
                if (v) {
                    report(kInfo, tr("Robot %1 is the active robot").arg(v->sysid()));
                    connect(v, &comms::vehicle::VehicleSession::gpsRaw, boundary_.get(), &comms::station::BoundaryRecorder::addGpsRaw);
                }
            });
    connect(&live_->run(), &comms::station::RunController::message, &messages_, &ui::livemap::MessagesPanel::addStationEvent);
    // The operator's own commands in the log beside the robot's answers (only the answers were).
    // The e-stop says itself in the readiness line; its resends would flood the list.
    connect(&live_->run(), &comms::station::RunController::commandChanged, &messages_,
            [this](const QString& key, int state, int attempts, double, const QString&) {
                const bool pending = state == int(comms::station::RunController::CommandState::Pending);
                if (pending && attempts == 1 && key != QStringLiteral("estop") && !sentLogged_.contains(key))
                    messages_.addStationEvent(kInfo, tr("Operator: %1 sent").arg(key));
                if (pending && attempts >= 1) // not "planning the field first" (0): its sending is still to come
                    sentLogged_.insert(key);
                else if (!pending)
                    sentLogged_.remove(key);
            });
    connect(recorder_.get(), &records::TrialRecorder::recordingFailed, this, [this](const QString& m) {
        report(kError, tr("Recording stopped (supervision goes on): %1").arg(m));
    }, Qt::QueuedConnection);
    connect(boundary_.get(), &comms::station::BoundaryRecorder::ringClosed, this, &StationLive::recordedBoundary);

    // Trials: RunController calls these when a run starts and ends.
    live_->run().setRecordHooks(ui::live::recordTrialsIn(*recorder_, QStringLiteral(PARKBOT_VERSION_STRING),
                                                         [this](records::TrialHeader& h) {
        // Named as parkbot trial names its robots (the filter of the review window lists them).
        h.robotName = demo_ ? "simulated robot" : "robot on " + live_->connection().url().toStdString();
        h.modelVersion = robotModel_.toStdString(); // empty: the robot has not named its model
        if (robotRule_) // else the software's defaults, as recordTrialsIn fills them in
            h.thresholdsJson = ui::live::thresholdsJson(*robotRule_).toStdString();
        if (auto* v = live_->connection().activeVehicle())
            h.robotSysid = v->sysid();
        if (recorder_->writer() && field_)
            recorder_->writer()->withStore([&](records::TrialStore& s) {
                h.fieldVersionId = s.fieldVersionFor(h.fieldName, h.fieldGeoJson, field_->area_m2());
            });
    }, &live_->run())); // and the plan the robot runs
}

StationLive::~StationLive()
{
    // A trial under way ends as the operator left it, not "interrupted" (the robot is told to abort).
    live_->run().stationClosing(tr("station closed"));
    if (demo_) {
        demo_->disconnect(this); // its last words would go to panels being torn down
        demo_->stop();
    }
    live_->connection().disconnectLink();
}

void StationLive::report(int severity, const QString& text)
{
    messages_.addStationEvent(severity, text);
    window_.showStatus(text, severity <= kWarning ? 15000 : 5000);
}

void StationLive::buildPanels()
{
    ui::map::MapView* map = window_.mapView();
    coverage_ = new ui::livemap::CoverageLayer(map->frame());
    trail_ = new ui::livemap::TrailLayer(map->frame());
    detections_ = new ui::livemap::DetectionLayer(map->frame());
    robot_ = new ui::livemap::RobotLayer(map->frame());
    for (ui::map::MapLayer* l : std::initializer_list<ui::map::MapLayer*>{coverage_, trail_, detections_, robot_})
        map->addLayer(l);

    // Always visible, never closable: the readiness line and the E-STOP.
    auto* top = new QToolBar(tr("Readiness and e-stop"), &window_);
    top->setObjectName(QStringLiteral("toolBarReadiness"));
    top->setMovable(false);
    top->setFloatable(false);
    top->toggleViewAction()->setVisible(false);
    top->setContextMenuPolicy(Qt::PreventContextMenu);
    readiness_ = new ui::live::ReadinessBar;
    readiness_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    top->addWidget(readiness_);
    auto* estop = new QPushButton(tr("E-STOP  (F1)"));
    estop->setObjectName(QStringLiteral("estopToolbarButton"));
    estop->setToolTip(tr("Stops the robot at once, without asking; latched until cleared in Commands"));
    estop->setMinimumSize(170, 48);
    estop->setStyleSheet(QStringLiteral("QPushButton { background: #c00000; color: white; font-weight: bold; font-size: 16pt;"
                                        " border: 3px solid black; border-radius: 6px; } QPushButton:pressed { background: #800000; }"));
    estop->setFocusPolicy(Qt::NoFocus);
    top->addWidget(estop);
    window_.addToolBarBreak(Qt::TopToolBarArea);
    window_.addToolBar(Qt::TopToolBarArea, top);
    // On press, as the Commands panel's: a click waits for the release, and a hand that slides
    // off the button would never send it.
    connect(estop, &QPushButton::pressed, &live_->run(), &comms::station::RunController::estop);
    connect(&live_->readiness(), &comms::station::Readiness::changed, readiness_, &ui::live::ReadinessBar::setReadiness);
    connect(&live_->run(), &comms::station::RunController::fieldUploadedChanged, this, [this](bool uploaded) {
        // An upload opens a new trial: its coverage starts afresh (a second run of the same
        // field went on from the first one's).
        if (uploaded && (coverageGridOwed_ || coverage_->coveredCells() > 0))
            showPlannedGrid();
    });
    readiness_->setReadiness(int(live_->readiness().report().state), comms::station::readinessName(live_->readiness().report().state),
                             live_->readiness().report().reasons);

    status_ = new ui::live::StatusPanel;
    commands_ = new ui::live::CommandPanel;
    commands_->attach(&live_->run());
    // One e-stop shortcut for the whole application, owned by the window (the panel's own
    // would die with its dock being closed, and two would make F1 ambiguous).
    if (QShortcut* own = commands_->estopShortcut())
        own->setEnabled(false);
    commands_->setEStopInWindow(true); // the big one is beside the readiness line
    // F1 from every window, a modal dialog's included (a shortcut is blocked by the dialog).
    auto* f1 = new ui::live::EStopKey(&window_);
    f1->setObjectName(QStringLiteral("estopKey"));
    connect(f1, &ui::live::EStopKey::pressed, &live_->run(), &comms::station::RunController::estop);
    connect(&live_->run(), &comms::station::RunController::fieldLoadedChanged, status_,
            [this] { status_->setStationDigest(live_->run().stationDigest()); });
    connect(&live_->run(), &comms::station::RunController::fieldLoadedChanged, this, [this](bool loaded) {
        if (loaded)
            robotCopyReady();
    });
    connect(&live_->run(), &comms::station::RunController::fieldRefused, this, &StationLive::robotCopyRefused);

    auto* connection = new ui::live::ConnectionWidget(live_->connection());
    camera_ = new ui::livemap::CameraPanel;
    auto* rtkPanel = new ui::rtk::RtkPanel(*rtk_);
    rtkPanel_ = rtkPanel;
    // The caster's failures in the messages too (they were only in the panel's status line).
    connect(rtk_.get(), &gnss::RtkCorrectionsSession::problem, this, [this](const QString& why) { report(kWarning, tr("RTK corrections: %1").arg(why)); });
    connect(rtk_.get(), &gnss::RtkCorrectionsSession::phaseChanged, this, [this](gnss::RtkCorrectionsSession::Phase phase, const QString& text) {
        const bool bad = phase == gnss::RtkCorrectionsSession::Phase::Failed || phase == gnss::RtkCorrectionsSession::Phase::Retrying;
        if (bad && text != lastRtkProblem_) // a retry every 10 s says the same: once
            report(kWarning, tr("RTK corrections: %1").arg(text));
        lastRtkProblem_ = bad ? text : QString();
    });
    auto* boundaryWidget = new ui::rtk::BoundaryRecorderWidget(*boundary_);

    window_.addPanel(connection, tr("Connection"), Qt::RightDockWidgetArea, QStringLiteral("dockConnection"));
    window_.addPanel(status_, tr("Status"), Qt::RightDockWidgetArea, QStringLiteral("dockStatus"));
    window_.addPanel(commands_, tr("Commands"), Qt::RightDockWidgetArea, QStringLiteral("dockCommands"));
    window_.addPanel(camera_, tr("Camera"), Qt::LeftDockWidgetArea, QStringLiteral("dockCamera"));
    window_.addPanel(rtkPanel, tr("RTK corrections"), Qt::RightDockWidgetArea, QStringLiteral("dockRtk"));
    window_.addPanel(boundaryWidget, tr("Record boundary"), Qt::RightDockWidgetArea, QStringLiteral("dockBoundary"));
    auto* capture = new ui::live::CapturePanel;
    capture->attach(&live_->capture());
    window_.addPanel(capture, tr("Dataset capture"), Qt::RightDockWidgetArea, QStringLiteral("dockCapture"));
    connect(&live_->capture(), &comms::station::CaptureController::requestFinished, this, [this](bool ok, const QString& m) {
        report(ok ? kInfo : kWarning, ok ? m : tr("Capture: %1").arg(m));
    });
    drive_ = new ui::live::ManualDriveController(window_.mapView(), this);

    coverageLabel_ = new QLabel(&window_);
    coverageLabel_->setObjectName(QStringLiteral("coverageLabel"));
    window_.statusBar()->addPermanentWidget(coverageLabel_);
    connect(coverage_, &ui::livemap::CoverageLayer::coverageChanged, this, &StationLive::showCoverage);
    signingIndicator_ = new ui::security::SigningStatusIndicator;
    window_.statusBar()->addPermanentWidget(signingIndicator_);

    connect(detections_, &ui::livemap::DetectionLayer::detectionClicked, camera_, &ui::livemap::CameraPanel::selectDetection);
    connect(camera_, &ui::livemap::CameraPanel::centreRequested, window_.mapView(), &ui::map::MapView::centreOnGeo);
}

void StationLive::buildMenus()
{
    QMenu* robot = new QMenu(tr("&Robot"), &window_);
    window_.menuBar()->insertMenu(window_.menuBar()->actions().constLast(), robot);
    QAction* drive = robot->addAction(tr("&Manual drive (arrow keys)"));
    drive->setObjectName(QStringLiteral("actionManualDrive"));
    drive->setCheckable(true);
    drive->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    drive->setToolTip(tr("Arrow keys drive the armed or paused robot; it stops when a key is released or the window loses focus"));
    connect(drive, &QAction::toggled, drive_, &ui::live::ManualDriveController::setEnabled);
    connect(drive, &QAction::toggled, readiness_, &ui::live::ReadinessBar::setManualDrive);
    QAction* centre = robot->addAction(tr("&Centre on robot"));
    centre->setObjectName(QStringLiteral("actionCentreOnRobot"));
    centre->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    connect(centre, &QAction::triggered, this, [this] {
        const GeoPoint p = robot_->patchCentre();
        if (p.lat_deg != 0 || p.lon_deg != 0)
            window_.mapView()->centreOnGeo(p);
    });
    QAction* estop = robot->addAction(tr("&E-stop (F1)"));
    connect(estop, &QAction::triggered, &live_->run(), &comms::station::RunController::estop);
    robot->addSeparator();
    QAction* signing = robot->addAction(tr("Link &signing key..."));
    signing->setObjectName(QStringLiteral("actionSigning"));
    connect(signing, &QAction::triggered, this, &StationLive::chooseSigning);
    window_.mainToolBar()->addSeparator();
    window_.mainToolBar()->addAction(centre);
}

void StationLive::chooseSigning()
{
    ui::security::SigningDialog dialog(signingSetting_, &window_);
    connect(&dialog, &ui::security::SigningDialog::signingChosen, this, [this](const QString& value) {
        signingSetting_ = value;
        QSettings().setValue(QLatin1String(kSettingsSigning), value);
        if (comms::link::MavlinkLink* l = live_->connection().link()) {
            try {
                const auto o = comms::link::signingOptionsFromSetting(value, tr("the signing setting"));
                if (o.key)
                    comms::link::applySigning(*l, o, comms::link::kStationSigningLinkId);
                else
                    l->clearSigning();
            } catch (const Error& e) {
                report(kError, QString::fromUtf8(e.what()));
            }
        }
        report(kInfo, value.isEmpty() ? tr("The link is not signed") : tr("The link is signed with the chosen key"));
    });
    dialog.exec();
}

bool StationLive::setSigningKeyFile(const QString& path, QString* error)
{
    try {
        comms::link::SigningOptions o;
        o.key = comms::link::loadSigningKeyFile(path);
        signingSetting_ = comms::link::signingSettingValue(o);
        return true;
    } catch (const Error& e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
}

void StationLive::openRecords(const QString& path)
{
    if (!recorder_->open(path))
        return; // recordingFailed said why
    for (const records::TrialId id : recorder_->recoveredTrials())
        report(kWarning, tr("Trial %1 had ended abruptly: it is listed as interrupted").arg(id));
}

void StationLive::onLinkCreated(comms::link::MavlinkLink* link)
{
    // Signing first, then the recorder: both must see the very first frame.
    if (!signingSetting_.isEmpty()) {
        try {
            comms::link::applySigning(*link, comms::link::signingOptionsFromSetting(signingSetting_, tr("the signing setting")),
                                      comms::link::kStationSigningLinkId);
        } catch (const Error& e) {
            report(kError, QString::fromUtf8(e.what()));
        }
    }
    if (recorder_->isOpen()) {
        records::mavlink_rows::LinkRecorder::Options o;
        o.waitForDurable = true; // commands on disk before they are sent (a commit is ~1 ms in WAL)
        auto* lr = new records::mavlink_rows::LinkRecorder(*link, *recorder_, o, link);
        lr->setObjectName(QStringLiteral("linkRecorder"));
    }
    auto* rtcm = new comms::vehicle::RtcmSender(*link, link);
    connect(rtk_.get(), &gnss::RtkCorrectionsSession::corrections, rtcm, &comms::vehicle::RtcmSender::send);
    signingIndicator_->watch(link);
    connect(link, &QObject::destroyed, signingIndicator_, [this] { signingIndicator_->watch(nullptr); });
}

void StationLive::onMonitor(comms::station::RobotMonitor* m)
{
    if (!m)
        return;
    connect(m, &comms::station::RobotMonitor::snapshotChanged, status_, &ui::live::StatusPanel::setSnapshot);
    connect(m, &comms::station::RobotMonitor::snapshotChanged, this, &StationLive::onSnapshot);
    connect(m, &comms::station::RobotMonitor::statusText, &messages_, &ui::livemap::MessagesPanel::addRobotStatusText);
    // The classifier the robot says it runs ("model NAME sha256:..."), for the trial's row.
    connect(m, &comms::station::RobotMonitor::statusText, this, [this](int, const QString& text) {
        if (const auto model = perception::parseModelStatusText(text.toStdString()))
            robotModel_ = QString::fromStdString(model->describe());
        if (const auto rule = perception::parseRuleStatusText(text.toStdString())) {
            robotRule_ = rule;
            // The camera panel judges frames and fires triggers by the robot's own rule (a learned
            // model's card threshold, not the paper's 0.5), or its TRASH captions and triggers are
            // not the robot's. The robot names it at boot and again at arming: only a change
            // restarts the chart.
            if (camera_->decisionParameters() != *rule) {
                try {
                    camera_->setDecisionParameters(*rule);
                } catch (const Error& e) {
                    report(kWarning, tr("The robot's rule \"%1\" cannot be shown: %2").arg(text, QString::fromUtf8(e.what())));
                }
            }
            // The trial opened at the upload, before the robot named its rule at arming.
            const qint64 trial = live_->run().currentTrial();
            if (trial && recorder_->writer()) {
                const std::string json = ui::live::thresholdsJson(*rule).toStdString();
                recorder_->writer()->withStore([&](records::TrialStore& st) { st.setThresholds(trial, json); });
            }
        }
    });
    connect(m, &comms::station::RobotMonitor::linkLost, this, [this] {
        coverage_->breakSweep();
        report(kError, tr("Link lost: no frame from the robot for %1 s").arg(comms::station::RobotMonitor::kSilence_ms / 1000.0));
    });
    connect(m, &comms::station::RobotMonitor::linkRegained, this, [this] { report(kInfo, tr("Link regained")); });
    connect(m, &comms::station::RobotMonitor::pose, this,
            [this](double lat, double lon, double heading, double hAcc, double t) {
                const GeoPoint g{lat, lon, 0};
                robot_->setPose(g, heading, hAcc);
                if (t < lastPoseTime_s_ - 1.0) // the robot restarted: a new track
                    trail_->clear();
                lastPoseTime_s_ = t;
                trail_->append(g, t);
                if (isMoving(missionState_))
                    coverage_->sweepPatch(robot_->patchCentre(), heading, t);
                else
                    coverage_->breakSweep();
            });
    connect(m, &comms::station::RobotMonitor::frameVerdict, camera_,
            [this](double t, int, double p, double, bool) { camera_->addFrameVerdict(t, p); });
    connect(m, &comms::station::RobotMonitor::detection, this,
            [this](int id, double t, double lat, double lon, double confidence, bool) {
                const GeoPoint g{lat, lon, 0};
                detectionTime_s_.insert(id, t);
                detections_->addDetection(quint32(id), t, g, confidence);
                camera_->addDetection(quint32(id), t, g, confidence);
                report(kInfo, tr("Detection %1: p(trash) %2").arg(id).arg(ui::decimal(confidence, 2)));
            });
    connect(m, &comms::station::RobotMonitor::thumbnail, this, [this](int id, const QByteArray& jpeg, int, int) {
        const QImage img = QImage::fromData(jpeg, "JPG");
        if (img.isNull())
            return;
        detections_->setThumbnail(quint32(id), img);
        camera_->setThumbnail(img, detectionTime_s_.value(id, lastPoseTime_s_));
    });
    connect(m, &comms::station::RobotMonitor::pickup, this,
            [this](int id, bool success, int result, double lat, double lon, double, double t) {
                detections_->addPickupResult(quint32(id), t, GeoPoint{lat, lon, 0}, success);
                camera_->setDetectionOutcome(quint32(id), ui::livemap::outcomeFromPickupResult(std::uint8_t(result)));
            });
    // The records' LinkRecorder takes thumbnails from the station's own image receiver.
    if (comms::link::MavlinkLink* l = live_->connection().link())
        if (auto* lr = l->findChild<records::mavlink_rows::LinkRecorder*>(QStringLiteral("linkRecorder")))
            connect(m, &comms::station::RobotMonitor::thumbnail, lr,
                    [lr](int, const QByteArray& jpeg, int, int) { lr->onThumbnail(jpeg); });
}

void StationLive::showCoverage()
{
    // A finished mission has nothing left to estimate: "ETA 1 s" stayed under DONE.
    const bool done = missionState_ == int(mission::MissionState::Done);
    coverageLabel_->setText(ui::livemap::coverageProgressText(coverage_->fraction(), coverage_->remaining_m2(),
                                                              done ? ui::livemap::kMissionDoneEta : coverage_->eta_s()));
}

void StationLive::onSnapshot(const comms::station::RobotSnapshot& s)
{
    commands_->setMissionState(s.missionState);
    const bool holding = s.missionState == int(mission::MissionState::Holding);
    robot_->setHold(holding, holding ? (s.holdReason.isEmpty() ? tr("holding") : s.holdReason) : QString());
    const bool changed = missionState_ != s.missionState;
    missionState_ = s.missionState;
    if (changed)
        showCoverage();
    // A field given during the mission goes to the run once the robot, heard, says the mission
    // is over (not on a disconnect or a lost link, when it may still be driving).
    // A mission started while an edit was being planned (a robot that had the field): the
    // edit waits for the run after it, as one made during the mission does.
    if (requested_ && live_->run().planningField() && missionUnderWay(int(live_->readiness().report().state), missionState_)) {
        pending_ = PendingField{requested_->field, requested_->params};
        live_->run().cancelFieldPlan();
        requested_.reset();
        emit robotPlanChanged(std::nullopt);
    }
    if (pending_ && !missionUnderWay(int(live_->readiness().report().state), missionState_) &&
        !isOnMission(missionState_)) {
        const PendingField p = *pending_;
        setField(p.field, p.params);
    }
    if (s.hasPose && s.fixType >= 2)
        rtkPanel_->setRoverPosition(s.lat_deg, s.lon_deg, 0.0); // the panel shows it and hands it on (GGA)
}

bool StationLive::connectTo(const QString& url)
{
    return live_->connection().connectTo(url);
}

void StationLive::startDemo(const QString& fieldPath, double speedUp)
{
    comms::station::DemoOptions o;
    o.fieldPath = fieldPath;
    o.speedUp = speedUp;
    o.params = params_; // the planning desk's, as an upload would send them
    demo_ = new comms::station::DemoController(live_->connection(), live_->run(), o, this);
    connect(demo_, &comms::station::DemoController::fieldLoaded, this, &StationLive::openFieldRequested);
    // Progress also goes to standard error (DESIGN.md §8: progress on stderr).
    connect(demo_, &comms::station::DemoController::progress, this, [this](const QString& line) {
        QTextStream(stderr) << "demo: " << line << '\n';
        report(kInfo, line);
    });
    connect(demo_, &comms::station::DemoController::failed, this, [this](const QString& why) {
        QTextStream(stderr) << "demo: failed: " << why << '\n';
        report(kError, tr("Demo: %1").arg(why));
    });
    connect(demo_, &comms::station::DemoController::robotExited, this, [this](int code, const QString& why) {
        QTextStream(stderr) << "demo: " << why << '\n';
        report(code == 0 ? kWarning : kError, tr("The simulated robot has stopped: %1. Start the demo again to get a robot.").arg(why));
    });
    connect(demo_, &comms::station::DemoController::running, this, [this] {
        report(kInfo, tr("Demo running at %1x: you are in control (pause, e-stop, manual drive)").arg(demo_->speedUp()));
    });
    demo_->start();
}

} // namespace parkbot::station
