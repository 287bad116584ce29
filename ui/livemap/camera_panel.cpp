#include "parkbot/ui/livemap/camera_panel.hpp"

#include "parkbot/ui/fit_height.hpp"
#include "parkbot/ui/steady_text.hpp"

#include "parkbot/ui/scaled_font.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QBuffer>
#include <QChart>
#include <QChartView>
#include <QGraphicsSimpleTextItem>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QTimer>
#include <QTreeWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::livemap {

namespace {
enum Column { ColTime, ColP, ColOutcome };
constexpr int kIdRole = Qt::UserRole;
constexpr int kLatRole = Qt::UserRole + 1;
constexpr int kLonRole = Qt::UserRole + 2;
constexpr int kHeightRole = Qt::UserRole + 3;

} // namespace

/// The thumbnail, scaled to fit with its aspect ratio, on black (letterboxed).
class ThumbnailView : public QWidget {
public:
    explicit ThumbnailView(QWidget* parent)
        : QWidget(parent)
    {
        setMinimumSize(150, 112);
        setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
        setAttribute(Qt::WA_OpaquePaintEvent, true);
    }
    void setImage(const QImage& image)
    {
        image_ = image;
        update();
    }
    const QImage& image() const { return image_; }
    // The height it keeps in a short dock (its row's height for the width); a taller dock gives it more.
    QSize sizeHint() const override { return {200, 140}; }

protected:
    void paintEvent(QPaintEvent*) override
    {
        QPainter p(this);
        p.fillRect(rect(), Qt::black);
        if (image_.isNull()) {
            QFont f = font();
            f.setBold(true);
            p.setFont(f);
            p.setPen(Qt::white);
            p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, CameraPanel::tr("No camera image yet"));
            return;
        }
        const QSize s = image_.size().scaled(size(), Qt::KeepAspectRatio);
        const QRect target(QPoint((width() - s.width()) / 2, (height() - s.height()) / 2), s);
        p.setRenderHint(QPainter::SmoothPixmapTransform, true);
        p.drawImage(target, image_);
    }

private:
    QImage image_;
};

/// The scrolled content: as tall as the dock when its parts fit, as tall as its parts need when
/// they do not (fit_height.hpp).
class ShrinkToFitContent : public QWidget {
public:
    using QWidget::QWidget;
    int heightForWidth(int width) const override
    {
        const int needed = neededHeightForWidth(layout(), width);
        return needed >= 0 ? needed : QWidget::heightForWidth(width);
    }
};

