#pragma once
// The replay's time (QtCore): the trial's span [start_us, end_us] in µs since the UNIX epoch
// (UTC, the records' t_us), the current time, play / pause and a speed of 0.1x to 50x.
// Playing advances by the wall time actually elapsed between ticks (QElapsedTimer) times the
// speed, so a late or skipped timer tick never slows the replay down; the tick only decides
// how often timeChanged() is emitted (about 60 Hz). Playing stops at the end.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <optional>

namespace parkbot::ui::review {

class ReplayClock : public QObject {
    Q_OBJECT
public:
    static constexpr double kMinSpeed = 0.1;
    static constexpr double kMaxSpeed = 50.0;
    static constexpr int kTick_ms = 16;
    static constexpr qint64 kStep_us = 1'000'000;      ///< arrow keys
    static constexpr qint64 kLargeStep_us = 10'000'000; ///< Shift + arrow keys

    explicit ReplayClock(QObject* parent = nullptr);

    qint64 start_us() const { return start_us_; }
    qint64 end_us() const { return end_us_; }
    qint64 time_us() const { return t_us_; }
    /// Seconds since the start of the span.
    double elapsed_s() const { return double(t_us_ - start_us_) / 1e6; }
    bool isPlaying() const { return playing_; }
    double speed() const { return speed_; }
    bool hasSpan() const { return hasSpan_; }

    /// An offset from the start as m:ss or h:mm:ss, with `decimals` (0 or 1) tenths of seconds.
    static QString formatOffset(qint64 offset_us, int decimals = 0);
    /// The jump-to-time field's text as an offset, µs: "h:mm:ss", "m:ss", "ss" (each may end in
    /// ".f"); nullopt when it is none of these.
    static std::optional<qint64> parseOffset(const QString& text);

    /// A new span: pauses and puts the time at its start. end_us < start_us is swapped.
    void setSpan(qint64 start_us, qint64 end_us);
    /// No trial: pauses, the span becomes empty.
    void clearSpan();

public slots:
    void play();
    void pause();
    void togglePlay();
    /// Clamped to [kMinSpeed, kMaxSpeed]; non-finite values are ignored.
    void setSpeed(double speed);
    /// Moves by delta_us (negative: back), clamped to the span.
    void step(qint64 delta_us);
    /// Moves to t_us, clamped to the span (the time changes even while playing).
    void jumpTo(qint64 t_us);
    void jumpToStart() { jumpTo(start_us_); }
    void jumpToEnd() { jumpTo(end_us_); }

signals:
    void timeChanged(qint64 t_us);
    void playingChanged(bool playing);
    void speedChanged(double speed);
    void spanChanged(qint64 start_us, qint64 end_us);

private:
    void tick();
    void setTime(qint64 t_us);

    QTimer timer_;
    QElapsedTimer wall_;
    qint64 lastWall_ns_ = 0;
    double carry_us_ = 0; ///< sub-microsecond remainder of the advance (slow speeds)
    qint64 start_us_ = 0, end_us_ = 0, t_us_ = 0;
    bool hasSpan_ = false;
    bool playing_ = false;
    double speed_ = 1.0;
};

} // namespace parkbot::ui::review
