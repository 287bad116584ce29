#include "parkbot/perception/decision_rule.hpp"

#include <cstdio>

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

std::string ruleStatusText(const DecisionParameters& p)
{
    char text[64];
    std::snprintf(text, sizeof text, "rule p>=%.3f avg>%.2f of %d", p.frameThreshold, p.triggerAbove, p.window);
    return text;
}

std::optional<DecisionParameters> parseRuleStatusText(const std::string& text)
{
    DecisionParameters p;
    int used = 0;
    if (std::sscanf(text.c_str(), "rule p>=%lf avg>%lf of %d%n", &p.frameThreshold, &p.triggerAbove, &p.window, &used) != 3 ||
        used != static_cast<int>(text.size()))
        return std::nullopt;
    if (!(p.frameThreshold > 0 && p.frameThreshold <= 1) || !(p.triggerAbove >= 0 && p.triggerAbove < 1) || p.window < 1)
        return std::nullopt;
    return p;
}

} // namespace parkbot::perception
