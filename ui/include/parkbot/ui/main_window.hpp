#pragma once
// The station's main window: it arranges the map (centre), the docks (layers, field problems,
// planning, live status, camera, messages...), menus, toolbar and status bar, and persists
// their layout, the recent files, the map background and the units (QSettings). It creates
// no sockets and opens no database: the app hands it the services it wires (StationServices).

#include "parkbot/ui/units.hpp"

#include <QMainWindow>
#include <QStringList>

#include <functional>

class QDockWidget;
class QLabel;
class QMenu;
class QToolBar;

namespace parkbot::ui {

class StatusMessage;

namespace map {
class MapView;
class LayerListWidget;
class MapLayer;
} // namespace map

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    map::MapView* mapView() const { return map_; }
    const Units& units() const { return units_; }

    /// Asked when the operator closes the window (File > Quit, the close button): false keeps it
    /// open. Quit used to drop unsaved field edits and abort a running mission without a word.
    using CloseGuard = std::function<bool()>;
    void setCloseGuard(CloseGuard guard) { closeGuard_ = std::move(guard); }
    /// Closes without asking the guard (SIGTERM, SIGINT).
    void closeWithoutQuestions();

    /// Adds a dock (objectName must be set: it keys the saved layout). Returns it.
    QDockWidget* addPanel(QWidget* panel, const QString& title, Qt::DockWidgetArea area, const QString& objectName);
    QMenu* fileMenu() const { return fileMenu_; }
    QMenu* editMenu() const { return editMenu_; }
    QMenu* viewMenu() const { return viewMenu_; }
    QMenu* panelsMenu() const { return panelsMenu_; }
    QToolBar* mainToolBar() const { return toolBar_; }

    /// Remembers a file in the recent list (most recent first, at most 10).
    void addRecentFile(const QString& path);
    QStringList recentFiles() const { return recent_; }
    /// The map background as the operator set it ("" = the grid): an .mbtiles path, an
    /// image with a world file, or an XYZ URL template.
    QString backgroundSpec() const { return backgroundSpec_; }

    /// Shows text in the status bar's message area for timeout_ms (0: until replaced), fitted
    /// to the room its permanent figures leave (StatusMessage).
    void showStatus(const QString& text, int timeout_ms = 5000);
    /// The status message as given, before fitting.
    QString statusText() const;

    /// Restores geometry, dock layout, hidden layers (call once after every panel is added).
    /// Without saved geometry (first start) the window takes the whole screen; returns
    /// whether there was a saved one.
    bool restoreLayout();
    /// Moves (and if need be shrinks) the window, frame included, onto its screen's available
    /// area: a restored geometry came back 20 px lower than saved under X11 without a window
    /// manager (a black band above, the status bar below the edge), or was saved on a larger screen.
    void fitOnScreen();
    /// Tabbed docks show their whole titles and scroll when they do not fit (Qt elides them to
    /// "S..." otherwise, which no one can read at a glance). Called after every arrangement.
    void keepDockTabTitlesWhole();

signals:
    /// The operator asked to open a field file (File > Open, recent files, drag and drop).
    void openFileRequested(const QString& path);
    void backgroundRequested(const QString& spec);
    void unitsChanged(const parkbot::ui::Units& units);

public slots:
    void showAbout();
    void setBackgroundSpec(const QString& spec);
    void fitToRect(const QRectF& sceneRect);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    CloseGuard closeGuard_;
    bool closingWithoutQuestions_ = false;
    void buildMenus();
    void rebuildRecentMenu();
    void chooseBackground();
    void setUnits(const Units& units);
    void saveLayout();
    void updateCursorLabel(const GeoPoint& geo, QPointF scenePos);

    map::MapView* map_ = nullptr;
    map::LayerListWidget* layerList_ = nullptr;
    QMenu* fileMenu_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* editMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* panelsMenu_ = nullptr;
    QToolBar* toolBar_ = nullptr;
    QLabel* cursorLabel_ = nullptr;
    StatusMessage* statusMessage_ = nullptr;
    QLabel* scaleLabel_ = nullptr;
    QStringList recent_;
    QString backgroundSpec_;
    Units units_;
};

} // namespace parkbot::ui
