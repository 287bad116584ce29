#include "station.hpp"

#include "station_live.hpp"
#include "parkbot/comms/station/live_station.hpp"
#include "station_review.hpp"

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/records/database.hpp"
#include "parkbot/records/field_library.hpp"
#include "parkbot/ui/livemap/messages_panel.hpp"
#include "parkbot/ui/main_window.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/ui/map/background_factory.hpp"
#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/models/field_draft.hpp"
#include "parkbot/ui/models/field_files.hpp"
#include "parkbot/ui/planning/planning_panel.hpp"
#include "parkbot/ui/tools/field_editor_controller.hpp"
#include "parkbot/ui/tools/field_library_dialog.hpp"
#include "parkbot/ui/tools/problems_panel.hpp"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLayout>
#include <QScreen>
#include <QHash>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMenuBar>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>

#include <algorithm>

namespace parkbot::station {

namespace {
// MAVLink severities (MAV_SEVERITY) used for the station's own events.
constexpr int kError = 3;
constexpr int kWarning = 4;
constexpr int kInfo = 6;
} // namespace

QString defaultDatabasePath()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation))
        .filePath(QStringLiteral("parkbot/records.db"));
}

Station::Station(StationOptions options, QObject* parent)
    : QObject(parent)
    , options_(std::move(options))
    , window_(std::make_unique<ui::MainWindow>())
{
    buildPart1();
    window_->setCloseGuard([this] { return mayClose(); });
}

bool Station::mayClose()
{
    if (live_ && live_->live().run().runUnderWay()) {
        const QString question = tr("A run is under way. Closing the station tells the robot to abort it and ends the trial. Close anyway?");
        const bool close = closeConfirm_ ? closeConfirm_(question)
                                         : QMessageBox::question(window_.get(), tr("Run under way"), question,
                                                                 QMessageBox::Close | QMessageBox::Cancel, QMessageBox::Cancel)
                                               == QMessageBox::Close;
        if (!close)
            return false;
    }
    return editor_->mayDiscard(tr("Quit and throw away the unsaved changes of the field?"));
}

Station::~Station()
{
    // The live half first (it stops the demo's robot and closes the link while the panels it
    // reports to still exist), then the widgets (they hold pointers into the library and the
    // database).
    delete live_;
    live_ = nullptr;
    window_.reset();
}

void Station::report(int severity, const QString& text)
{
    if (messages_)
        messages_->addStationEvent(severity, text);
    window_->showStatus(text, severity <= kWarning ? 15000 : 5000);
    emit stationEvent(severity, text);
}

namespace {

// The planning desk starts at the mission's values: its lanes and clearance, and the speed the
// robot drives at the default camera rate for the time estimate.
planning::PlannerParams missionDeskParams()
{
    planning::PlannerParams p = autonomy::defaultMissionPlanner();
    p.speed_mps = autonomy::missionSpeedFor_mps(autonomy::kDefaultCameraRate_hz);
    return p;
}

} // namespace