CameraPanel::CameraPanel(QWidget* parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("cameraPanel"));
    setAutoFillBackground(true);
    // Everything stays at a readable size: when the dock is shorter than that, the panel
    // scrolls instead of squeezing the chart and labels into each other.
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("cameraScroll"));
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    outer->addWidget(scroll);
    auto* content = new ShrinkToFitContent(scroll);
    content->setAutoFillBackground(true);
    scroll->setWidget(content);
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->setSpacing(4);

    thumbnail_ = new ThumbnailView(content);
    thumbnail_->setObjectName(QStringLiteral("cameraThumbnail"));
    thumbnail_->setToolTip(tr("The camera's latest image of the patch ahead of the robot"));
    auto* top = new QHBoxLayout;
    top->setSpacing(6);
    top->addWidget(thumbnail_, 3);

    caption_ = new QLabel(content);
    caption_->setObjectName(QStringLiteral("cameraCaption"));
    caption_->setFont(scaledFont(font(), 1.25, true));
    caption_->setWordWrap(true);
    caption_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    caption_->setMinimumWidth(110);
    top->addWidget(caption_, 2);
    layout->addLayout(top, 3);

    chart_ = new QChart;
    chart_->setAnimationOptions(QChart::NoAnimation);
    chart_->setBackgroundBrush(Qt::white);
    chart_->setBackgroundRoundness(0);
    chart_->setMargins(QMargins(2, 2, 2, 2));
    // QLegend does not wrap and truncates names in a narrow dock: the key is a word-wrapped
    // label under the chart instead, the thresholds are labelled on the chart itself.
    chart_->legend()->hide();

    frameSeries_ = new QLineSeries;
    frameSeries_->setName(tr("p(trash) per frame"));
    frameSeries_->setPen(QPen(QColor(0x15, 0x65, 0xc0), 1.5));
    averageSeries_ = new QLineSeries;
    averageSeries_->setPen(QPen(Qt::black, 3.0));
    frameThreshold_ = new QLineSeries;
    frameThreshold_->setPen(QPen(QColor(0xe6, 0x51, 0x00), 2.0, Qt::DashLine));
    triggerThreshold_ = new QLineSeries;
    triggerThreshold_->setPen(QPen(QColor(0xc6, 0x28, 0x28), 2.0, Qt::DashDotLine));
    triggerSeries_ = new QScatterSeries;
    triggerSeries_->setName(tr("pickup trigger"));
    triggerSeries_->setMarkerShape(QScatterSeries::MarkerShapeTriangle);
    triggerSeries_->setMarkerSize(16);
    triggerSeries_->setBrush(QColor(0xc6, 0x28, 0x28));
    triggerSeries_->setPen(QPen(Qt::black, 1.5));

    axisX_ = new QValueAxis;
    axisX_->setTitleText(tr("robot time (s)"));
    axisX_->setLabelFormat(QStringLiteral("%.0f"));
    axisX_->setTickCount(4);
    axisY_ = new QValueAxis;
    axisY_->setRange(0.0, 1.0);
    axisY_->setTickCount(3);
    axisY_->setLabelFormat(QStringLiteral("%.1f"));
    axisY_->setTitleText(tr("p(trash)"));
    for (QValueAxis* a : {axisX_, axisY_}) {
        a->setLabelsFont(scaledFont(font(), 1.0, true));
        a->setTitleFont(scaledFont(font(), 1.0, false));
        a->setLabelsColor(Qt::black);
        a->setGridLineColor(QColor(0xcc, 0xcc, 0xcc));
    }
    chart_->addAxis(axisX_, Qt::AlignBottom);
    chart_->addAxis(axisY_, Qt::AlignLeft);
    for (QXYSeries* s : std::initializer_list<QXYSeries*>{frameThreshold_, triggerThreshold_, frameSeries_, averageSeries_, triggerSeries_}) {
        chart_->addSeries(s);
        s->attachAxis(axisX_);
        s->attachAxis(axisY_);
    }
    segments_.push_back({frameSeries_, averageSeries_});
    frameThresholdLabel_ = new QGraphicsSimpleTextItem(chart_);
    triggerThresholdLabel_ = new QGraphicsSimpleTextItem(chart_);
    for (QGraphicsSimpleTextItem* t : {frameThresholdLabel_, triggerThresholdLabel_}) {
        t->setFont(scaledFont(font(), 1.0, true));
        t->setZValue(10);
    }
    frameThresholdLabel_->setBrush(QColor(0xb3, 0x3c, 0x00));
    triggerThresholdLabel_->setBrush(QColor(0xa0, 0x1c, 0x1c));
    connect(chart_, &QChart::plotAreaChanged, this, [this] { placeThresholdLabels(); });

    chartView_ = new QChartView(chart_, content);
    chartView_->setObjectName(QStringLiteral("cameraChart"));
    chartView_->setRenderHint(QPainter::Antialiasing, true);
    chartView_->setMinimumHeight(170);
    chartView_->setToolTip(tr("Each frame's p(trash), the moving average of the decision window, the paper's thresholds and the pickup triggers"));
    layout->addWidget(chartView_, 4);

    key_ = new QLabel(content);
    key_->setObjectName(QStringLiteral("cameraChartKey"));
    key_->setWordWrap(true);
    key_->setTextFormat(Qt::RichText);
    layout->addWidget(key_);

    readout_ = new QLabel(content);
    readout_->setObjectName(QStringLiteral("cameraReadout"));
    readout_->setFont(scaledFont(font(), 1.1, true));
    readout_->setWordWrap(true);
    layout->addWidget(readout_);

    list_ = new QTreeWidget(content);
    list_->setObjectName(QStringLiteral("detectionList"));
    list_->setColumnCount(3);
    list_->setHeaderLabels({tr("Time (s)"), tr("p(trash)"), tr("Outcome")});
    list_->setRootIsDecorated(false);
    list_->setUniformRowHeights(true);
    list_->setAlternatingRowColors(true);
    list_->setIconSize(QSize(18, 18));
    list_->setMinimumHeight(80);
    list_->setToolTip(tr("Detections; click one (or press Enter) to centre the map on it"));
    list_->header()->setStretchLastSection(true);
    list_->header()->setSectionResizeMode(ColTime, QHeaderView::ResizeToContents);
    list_->header()->setSectionResizeMode(ColP, QHeaderView::ResizeToContents);
    connect(list_, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) { onItemChosen(item); });
    connect(list_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) { onItemChosen(item); });
    layout->addWidget(list_, 2);

    flushTimer_ = new QTimer(this);
    flushTimer_->setInterval(kFlushInterval_ms);
    connect(flushTimer_, &QTimer::timeout, this, &CameraPanel::flushSeries);
    flushTimer_->start();

    restartChart();
}

