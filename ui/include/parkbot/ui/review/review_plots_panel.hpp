#pragma once
// The review's plots of one recorded trial, stacked on one time axis (seconds since the
// trial's start, the same pixel for the same time on every chart): speed; GNSS fix type
// (labelled levels none .. RTK fixed) with the horizontal accuracy; cross-track error;
// p(trash) per frame with the moving average, the frame and pickup thresholds and the pickup
// triggers; link loss and command round trips. A cursor line on every chart follows the
// replay (setCursorTime), a readout writes the values at the cursor as text, and a click on
// any chart asks the replay to go to that time (seekRequested). The wheel zooms all charts
// around the pointer; "Whole trial" shows everything again.
//
// Long trials are thinned for display (min and max per ~pixel bucket, review_series.hpp), so
// a 2-hour trial (360 000 poses) loads in a fraction of a second (benchmarks/review_plots_bench).
// Reads the store only inside showTrial(); keeps no pointer to it.

#include "parkbot/records/trial_store.hpp"

#include <QHash>
#include <QPointF>
#include <QWidget>

#include <array>
#include <vector>

class QChart;
class QLabel;
class QPushButton;
class QAbstractAxis;
class QLogValueAxis;
class QValueAxis;
class QXYSeries;
class QGraphicsSimpleTextItem;

namespace parkbot::ui::review {

class ReviewChartView;

class ReviewPlotsPanel : public QWidget {
    Q_OBJECT
public:
    enum class Chart { Speed, Fix, CrossTrack, PTrash, Link };
    static constexpr int kChartCount = 5;

    explicit ReviewPlotsPanel(QWidget* parent = nullptr);

    /// Loads the trial's poses, classifications, detections, link statistics and commands.
    /// A store error is shown in the panel and emitted as loadFailed (nothing thrown).
    void showTrial(const parkbot::records::TrialStore& store, qint64 trialId);
    void clear();

    qint64 trialId() const { return trialId_; }
    /// t_us (UNIX microseconds, the store's time base) of x = 0 s: the trial's first row.
    qint64 originUs() const { return origin_us_; }
    double duration_s() const { return duration_s_; }
    /// The time range shown, seconds since the start.
    QPointF visibleRange_s() const { return {from_s_, to_s_}; }
    /// Zooms every chart to [from_s, to_s] (clamped to the trial) and thins again for it.
    void setVisibleRange(double from_s, double to_s);
    void showWholeTrial();

    ReviewChartView* chartView(Chart chart) const;
    /// A series by name: speed, fixLevel, hAcc, crossTrack, pFrame, pAverage, frameThreshold,
    /// triggerThreshold, triggers, loss, roundTrip (nullptr for others).
    QXYSeries* series(const QString& name) const { return series_.value(name); }
    /// Samples loaded (before thinning) of a series by the same names.
    int loadedSamples(const QString& name) const;
    /// The readout of the values at the cursor.
    QString readoutText() const;
    /// The thresholds drawn on the p(trash) chart (from the trial's thresholds, else the paper's).
    double frameThreshold() const { return frameThreshold_; }
    double triggerThreshold() const { return triggerThreshold_; }

public slots:
    /// Moves the cursor on every chart; t_us in the store's time base (UNIX microseconds).
    void setCursorTime(qint64 t_us);

signals:
    /// A click on a chart: go to this time (UNIX microseconds).
    void seekRequested(qint64 t_us);
    void loadFailed(const QString& message);

private:
    struct ChartParts {
        QChart* chart = nullptr;
        QValueAxis* time = nullptr;
        ReviewChartView* view = nullptr;
        QLabel* key = nullptr;
        QGraphicsSimpleTextItem* note = nullptr; ///< "no data" text over an empty chart
    };
    ChartParts makeChart(Chart id, const QString& objectName, const QString& tooltip);
    QXYSeries* addSeries(ChartParts& parts, QXYSeries* series, const QString& name, QAbstractAxis* y);
    void buildCharts();
    void rebuildSeries();
    void placeOverlays();
    void updateReadout();
    void setNote(Chart chart, const QString& text);
    void zoomAround(double t_s, double factor);
    /// The loaded samples of a series (no copy; empty when none).
    const std::vector<QPointF>& samplesOf(const QString& name) const;

    std::array<ChartParts, kChartCount> charts_{};
    QHash<QString, QXYSeries*> series_;
    QHash<QString, std::vector<QPointF>> samples_; ///< loaded samples, x seconds since the start
    QValueAxis* speedAxis_ = nullptr;
    QLogValueAxis* accuracyAxis_ = nullptr;
    QValueAxis* crossTrackAxis_ = nullptr;
    QValueAxis* lossAxis_ = nullptr;
    QValueAxis* roundTripAxis_ = nullptr;
    QGraphicsSimpleTextItem* frameThresholdLabel_ = nullptr;
    QGraphicsSimpleTextItem* triggerThresholdLabel_ = nullptr;
    QLabel* title_ = nullptr;
    QLabel* readout_ = nullptr;
    QLabel* rangeLabel_ = nullptr;
    QPushButton* wholeTrial_ = nullptr;

    qint64 trialId_ = 0;
    qint64 origin_us_ = 0;
    qint64 cursor_us_ = 0;
    double duration_s_ = 0;
    double from_s_ = 0, to_s_ = 1;
    double frameThreshold_ = 0.5, triggerThreshold_ = 0.9;
    int window_ = 10;
    bool thresholdsRecorded_ = false;
};

} // namespace parkbot::ui::review