void Station::buildPart1()
{
    ui::map::MapView* map = window_->mapView();
    editor_ = new ui::tools::FieldEditorController(map, this);
    problems_ = new ui::tools::ProblemsPanel(editor_);
    planning_ = new ui::planning::PlanningPanel;
    planning_->attachMap(map);
    planning_->setRobotDefaults(missionDeskParams());
    messages_ = new ui::livemap::MessagesPanel;

    window_->addPanel(problems_, tr("Field check"), Qt::LeftDockWidgetArea, QStringLiteral("dockProblems"));
    window_->addPanel(planning_, tr("Planning"), Qt::RightDockWidgetArea, QStringLiteral("dockPlanning"));
    QDockWidget* messagesDock = window_->addPanel(messages_, tr("Messages"), Qt::BottomDockWidgetArea, QStringLiteral("dockMessages"));
    connect(messages_, &ui::livemap::MessagesPanel::unseenImportantChanged, messagesDock, [messagesDock](int n) {
        messagesDock->setWindowTitle(n > 0 ? tr("Messages (%n unseen)", nullptr, n) : tr("Messages"));
    });

    // Field editor -> problems, planning, status bar.
    connect(problems_, &ui::tools::ProblemsPanel::problemActivated, editor_, &ui::tools::FieldEditorController::showProblem);
    connect(editor_, &ui::tools::FieldEditorController::showSceneRect, window_.get(), &ui::MainWindow::fitToRect);
    connect(editor_, &ui::tools::FieldEditorController::statusMessage, window_.get(), [this](const QString& t) { window_->showStatus(t); });
    connect(editor_, &ui::tools::FieldEditorController::errorOccurred, this, [this](const QString& t) { report(kError, t); });
    connect(editor_, &ui::tools::FieldEditorController::validFieldChanged, this, &Station::fieldValidityChanged);
    connect(editor_, &ui::tools::FieldEditorController::problemsChanged, this, &Station::fieldValidityChanged);
    auto* stats = new QLabel(window_.get());
    stats->setObjectName(QStringLiteral("fieldStatsLabel"));
    window_->statusBar()->addPermanentWidget(stats);
    connect(editor_, &ui::tools::FieldEditorController::statsChanged, stats, [this, stats](double area, double perimeter) {
        // A ring that crosses itself has no area: the Field check said "undefined" while this
        // said "Area 0.0 m²" or, after a drag, "Area 2625.0 m²".
        const bool undefinedArea = editor_->draft()->hasBoundary() && !editor_->draft()->areaDefined();
        stats->setText(undefinedArea ? tr("Area undefined (a ring crosses itself), perimeter %1").arg(window_->units().length(perimeter))
                               : tr("Area %1, perimeter %2").arg(window_->units().area(area), window_->units().length(perimeter)));
    });
    connect(planning_, &ui::planning::PlanningPanel::showOnMap, window_.get(), &ui::MainWindow::fitToRect);
    connect(planning_, &ui::planning::PlanningPanel::statusMessage, window_.get(), [this](const QString& t) { window_->showStatus(t); });
    connect(planning_, &ui::planning::PlanningPanel::planFailed, this, [this](const QString& t) { report(kError, tr("Planning failed: %1").arg(t)); });

    live_ = new StationLive(*window_, *messages_, this);
    connect(live_, &StationLive::robotPlanChanged, planning_, &ui::planning::PlanningPanel::setRobotPlanReport);
    // What the desk plans is what Upload sends: the robot is given the desk's parameters.
    connect(planning_, &ui::planning::PlanningPanel::paramsChanged, this, [this] {
        if (std::optional<Field> f = plannableField())
            sendFieldToRobot(f);
    });
    connect(live_, &StationLive::openFieldRequested, this, &Station::openField);
    connect(live_, &StationLive::recordedBoundary, this, &Station::openRecordedRing);

    connect(window_.get(), &ui::MainWindow::openFileRequested, this, &Station::openField);
    connect(window_.get(), &ui::MainWindow::backgroundRequested, this, &Station::setBackground);
    buildMenus();
    fieldValidityChanged();
}

