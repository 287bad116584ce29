#include "parkbot/ui/review/review_chart_view.hpp"

#include <QChart>
#include <QGraphicsLineItem>
#include <QMouseEvent>
#include <QPen>
#include <QValueAxis>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::review {

ReviewChartView::ReviewChartView(QChart* chart, QValueAxis* timeAxis, QWidget* parent)
    : QChartView(chart, parent)
    , timeAxis_(timeAxis)
{
    setRenderHint(QPainter::Antialiasing, true);
    setFocusPolicy(Qt::ClickFocus);
    setRubberBand(QChartView::NoRubberBand);
    setCursor(Qt::CrossCursor);
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->setBackgroundBrush(Qt::white);
    chart->setBackgroundRoundness(0);
    chart->setMargins(QMargins(0, 0, 0, 0));
    chart->legend()->hide(); // the panel writes each chart's key as a wrapped label instead
    // Drawn over the series: a thick black line on a white edge reads on any curve.
    cursorEdge_ = new QGraphicsLineItem(chart);
    cursorEdge_->setPen(QPen(Qt::white, 5.5));
    cursorEdge_->setZValue(19);
    cursorLine_ = new QGraphicsLineItem(chart);
    cursorLine_->setPen(QPen(Qt::black, 2.5));
    cursorLine_->setZValue(20);
    connect(chart, &QChart::plotAreaChanged, this, [this] { placeCursor(); });
    connect(timeAxis_, &QValueAxis::rangeChanged, this, [this] { placeCursor(); });
    placeCursor();
}

double ReviewChartView::sceneX(double t_s) const
{
    const QRectF plot = chart()->plotArea();
    const double span = timeAxis_->max() - timeAxis_->min();
    if (!(span > 0))
        return plot.left();
    return plot.left() + (t_s - timeAxis_->min()) / span * plot.width();
}

double ReviewChartView::timeAtSceneX(double x) const
{
    const QRectF plot = chart()->plotArea();
    if (!(plot.width() > 0))
        return timeAxis_->min();
    const double f = std::clamp((x - plot.left()) / plot.width(), 0.0, 1.0);
    return timeAxis_->min() + f * (timeAxis_->max() - timeAxis_->min());
}

void ReviewChartView::setCursor_s(double t_s)
{
    cursor_s_ = t_s;
    placeCursor();
}

void ReviewChartView::placeCursor()
{
    const QRectF plot = chart()->plotArea();
    const bool inside = !plot.isEmpty() && cursor_s_ >= timeAxis_->min() && cursor_s_ <= timeAxis_->max();
    cursorLine_->setVisible(inside);
    cursorEdge_->setVisible(inside);
    if (!inside)
        return;
    const double x = sceneX(cursor_s_);
    cursorLine_->setLine(x, plot.top(), x, plot.bottom());
    cursorEdge_->setLine(x, plot.top(), x, plot.bottom());
}

void ReviewChartView::layoutPlotArea()
{
    const QRectF r(kLeftMargin_px, kTopMargin_px, std::max(10, width() - kLeftMargin_px - kRightMargin_px),
                   std::max(10, height() - kTopMargin_px - kBottomMargin_px));
    chart()->setPlotArea(r);
    // A time label ("120 s") needs about 55 px: fewer ticks on a narrow plot than labels that
    // run into each other.
    timeAxis_->setTickCount(std::clamp(static_cast<int>(r.width() / 55.0) + 1, 3, 7));
}

void ReviewChartView::resizeEvent(QResizeEvent* event)
{
    QChartView::resizeEvent(event);
    layoutPlotArea();
    placeCursor();
}

void ReviewChartView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton) {
        QChartView::mousePressEvent(event);
        return;
    }
    const QPointF scene = mapToScene(event->position().toPoint());
    const QRectF plot = chart()->plotArea();
    if (scene.x() < plot.left() - 2 || scene.x() > plot.right() + 2 || scene.y() < plot.top() - 2 || scene.y() > plot.bottom() + 2) {
        event->ignore();
        return;
    }
    setFocus(Qt::MouseFocusReason);
    event->accept();
    emit timeClicked(timeAtSceneX(scene.x()));
}

// The base class would start panning or rubber bands: the plots have one job (go to a time).
void ReviewChartView::mouseMoveEvent(QMouseEvent* event)
{
    event->ignore();
}

void ReviewChartView::mouseReleaseEvent(QMouseEvent* event)
{
    event->accept();
}

void ReviewChartView::wheelEvent(QWheelEvent* event)
{
    const int steps = event->angleDelta().y() / 120;
    if (steps == 0) {
        event->ignore();
        return;
    }
    event->accept();
    const QPointF scene = mapToScene(event->position().toPoint());
    emit zoomRequested(timeAtSceneX(scene.x()), std::pow(0.8, steps));
}

} // namespace parkbot::ui::review
