#pragma once
// parkbot-station's wiring: the objects the station is made of and the connections between
// them. The app layer only wires: every behaviour lives in ui (widgets, tools), comms (links,
// sessions) and records (the database). main.cpp parses the command line into
// StationOptions and runs a Station; the station's integration tests build one the same way.

#include "parkbot/field/field.hpp"
#include "parkbot/geo/point.hpp"

#include <QList>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

namespace parkbot::records {
class Database;
class FieldLibrary;
} // namespace parkbot::records

namespace parkbot::ui {
class MainWindow;
namespace tools {
class FieldEditorController;
class ProblemsPanel;
} // namespace tools
namespace planning {
class PlanningPanel;
}
namespace livemap {
class MessagesPanel;
}
} // namespace parkbot::ui

namespace parkbot::station {

class StationLive;
class StationReview;

struct StationOptions {
    QString fieldPath;     ///< a field file to open (and plan) at start; empty: none
    QString databasePath;  ///< the records database; empty: defaultDatabasePath()
    QString linkUrl;       ///< connect at start (docs/link.md); empty: not connected
    QString background;    ///< map background spec (map/background_factory.hpp); empty: the saved one
    QString signingKeyPath; ///< MAVLink signing key file for the link
    bool demo = false;     ///< start parkbot-onboard --sim and run the field by itself
    double demoSpeedUp = 0; ///< the demo's speed-up; 0: one that ends the paper field in ~2 min
    bool openReview = false; ///< open the review of recorded trials at start (File > Review trials...)
};

/// GenericDataLocation/parkbot/records.db, the same default as `parkbot trial`.
QString defaultDatabasePath();

class Station : public QObject {
    Q_OBJECT
public:
    explicit Station(StationOptions options, QObject* parent = nullptr);
    ~Station() override;

    /// Opens the database, the background, the field, the link or the demo as the options
    /// say. Problems become visible messages (the station still starts); returns false only
    /// when nothing useful can run (reported in *error).
    bool start(QString* error = nullptr);

    ui::MainWindow* window() const { return window_.get(); }
    ui::tools::FieldEditorController* editor() const { return editor_; }
    ui::planning::PlanningPanel* planning() const { return planning_; }
    ui::livemap::MessagesPanel* messages() const { return messages_; }
    records::Database* database() const { return database_.get(); }
    StationLive* live() const { return live_; }

    /// Opens a field file into the editor and plans it when it is valid.
    bool openField(const QString& path);
    /// Replaces the map background (see map/background_factory.hpp); false with a message.
    bool setBackground(const QString& spec);

    /// How closing the window asks whether to abort a run under way (default: a question box;
    /// tests answer it themselves). Unsaved field edits are asked through the editor's own
    /// discard confirmation.
    using CloseConfirmation = std::function<bool(const QString& question)>;
    void setCloseConfirmation(CloseConfirmation confirm) { closeConfirm_ = std::move(confirm); }
    /// What the window's close guard answers: a run under way or unsaved field edits are asked
    /// about first.
    bool mayClose();

signals:
    /// Something the operator should know about (also in the messages panel).
    void stationEvent(int severity, const QString& text);

private:
    StationReview* review_ = nullptr; // File > Review trials... (child of this)
    void buildPart1();
    void buildMenus();
    void arrangeDocks();
    /// View > Panels > Reset panel layout: every panel shown, docked and arranged as at the first start.
    void resetPanelLayout();
    void openDatabase();
    void report(int severity, const QString& text);
    void showFieldLibrary();
    void saveFieldAs();
    void exportPlan(bool qgc);
    void fieldValidityChanged();
    /// The editor's valid field as it is planned (a drawn one as its saved GeoJSON reads back).
    std::optional<Field> plannableField() const;
    /// Started to supervise a robot: the demo, or a robot's link at start.
    bool supervising() const { return options_.demo || !options_.linkUrl.isEmpty(); }
    /// The field and the desk's parameters to the live run; the desk shows the robot's plan.
    void sendFieldToRobot(const std::optional<Field>& field);
    void openRecordedRing(const QList<parkbot::GeoPoint>& ring);

    StationOptions options_;
    std::unique_ptr<ui::MainWindow> window_;
    std::unique_ptr<records::Database> database_;
    std::unique_ptr<records::FieldLibrary> library_;
    ui::tools::FieldEditorController* editor_ = nullptr;
    ui::tools::ProblemsPanel* problems_ = nullptr;
    ui::planning::PlanningPanel* planning_ = nullptr;
    ui::livemap::MessagesPanel* messages_ = nullptr;
    StationLive* live_ = nullptr;
    CloseConfirmation closeConfirm_;
    bool planOnValid_ = false;
    bool discardPlanOnOpen_ = false; ///< set while a file opens: the old plan goes at its first validity change
};

} // namespace parkbot::station
