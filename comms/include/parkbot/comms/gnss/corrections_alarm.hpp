#pragma once
// The "corrections stopped" alarm with debounce (no Qt; time passed in, seconds on any
// monotonic clock, so tests drive it with a fake clock). It raises once no correction data has
// arrived for raiseAfter_s, and clears only after clearAfter_s of steady data (no gap longer
// than steadyGap_s): a stream that flaps near trees raises one alarm, not one per gap.

#include <cstdint>

namespace parkbot::gnss {

class CorrectionsAlarm {
public:
    struct Options {
        double raiseAfter_s = 5.0;  ///< silence before the alarm raises
        double clearAfter_s = 10.0; ///< steady data before a raised alarm clears
        double steadyGap_s = 2.0;   ///< a longer gap restarts the steady count
    };
    CorrectionsAlarm() : CorrectionsAlarm(Options{}) {}
    explicit CorrectionsAlarm(Options options) : o_(options) {}

    /// Starts watching at now_s (a connection was made): silence counts from here.
    void arm(double now_s);
    /// Stops watching (disconnected on purpose): the alarm clears at once.
    void disarm();
    /// Correction data arrived at now_s.
    void onData(double now_s);
    /// Re-evaluates at now_s; true when the raised state changed (raised() tells which way).
    bool update(double now_s);

    bool armed() const { return armed_; }
    bool raised() const { return raised_; }
    /// How many times the alarm has raised since construction.
    std::uint64_t raises() const { return raises_; }
    /// Seconds since the last data (or since arm() when none came yet); 0 when disarmed.
    double silence_s(double now_s) const { return armed_ ? now_s - lastData_s_ : 0.0; }
    /// While raised: seconds of steady data so far (0 when the data has not resumed).
    double steady_s(double now_s) const;
    const Options& options() const { return o_; }

private:
    Options o_;
    bool armed_ = false, raised_ = false;
    double lastData_s_ = 0;
    double steadySince_s_ = -1; ///< start of the current steady run while raised; -1: none
    std::uint64_t raises_ = 0;
};

} // namespace parkbot::gnss
