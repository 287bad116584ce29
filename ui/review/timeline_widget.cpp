#include "parkbot/ui/review/timeline_widget.hpp"

#include "parkbot/ui/review/replay_clock.hpp"

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>
#include <array>
#include <cmath>

#include <vector>

namespace parkbot::ui::review {

namespace {

constexpr int kTop_px = 4;
constexpr int kRightMargin_px = 14;

constexpr std::array<TimelineEventKind, kTimelineEventKindCount> kKinds{
    TimelineEventKind::Command,      TimelineEventKind::State,    TimelineEventKind::Detection,
    TimelineEventKind::Pickup,       TimelineEventKind::LinkDrop, TimelineEventKind::GeofenceHold,
    TimelineEventKind::Message,
};

QColor fillOf(TimelineEventKind kind)
{
    // Light fills so the black letter stays readable; the shape and letter carry the kind.
    switch (kind) {
    case TimelineEventKind::Command: return QColor(0x9e, 0xca, 0xe1);
    case TimelineEventKind::State: return QColor(0xa1, 0xd9, 0x9b);
    case TimelineEventKind::Detection: return QColor(0xff, 0xd9, 0x2f);
    case TimelineEventKind::Pickup: return QColor(0xca, 0xb2, 0xd6);
    case TimelineEventKind::LinkDrop: return QColor(0xfd, 0xae, 0x6b);
    case TimelineEventKind::GeofenceHold: return QColor(0xfb, 0x8a, 0x72);
    case TimelineEventKind::Message: return QColor(0xd9, 0xd9, 0xd9);
    }
    return Qt::white;
}

QPolygonF regular(const QRectF& box, int corners, double rotation_deg)
{
    QPolygonF poly;
    const QPointF c = box.center();
    const double r = box.width() / 2.0;
    for (int i = 0; i < corners; ++i) {
        const double a = (rotation_deg + 360.0 * i / corners) * M_PI / 180.0;
        poly << QPointF(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
    }
    return poly;
}

/// A step of the axis (seconds) whose labels are at least minPx apart.
double axisStep_s(double span_s, double width_px, double minPx)
{
    static constexpr double kSteps[] = {1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 14400};
    for (double s : kSteps)
        if (width_px * s / std::max(span_s, 1e-6) >= minPx)
            return s;
    return 14400;
}

} // namespace

void paintTimelineMarker(QPainter& painter, TimelineEventKind kind, const QRectF& box)
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(Qt::black, 1.4));
    painter.setBrush(fillOf(kind));
    QRectF letterBox = box;
    switch (kind) {
    case TimelineEventKind::Command:
        painter.drawRect(box.adjusted(1, 1, -1, -1));
        break;
    case TimelineEventKind::State:
        painter.drawEllipse(box.adjusted(0.5, 0.5, -0.5, -0.5));
        break;
    case TimelineEventKind::Detection:
        painter.drawPolygon(QPolygonF{{box.center().x(), box.top()}, box.bottomRight(), box.bottomLeft()});
        letterBox = box.adjusted(0, box.height() * 0.25, 0, 0);
        break;
    case TimelineEventKind::Pickup:
        painter.drawPolygon(regular(box, 4, -90));
        break;
    case TimelineEventKind::LinkDrop:
        painter.drawPolygon(QPolygonF{box.topLeft(), box.topRight(), {box.center().x(), box.bottom()}});
        letterBox = box.adjusted(0, 0, 0, -box.height() * 0.25);
        break;
    case TimelineEventKind::GeofenceHold:
        painter.drawPolygon(regular(box, 8, 22.5));
        break;
    case TimelineEventKind::Message:
        painter.drawPolygon(regular(box, 6, 0));
        break;
    }
    QFont f = painter.font();
    f.setBold(true);
    f.setPixelSize(std::max(8, int(box.height() * 0.6)));
    painter.setFont(f);
    painter.setPen(Qt::black);
    painter.drawText(letterBox, Qt::AlignCenter, QString(TimelineEvents::kindLetter(kind)));
    painter.restore();
}

