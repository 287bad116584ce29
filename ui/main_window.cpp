#include "parkbot/ui/main_window.hpp"

#include "parkbot/ui/about_dialog.hpp"
#include "parkbot/ui/map/grid_background_layer.hpp"
#include "parkbot/ui/map/layer_list_widget.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/models/field_files.hpp"
#include "parkbot/ui/status_message.hpp"
#include "parkbot/ui/wheel_guard.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QTabBar>
#include <QStatusBar>
#include <QToolBar>

namespace parkbot::ui {

namespace {
constexpr int kMaxRecent = 10;
const char* kSettingsGeometry = "window/geometry";
const char* kSettingsState = "window/state";
const char* kSettingsRecent = "files/recent";
const char* kSettingsBackground = "map/background";
const char* kSettingsHiddenLayers = "map/hiddenLayers";
const char* kSettingsCoordinates = "units/coordinates";
const char* kSettingsLengths = "units/lengths";
constexpr int kStateVersion = 2;
} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
{
    setWindowTitle(tr("Parkbot Station"));
    setObjectName(QStringLiteral("parkbotMainWindow"));
    setAcceptDrops(true);
    WheelGuard::install();
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);
    resize(1366, 768);

    QSettings settings;
    recent_ = settings.value(QLatin1String(kSettingsRecent)).toStringList();
    backgroundSpec_ = settings.value(QLatin1String(kSettingsBackground)).toString();
    units_.coordinates = Units::coordinateFormatFrom(settings.value(QLatin1String(kSettingsCoordinates)).toString());
    units_.lengths = Units::lengthUnitsFrom(settings.value(QLatin1String(kSettingsLengths)).toString());

    map_ = new map::MapView(this);
    map_->addLayer(new map::GridBackgroundLayer);
    setCentralWidget(map_);

    layerList_ = new map::LayerListWidget(map_, this);
    buildMenus();
    addPanel(layerList_, tr("Layers"), Qt::LeftDockWidgetArea, QStringLiteral("dockLayers"));

    statusMessage_ = new StatusMessage(statusBar());
    cursorLabel_ = new QLabel(this);
    cursorLabel_->setObjectName(QStringLiteral("cursorLabel"));
    cursorLabel_->setMinimumWidth(cursorLabel_->fontMetrics().horizontalAdvance(QStringLiteral("00.0000000° N, 000.0000000° E   E -0000.00 m  N -0000.00 m")));
    scaleLabel_ = new QLabel(this);
    scaleLabel_->setObjectName(QStringLiteral("scaleLabel"));
    statusBar()->addPermanentWidget(scaleLabel_);
    statusBar()->addPermanentWidget(cursorLabel_);
    connect(map_, &map::MapView::cursorMoved, this, &MainWindow::updateCursorLabel);
    // Shown while the cursor is over the map: its reserved width (some 330 px, so the figures do
    // not jump as the cursor moves) left a station message 190 px, cut mid-word, the rest of the time.
    cursorLabel_->setVisible(false);
    connect(map_, &map::MapView::cursorLeft, cursorLabel_, [this] {
        cursorLabel_->clear();
        cursorLabel_->setVisible(false);
    });
    connect(map_, &map::MapView::viewChanged, this, [this] {
        scaleLabel_->setText(tr("Scale %1 px/m").arg(decimal(map_->pixelsPerMetre(), map_->pixelsPerMetre() < 10 ? 2 : 0)));
    });
    showStatus(tr("No robot connected"), 0);
}

MainWindow::~MainWindow() = default;