void Station::buildMenus()
{
    QMenu* file = window_->fileMenu();
    QAction* quit = file->actions().constLast();
    QAction* saveAs = new QAction(tr("&Save field as..."), this);
    saveAs->setObjectName(QStringLiteral("actionSaveFieldAs"));
    saveAs->setShortcut(QKeySequence::SaveAs);
    saveAs->setToolTip(tr("Write the field as GeoJSON, KML or OpenMower map.json"));
    connect(saveAs, &QAction::triggered, this, &Station::saveFieldAs);
    QAction* library = new QAction(tr("Field &library..."), this);
    library->setObjectName(QStringLiteral("actionFieldLibrary"));
    library->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    library->setToolTip(tr("Fields saved in the station's records, with every version"));
    connect(library, &QAction::triggered, this, &Station::showFieldLibrary);
    QAction* exportGeo = new QAction(tr("Export plan as &GeoJSON..."), this);
    exportGeo->setObjectName(QStringLiteral("actionExportPlanGeoJson"));
    connect(exportGeo, &QAction::triggered, this, [this] { exportPlan(false); });
    QAction* exportQgc = new QAction(tr("Export plan as &QGroundControl mission..."), this);
    exportQgc->setObjectName(QStringLiteral("actionExportPlanQgc"));
    exportQgc->setToolTip(tr("A .plan waypoint mission with the field as geofence, for generic MAVLink rovers"));
    connect(exportQgc, &QAction::triggered, this, [this] { exportPlan(true); });
    for (QAction* a : {saveAs, library})
        file->insertAction(quit, a);
    file->insertSeparator(quit);
    file->insertAction(quit, exportGeo);
    file->insertAction(quit, exportQgc);
    file->insertSeparator(quit);

    // Field editing: the editor's own actions, in its order (new, edit, save, cancel |
    // undo, redo | tools).
    QMenu* edit = window_->editMenu();
    QMenu* fieldMenu = new QMenu(tr("Fie&ld"), window_.get());
    window_->menuBar()->insertMenu(window_->viewMenu()->menuAction(), fieldMenu);
    edit->addAction(editor_->undoAction());
    edit->addAction(editor_->redoAction());
    for (QAction* a : {editor_->newFieldAction(), editor_->beginEditAction(), editor_->saveEditsAction(), editor_->cancelEditsAction()})
        fieldMenu->addAction(a);
    fieldMenu->addSeparator();
    for (QAction* a : {editor_->drawBoundaryAction(), editor_->drawObstacleAction(), editor_->editVerticesAction(),
                       editor_->typeCoordinatesAction(), editor_->deleteVertexAction()})
        fieldMenu->addAction(a);

    QMenu* view = window_->viewMenu();
    window_->panelsMenu()->addSeparator();
    QAction* resetLayout = window_->panelsMenu()->addAction(tr("&Reset panel layout"), this, &Station::resetPanelLayout);
    resetLayout->setObjectName(QStringLiteral("actionResetPanelLayout"));
    resetLayout->setToolTip(tr("Every panel back, docked where it was at the first start"));
    QAction* fit = new QAction(tr("&Fit to field"), this);
    fit->setObjectName(QStringLiteral("actionFitField"));
    fit->setShortcut(QKeySequence(Qt::Key_Home));
    connect(fit, &QAction::triggered, this, [this] { window_->fitToRect(editor_->fieldSceneRect()); });
    view->insertAction(view->actions().value(2), fit);

    QToolBar* bar = window_->mainToolBar();
    bar->addAction(fit);
    bar->addSeparator();
    bar->addAction(editor_->beginEditAction());
    bar->addAction(editor_->saveEditsAction());
    bar->addAction(editor_->cancelEditsAction());
    bar->addAction(editor_->undoAction());
    bar->addAction(editor_->redoAction());
    review_ = new StationReview(*window_, options_.databasePath.isEmpty() ? defaultDatabasePath() : options_.databasePath, this); // File > Review trials...
}

void Station::fieldValidityChanged()
{
    if (discardPlanOnOpen_) { // the first change after another file opened: its plan is not this field's
        discardPlanOnOpen_ = false;
        planning_->discardPlan();
    }
    if (std::optional<Field> f = plannableField()) {
        sendFieldToRobot(f);
        planning_->setField(std::move(f));
        if (planOnValid_ && planning_->canPlan()) {
            planOnValid_ = false;
            planning_->startPlanning();
        }
        return;
    }
    const auto& problems = editor_->draft()->problems();
    QString reason = tr("No field: open one or draw its boundary.");
    for (const auto& p : problems)
        if (p.problem.severity == Severity::Error) {
            reason = tr("The field has problems: %1").arg(QString::fromStdString(describe(p.problem)));
            break;
        }
    if (editor_->draft()->hasBoundary() && problems.empty())
        reason = tr("The field is not complete yet.");
    planning_->setFieldUnavailable(reason);
}