TimelineWidget::TimelineWidget(QWidget* parent)
    : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMouseTracking(true);
    setAccessibleName(tr("Replay timeline"));
    setToolTip(tr("Click or drag to seek; click an event marker to jump to it.\n"
                  "Space: play or pause · Left/Right: 1 s · Shift+Left/Right: 10 s · Home/End"));
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void TimelineWidget::setClock(ReplayClock* clock)
{
    if (clock_)
        disconnect(clock_, nullptr, this, nullptr);
    clock_ = clock;
    if (clock_) {
        connect(clock_, &ReplayClock::timeChanged, this, qOverload<>(&QWidget::update));
        connect(clock_, &ReplayClock::spanChanged, this, qOverload<>(&QWidget::update));
    }
    update();
}

void TimelineWidget::setEvents(std::vector<TimelineEvent> events)
{
    events_ = std::move(events);
    std::stable_sort(events_.begin(), events_.end(), [](const auto& a, const auto& b) { return a.t_us < b.t_us; });
    update();
}

int TimelineWidget::gutterWidth() const
{
    const QFontMetrics fm(font());
    int w = 0;
    for (TimelineEventKind k : kKinds)
        w = std::max(w, fm.horizontalAdvance(TimelineEvents::kindName(k)));
    return 8 + kMarker_px + 6 + w + 10;
}

int TimelineWidget::trackLeft() const { return gutterWidth(); }
int TimelineWidget::trackRight() const { return std::max(trackLeft() + 1, width() - kRightMargin_px); }
qint64 TimelineWidget::spanStart() const { return clock_ ? clock_->start_us() : 0; }
qint64 TimelineWidget::spanEnd() const { return clock_ ? clock_->end_us() : 0; }

int TimelineWidget::xForTime(qint64 t_us) const
{
    const qint64 a = spanStart(), b = spanEnd();
    if (b <= a)
        return trackLeft();
    const double f = std::clamp(double(t_us - a) / double(b - a), 0.0, 1.0);
    return trackLeft() + int(std::lround(f * (trackRight() - trackLeft())));
}

qint64 TimelineWidget::timeAtX(int x) const
{
    const qint64 a = spanStart(), b = spanEnd();
    const double f = std::clamp(double(x - trackLeft()) / double(trackRight() - trackLeft()), 0.0, 1.0);
    return a + static_cast<qint64>(std::llround(f * double(b - a)));
}

QRect TimelineWidget::laneRect(TimelineEventKind kind) const
{
    const int i = static_cast<int>(kind);
    return QRect(0, kTop_px + i * kLane_px, width(), kLane_px);
}

std::optional<TimelineEvent> TimelineWidget::eventAt(QPoint pos) const
{
    std::optional<TimelineEvent> best;
    int bestDx = kSnap_px + 1;
    for (TimelineEventKind k : kKinds) {
        if (!laneRect(k).contains(pos))
            continue;
        for (const TimelineEvent& e : events_) {
            if (e.kind != k)
                continue;
            const int dx = std::abs(xForTime(e.t_us) - pos.x());
            if (dx < bestDx) {
                bestDx = dx;
                best = e;
            }
        }
    }
    return best;
}

QSize TimelineWidget::sizeHint() const { return {800, kTop_px + kTimelineEventKindCount * kLane_px + kAxis_px + 4}; }
QSize TimelineWidget::minimumSizeHint() const { return {gutterWidth() + 200, sizeHint().height()}; }

