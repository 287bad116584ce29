#include "parkbot/comms/gnss/corrections_alarm.hpp"

namespace parkbot::gnss {

void CorrectionsAlarm::arm(double now_s)
{
    armed_ = true;
    lastData_s_ = now_s;
    steadySince_s_ = -1;
}

void CorrectionsAlarm::disarm()
{
    armed_ = false;
    raised_ = false;
    steadySince_s_ = -1;
}

void CorrectionsAlarm::onData(double now_s)
{
    if (!armed_)
        return;
    if (raised_ && (steadySince_s_ < 0 || now_s - lastData_s_ > o_.steadyGap_s))
        steadySince_s_ = now_s; // data (re)started after a gap: the steady run starts here
    lastData_s_ = now_s;
}

double CorrectionsAlarm::steady_s(double now_s) const
{
    return raised_ && steadySince_s_ >= 0 ? now_s - steadySince_s_ : 0.0;
}

bool CorrectionsAlarm::update(double now_s)
{
    if (!armed_)
        return false;
    const double silence = now_s - lastData_s_;
    if (!raised_) {
        if (silence < o_.raiseAfter_s)
            return false;
        raised_ = true;
        ++raises_;
        steadySince_s_ = -1;
        return true;
    }
    if (silence > o_.steadyGap_s) {
        steadySince_s_ = -1; // the data stopped again: the steady count starts over
        return false;
    }
    if (steadySince_s_ >= 0 && now_s - steadySince_s_ >= o_.clearAfter_s) {
        raised_ = false;
        steadySince_s_ = -1;
        return true;
    }
    return false;
}

} // namespace parkbot::gnss
