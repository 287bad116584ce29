#pragma once
// The replay's timeline: the trial's span left to right, a time axis (time since the start,
// m:ss or h:mm:ss), the cursor at the clock's time, and one lane per event kind (commands,
// state changes, detections, pickups, link drops, geofence holds, messages), each lane named
// in the gutter and each event drawn as the kind's own shape with its letter, so nothing is
// told by colour alone. Events closer than a marker's width in one lane are drawn once (the
// tooltip lists them all).
//
// Mouse: press or drag anywhere seeks to that time; a press on an event marker (within
// kSnap_px) jumps to the event's time exactly. Keyboard (when focused): Space play/pause,
// Left/Right 1 s, Shift+Left/Right 10 s, Home/End. Seeks go to the clock (jumpTo) and are
// also emitted as seekRequested.

#include "parkbot/ui/review/timeline_events.hpp"

#include <QPointer>
#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

namespace parkbot::ui::review {

class ReplayClock;

class TimelineWidget : public QWidget {
    Q_OBJECT
public:
    static constexpr int kLane_px = 22;
    static constexpr int kMarker_px = 18;
    /// How far a count badge reaches right of its marker's edge: "99+" in 10 px bold is about
    /// 22 px wide, from 5 px inside the marker.
    static constexpr int kBadgeReach_px = 18;
    static constexpr int kSnap_px = 7;
    static constexpr int kAxis_px = 30;

    explicit TimelineWidget(QWidget* parent = nullptr);

    /// The clock whose span and time this shows and which seeks move (not owned).
    void setClock(ReplayClock* clock);
    ReplayClock* clock() const { return clock_; }
    void setEvents(std::vector<TimelineEvent> events);
    const std::vector<TimelineEvent>& events() const { return events_; }

    /// The horizontal pixel range of the span (the left edge is after the lane names).
    int trackLeft() const;
    int trackRight() const;
    /// x (widget pixels) of a time and back, clamped to the span.
    int xForTime(qint64 t_us) const;
    qint64 timeAtX(int x) const;
    /// The lane of a kind, widget pixels.
    QRect laneRect(TimelineEventKind kind) const;
    /// The event whose marker is at pos (nearest within kSnap_px in the lane under pos).
    std::optional<TimelineEvent> eventAt(QPoint pos) const;
    /// The markers a lane draws: (x, events) each, left to right; events closer than a marker's
    /// width share one, which shows their count when there are several.
    std::vector<std::pair<int, int>> markerClusters(TimelineEventKind kind) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void seekRequested(qint64 t_us);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    bool event(QEvent* event) override;

private:
    void seek(qint64 t_us);
    int gutterWidth() const;
    qint64 spanStart() const;
    qint64 spanEnd() const;
    void paintAxis(QPainter& p) const;
    void paintLanes(QPainter& p) const;
    void paintClusterCount(QPainter& p, const QRectF& marker, int events) const;
    void paintCursor(QPainter& p) const;
    QString eventsTooltip(QPoint pos) const;

    QPointer<ReplayClock> clock_;
    std::vector<TimelineEvent> events_;
    bool dragging_ = false;
};

/// Draws the kind's marker (shape, fill, black outline, letter) in box (pixels). Also for legends.
void paintTimelineMarker(QPainter& painter, TimelineEventKind kind, const QRectF& box);

} // namespace parkbot::ui::review