void Station::sendFieldToRobot(const std::optional<Field>& field)
{
    live_->setField(field, planning_->params()); // robotPlanChanged tells the planning desk
}

std::optional<Field> Station::plannableField() const
{
    std::optional<Field> f = editor_->validField();
    // A drawn or edited field (saved or not) is planned as its GeoJSON reads back, so saving it
    // does not change the plan, nor make it differ from `parkbot plan` on the file; one opened
    // and untouched is the file's own already.
    if (f && !editor_->isAsOpened())
        f = ui::models::FieldFiles::asSavedGeoJson(*f);
    return f;
}

bool Station::openField(const QString& path)
{
    planOnValid_ = true;
    discardPlanOnOpen_ = true;
    if (!editor_->openFile(path)) {
        planOnValid_ = false;
        discardPlanOnOpen_ = false; // the field shown is still the one planned
        return false;
    }
    window_->addRecentFile(path);
    const bool valid = editor_->validField().has_value();
    report(valid ? kInfo : kWarning,
           valid ? tr("Opened %1").arg(QFileInfo(path).fileName())
                 : tr("Opened %1: it has problems (Field check lists them); it cannot be planned").arg(QFileInfo(path).fileName()));
    fieldValidityChanged();
    planOnValid_ = false;
    return true;
}

bool Station::setBackground(const QString& spec)
{
    QString error, attribution;
    std::unique_ptr<ui::map::MapLayer> layer = ui::map::makeBackgroundLayer(spec, &error, &attribution);
    if (!layer) {
        report(kError, tr("Map background not changed: %1").arg(error));
        return false;
    }
    ui::map::MapView* map = window_->mapView();
    for (const QString& id : {QStringLiteral("background"), QStringLiteral("grid")})
        if (ui::map::MapLayer* old = map->layer(id))
            map->removeLayer(old);
    map->addLayer(layer.release());
    map->setAttribution(attribution);
    window_->setBackgroundSpec(spec);
    if (!spec.isEmpty())
        report(kInfo, tr("Map background: %1").arg(ui::map::describeBackground(ui::map::BackgroundSpec::parse(spec))));
    return true;
}

void Station::openDatabase()
{
    const QString path = options_.databasePath.isEmpty() ? defaultDatabasePath() : options_.databasePath;
    try {
        QDir().mkpath(QFileInfo(path).absolutePath());
        database_ = std::make_unique<records::Database>(path.toStdString());
        library_ = std::make_unique<records::FieldLibrary>(*database_);
    } catch (const Error& e) {
        library_.reset();
        database_.reset();
        report(kError, tr("Records database unavailable, trials will not be recorded: %1").arg(QString::fromUtf8(e.what())));
    }
}

void Station::showFieldLibrary()
{
    if (!library_) {
        report(kWarning, tr("The field library needs the records database, which could not be opened."));
        return;
    }
    ui::tools::FieldLibraryDialog dialog(library_.get(), editor_, window_.get());
    connect(&dialog, &ui::tools::FieldLibraryDialog::versionSaved, this, [this](std::int64_t, int version, std::int64_t) {
        report(kInfo, tr("Field saved in the library as version %1").arg(version));
    });
    dialog.exec();
}

