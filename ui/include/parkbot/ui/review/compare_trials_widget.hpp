#pragma once
// Two recorded trials side by side: their facts and Table IV figures in one table with the
// difference B - A (counts, percentage points, seconds; "same" / "differs" for words), and
// both tracks drawn together on one small map: A a thick blue line with a white edge, B a
// thin orange line with direction arrows (told apart by line style and the legend's words,
// not by colour alone). The replay's time puts a labelled marker on each track at the same
// time since each trial's start; clicking near track A asks the replay to go to that point's
// time. Reads the store only inside showTrials(); keeps no pointer to it.

#include "parkbot/records/trial_store.hpp"

#include <QRectF>
#include <QWidget>

#include <vector>

class QLabel;
class QTableWidget;

namespace parkbot::ui::map {
class MapView;
class PolylineLayer;
} // namespace parkbot::ui::map

namespace parkbot::ui::review {

class ReviewCompareMarkers;

class CompareTrialsWidget : public QWidget {
    Q_OBJECT
public:
    enum Column { ColWhat, ColA, ColB, ColDifference, ColumnCount };

    explicit CompareTrialsWidget(QWidget* parent = nullptr);
    ~CompareTrialsWidget() override;

    /// Compares trial a (left, the replay's) with trial b. A store error is shown and emitted
    /// as loadFailed (nothing thrown).
    void showTrials(const parkbot::records::TrialStore& store, qint64 trialA, qint64 trialB);
    /// Makes trialId trial A, keeping B (the review window's "open" follows the replay).
    void showTrial(const parkbot::records::TrialStore& store, qint64 trialId);
    void clear();

    qint64 trialA() const { return ids_[0]; }
    qint64 trialB() const { return ids_[1]; }
    QTableWidget* table() const { return table_; }
    /// The table's row with this key (trial, field, robot, outcome, started, duration,
    /// recorded, items, navigation, detection, pickup, total, outside, false, distractors,
    /// detections, poses, length, speed); -1 when unknown.
    int rowOf(const QString& key) const;
    parkbot::ui::map::MapView* mapView() const { return map_; }
    parkbot::ui::map::PolylineLayer* trackLayer(int which) const { return tracks_[which]; }
    QString legendText() const;
    /// Scene position of the marker of trial which (0 A, 1 B); null QPointF when hidden.
    QPointF markerScenePos(int which) const;

public slots:
    /// t_us in trial A's time base (UNIX microseconds); B's marker at the same time since its start.
    void setCursorTime(qint64 t_us);

signals:
    /// A click near track A: its nearest point's time (UNIX microseconds).
    void seekRequested(qint64 t_us);
    void loadFailed(const QString& message);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Loaded;
    void fillTable(const Loaded& a, const Loaded& b);

    QLabel* title_;
    QTableWidget* table_;
    parkbot::ui::map::MapView* map_;
    parkbot::ui::map::PolylineLayer* tracks_[2];
    ReviewCompareMarkers* markers_;
    QLabel* legend_;
    qint64 ids_[2] = {0, 0};
    qint64 starts_us_[2] = {0, 0};
    std::vector<parkbot::records::TrialStore::TrackPoint> points_[2];
    QStringList rowKeys_;
    QPoint pressPos_;
    QRectF fitBounds_; ///< scene rect of both tracks, fitted whenever the map's size changes
};

} // namespace parkbot::ui::review
