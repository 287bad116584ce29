#pragma once
// The live half of the station's wiring (DESIGN.md §4 "Run" and "Record"): the connection, the
// active robot's monitor, readiness line and commands (comms LiveStation), the live map layers
// and panels (ui/live, ui/livemap), RTK corrections, recording a boundary by driving, link
// signing, the demo, and the trial's recording into the records database (TrialRecorder +
// LinkRecorder on the link, so every frame is on disk before the GUI shows it).

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/field/field.hpp"

#include "parkbot/perception/decision_rule.hpp"

#include <QObject>
#include <QSet>
#include <QHash>
#include <QList>
#include <QPointer>
#include <QString>

#include <memory>
#include <optional>

namespace parkbot::comms::link {
class MavlinkLink;
}
namespace parkbot::comms::station {
class LiveStation;
class DemoController;
class BoundaryRecorder;
class RobotMonitor;
struct RobotSnapshot;
} // namespace parkbot::comms::station
namespace parkbot::gnss {
class RtkCorrectionsSession;
}
namespace parkbot::records {
class TrialRecorder;
}
namespace parkbot::ui {
class MainWindow;
namespace livemap {
class CameraPanel;
class CoverageLayer;
class DetectionLayer;
class MessagesPanel;
class RobotLayer;
class TrailLayer;
} // namespace livemap
namespace live {
class CommandPanel;
class ManualDriveController;
class ReadinessBar;
class StatusPanel;
} // namespace live
namespace rtk {
class RtkPanel;
}
namespace security {
class SigningStatusIndicator;
}
} // namespace parkbot::ui

class QLabel;

namespace parkbot::station {

class StationLive : public QObject {
    Q_OBJECT
public:
    StationLive(ui::MainWindow& window, ui::livemap::MessagesPanel& messages, QObject* parent = nullptr);
    ~StationLive() override;

    comms::station::LiveStation& live() { return *live_; }
    records::TrialRecorder* recorder() const { return recorder_.get(); }
    ui::live::ReadinessBar* readinessBar() const { return readiness_; }
    ui::live::CommandPanel* commandPanel() const { return commands_; }
    ui::live::StatusPanel* statusPanel() const { return status_; }
    ui::livemap::CameraPanel* cameraPanel() const { return camera_; }
    ui::livemap::RobotLayer* robotLayer() const { return robot_; }
    ui::livemap::CoverageLayer* coverageLayer() const { return coverage_; }
    comms::station::DemoController* demo() const { return demo_; }

    /// Opens the records database for trials (a failure is a visible message; the station goes on).
    void openRecords(const QString& path);
    /// Signs the link with the key in this file (from --signing-key); false with *error.
    bool setSigningKeyFile(const QString& path, QString* error);
    /// The field the robot will run (the editor's valid field) and the planner parameters Upload
    /// sends with it (the planning desk's); kept for after a run given during one. The robot's
    /// copy is planned off the GUI thread: robotPlanChanged says when the run holds it.
    void setField(const std::optional<Field>& field, const planning::PlannerParams& params);
    /// The report of the plan the robot will be asked to agree to, if any.
    std::optional<planning::PlanReport> robotPlanReport() const;
    bool connectTo(const QString& url);
    /// parkbot-station --demo: the simulated robot as a child process runs fieldPath by itself.
    void startDemo(const QString& fieldPath, double speedUp);

signals:
    /// The demo (or a boundary recording) wants a field opened in the editor.
    void openFieldRequested(const QString& path);
    /// A ring recorded by driving, WGS84, to open in the editor as a new field.
    void recordedBoundary(const QList<parkbot::GeoPoint>& ring);
    /// The run took the field last given (setField), or a field given during the last run now
    /// that it ended: the robot's plan, or none when the robot cannot run it (or not yet).
    void robotPlanChanged(const std::optional<parkbot::planning::PlanReport>& report);

private:
    void buildPanels();
    void buildMenus();
    void onLinkCreated(comms::link::MavlinkLink* link);
    void onMonitor(comms::station::RobotMonitor* monitor);
    void onSnapshot(const comms::station::RobotSnapshot& s);
    void report(int severity, const QString& text);
    void chooseSigning();

    ui::MainWindow& window_;
    ui::livemap::MessagesPanel& messages_;
    std::unique_ptr<comms::station::LiveStation> live_;
    std::unique_ptr<records::TrialRecorder> recorder_;
    std::unique_ptr<gnss::RtkCorrectionsSession> rtk_;
    std::unique_ptr<comms::station::BoundaryRecorder> boundary_;
    comms::station::DemoController* demo_ = nullptr;
    ui::live::ReadinessBar* readiness_ = nullptr;
    ui::live::CommandPanel* commands_ = nullptr;
    ui::live::StatusPanel* status_ = nullptr;
    ui::live::ManualDriveController* drive_ = nullptr;
    ui::livemap::CameraPanel* camera_ = nullptr;
    ui::livemap::RobotLayer* robot_ = nullptr;
    ui::livemap::TrailLayer* trail_ = nullptr;
    ui::livemap::CoverageLayer* coverage_ = nullptr;
    ui::livemap::DetectionLayer* detections_ = nullptr;
    ui::security::SigningStatusIndicator* signingIndicator_ = nullptr;
    ui::rtk::RtkPanel* rtkPanel_ = nullptr;
    QLabel* coverageLabel_ = nullptr; ///< status bar: covered %, area left, ETA (or "mission done")
    void showCoverage();
    /// The coverage layer on the run's planned grid (cleared: a new run's coverage).
    void showPlannedGrid();
    bool coverageGridOwed_ = false; ///< a finished run's coverage stays on the map until the next upload
    QString signingSetting_; ///< comms::link::signingSettingValue of the key in use ("" none)
    std::optional<Field> field_;
    QString fieldGeoJson_;
    struct PendingField {
        Field field;
        planning::PlannerParams params;
    };
    std::optional<PendingField> pending_; ///< given during a run, for the run after it
    struct RequestedField {
        Field field;
        planning::PlannerParams params;
        QString key;      ///< RunController::planKey
        bool wasUploaded; ///< the run had an upload when this (or an edit before it) came
    };
    std::optional<RequestedField> requested_; ///< given to the run, its robot copy being planned
    void robotCopyReady();
    void robotCopyRefused(const QString& error);
    QString planKey_;   ///< field and parameters the run last took (RunController::planKey)
    planning::PlannerParams params_ = autonomy::defaultMissionPlanner();
    QSet<QString> sentLogged_; ///< commands pending whose sending is in the messages already
    QString refusedKey_; ///< a field and parameters the robot cannot run, said once
    QString lastRtkProblem_; ///< the caster's failure last reported (retries repeat it) ///< the field the robot's planner last refused (reported once)
    int missionState_ = -1;
    double lastPoseTime_s_ = -1;
    QHash<int, double> detectionTime_s_;
    QString robotModel_; ///< the model the active robot reported (STATUSTEXT), "" none
    std::optional<perception::DecisionParameters> robotRule_; ///< the rule it reported ("rule ..." STATUSTEXT)
};

} // namespace parkbot::station