void Station::saveFieldAs()
{
    if (!editor_->validField()) {
        report(kWarning, tr("Only a field without errors can be saved: see the field check."));
        return;
    }
    QString filter;
    const QString typed = QFileDialog::getSaveFileName(window_.get(), tr("Save field"), editor_->filePath(),
                                                       ui::models::FieldFiles::saveFilter(), &filter);
    if (typed.isEmpty())
        return;
    const auto format = ui::models::FieldFiles::saveFormatFor(typed, filter);
    if (!format) {
        report(kError, tr("%1: choose a .geojson, .kml or .json (OpenMower) file name").arg(typed));
        return;
    }
    const QString path = ui::models::FieldFiles::withSuffixFor(typed, *format);
    // The dialog asked about the name typed, not about the one with its suffix.
    if (path != typed && QFileInfo::exists(path)
        && QMessageBox::question(window_.get(), tr("Save field"), tr("%1 exists. Replace it?").arg(QFileInfo(path).fileName()),
                                 QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel)
               != QMessageBox::Yes)
        return;
    if (editor_->saveFile(path, *format)) {
        window_->addRecentFile(path);
        report(kInfo, tr("Saved %1").arg(QFileInfo(path).fileName()));
    }
}

void Station::exportPlan(bool qgc)
{
    if (!planning_->plan()) {
        report(kWarning, tr("There is no plan to export yet: plan the field first."));
        return;
    }
    const QString path = QFileDialog::getSaveFileName(window_.get(), qgc ? tr("Export QGroundControl mission") : tr("Export plan"), {},
                                                      qgc ? tr("QGroundControl plan (*.plan)") : tr("GeoJSON (*.geojson)"));
    if (path.isEmpty())
        return;
    QString error;
    const bool ok = qgc ? planning_->exportQgcPlan(path, &error) : planning_->exportGeoJson(path, &error);
    if (ok)
        report(kInfo, tr("Plan exported to %1").arg(path));
    else
        report(kError, tr("Plan not exported: %1").arg(error));
}

void Station::openRecordedRing(const QList<GeoPoint>& ring)
{
    if (ring.size() < 3)
        return;
    ui::models::FieldDraftState state;
    state.name = tr("Recorded boundary").toStdString();
    state.origin = ring.first();
    const LocalFrame frame(state.origin);
    for (const GeoPoint& g : ring)
        state.boundary.push_back(frame.toLocal2(g));
    if (editor_->loadState(state, tr("a boundary recorded by driving")))
        report(kInfo, tr("The recorded boundary (%n points) is open in the field editor: check it and save it", nullptr, int(ring.size())));
}

void Station::resetPanelLayout()
{
    for (QDockWidget* w : window_->findChildren<QDockWidget*>()) {
        w->setFloating(false);
        w->show();
    }
    arrangeDocks();
}

