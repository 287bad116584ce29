#include "parkbot/ui/review/replay_clock.hpp"

#include <QRegularExpression>
#include <QString>

#include <algorithm>
#include <cmath>
#include <utility>

namespace parkbot::ui::review {

QString ReplayClock::formatOffset(qint64 offset_us, int decimals)
{
    const bool negative = offset_us < 0;
    const qint64 a = negative ? -offset_us : offset_us;
    const qint64 tenths = decimals > 0 ? (a / 100'000) % 10 : 0;
    const qint64 s = decimals > 0 ? a / 1'000'000 : (a + 500'000) / 1'000'000;
    const qint64 h = s / 3600, m = (s / 60) % 60, sec = s % 60;
    QString text = h > 0 ? QStringLiteral("%1:%2:%3").arg(h).arg(m, 2, 10, QLatin1Char('0')).arg(sec, 2, 10, QLatin1Char('0'))
                         : QStringLiteral("%1:%2").arg(m).arg(sec, 2, 10, QLatin1Char('0'));
    if (decimals > 0)
        text += QLatin1Char('.') + QString::number(tenths);
    return negative ? QLatin1Char('-') + text : text;
}

std::optional<qint64> ReplayClock::parseOffset(const QString& text)
{
    static const QRegularExpression re(QStringLiteral(R"(^\s*(?:(?:(\d+):)?(\d{1,2}):)?(\d+)(?:[.,](\d{1,6}))?\s*$)"));
    const QRegularExpressionMatch m = re.match(text);
    if (!m.hasMatch())
        return std::nullopt;
    const qint64 h = m.captured(1).toLongLong(), min = m.captured(2).toLongLong(), sec = m.captured(3).toLongLong();
    if ((m.capturedLength(2) > 0 && sec >= 60) || (m.capturedLength(1) > 0 && min >= 60))
        return std::nullopt; // 1:75 is a typo, not 2:15
    QString frac = m.captured(4);
    const qint64 frac_us = frac.isEmpty() ? 0 : frac.leftJustified(6, QLatin1Char('0')).toLongLong();
    return ((h * 60 + min) * 60 + sec) * 1'000'000 + frac_us;
}

ReplayClock::ReplayClock(QObject* parent)
    : QObject(parent)
{
    timer_.setInterval(kTick_ms);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &ReplayClock::tick);
}

void ReplayClock::setSpan(qint64 start_us, qint64 end_us)
{
    if (end_us < start_us)
        std::swap(start_us, end_us);
    pause();
    start_us_ = start_us;
    end_us_ = end_us;
    hasSpan_ = true;
    emit spanChanged(start_us_, end_us_);
    t_us_ = start_us_ - 1; // so that setTime emits even when the time equals the old one
    setTime(start_us_);
}

void ReplayClock::clearSpan()
{
    pause();
    hasSpan_ = false;
    start_us_ = end_us_ = t_us_ = 0;
    emit spanChanged(0, 0);
}

void ReplayClock::play()
{
    if (playing_ || !hasSpan_)
        return;
    if (t_us_ >= end_us_)
        setTime(start_us_); // play at the end starts again
    playing_ = true;
    carry_us_ = 0;
    wall_.start();
    lastWall_ns_ = 0;
    timer_.start();
    emit playingChanged(true);
}

void ReplayClock::pause()
{
    if (!playing_)
        return;
    tick(); // count the time since the last tick
    timer_.stop();
    playing_ = false;
    emit playingChanged(false);
}

void ReplayClock::togglePlay()
{
    if (playing_)
        pause();
    else
        play();
}

void ReplayClock::setSpeed(double speed)
{
    if (!std::isfinite(speed))
        return;
    speed = std::clamp(speed, kMinSpeed, kMaxSpeed);
    if (speed == speed_)
        return;
    if (playing_)
        tick(); // the time so far at the old speed
    speed_ = speed;
    emit speedChanged(speed_);
}

void ReplayClock::step(qint64 delta_us) { jumpTo(t_us_ + delta_us); }

void ReplayClock::jumpTo(qint64 t_us)
{
    if (!hasSpan_)
        return;
    setTime(std::clamp(t_us, start_us_, end_us_));
    if (playing_) {
        // From the new time on, count only wall time that passes after the jump.
        lastWall_ns_ = wall_.nsecsElapsed();
        carry_us_ = 0;
    }
}

void ReplayClock::tick()
{
    if (!playing_)
        return;
    const qint64 now_ns = wall_.nsecsElapsed();
    const double advance_us = double(now_ns - lastWall_ns_) / 1000.0 * speed_ + carry_us_;
    lastWall_ns_ = now_ns;
    const double whole = std::floor(advance_us);
    carry_us_ = advance_us - whole;
    const qint64 next = t_us_ + static_cast<qint64>(whole);
    if (next >= end_us_) {
        setTime(end_us_);
        timer_.stop();
        playing_ = false;
        emit playingChanged(false);
        return;
    }
    setTime(next);
}

void ReplayClock::setTime(qint64 t_us)
{
    if (t_us == t_us_)
        return;
    t_us_ = t_us;
    emit timeChanged(t_us_);
}

} // namespace parkbot::ui::review