QDockWidget* MainWindow::addPanel(QWidget* panel, const QString& title, Qt::DockWidgetArea area, const QString& objectName)
{
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(objectName);
    // Inside a scroll area, so a tall panel never forces the window past the screen: on a
    // 1366x768 laptop the panel scrolls instead of pushing the map (or the e-stop) away.
    auto* scroll = new QScrollArea(dock);
    scroll->setObjectName(objectName + QStringLiteral("Scroll"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    scroll->setWidget(panel);
    dock->setWidget(scroll);
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
    addDockWidget(area, dock);
    panelsMenu_->addAction(dock->toggleViewAction());
    return dock;
}

void MainWindow::buildMenus()
{
    fileMenu_ = menuBar()->addMenu(tr("&File"));
    QAction* open = fileMenu_->addAction(QIcon::fromTheme(QStringLiteral("document-open")), tr("&Open field..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open field"), recent_.value(0), models::FieldFiles::openFilter());
        if (!path.isEmpty())
            emit openFileRequested(path);
    });
    open->setObjectName(QStringLiteral("actionOpen"));
    open->setShortcut(QKeySequence::Open);
    open->setToolTip(tr("Open or import a field file (GeoJSON, KML, GML, OpenMower map.json)"));
    recentMenu_ = fileMenu_->addMenu(tr("Open &recent"));
    rebuildRecentMenu();
    fileMenu_->addSeparator();
    QAction* quit = fileMenu_->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setObjectName(QStringLiteral("actionQuit"));

    editMenu_ = menuBar()->addMenu(tr("&Edit"));

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    QAction* zoomIn = viewMenu_->addAction(tr("Zoom &in"), map_, &map::MapView::zoomIn);
    zoomIn->setShortcuts({QKeySequence::ZoomIn, QKeySequence(Qt::CTRL | Qt::Key_Equal)});
    zoomIn->setObjectName(QStringLiteral("actionZoomIn"));
    QAction* zoomOut = viewMenu_->addAction(tr("Zoom &out"), map_, &map::MapView::zoomOut);
    zoomOut->setShortcut(QKeySequence::ZoomOut);
    zoomOut->setObjectName(QStringLiteral("actionZoomOut"));
    viewMenu_->addSeparator();
    QAction* background = viewMenu_->addAction(tr("Map &background..."), this, &MainWindow::chooseBackground);
    background->setObjectName(QStringLiteral("actionBackground"));
    background->setToolTip(tr("An MBTiles file, a georeferenced image with its world file, or an XYZ tile URL"));
    QMenu* unitsMenu = viewMenu_->addMenu(tr("&Units"));
    auto* coordGroup = new QActionGroup(this);
    QAction* decimal = unitsMenu->addAction(tr("Decimal degrees"));
    QAction* dmsAction = unitsMenu->addAction(tr("Degrees, minutes, seconds"));
    unitsMenu->addSeparator();
    auto* lengthGroup = new QActionGroup(this);
    QAction* metric = unitsMenu->addAction(tr("Metric (m, ha)"));
    QAction* imperial = unitsMenu->addAction(tr("Imperial (ft, acres)"));
    for (QAction* a : {decimal, dmsAction, metric, imperial})
        a->setCheckable(true);
    coordGroup->addAction(decimal);
    coordGroup->addAction(dmsAction);
    lengthGroup->addAction(metric);
    lengthGroup->addAction(imperial);
    decimal->setObjectName(QStringLiteral("actionUnitsDecimal"));
    dmsAction->setObjectName(QStringLiteral("actionUnitsDms"));
    metric->setObjectName(QStringLiteral("actionUnitsMetric"));
    imperial->setObjectName(QStringLiteral("actionUnitsImperial"));
    (units_.coordinates == CoordinateFormat::DecimalDegrees ? decimal : dmsAction)->setChecked(true);
    (units_.lengths == LengthUnits::Metric ? metric : imperial)->setChecked(true);
    auto applyUnits = [=, this] {
        Units u;
        u.coordinates = dmsAction->isChecked() ? CoordinateFormat::DegreesMinutesSeconds : CoordinateFormat::DecimalDegrees;
        u.lengths = imperial->isChecked() ? LengthUnits::Imperial : LengthUnits::Metric;
        setUnits(u);
    };
    for (QAction* a : {decimal, dmsAction, metric, imperial})
        connect(a, &QAction::triggered, this, applyUnits);
    viewMenu_->addSeparator();
    panelsMenu_ = viewMenu_->addMenu(tr("&Panels"));

    toolBar_ = addToolBar(tr("Main"));
    toolBar_->setObjectName(QStringLiteral("toolBarMain"));
    toolBar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    toolBar_->addAction(open);
    toolBar_->addAction(zoomIn);
    toolBar_->addAction(zoomOut);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(tr("&About Parkbot"), this, &MainWindow::showAbout);
    about->setObjectName(QStringLiteral("actionAbout"));
}

void MainWindow::rebuildRecentMenu()
{
    recentMenu_->clear();
    for (const QString& path : recent_) {
        QAction* a = recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] { emit openFileRequested(path); });
        a->setToolTip(path);
        a->setStatusTip(path);
    }
    recentMenu_->setEnabled(!recent_.isEmpty());
}

void MainWindow::addRecentFile(const QString& path)
{
    const QString abs = QFileInfo(path).absoluteFilePath();
    recent_.removeAll(abs);
    recent_.prepend(abs);
    while (recent_.size() > kMaxRecent)
        recent_.removeLast();
    QSettings().setValue(QLatin1String(kSettingsRecent), recent_);
    rebuildRecentMenu();
}