void CameraPanel::setWindow_s(double seconds)
{
    if (!(seconds >= 1.0))
        return;
    window_s_ = seconds;
    dirty_ = true;
}

void CameraPanel::setDecisionParameters(const perception::DecisionParameters& parameters)
{
    rule_ = perception::TrashDecisionRule(parameters); // throws before anything changes
    restartChart();
}

int CameraPanel::detectionCount() const
{
    return list_->topLevelItemCount();
}

void CameraPanel::restartChart()
{
    rule_ = perception::TrashDecisionRule(rule_.parameters()); // window and cooldown afresh
    latest_ = {};
    frames_.clear();
    triggerTimes_.clear();
    triggerPoints_.clear();
    frameCount_ = 0;
    const auto& p = rule_.parameters();
    averageSeries_->setName(tr("moving average of %1").arg(p.window));
    // Line style and a word in the key, not colour alone: thin blue, thick black, triangles.
    key_->setText(QStringLiteral("<span style='color:#1565c0'>\u2500\u2500</span> %1 &nbsp; <b>\u2501\u2501</b> %2 &nbsp; "
                                 "<span style='color:#c62828'>\u25b2</span> %3")
                      .arg(tr("p(trash) per frame (thin)").toHtmlEscaped(), tr("moving average of %1 (thick)").arg(p.window).toHtmlEscaped(),
                           tr("pickup trigger").toHtmlEscaped()));
    frameThresholdLabel_->setText(tr("%1 frame is trash").arg(QLocale().toString(p.frameThreshold, 'g', 3)));
    triggerThresholdLabel_->setText(tr("%1 pickup starts").arg(QLocale().toString(p.triggerAbove, 'g', 3)));
    dirty_ = true;
    flushSeries();
    placeThresholdLabels();
    updateCaption();
}

void CameraPanel::clear()
{
    list_->clear();
    detectionFrames_.clear();
    haveThumbnail_ = false;
    thumbnail_->setImage({});
    restartChart();
}

void CameraPanel::addFrameVerdict(double t_s, double p_trash)
{
    if (!std::isfinite(t_s) || !std::isfinite(p_trash))
        return;
    if (!frames_.empty() && t_s < frames_.back().t_s - 1.0)
        restartChart();
    latest_ = rule_.addFrame(t_s, p_trash);
    frames_.push_back({t_s, p_trash, latest_.movingAverage});
    ++frameCount_;
    if (latest_.trigger) {
        triggerTimes_.push_back(t_s);
        triggerPoints_.emplace_back(t_s, latest_.movingAverage);
    }
    // Keep a little more than the window, for the thumbnail's p look-up.
    while (!frames_.empty() && frames_.front().t_s < t_s - window_s_ - 5.0)
        frames_.pop_front();
    dirty_ = true;
}

