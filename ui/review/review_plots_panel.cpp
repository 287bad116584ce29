#include "parkbot/ui/review/review_plots_panel.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/ui/review/review_chart_view.hpp"
#include "parkbot/ui/review/review_series.hpp"

#include "parkbot/ui/scaled_font.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QCategoryAxis>
#include <QChart>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPushButton>
#include <QScatterSeries>
#include <QScrollArea>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::review {

namespace {

void styleAxis(QAbstractAxis* a, const QFont& base)
{
    a->setLabelsFont(scaledFont(base, 1.0, true));
    a->setTitleFont(scaledFont(base, 1.0, false));
    a->setLabelsColor(Qt::black);
    a->setTitleBrush(Qt::black);
    a->setGridLineColor(QColor(0xcc, 0xcc, 0xcc));
    a->setLinePen(QPen(Qt::black, 1));
}

double maxOf(const std::vector<QPointF>& v, double floor)
{
    double m = floor;
    for (const QPointF& p : v)
        m = std::max(m, std::abs(p.y()));
    return m;
}

// Colours are paired with a line style and a word in each chart's key (never colour alone).
const QColor kBlue(0x15, 0x65, 0xc0);
const QColor kRed(0xc6, 0x28, 0x28);
const QColor kOrange(0xb3, 0x3c, 0x00);
} // namespace

ReviewPlotsPanel::ReviewPlotsPanel(QWidget* parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("reviewPlotsPanel"));
    setAutoFillBackground(true);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(6, 6, 6, 6);
    outer->setSpacing(4);

    auto* header = new QHBoxLayout;
    title_ = new QLabel(tr("No trial open"), this);
    title_->setObjectName(QStringLiteral("plotsTitle"));
    title_->setFont(scaledFont(font(), 1.2, true));
    title_->setWordWrap(true);
    header->addWidget(title_, 1);
    rangeLabel_ = new QLabel(this);
    rangeLabel_->setObjectName(QStringLiteral("plotsRange"));
    header->addWidget(rangeLabel_);
    wholeTrial_ = new QPushButton(tr("Whole trial"), this);
    wholeTrial_->setObjectName(QStringLiteral("plotsWholeTrial"));
    wholeTrial_->setToolTip(tr("Show the whole trial again (the mouse wheel over a chart zooms all charts)"));
    connect(wholeTrial_, &QPushButton::clicked, this, &ReviewPlotsPanel::showWholeTrial);
    header->addWidget(wholeTrial_);
    outer->addLayout(header);

    readout_ = new QLabel(this);
    readout_->setObjectName(QStringLiteral("plotsReadout"));
    readout_->setFont(scaledFont(font(), 1.1, true));
    readout_->setWordWrap(true);
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    readout_->setToolTip(tr("The values at the replay's time (the black line on every chart)"));
    outer->addWidget(readout_);

    // Each chart keeps a readable height: a short window scrolls instead of squeezing them.
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("plotsScroll"));
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* content = new QWidget(scroll);
    content->setObjectName(QStringLiteral("plotsContent"));
    content->setAutoFillBackground(true);
    auto* column = new QVBoxLayout(content);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(2);
    scroll->setWidget(content);
    outer->addWidget(scroll, 1);
    buildCharts();
    for (const ChartParts& c : charts_) {
        column->addWidget(c.key);
        column->addWidget(c.view, 1);
    }
    clear();
}

ReviewPlotsPanel::ChartParts ReviewPlotsPanel::makeChart(Chart id, const QString& objectName, const QString& tooltip)
{
    ChartParts p;
    p.chart = new QChart;
    p.time = new QValueAxis;
    p.time->setLabelFormat(tr("%.0f s", "time axis labels: seconds since the start"));
    p.time->setTickCount(7);
    styleAxis(p.time, font());
    p.chart->addAxis(p.time, Qt::AlignBottom);
    p.view = new ReviewChartView(p.chart, p.time, this);
    p.view->setObjectName(objectName);
    p.view->setMinimumHeight(170);
    p.view->setToolTip(tooltip);
    connect(p.view, &ReviewChartView::timeClicked, this,
            [this](double t_s) { emit seekRequested(origin_us_ + static_cast<qint64>(std::llround(t_s * 1e6))); });
    connect(p.view, &ReviewChartView::zoomRequested, this, &ReviewPlotsPanel::zoomAround);
    p.key = new QLabel(this);
    p.key->setObjectName(objectName + QStringLiteral("Key"));
    p.key->setWordWrap(true);
    p.key->setTextFormat(Qt::RichText);
    p.note = new QGraphicsSimpleTextItem(p.chart);
    p.note->setFont(scaledFont(font(), 1.1, true));
    p.note->setBrush(Qt::black);
    p.note->setZValue(30);
    charts_[static_cast<std::size_t>(id)] = p;
    return p;
}

