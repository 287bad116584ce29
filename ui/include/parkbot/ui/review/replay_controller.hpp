#pragma once
// A recorded trial replayed on the map: for the replay clock's time t it puts the robot at
// TrialStore::poseAt(trial, t) ("latest value at or before t", one index probe in the
// database, never a position in a file), the driven trail up to t, the detections (and their
// pickups) up to t, and the trial's field as it was recorded (trials.field_geojson). It reuses
// the live map's layers (RobotLayer, TrailLayer, DetectionLayer) and the editor's FieldLayer,
// so a replay looks exactly like the live run did.
//
// What open() loads once: the trial's row, its span, the whole pose track (positions only, for
// the trail), its detections and the timeline's events. Everything per time step is a seek.
//
// The trail: the track thinned to points at least TrailLayer::kMinTolerance_m (2 cm) apart,
// the finest the layer ever draws, so nothing visible is lost (a 2-hour trial at 0.2 m/s goes
// from 360 000 to ~72 000 points). A jump back starts the trail afresh; a seek appends at most
// kTrailSlice points at once and the rest in later event-loop turns, so no seek blocks the GUI
// for long whatever the trial's length (the robot is at its pose at once; trailComplete()
// says when the trail has caught up).
// Store errors become errorOccurred(text) and a false return, never an exception or a crash.

#include "parkbot/records/trial_store.hpp"
#include "parkbot/ui/review/replay_clock.hpp"
#include "parkbot/ui/review/timeline_events.hpp"

#include <QObject>
#include <QPointer>
#include <QRectF>

#include <optional>
#include <vector>

namespace parkbot::ui {
namespace map {
class MapView;
}
namespace models {
class FieldDraft;
}
namespace tools {
class FieldLayer;
}
namespace livemap {
class DetectionLayer;
class RobotLayer;
class TrailLayer;
} // namespace livemap
} // namespace parkbot::ui

namespace parkbot::ui::review {

class ReplayController : public QObject {
    Q_OBJECT
public:
    /// Adds the replay's layers (field, trail, detections, robot) to view.
    /// Trail points appended per event-loop turn.
    static constexpr std::size_t kTrailSlice = 10000;

    explicit ReplayController(map::MapView* view, QObject* parent = nullptr);
    ~ReplayController() override;

    /// Loads trial id of store for replay (the store must outlive this controller or the next
    /// open()/close()). The clock gets the trial's span and is at its start, paused. Returns
    /// false with *error (also emitted) when the trial does not exist, has no rows, or the
    /// store fails; the previous replay is closed then.
    bool open(const records::TrialStore& store, records::TrialId id, QString* error = nullptr);
    /// Clears the map's replay layers and the clock.
    void close();

    bool isOpen() const { return store_ != nullptr; }
    records::TrialId trialId() const { return id_; }
    const records::TrialStore* store() const { return store_; }
    const records::TrialRow& trial() const { return trial_; }
    ReplayClock* clock() { return &clock_; }
    const std::vector<TimelineEvent>& events() const { return events_; }
    const std::vector<records::TrialStore::TrackPoint>& track() const { return track_; }
    /// The thinned track the trail is drawn from.
    const std::vector<records::TrialStore::TrackPoint>& trailTrack() const { return trailTrack_; }
    /// True when the trail holds every thinned point up to the time shown.
    bool trailComplete() const { return trailShown_ == trailTarget_; }
    /// The pose shown now (nullopt before the first pose of the trial).
    const std::optional<records::PoseRow>& currentPose() const { return pose_; }
    /// Scene rect of the field and the whole track (what fitToTrial() shows).
    QRectF trialSceneRect() const { return sceneRect_; }
    /// A note when the recorded field could not be drawn (the replay still runs).
    QString fieldProblem() const { return fieldProblem_; }

    livemap::RobotLayer* robotLayer() const { return robot_; }
    livemap::TrailLayer* trailLayer() const { return trail_; }
    livemap::DetectionLayer* detectionLayer() const { return detections_; }
    tools::FieldLayer* fieldLayer() const { return field_; }

public slots:
    /// Shows the trial at t_us (µs since the UNIX epoch, UTC). Connected to clock()->timeChanged.
    void showTime(qint64 t_us);
    /// Fits the map to the field and the track.
    void fitToTrial();

signals:
    void opened(qint64 trialId);
    void closed();
    /// After showTime: the map shows the trial at t_us.
    void timeShown(qint64 t_us);
    void errorOccurred(const QString& text);

private:
    void updateTrail(qint64 t_us);
    void extendTrail();
    void updateHold(qint64 t_us);
    void updateDetections(qint64 t_us);
    void fail(const QString& text, QString* error);

    QPointer<map::MapView> view_;
    ReplayClock clock_;
    models::FieldDraft* draft_ = nullptr;
    tools::FieldLayer* field_ = nullptr;
    livemap::TrailLayer* trail_ = nullptr;
    livemap::DetectionLayer* detections_ = nullptr;
    livemap::RobotLayer* robot_ = nullptr;

    const records::TrialStore* store_ = nullptr;
    records::TrialId id_ = 0;
    records::TrialRow trial_;
    std::vector<records::TrialStore::TrackPoint> track_;
    std::vector<records::TrialStore::TrackPoint> trailTrack_; ///< thinned, time order
    std::vector<records::TrialStore::Detection> detectionRows_; ///< time order
    std::vector<TimelineEvent> events_;
    struct HoldChange {
        qint64 t_us;
        bool held;
        QString reason;
    };
    std::vector<HoldChange> holds_; ///< time order: the robot held from a hold event to the next mode change
    std::optional<records::PoseRow> pose_;
    std::size_t trailShown_ = 0;      ///< trailTrack_ points in the trail
    std::size_t trailTarget_ = 0;     ///< trailTrack_ points at or before the time shown
    bool trailScheduled_ = false;
    std::size_t detectionsShown_ = 0; ///< detections on the map (the first n in time order)
    std::size_t pickupsShown_ = 0;    ///< of those, pickups shown
    QRectF sceneRect_;
    QString fieldProblem_;
    bool reportedSeekError_ = false;
};

} // namespace parkbot::ui::review