void CameraPanel::flushSeries()
{
    if (!dirty_)
        return;
    dirty_ = false;
    const double tEnd = frames_.empty() ? window_s_ : std::max(window_s_, frames_.back().t_s);
    const double tStart = tEnd - window_s_;
    // A line across an outage read as frames that were seen: each run of frames is a segment.
    std::vector<QList<QPointF>> p, ma;
    double last_s = -1e300;
    for (const Frame& f : frames_) {
        if (f.t_s < tStart)
            continue;
        if (p.empty() || f.t_s - last_s > kGap_s) {
            if (p.size() == kMaxSegments) { // join the two oldest runs, keep the rest apart
                p[0].append(p[1]);
                ma[0].append(ma[1]);
                p.erase(p.begin() + 1);
                ma.erase(ma.begin() + 1);
            }
            p.emplace_back();
            ma.emplace_back();
        }
        last_s = f.t_s;
        p.back().append({f.t_s, f.p});
        ma.back().append({f.t_s, f.movingAverage});
    }
    for (std::size_t k = 0; k < std::max(p.size(), segments_.size()); ++k) {
        Segment& seg = segment(k);
        if (k >= p.size() && seg.p->count() == 0)
            continue; // emptied at an earlier flush: nothing to redraw
        seg.p->replace(k < p.size() ? p[k] : QList<QPointF>{});
        seg.ma->replace(k < ma.size() ? ma[k] : QList<QPointF>{});
        // A lone frame between two gaps is a point (a line of one point draws nothing).
        const bool lone = k < p.size() && p[k].size() == 1;
        seg.p->setPointsVisible(lone);
        seg.ma->setPointsVisible(lone);
    }
    segmentsShown_ = p.size();
    QList<QPointF> trig;
    for (const QPointF& t : triggerPoints_)
        if (t.x() >= tStart)
            trig.append(t);
    triggerSeries_->replace(trig);
    const auto& par = rule_.parameters();
    frameThreshold_->replace(QList<QPointF>{{tStart, par.frameThreshold}, {tEnd, par.frameThreshold}});
    triggerThreshold_->replace(QList<QPointF>{{tStart, par.triggerAbove}, {tEnd, par.triggerAbove}});
    axisX_->setRange(tStart, tEnd);

    if (frameCount_ == 0) {
        setSteadyText(readout_, tr("No frames yet"));
    } else {
        setSteadyText(readout_, tr("Moving average of %1: %2 (pickup above %3) \u2013 %n trigger(s)", nullptr, static_cast<int>(triggerTimes_.size()))
                              .arg(par.window)
                              .arg(decimal(latest_.movingAverage, 2))
                              .arg(decimal(par.triggerAbove, 2)));
    }
    updateCaption();
}

CameraPanel::Segment& CameraPanel::segment(std::size_t k)
{
    while (segments_.size() <= k) {
        Segment seg{new QLineSeries, new QLineSeries};
        seg.p->setPen(frameSeries_->pen());
        seg.ma->setPen(averageSeries_->pen());
        // Under the trigger markers, as the first segment's lines are.
        chart_->removeSeries(triggerSeries_);
        for (QXYSeries* x : std::initializer_list<QXYSeries*>{seg.p, seg.ma, triggerSeries_}) {
            chart_->addSeries(x);
            x->attachAxis(axisX_);
            x->attachAxis(axisY_);
        }
        segments_.push_back(seg);
    }
    return segments_[k];
}

void CameraPanel::placeThresholdLabels()
{
    const QRectF plot = chart_->plotArea();
    if (plot.isEmpty())
        return;
    const auto& par = rule_.parameters();
    const auto yOf = [&](double v) { return plot.bottom() - (v - axisY_->min()) / (axisY_->max() - axisY_->min()) * plot.height(); };
    for (auto [label, value] : {std::pair{frameThresholdLabel_, par.frameThreshold}, std::pair{triggerThresholdLabel_, par.triggerAbove}}) {
        const QRectF b = label->boundingRect();
        // Just above its line at the left end, where the newest data (right) does not run.
        label->setPos(plot.left() + 4, yOf(value) - b.height() - 1);
    }
}

void CameraPanel::setThumbnail(const QImage& image, double t_s)
{
    thumbnail_->setImage(image);
    haveThumbnail_ = !image.isNull();
    thumbnail_t_s_ = t_s;
    updateCaption();
}

QImage CameraPanel::thumbnail() const
{
    return thumbnail_->image();
}

QString CameraPanel::captionText() const
{
    return caption_->text();
}

void CameraPanel::updateCaption()
{
    if (!haveThumbnail_) {
        setSteadyText(caption_, frameCount_ == 0 ? tr("Waiting for the camera") : tr("Frame at t = %1 s: p(trash) %2").arg(decimal(frames_.back().t_s, 1)).arg(decimal(frames_.back().p, 2)));
        return;
    }
    // The frame closest in time to the image, within a quarter second: among the recent frames,
    // else among the detections' own frames.
    const Frame* best = frameNear(thumbnail_t_s_);
    if (!best)
        for (const Frame& f : detectionFrames_)
            if (std::abs(f.t_s - thumbnail_t_s_) <= 0.25 && (!best || std::abs(f.t_s - thumbnail_t_s_) < std::abs(best->t_s - thumbnail_t_s_)))
                best = &f;
    if (!best) {
        setSteadyText(caption_, tr("Image at t = %1 s: p(trash) not received").arg(decimal(thumbnail_t_s_, 1)));
        return;
    }
    const bool trash = best->p >= rule_.parameters().frameThreshold;
    setSteadyText(caption_, tr("Image at t = %1 s: p(trash) %2, %3")
                          .arg(decimal(thumbnail_t_s_, 1))
                          .arg(decimal(best->p, 2))
                          .arg(trash ? tr("TRASH") : tr("no trash")));
}