QXYSeries* ReviewPlotsPanel::addSeries(ChartParts& parts, QXYSeries* s, const QString& name, QAbstractAxis* y)
{
    s->setObjectName(name);
    parts.chart->addSeries(s);
    s->attachAxis(parts.time);
    s->attachAxis(y);
    series_.insert(name, s);
    return s;
}

void ReviewPlotsPanel::buildCharts()
{
    const auto line = [](const QPen& pen) {
        auto* s = new QLineSeries;
        s->setPen(pen);
        return s;
    };
    const auto key = [](const QString& title, const QString& body) {
        return QStringLiteral("<b>%1</b> &nbsp; %2").arg(title.toHtmlEscaped(), body);
    };

    // Speed.
    ChartParts speed = makeChart(Chart::Speed, QStringLiteral("speedChart"), tr("The robot's speed over ground; click to go to that time"));
    speedAxis_ = new QValueAxis;
    speedAxis_->setTitleText(tr("m/s"));
    speedAxis_->setLabelFormat(QStringLiteral("%.2f"));
    styleAxis(speedAxis_, font());
    speed.chart->addAxis(speedAxis_, Qt::AlignLeft);
    addSeries(speed, line(QPen(Qt::black, 2.0)), QStringLiteral("speed"), speedAxis_);
    speed.key->setText(key(tr("Speed"), tr("\u2501 speed over ground (m/s)").toHtmlEscaped()));

    // Fix type (a step line on labelled levels) and horizontal accuracy (log metres, right).
    ChartParts fix = makeChart(Chart::Fix, QStringLiteral("fixChart"), tr("GNSS fix type and horizontal accuracy; click to go to that time"));
    auto* levels = new QCategoryAxis;
    levels->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    // The axis keeps ~50 px for a level's name and elides longer ones ("RTK fi..."): RTK's two
    // levels go by their short names there, and the key says they are RTK's.
    for (int l = 0; l <= 4; ++l) {
        const auto level = static_cast<FixLevel>(l);
        levels->append(level == FixLevel::Fixed ? tr("fixed", "RTK fixed, on the fix chart's axis")
                       : level == FixLevel::Float ? tr("float", "RTK float, on the fix chart's axis")
                                                  : fixLevelName(level),
                       l);
    }
    levels->setRange(-0.3, 4.3);
    styleAxis(levels, font());
    fix.chart->addAxis(levels, Qt::AlignLeft);
    accuracyAxis_ = new QLogValueAxis;
    accuracyAxis_->setBase(10);
    accuracyAxis_->setLabelFormat(QStringLiteral("%g"));
    accuracyAxis_->setTitleText(tr("accuracy (m)"));
    styleAxis(accuracyAxis_, font());
    accuracyAxis_->setGridLineVisible(false);
    fix.chart->addAxis(accuracyAxis_, Qt::AlignRight);
    addSeries(fix, line(QPen(Qt::black, 3.0)), QStringLiteral("fixLevel"), levels);
    addSeries(fix, line(QPen(kBlue, 2.0, Qt::DashLine)), QStringLiteral("hAcc"), accuracyAxis_);
    fix.key->setText(key(tr("GNSS fix"), tr("\u2501 fix type (thick step, left; fixed and float: RTK) &nbsp; <span style='color:#1565c0'>\u254d\u254d</span> horizontal "
                                           "accuracy (dashed, right, metres, logarithmic)")));

    // Cross-track error.
    ChartParts xt = makeChart(Chart::CrossTrack, QStringLiteral("crossTrackChart"), tr("Distance from the planned lane; click to go to that time"));
    crossTrackAxis_ = new QValueAxis;
    crossTrackAxis_->setTitleText(tr("m"));
    crossTrackAxis_->setLabelFormat(QStringLiteral("%+.2f"));
    styleAxis(crossTrackAxis_, font());
    xt.chart->addAxis(crossTrackAxis_, Qt::AlignLeft);
    addSeries(xt, line(QPen(kBlue, 2.0)), QStringLiteral("crossTrack"), crossTrackAxis_);
    xt.key->setText(key(tr("Cross-track error"), tr("<span style='color:#1565c0'>\u2501</span> distance from the planned lane (m, + right of it)")));

    // p(trash) per frame, moving average, thresholds, triggers.
    ChartParts pt = makeChart(Chart::PTrash, QStringLiteral("pTrashChart"),
                              tr("Each frame's p(trash), the moving average, the thresholds and the pickup triggers; click to go to that time"));
    auto* pAxis = new QValueAxis;
    pAxis->setRange(0.0, 1.0);
    pAxis->setTickCount(3);
    pAxis->setLabelFormat(QStringLiteral("%.1f"));
    pAxis->setTitleText(tr("p(trash)"));
    styleAxis(pAxis, font());
    pt.chart->addAxis(pAxis, Qt::AlignLeft);
    addSeries(pt, line(QPen(kOrange, 2.0, Qt::DashLine)), QStringLiteral("frameThreshold"), pAxis);
    addSeries(pt, line(QPen(kRed, 2.0, Qt::DashDotLine)), QStringLiteral("triggerThreshold"), pAxis);
    addSeries(pt, line(QPen(kBlue, 1.2)), QStringLiteral("pFrame"), pAxis);
    addSeries(pt, line(QPen(Qt::black, 3.0)), QStringLiteral("pAverage"), pAxis);
    auto* triggers = new QScatterSeries;
    triggers->setMarkerShape(QScatterSeries::MarkerShapeTriangle);
    triggers->setMarkerSize(16);
    triggers->setBrush(kRed);
    triggers->setPen(QPen(Qt::black, 1.5));
    addSeries(pt, triggers, QStringLiteral("triggers"), pAxis);
    // The thresholds' words sit on a white box above everything, so markers never cover them.
    for (QGraphicsSimpleTextItem** t : {&frameThresholdLabel_, &triggerThresholdLabel_}) {
        auto* box = new QGraphicsRectItem(pt.chart);
        box->setBrush(Qt::white);
        box->setPen(QPen(Qt::black, 1));
        box->setZValue(1000);
        *t = new QGraphicsSimpleTextItem(box);
        (*t)->setFont(scaledFont(font(), 1.0, true));
    }
    frameThresholdLabel_->setBrush(kOrange);
    triggerThresholdLabel_->setBrush(kRed.darker(120));

    // Link quality: loss (left, %) and command round trips (right, ms).
    ChartParts link = makeChart(Chart::Link, QStringLiteral("linkChart"), tr("Link loss and command round-trip times; click to go to that time"));
    lossAxis_ = new QValueAxis;
    lossAxis_->setTitleText(tr("loss (%)"));
    lossAxis_->setLabelFormat(QStringLiteral("%.0f"));
    styleAxis(lossAxis_, font());
    link.chart->addAxis(lossAxis_, Qt::AlignLeft);
    roundTripAxis_ = new QValueAxis;
    roundTripAxis_->setTitleText(tr("round trip (ms)"));
    roundTripAxis_->setLabelFormat(QStringLiteral("%.0f"));
    styleAxis(roundTripAxis_, font());
    roundTripAxis_->setGridLineVisible(false);
    link.chart->addAxis(roundTripAxis_, Qt::AlignRight);
    addSeries(link, line(QPen(kRed, 2.5)), QStringLiteral("loss"), lossAxis_);
    auto* rtt = new QScatterSeries;
    rtt->setMarkerShape(QScatterSeries::MarkerShapeCircle);
    rtt->setMarkerSize(9);
    rtt->setBrush(kBlue);
    rtt->setPen(QPen(Qt::black, 1));
    addSeries(link, rtt, QStringLiteral("roundTrip"), roundTripAxis_);
    link.key->setText(key(tr("Link"), tr("<span style='color:#c62828'>\u2501</span> frames lost (%, left) &nbsp; "
                                        "<span style='color:#1565c0'>\u25cf</span> command round trip: sent to acknowledged (ms, right)")));

    for (ChartParts& c : charts_)
        connect(c.chart, &QChart::plotAreaChanged, this, [this] { placeOverlays(); });
}

