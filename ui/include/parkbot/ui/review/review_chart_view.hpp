#pragma once
// One chart of the review plots: a QChartView whose plot area has fixed left and right
// margins, so every chart stacked in the panel puts the same time at the same pixel (one
// shared time axis), a vertical cursor line at the replay's time, and a click that asks to
// go to the time under the pointer (the keyboard way to a time is the replay's timeline).
// Times are seconds since the trial's start.

#include <QChartView>

class QGraphicsLineItem;
class QGraphicsSimpleTextItem;
class QValueAxis;

namespace parkbot::ui::review {

class ReviewChartView : public QChartView {
    Q_OBJECT
public:
    /// Room left of the plot for the y labels and title, and right of it for a second axis, pixels.
    static constexpr int kLeftMargin_px = 92;
    static constexpr int kRightMargin_px = 92;
    static constexpr int kTopMargin_px = 16;
    static constexpr int kBottomMargin_px = 34;

    /// Takes ownership of chart; timeAxis is its x axis (seconds since the trial's start).
    ReviewChartView(QChart* chart, QValueAxis* timeAxis, QWidget* parent = nullptr);

    QValueAxis* timeAxis() const { return timeAxis_; }
    /// Moves the cursor line (hidden outside the axis range).
    void setCursor_s(double t_s);
    double cursor_s() const { return cursor_s_; }
    /// The cursor line (for tests: its scene x is the cursor's position).
    QGraphicsLineItem* cursorLine() const { return cursorLine_; }
    /// Scene x of a time on this chart's plot area; and the time at a scene x.
    double sceneX(double t_s) const;
    double timeAtSceneX(double x) const;

signals:
    /// The operator clicked the plot at t_s.
    void timeClicked(double t_s);
    /// The wheel over the plot: zoom by factor (< 1 closer) keeping t_s under the pointer.
    void zoomRequested(double t_s, double factor);

protected:
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    void layoutPlotArea();
    void placeCursor();

    QValueAxis* timeAxis_;
    QGraphicsLineItem* cursorLine_;
    QGraphicsLineItem* cursorEdge_; ///< wider white line under the cursor: it reads on any curve
    double cursor_s_ = 0;
};

} // namespace parkbot::ui::review