const CameraPanel::Frame* CameraPanel::frameNear(double t_s) const
{
    const Frame* best = nullptr;
    for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
        if (std::abs(it->t_s - t_s) <= 0.25 && (!best || std::abs(it->t_s - t_s) < std::abs(best->t_s - t_s)))
            best = &*it;
        if (it->t_s < t_s - 0.25)
            break;
    }
    return best;
}

QTreeWidgetItem* CameraPanel::itemFor(quint32 id) const
{
    for (int i = 0; i < list_->topLevelItemCount(); ++i) {
        QTreeWidgetItem* it = list_->topLevelItem(i);
        if (it->data(ColTime, kIdRole).toUInt() == id)
            return it;
    }
    return nullptr;
}

void CameraPanel::addDetection(quint32 id, double t_s, const GeoPoint& position, double p_trash, const QImage& thumbnail)
{
    // The detection's own frame verdict, kept for its thumbnail: the image completes seconds of
    // wall time later, when at a speed-up the frame may have left the chart's buffer.
    if (const Frame* f = frameNear(t_s)) {
        detectionFrames_.push_back(*f);
        while (detectionFrames_.size() > 64)
            detectionFrames_.pop_front();
    }
    QTreeWidgetItem* item = itemFor(id);
    if (!item) {
        item = new QTreeWidgetItem(list_);
        item->setData(ColTime, kIdRole, id);
        item->setText(ColOutcome, outcomeText(DetectionOutcome::Pending));
        item->setIcon(ColOutcome, outcomeIcon(DetectionOutcome::Pending, 18));
    }
    item->setText(ColTime, decimal(t_s, 1));
    item->setText(ColP, std::isfinite(p_trash) ? decimal(p_trash, 2) : tr("unknown"));
    item->setData(ColTime, kLatRole, position.lat_deg);
    item->setData(ColTime, kLonRole, position.lon_deg);
    item->setData(ColTime, kHeightRole, position.height_m);
    // The row's tooltip shows the detection's thumbnail (inline PNG), so the list alone tells
    // what was seen.
    QString tip = QStringLiteral("<b>%1</b>").arg(tr("Detection %1; click to centre the map on it").arg(id).toHtmlEscaped());
    if (!thumbnail.isNull()) {
        QByteArray png;
        QBuffer buffer(&png);
        buffer.open(QIODevice::WriteOnly);
        thumbnail.scaled(160, 160, Qt::KeepAspectRatio, Qt::SmoothTransformation).save(&buffer, "PNG");
        tip += QStringLiteral("<br><img src=\"data:image/png;base64,%1\">").arg(QString::fromLatin1(png.toBase64()));
    }
    for (int c = ColTime; c <= ColOutcome; ++c)
        item->setToolTip(c, tip);
    list_->scrollToItem(item);
}

void CameraPanel::setDetectionOutcome(quint32 id, DetectionOutcome outcome)
{
    QTreeWidgetItem* item = itemFor(id);
    if (!item)
        return;
    item->setText(ColOutcome, outcomeText(outcome));
    item->setIcon(ColOutcome, outcomeIcon(outcome, 18));
}

void CameraPanel::selectDetection(quint32 id)
{
    if (QTreeWidgetItem* item = itemFor(id)) {
        const QSignalBlocker block(list_);
        list_->setCurrentItem(item);
        list_->scrollToItem(item);
    }
}

void CameraPanel::onItemChosen(QTreeWidgetItem* item)
{
    if (!item)
        return;
    const GeoPoint p{item->data(ColTime, kLatRole).toDouble(), item->data(ColTime, kLonRole).toDouble(), item->data(ColTime, kHeightRole).toDouble()};
    emit detectionSelected(item->data(ColTime, kIdRole).toUInt());
    emit centreRequested(p);
}

} // namespace parkbot::ui::livemap