ReviewChartView* ReviewPlotsPanel::chartView(Chart chart) const
{
    return charts_[static_cast<std::size_t>(chart)].view;
}

const std::vector<QPointF>& ReviewPlotsPanel::samplesOf(const QString& name) const
{
    static const std::vector<QPointF> none;
    const auto it = samples_.constFind(name);
    return it == samples_.constEnd() ? none : *it;
}

int ReviewPlotsPanel::loadedSamples(const QString& name) const
{
    const auto it = samples_.constFind(name);
    return it == samples_.constEnd() ? 0 : static_cast<int>(it->size());
}

void ReviewPlotsPanel::clear()
{
    trialId_ = 0;
    origin_us_ = 0;
    cursor_us_ = 0;
    duration_s_ = 0;
    samples_.clear();
    title_->setText(tr("No trial open"));
    from_s_ = 0;
    to_s_ = 1;
    rebuildSeries();
}

void ReviewPlotsPanel::showTrial(const records::TrialStore& store, qint64 trialId)
{
    QHash<QString, std::vector<QPointF>> s;
    std::optional<records::TrialRow> trial;
    std::optional<std::pair<std::int64_t, std::int64_t>> span;
    std::vector<records::PoseRow> poses;
    std::vector<records::ClassificationRow> frames;
    std::vector<records::LinkStatsRow> link;
    std::vector<records::TrialStore::Command> commands;
    std::vector<records::TrialStore::Detection> detections;
    try {
        trial = store.trial(trialId);
        if (!trial)
            throw Error("records: no trial " + std::to_string(trialId));
        span = store.timeSpan(trialId);
        if (span) {
            poses = store.poses(trialId, span->first, span->second);
            frames = store.classifications(trialId, span->first, span->second);
            link = store.linkStats(trialId, span->first, span->second);
        }
        commands = store.commands(trialId);
        detections = store.detections(trialId, false);
    } catch (const std::exception& e) {
        clear();
        const QString message = tr("Cannot show the plots of trial %1: %2").arg(trialId).arg(QString::fromUtf8(e.what()));
        title_->setText(message);
        emit loadFailed(message);
        return;
    }
    trialId_ = trialId;
    origin_us_ = span ? span->first : 0;
    duration_s_ = span ? double(span->second - span->first) / 1e6 : 0.0;
    const auto sec = [this](std::int64_t t_us) { return double(t_us - origin_us_) / 1e6; };

    auto& speed = s[QStringLiteral("speed")];
    auto& fix = s[QStringLiteral("fixLevel")];
    auto& acc = s[QStringLiteral("hAcc")];
    auto& xt = s[QStringLiteral("crossTrack")];
    speed.reserve(poses.size());
    for (const records::PoseRow& p : poses) {
        const double t = sec(p.t_us);
        speed.emplace_back(t, p.speed_mps);
        if (p.fixType)
            fix.emplace_back(t, double(static_cast<int>(fixLevelOf(*p.fixType))));
        if (p.hAcc_m && *p.hAcc_m > 0)
            acc.emplace_back(t, std::max(0.001, *p.hAcc_m));
        if (p.crossTrack_m)
            xt.emplace_back(t, *p.crossTrack_m);
    }
    auto& pf = s[QStringLiteral("pFrame")];
    auto& pa = s[QStringLiteral("pAverage")];
    pf.reserve(frames.size());
    pa.reserve(frames.size());
    for (const records::ClassificationRow& c : frames) {
        pf.emplace_back(sec(c.t_us), c.pTrash);
        pa.emplace_back(sec(c.t_us), c.movingAverage);
    }
    // A pickup trigger is a detection: drawn on the moving average at its time.
    auto& trig = s[QStringLiteral("triggers")];
    for (const records::TrialStore::Detection& d : detections) {
        const double t = sec(d.row.t_us);
        const auto ma = sampleAtOrBefore(pa, t);
        trig.emplace_back(t, ma ? ma->y() : triggerThreshold_);
    }
    std::sort(trig.begin(), trig.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
    auto& loss = s[QStringLiteral("loss")];
    for (const records::LinkStatsRow& l : link)
        loss.emplace_back(sec(l.t_us), 100.0 * l.loss);
    auto& rtt = s[QStringLiteral("roundTrip")];
    for (const records::TrialStore::Command& c : commands)
        if (c.result && c.result->acked)
            rtt.emplace_back(sec(c.row.t_us), 1000.0 * c.result->latency_s);
    std::sort(rtt.begin(), rtt.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
    samples_ = std::move(s);

    // Thresholds as recorded with the trial (TrialHeader::thresholdsJson), else the paper's.
    frameThreshold_ = 0.5;
    triggerThreshold_ = 0.9;
    window_ = 10;
    thresholdsRecorded_ = false;
    const QJsonObject th = QJsonDocument::fromJson(QByteArray::fromStdString(trial->thresholdsJson)).object();
    for (const char* k : {"frame_p", "frameThreshold", "frame_threshold"})
        if (th.value(QLatin1String(k)).isDouble()) {
            frameThreshold_ = th.value(QLatin1String(k)).toDouble();
            thresholdsRecorded_ = true;
        }
    for (const char* k : {"moving_average", "triggerAbove", "trigger_above"})
        if (th.value(QLatin1String(k)).isDouble()) {
            triggerThreshold_ = th.value(QLatin1String(k)).toDouble();
            thresholdsRecorded_ = true;
        }
    if (th.value(QLatin1String("window")).isDouble())
        window_ = th.value(QLatin1String("window")).toInt();

    title_->setText(tr("Trial %1 \u2013 %2, %3 since the first record").arg(trialId).arg(QString::fromStdString(trial->fieldName),
                                                                                      tr("%1 s").arg(decimal(duration_s_, 1))));
    ChartParts& pt = charts_[static_cast<std::size_t>(Chart::PTrash)];
    pt.key->setText(QStringLiteral("<b>%1</b> &nbsp; %2")
                        .arg(tr("p(trash)").toHtmlEscaped(),
                             tr("<span style='color:#1565c0'>\u2500</span> per frame (thin) &nbsp; \u2501 moving average of %1 (thick) &nbsp; "
                                "<span style='color:#b33c00'>\u254c</span> %2 frame is trash (dashed) &nbsp; "
                                "<span style='color:#c62828'>\u2012\u00b7</span> %3 pickup starts (dash-dot) &nbsp; "
                                "<span style='color:#c62828'>\u25b2</span> pickup trigger (detection)%4")
                                 .arg(window_)
                                 .arg(QLocale().toString(frameThreshold_, 'g', 3))
                                 .arg(QLocale().toString(triggerThreshold_, 'g', 3))
                                 .arg(thresholdsRecorded_ ? QString() : tr(" \u2013 thresholds not recorded: the paper's shown"))));
    frameThresholdLabel_->setText(tr("%1 frame is trash").arg(QLocale().toString(frameThreshold_, 'g', 3)));
    triggerThresholdLabel_->setText(tr("%1 pickup starts").arg(QLocale().toString(triggerThreshold_, 'g', 3)));
    cursor_us_ = origin_us_;
    from_s_ = 0;
    to_s_ = std::max(duration_s_, 1.0);
    rebuildSeries();
}

void ReviewPlotsPanel::setVisibleRange(double from_s, double to_s)
{
    const double end = std::max(duration_s_, 1.0);
    double width = std::clamp(to_s - from_s, 1.0, end);
    from_s = std::clamp(from_s, 0.0, end - width);
    from_s_ = from_s;
    to_s_ = from_s + width;
    rebuildSeries();
}

void ReviewPlotsPanel::showWholeTrial()
{
    setVisibleRange(0, std::max(duration_s_, 1.0));
}

void ReviewPlotsPanel::zoomAround(double t_s, double factor)
{
    const double width = (to_s_ - from_s_) * factor;
    const double f = (to_s_ > from_s_) ? (t_s - from_s_) / (to_s_ - from_s_) : 0.5;
    setVisibleRange(t_s - f * width, t_s - f * width + width);
}

void ReviewPlotsPanel::rebuildSeries()
{
    const auto thin = [&](const QString& name) { return decimateMinMax(samplesOf(name), from_s_, to_s_); };
    series_[QStringLiteral("speed")]->replace(thin(QStringLiteral("speed")));
    series_[QStringLiteral("fixLevel")]->replace(stepLine(samplesOf(QStringLiteral("fixLevel")), from_s_, to_s_));
    series_[QStringLiteral("hAcc")]->replace(thin(QStringLiteral("hAcc")));
    series_[QStringLiteral("crossTrack")]->replace(thin(QStringLiteral("crossTrack")));
    series_[QStringLiteral("pFrame")]->replace(thin(QStringLiteral("pFrame")));
    series_[QStringLiteral("pAverage")]->replace(thin(QStringLiteral("pAverage")));
    series_[QStringLiteral("loss")]->replace(thin(QStringLiteral("loss")));
    // Discrete markers are never thinned (a trigger or a round trip is an event).
    const auto inRange = [&](const QString& name) {
        QList<QPointF> out;
        for (const QPointF& p : samplesOf(name))
            if (p.x() >= from_s_ && p.x() <= to_s_)
                out.append(p);
        return out;
    };
    series_[QStringLiteral("triggers")]->replace(inRange(QStringLiteral("triggers")));
    series_[QStringLiteral("roundTrip")]->replace(inRange(QStringLiteral("roundTrip")));
    series_[QStringLiteral("frameThreshold")]->replace(QList<QPointF>{{from_s_, frameThreshold_}, {to_s_, frameThreshold_}});
    series_[QStringLiteral("triggerThreshold")]->replace(QList<QPointF>{{from_s_, triggerThreshold_}, {to_s_, triggerThreshold_}});

    // Round axis ends and ticks (0.1, 0.2, ...) read faster than the data's own extremes.
    speedAxis_->setRange(0.0, maxOf(samplesOf(QStringLiteral("speed")), 0.25) * 1.1);
    speedAxis_->applyNiceNumbers();
    const double xtMax = maxOf(samplesOf(QStringLiteral("crossTrack")), 0.05) * 1.1;
    crossTrackAxis_->setRange(-xtMax, xtMax);
    crossTrackAxis_->applyNiceNumbers();
    double accLo = 0.01, accHi = 1.0;
    for (const QPointF& p : samplesOf(QStringLiteral("hAcc"))) {
        accLo = std::min(accLo, p.y());
        accHi = std::max(accHi, p.y());
    }
    accuracyAxis_->setRange(std::pow(10.0, std::floor(std::log10(accLo))), std::pow(10.0, std::ceil(std::log10(accHi))));
    lossAxis_->setRange(0.0, std::max(10.0, maxOf(samplesOf(QStringLiteral("loss")), 0) * 1.1));
    lossAxis_->applyNiceNumbers();
    roundTripAxis_->setRange(0.0, std::max(100.0, maxOf(samplesOf(QStringLiteral("roundTrip")), 0) * 1.1));
    roundTripAxis_->applyNiceNumbers();
    for (ChartParts& c : charts_)
        c.time->setRange(from_s_, to_s_);

    const bool open = trialId_ != 0;
    setNote(Chart::Speed, !open ? tr("No trial open") : samplesOf(QStringLiteral("speed")).empty() ? tr("No positions recorded") : QString());
    setNote(Chart::Fix, !open                                               ? QString()
                        : samplesOf(QStringLiteral("fixLevel")).empty() ? tr("No fix type recorded (no GPS_RAW_INT)")
                                                                             : QString());
    setNote(Chart::CrossTrack, !open                                                 ? QString()
                               : samplesOf(QStringLiteral("crossTrack")).empty() ? tr("No cross-track error recorded (no NAV_CONTROLLER_OUTPUT)")
                                                                                      : QString());
    setNote(Chart::PTrash, !open ? QString() : samplesOf(QStringLiteral("pFrame")).empty() ? tr("No camera frames classified") : QString());
    setNote(Chart::Link, !open ? QString()
                         : samplesOf(QStringLiteral("loss")).empty() && samplesOf(QStringLiteral("roundTrip")).empty()
                             ? tr("No link statistics recorded")
                             : QString());
    rangeLabel_->setText(open ? tr("Showing %1\u2013%2 s").arg(decimal(from_s_, 0)).arg(decimal(to_s_, 0)) : QString());
    wholeTrial_->setEnabled(open && (from_s_ > 0 || to_s_ < std::max(duration_s_, 1.0)));
    placeOverlays();
    setCursorTime(cursor_us_);
}

void ReviewPlotsPanel::setNote(Chart chart, const QString& text)
{
    charts_[static_cast<std::size_t>(chart)].note->setText(text);
    charts_[static_cast<std::size_t>(chart)].note->setVisible(!text.isEmpty());
}

void ReviewPlotsPanel::placeOverlays()
{
    for (ChartParts& c : charts_) {
        const QRectF plot = c.chart->plotArea();
        const QRectF b = c.note->boundingRect();
        c.note->setPos(plot.center().x() - b.width() / 2, plot.center().y() - b.height() / 2);
    }
    const ChartParts& pt = charts_[static_cast<std::size_t>(Chart::PTrash)];
    const QRectF plot = pt.chart->plotArea();
    if (plot.isEmpty())
        return;
    // Right of the plot's start, just under its line: the frame label left, the trigger label
    // further right, so neither covers the other when the thresholds are close.
    double x = plot.left() + 6;
    for (auto [label, value] : {std::pair{frameThresholdLabel_, frameThreshold_}, std::pair{triggerThresholdLabel_, triggerThreshold_}}) {
        auto* box = static_cast<QGraphicsRectItem*>(label->parentItem());
        const QRectF b = label->boundingRect().adjusted(-3, -1, 3, 1);
        box->setRect(QRectF(QPointF(0, 0), b.size()));
        label->setPos(3, 1);
        box->setPos(x, plot.bottom() - value * plot.height() + 3);
        x += b.width() + 12;
    }
}

void ReviewPlotsPanel::setCursorTime(qint64 t_us)
{
    cursor_us_ = t_us;
    const double t = double(t_us - origin_us_) / 1e6;
    for (ChartParts& c : charts_)
        c.view->setCursor_s(t);
    updateReadout();
}

void ReviewPlotsPanel::updateReadout()
{
    if (trialId_ == 0) {
        readout_->setText(tr("Open a trial to see its plots."));
        return;
    }
    const double t = double(cursor_us_ - origin_us_) / 1e6;
    const auto at = [&](const char* name) { return sampleAtOrBefore(samplesOf(QLatin1String(name)), t); };
    const QString none = QStringLiteral("\u2013");
    QStringList parts;
    parts << tr("At %1 s").arg(decimal(t, 1));
    const auto speed = at("speed");
    parts << tr("speed %1 m/s").arg(speed ? decimal(speed->y(), 2) : none);
    const auto fix = at("fixLevel");
    const auto acc = at("hAcc");
    parts << tr("fix %1, accuracy %2 m")
                 .arg(fix ? fixLevelName(static_cast<FixLevel>(static_cast<int>(fix->y()))) : none,
                      acc ? decimal(acc->y(), 3) : none);
    const auto xt = at("crossTrack");
    parts << tr("cross-track %1 m").arg(xt ? decimal(xt->y(), 2) : none);
    const auto p = at("pFrame");
    const auto ma = at("pAverage");
    parts << tr("p(trash) %1, average %2").arg(p ? decimal(p->y(), 2) : none, ma ? decimal(ma->y(), 2) : none);
    const auto loss = at("loss");
    parts << tr("loss %1 %").arg(loss ? decimal(loss->y(), 1) : none);
    readout_->setText(parts.join(QStringLiteral(" \u00b7 ")));
}

QString ReviewPlotsPanel::readoutText() const
{
    return readout_->text();
}

} // namespace parkbot::ui::review