void MainWindow::chooseBackground()
{
    bool ok = false;
    const QString spec = QInputDialog::getText(
        this, tr("Map background"),
        tr("An MBTiles file, a georeferenced image (PNG/JPEG/TIFF with its world file beside it)\n"
           "or an XYZ tile URL such as https://tile.example.org/{z}/{x}/{y}.png.\nEmpty: the plain grid."),
        QLineEdit::Normal, backgroundSpec_, &ok);
    if (ok)
        emit backgroundRequested(spec.trimmed());
}

void MainWindow::setBackgroundSpec(const QString& spec)
{
    backgroundSpec_ = spec;
    QSettings().setValue(QLatin1String(kSettingsBackground), spec);
}

void MainWindow::setUnits(const Units& units)
{
    units_ = units;
    QSettings settings;
    settings.setValue(QLatin1String(kSettingsCoordinates), Units::settingValue(units.coordinates));
    settings.setValue(QLatin1String(kSettingsLengths), Units::settingValue(units.lengths));
    emit unitsChanged(units_);
}

void MainWindow::fitToRect(const QRectF& sceneRect)
{
    map_->fitSceneRect(sceneRect);
}

void MainWindow::updateCursorLabel(const GeoPoint& geo, QPointF scenePos)
{
    const Point2 enu = map::MapFrame::sceneToLocal(scenePos);
    cursorLabel_->setText(tr("%1   E %2  N %3").arg(units_.latLon(geo), units_.length(enu.x), units_.length(enu.y)));
    cursorLabel_->setVisible(true);
}

void MainWindow::showStatus(const QString& text, int timeout_ms)
{
    statusMessage_->show(text, timeout_ms);
}

QString MainWindow::statusText() const { return statusMessage_->text(); }

void MainWindow::showAbout()
{
    AboutDialog dialog(this);
    dialog.exec();
}

bool MainWindow::restoreLayout()
{
    QSettings settings;
    const bool hadGeometry = restoreGeometry(settings.value(QLatin1String(kSettingsGeometry)).toByteArray());
    if (!hadGeometry && screen()) // first start: the whole screen, the map as large as it can be
        setGeometry(screen()->availableGeometry());
    restoreState(settings.value(QLatin1String(kSettingsState)).toByteArray(), kStateVersion);
    layerList_->setHiddenLayerIds(settings.value(QLatin1String(kSettingsHiddenLayers)).toStringList());
    keepDockTabTitlesWhole();
    return hadGeometry;
}

void MainWindow::keepDockTabTitlesWhole()
{
    for (QTabBar* bar : findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly)) {
        bar->setElideMode(Qt::ElideNone);
        bar->setUsesScrollButtons(true);
    }
}

void MainWindow::fitOnScreen()
{
    const QScreen* shown = screen();
    // Full screen covers the panels by design. A maximized window is left alone where it fits
    // (a window manager's maximized frame is the available area); one that does not, is not
    // maximized in fact (X11 without a window manager: the window came back 20 px low).
    if (!shown || isFullScreen())
        return;
    const QRect available = shown->availableGeometry();
    const QRect frame = frameGeometry();
    const QRect client = geometry();
    const QMargins margins(client.left() - frame.left(), client.top() - frame.top(), frame.right() - client.right(),
                           frame.bottom() - client.bottom());
    QRect f(frame.topLeft(), frame.size().boundedTo(available.size()));
    if (f.bottom() > available.bottom())
        f.moveBottom(available.bottom());
    if (f.right() > available.right())
        f.moveRight(available.right());
    if (f.top() < available.top())
        f.moveTop(available.top());
    if (f.left() < available.left())
        f.moveLeft(available.left());
    if (f == frame)
        return;
    setGeometry(f.marginsRemoved(margins));
}

void MainWindow::saveLayout()
{
    QSettings settings;
    settings.setValue(QLatin1String(kSettingsGeometry), saveGeometry());
    settings.setValue(QLatin1String(kSettingsState), saveState(kStateVersion));
    settings.setValue(QLatin1String(kSettingsHiddenLayers), layerList_->hiddenLayerIds());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!closingWithoutQuestions_ && closeGuard_ && !closeGuard_()) {
        event->ignore();
        return;
    }
    saveLayout();
    QMainWindow::closeEvent(event);
}

void MainWindow::closeWithoutQuestions()
{
    closingWithoutQuestions_ = true;
    close();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (!models::FieldFiles::fieldFileFromMime(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    QString error;
    const QString path = models::FieldFiles::fieldFileFromMime(event->mimeData(), &error);
    if (path.isEmpty()) {
        showStatus(error, 10000);
        return;
    }
    event->acceptProposedAction();
    emit openFileRequested(path);
}

} // namespace parkbot::ui
