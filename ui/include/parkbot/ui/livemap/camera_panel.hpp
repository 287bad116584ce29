#pragma once
// The camera's view of the run: the latest thumbnail (big, with its time and p(trash)), a
// strip chart of each frame's p(trash) over the last window_s seconds with the moving
// average of the decision window, the paper's 0.5 (frame is trash) and 0.9 (pickup starts)
// thresholds labelled on the chart, the trigger moments marked, and the list of detections
// (time, p, outcome); choosing one asks the map to centre on it.
//
// The moving average and the triggers come from perception::TrashDecisionRule, the rule the
// robot runs, fed with the same frame probabilities: the chart shows what the robot decided.
// Cheap at 10-30 frames/s: frames are buffered and the series replaced in one batch by a
// 10 Hz timer, never appended one by one.

#include "parkbot/geo/point.hpp"
#include "parkbot/perception/decision_rule.hpp"
#include "parkbot/ui/livemap/detection_outcome.hpp"

#include <QImage>
#include <QWidget>

#include <deque>
#include <vector>

class QChart;
class QChartView;
class QGraphicsSimpleTextItem;
class QLabel;
class QLineSeries;
class QScatterSeries;
class QTimer;
class QTreeWidget;
class QTreeWidgetItem;
class QValueAxis;

namespace parkbot::ui::livemap {

class ThumbnailView;

class CameraPanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kFlushInterval_ms = 100;

    explicit CameraPanel(QWidget* parent = nullptr);

    /// Seconds of history on the chart (default 30).
    double window_s() const { return window_s_; }
    void setWindow_s(double seconds);
    /// The robot's rule parameters (thresholds, window, cooldown); resets the rule.
    /// Throws parkbot::Error for parameters the rule refuses.
    void setDecisionParameters(const perception::DecisionParameters& parameters);
    const perception::DecisionParameters& decisionParameters() const { return rule_.parameters(); }

    /// Frames received since the last clear.
    std::size_t frameCount() const { return frameCount_; }
    /// Robot times of the triggers the rule fired, s.
    const std::vector<double>& triggerTimes() const { return triggerTimes_; }
    /// The rule's verdict on the newest frame.
    const perception::FrameDecision& latestDecision() const { return latest_; }
    int detectionCount() const;

    /// The oldest run of frames in the window (the only one without a gap).
    QLineSeries* frameSeries() const { return frameSeries_; }
    QLineSeries* movingAverageSeries() const { return averageSeries_; }
    /// Frames further apart than kGap_s (robot time: a link outage, frames not sent) are not
    /// joined by a line: each run of frames is a segment of its own, oldest first.
    static constexpr double kGap_s = 1.0;
    std::size_t frameSegmentCount() const { return segmentsShown_; }
    QLineSeries* frameSegment(std::size_t k) const { return k < segments_.size() ? segments_[k].p : nullptr; }
    QLineSeries* movingAverageSegment(std::size_t k) const { return k < segments_.size() ? segments_[k].ma : nullptr; }
    QScatterSeries* triggerSeries() const { return triggerSeries_; }
    QValueAxis* timeAxis() const { return axisX_; }
    QTreeWidget* detectionList() const { return list_; }
    QString captionText() const;
    QImage thumbnail() const;

public slots:
    /// One classified frame: robot time t_s, p_trash 0..1. A time going back by more than
    /// a second (replay seek, robot reboot) restarts the chart and the rule.
    void addFrameVerdict(double t_s, double p_trash);
    void addDetection(quint32 id, double t_s, const parkbot::GeoPoint& position, double p_trash, const QImage& thumbnail = {});
    void setDetectionOutcome(quint32 id, parkbot::ui::livemap::DetectionOutcome outcome);
    /// The camera's latest image at robot time t_s (its p is looked up among the frames).
    void setThumbnail(const QImage& image, double t_s);
    /// Makes a detection the list's current row and scrolls to it (a marker clicked on the
    /// map); emits nothing.
    void selectDetection(quint32 id);
    /// Writes the buffered frames into the series now (the timer does it every 100 ms).
    void flushSeries();
    /// Forget frames, triggers and detections (a new trial).
    void clear();

signals:
    void centreRequested(const parkbot::GeoPoint& position);
    void detectionSelected(quint32 id);

private:
    struct Frame {
        double t_s;
        double p;
        double movingAverage;
    };
    void restartChart();
    void placeThresholdLabels();
    void updateCaption();
    void onItemChosen(QTreeWidgetItem* item);
    QTreeWidgetItem* itemFor(quint32 id) const;
    /// The recent frame closest to t_s within a quarter second, or nullptr.
    const Frame* frameNear(double t_s) const;

    perception::TrashDecisionRule rule_;
    perception::FrameDecision latest_;
    double window_s_ = 30.0;
    std::deque<Frame> frames_;
    std::deque<Frame> detectionFrames_; ///< the frame verdict of each recent detection (its thumbnail's)
    std::vector<double> triggerTimes_;
    std::vector<QPointF> triggerPoints_;
    std::size_t frameCount_ = 0;
    bool dirty_ = false;
    double thumbnail_t_s_ = 0;
    bool haveThumbnail_ = false;

    ThumbnailView* thumbnail_ = nullptr;
    QLabel* caption_ = nullptr;
    QLabel* readout_ = nullptr;
    QLabel* key_ = nullptr;
    QChartView* chartView_ = nullptr;
    QChart* chart_ = nullptr;
    QValueAxis* axisX_ = nullptr;
    QValueAxis* axisY_ = nullptr;
    QLineSeries* frameSeries_ = nullptr;
    QLineSeries* averageSeries_ = nullptr;
    struct Segment {
        QLineSeries* p = nullptr;
        QLineSeries* ma = nullptr;
    };
    std::vector<Segment> segments_; ///< [0] = frameSeries_, averageSeries_; more made on demand
    std::size_t segmentsShown_ = 0;
    static constexpr std::size_t kMaxSegments = 16; ///< more runs in the window: the oldest are joined
    /// Segment k, made (with the first one's pens, on the axes) when it is the first time.
    Segment& segment(std::size_t k);
    QLineSeries* frameThreshold_ = nullptr;
    QLineSeries* triggerThreshold_ = nullptr;
    QScatterSeries* triggerSeries_ = nullptr;
    QGraphicsSimpleTextItem* frameThresholdLabel_ = nullptr;
    QGraphicsSimpleTextItem* triggerThresholdLabel_ = nullptr;
    QTreeWidget* list_ = nullptr;
    QTimer* flushTimer_ = nullptr;
};

} // namespace parkbot::ui::livemap
