#include "parkbot/perception/decision_rule.hpp"

#include "parkbot/core/error.hpp"

#include <string>

namespace parkbot::perception {

TrashDecisionRule::TrashDecisionRule(const DecisionParameters& parameters)
    : p_(parameters)
{
    if (!(p_.frameThreshold > 0.0 && p_.frameThreshold <= 1.0))
        throw Error("decision rule: frame threshold " + std::to_string(p_.frameThreshold) + " must be in (0, 1]");
    if (p_.window < 1 || p_.window > 1000)
        throw Error("decision rule: window " + std::to_string(p_.window) + " must be 1..1000 frames");
    if (!(p_.triggerAbove >= 0.0 && p_.triggerAbove < 1.0))
        throw Error("decision rule: trigger level " + std::to_string(p_.triggerAbove) + " must be in [0, 1)");
    if (!(p_.cooldown_s >= 0.0))
        throw Error("decision rule: cooldown must be >= 0 s");
}

FrameDecision TrashDecisionRule::addFrame(double t_s, double pTrash)
{
    FrameDecision d;
    d.frameIsTrash = pTrash >= p_.frameThreshold;
    window_.push_back(d.frameIsTrash);
    trashInWindow_ += d.frameIsTrash ? 1 : 0;
    if (static_cast<int>(window_.size()) > p_.window) {
        trashInWindow_ -= window_.front() ? 1 : 0;
        window_.pop_front();
    }
    // The average is over a full window only: 1 trash frame out of 1 is not 100 %.
    d.movingAverage = double(trashInWindow_) / double(p_.window);
    if (d.movingAverage > p_.triggerAbove && t_s - lastTrigger_s_ >= p_.cooldown_s) {
        d.trigger = true;
        lastTrigger_s_ = t_s;
        reset();
    }
    return d;
}

void TrashDecisionRule::reset()
{
    window_.clear();
    trashInWindow_ = 0;
}

} // namespace parkbot::perception