void TimelineWidget::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    paintLanes(p);
    paintAxis(p);
    paintCursor(p);
    if (hasFocus()) {
        p.setPen(QPen(Qt::black, 2, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawRect(rect().adjusted(1, 1, -1, -1));
    }
}

void TimelineWidget::paintLanes(QPainter& p) const
{
    const int left = trackLeft(), right = trackRight();
    const bool hasSpan = clock_ && clock_->hasSpan();
    // The part already played, shaded (the cursor line marks the time itself).
    if (hasSpan) {
        const QRect lanes(left, kTop_px, xForTime(clock_->time_us()) - left, kTimelineEventKindCount * kLane_px);
        p.fillRect(lanes, QColor(0xde, 0xeb, 0xf7));
    }
    for (TimelineEventKind k : kKinds) {
        const QRect lane = laneRect(k);
        if (static_cast<int>(k) % 2 == 1)
            p.fillRect(QRect(0, lane.top(), left, lane.height()), QColor(0xf0, 0xf0, 0xf0));
        p.setPen(QColor(0xc8, 0xc8, 0xc8));
        p.drawLine(left, lane.bottom(), right, lane.bottom());
        const QRectF icon(8, lane.top() + (kLane_px - kMarker_px) / 2.0, kMarker_px, kMarker_px);
        paintTimelineMarker(p, k, icon);
        p.setPen(Qt::black);
        p.drawText(QRect(int(icon.right()) + 6, lane.top(), left - int(icon.right()) - 8, lane.height()),
                   Qt::AlignLeft | Qt::AlignVCenter, TimelineEvents::kindName(k));
        if (!hasSpan)
            continue;
        // One marker per cluster: markers never overlap (the tooltip lists every event there),
        // and one that stands for several says how many (it read as one event).
        for (const auto& [x, n] : markerClusters(k)) {
            const QRectF box(x - kMarker_px / 2.0, lane.top() + (kLane_px - kMarker_px) / 2.0, kMarker_px, kMarker_px);
            paintTimelineMarker(p, k, box);
            if (n > 1)
                paintClusterCount(p, box, n);
        }
    }
    p.setPen(QPen(Qt::black, 1));
    p.drawLine(left, kTop_px, left, kTop_px + kTimelineEventKindCount * kLane_px);
}

std::vector<std::pair<int, int>> TimelineWidget::markerClusters(TimelineEventKind kind) const
{
    std::vector<std::pair<int, int>> clusters;
    if (!clock_ || !clock_->hasSpan())
        return clusters;
    for (const TimelineEvent& e : events_) {
        if (e.kind != kind)
            continue;
        const int x = xForTime(e.t_us);
        // A cluster of several wears a count badge at its right: the next marker keeps clear of it.
        const int reach = kMarker_px + 1 + (!clusters.empty() && clusters.back().second > 1 ? kBadgeReach_px : 0);
        if (!clusters.empty() && x - clusters.back().first < reach)
            ++clusters.back().second;
        else
            clusters.emplace_back(x, 1);
    }
    return clusters;
}

void TimelineWidget::paintClusterCount(QPainter& p, const QRectF& marker, int events) const
{
    const QString text = events > 99 ? QStringLiteral("99+") : QString::number(events);
    QFont f = font();
    f.setPixelSize(10);
    f.setBold(true);
    const QFontMetrics m(f);
    const QRectF badge(marker.right() - 5, marker.top() - 3, m.horizontalAdvance(text) + 4, m.height());
    p.save();
    p.setFont(f);
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(Qt::white);
    p.drawRoundedRect(badge, 3, 3);
    p.drawText(badge, Qt::AlignCenter, text);
    p.restore();
}

void TimelineWidget::paintAxis(QPainter& p) const
{
    const int left = trackLeft(), right = trackRight();
    const int y = kTop_px + kTimelineEventKindCount * kLane_px;
    p.setPen(QPen(Qt::black, 2));
    p.drawLine(left, y, right, y);
    if (!clock_ || !clock_->hasSpan()) {
        p.drawText(QRect(left, y, right - left, kAxis_px), Qt::AlignCenter, tr("No trial open"));
        return;
    }
    const QFontMetrics fm(font());
    const double span_s = double(spanEnd() - spanStart()) / 1e6;
    const int labelWidth = fm.horizontalAdvance(QStringLiteral("0:00:00")) + 24;
    const double step = axisStep_s(span_s, right - left, labelWidth);
    p.setPen(Qt::black);
    for (double s = 0; s <= span_s + 1e-9; s += step) {
        const int x = xForTime(spanStart() + static_cast<qint64>(s * 1e6));
        p.drawLine(x, y, x, y + 6);
        const QString label = ReplayClock::formatOffset(static_cast<qint64>(s * 1e6));
        const int w = fm.horizontalAdvance(label);
        // Keep every label whole inside the widget.
        const int lx = std::clamp(x - w / 2, 2, width() - w - 2);
        p.drawText(QRect(lx, y + 7, w + 2, fm.height()), Qt::AlignLeft | Qt::AlignTop, label);
    }
}

void TimelineWidget::paintCursor(QPainter& p) const
{
    if (!clock_ || !clock_->hasSpan())
        return;
    const int x = xForTime(clock_->time_us());
    const int bottom = kTop_px + kTimelineEventKindCount * kLane_px + 8;
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(Qt::white, 5));
    p.drawLine(x, kTop_px, x, bottom);
    p.setPen(QPen(Qt::black, 3));
    p.drawLine(x, kTop_px, x, bottom);
    // A handle at the top: the cursor stays findable among the markers.
    p.setPen(QPen(Qt::white, 1));
    p.setBrush(Qt::black);
    p.drawPolygon(QPolygonF{{x - 7.0, 0.0}, {x + 7.0, 0.0}, {double(x), 9.0}});
}