void Station::arrangeDocks()
{
    // The default layout (the operator's own is restored over it): the map in the middle as
    // large as it can be; left the field check and layers over the camera; right planning and
    // supervision as tabs over the commands; the messages along the bottom.
    QHash<QString, QDockWidget*> d;
    for (QDockWidget* w : window_->findChildren<QDockWidget*>())
        d.insert(w->objectName(), w);
    const auto dock = [&d](const char* name) { return d.value(QString::fromLatin1(name)); };
    QDockWidget* problems = dock("dockProblems");
    QDockWidget* camera = dock("dockCamera");
    QDockWidget* planning = dock("dockPlanning");
    QDockWidget* commands = dock("dockCommands");
    if (!problems || !camera || !planning || !commands)
        return;
    window_->addDockWidget(Qt::LeftDockWidgetArea, problems);
    window_->addDockWidget(Qt::LeftDockWidgetArea, camera, Qt::Vertical);
    window_->tabifyDockWidget(problems, dock("dockLayers"));
    window_->addDockWidget(Qt::RightDockWidgetArea, planning);
    window_->addDockWidget(Qt::RightDockWidgetArea, commands, Qt::Vertical);
    QDockWidget* last = planning;
    for (const char* name : {"dockStatus", "dockConnection", "dockRtk", "dockBoundary", "dockCapture"})
        if (QDockWidget* w = dock(name)) {
            window_->tabifyDockWidget(last, w);
            last = w;
        }
    (supervising() ? dock("dockStatus") : planning)->raise();
    problems->raise();
    window_->addDockWidget(Qt::BottomDockWidgetArea, dock("dockMessages"));
    // Widths from the screenshots (scripts/screenshot, 1600 x 1000): the status panel's values
    // and the planning results fit at 460 px; the field check and camera at 300 (1366 px). A wider
    // screen gives the camera a fifth of it, up to 420 px (at 1920 px the map had white margins beside a 300 px
    // camera whose chart and detections needed scrolling). Before the window is first shown
    // its width is not yet the screen's, which it will take.
    const QScreen* screen = window_->screen();
    const int windowWidth = window_->isVisible() || !screen ? window_->width() : screen->availableGeometry().width();
    window_->resizeDocks({problems, planning}, {std::clamp(windowWidth / 5, 300, 420), 470}, Qt::Horizontal);
    window_->resizeDocks({dock("dockMessages")}, {130}, Qt::Vertical);
    // Supervising, the commands get room for all nine buttons and their answers at 768 px;
    // at the desk (no robot yet) the planning panel takes more of it.
    window_->resizeDocks({planning, commands}, {supervising() ? 470 : 640, 300}, Qt::Vertical);
    // Supervising, the camera's frames, chart and detections matter more than the field check
    // (the chart was cut at 768 px under a field check mostly empty).
    if (supervising())
        window_->resizeDocks({problems, camera}, {150, 600}, Qt::Vertical);
    window_->keepDockTabTitlesWhole();
}

bool Station::start(QString* error)
{
    arrangeDocks();
    openDatabase();
    live_->openRecords(options_.databasePath.isEmpty() ? defaultDatabasePath() : options_.databasePath);
    if (!options_.signingKeyPath.isEmpty()) {
        QString why;
        if (!live_->setSigningKeyFile(options_.signingKeyPath, &why)) {
            if (error)
                *error = why;
            return false;
        }
    }
    const QString background = options_.background.isNull() || options_.background.isEmpty() ? window_->backgroundSpec() : options_.background;
    if (!background.isEmpty())
        setBackground(background);
    const bool restored = window_->restoreLayout();
    // Never larger than the screen: on a 1366 x 768 field laptop the window came up 808 px tall,
    // its status bar (coverage, ETA, link signing) below the screen's edge.
    window_->layout()->activate(); // its minimum from the docks as arranged, not as first added
    if (const QScreen* screen = window_->screen())
        window_->resize(window_->size().boundedTo(screen->availableGeometry().size()));
    // Supervising: the Status tab in front whatever the last session left there (the docs' live
    // picture showed the planning desk).
    if (supervising())
        if (auto* status = window_->findChild<QDockWidget*>(QStringLiteral("dockStatus")))
            status->raise();
    if (restored) {
        window_->show();
        window_->fitOnScreen();
    } else
        window_->showMaximized();
    if (options_.openReview)
        review_->openLatestTrial(); // no trial yet: the (empty) table
    if (options_.demo) {
        live_->startDemo(options_.fieldPath, options_.demoSpeedUp);
        return true;
    }
    if (!options_.fieldPath.isEmpty()) {
        // The reason on standard error too, not only in the window's messages.
        QString why;
        const QMetaObject::Connection c =
            connect(editor_, &ui::tools::FieldEditorController::errorOccurred, this, [&why](const QString& text) { why = text; });
        const bool opened = openField(options_.fieldPath);
        disconnect(c);
        if (!opened && error)
            *error = why.isEmpty() ? tr("Could not open the field %1").arg(options_.fieldPath)
                                   : tr("Could not open the field %1: %2").arg(options_.fieldPath, why);
    }
    if (!options_.linkUrl.isEmpty() && !live_->connectTo(options_.linkUrl) && error)
        *error = tr("Could not open the link %1").arg(options_.linkUrl);
    return true;
}

} // namespace parkbot::station