void TimelineWidget::seek(qint64 t_us)
{
    if (clock_)
        clock_->jumpTo(t_us);
    emit seekRequested(t_us);
}

void TimelineWidget::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton || !clock_ || !clock_->hasSpan()) {
        QWidget::mousePressEvent(event);
        return;
    }
    const QPoint pos = event->position().toPoint();
    if (const auto e = eventAt(pos)) {
        seek(e->t_us);
        dragging_ = false;
    } else {
        seek(timeAtX(pos.x()));
        dragging_ = true;
    }
    event->accept();
}

void TimelineWidget::mouseMoveEvent(QMouseEvent* event)
{
    if (dragging_ && (event->buttons() & Qt::LeftButton))
        seek(timeAtX(event->position().toPoint().x()));
    QWidget::mouseMoveEvent(event);
}

void TimelineWidget::mouseReleaseEvent(QMouseEvent* event)
{
    dragging_ = false;
    QWidget::mouseReleaseEvent(event);
}

void TimelineWidget::keyPressEvent(QKeyEvent* event)
{
    if (!clock_) {
        QWidget::keyPressEvent(event);
        return;
    }
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    const qint64 step = shift ? ReplayClock::kLargeStep_us : ReplayClock::kStep_us;
    switch (event->key()) {
    case Qt::Key_Space: clock_->togglePlay(); break;
    case Qt::Key_Left: clock_->step(-step); break;
    case Qt::Key_Right: clock_->step(step); break;
    case Qt::Key_Home: clock_->jumpToStart(); break;
    case Qt::Key_End: clock_->jumpToEnd(); break;
    default: QWidget::keyPressEvent(event); return;
    }
    event->accept();
}

QString TimelineWidget::eventsTooltip(QPoint pos) const
{
    if (!clock_ || !clock_->hasSpan())
        return {};
    const qint64 t0 = spanStart();
    for (TimelineEventKind k : kKinds) {
        if (!laneRect(k).contains(pos))
            continue;
        QStringList lines;
        int more = 0;
        for (const TimelineEvent& e : events_) {
            if (e.kind != k || std::abs(xForTime(e.t_us) - pos.x()) > kSnap_px)
                continue;
            if (lines.size() < 8)
                lines << tr("%1  %2").arg(ReplayClock::formatOffset(e.t_us - t0, 1), e.text.toHtmlEscaped());
            else
                ++more;
        }
        if (more > 0)
            lines << tr("... and %n more", nullptr, more);
        if (!lines.isEmpty())
            return QStringLiteral("<b>%1</b><br>%2").arg(TimelineEvents::kindName(k).toHtmlEscaped(), lines.join(QStringLiteral("<br>")));
    }
    if (pos.x() >= trackLeft())
        return tr("%1 — click to go there").arg(ReplayClock::formatOffset(timeAtX(pos.x()) - t0, 1));
    return {};
}

bool TimelineWidget::event(QEvent* event)
{
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const QString text = eventsTooltip(help->pos());
        QToolTip::showText(help->globalPos(), text.isEmpty() ? toolTip() : text, this);
        return true;
    }
    return QWidget::event(event);
}

} // namespace parkbot::ui::review
