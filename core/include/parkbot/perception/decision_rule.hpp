#pragma once
// The paper's rule from frame probabilities to a pickup: a frame counts as trash when
// p >= 0.5; a pickup starts when the moving average of the last 10 frame decisions exceeds
// 0.9. After a pickup the rule is quiet for a cooldown so the same item does not trigger
// twice. All numbers are parameters.

#include "parkbot/core_export.hpp"

#include <deque>
#include <optional>
#include <string>

namespace parkbot::perception {

struct DecisionParameters {
    double frameThreshold = 0.5; ///< p(trash) at or above which a frame counts as trash
    int window = 10;             ///< frames in the moving average
    double triggerAbove = 0.9;   ///< moving average above which a pickup starts
    double cooldown_s = 3.0;     ///< no new trigger this long after one
    bool operator==(const DecisionParameters&) const = default;
};

struct FrameDecision {
    bool frameIsTrash = false;
    double movingAverage = 0.0; ///< share of trash frames among the last `window`
    bool trigger = false;       ///< start a pickup now
};

/// "rule p>=0.620 avg>0.90 of 10": the STATUSTEXT in which the robot names the rule it runs
/// (docs/protocol.md "Model report"), so the station records the thresholds the robot used.
PARKBOT_CORE_EXPORT std::string ruleStatusText(const DecisionParameters& p);
/// The parameters of such a text (cooldown the default); nothing for any other text.
PARKBOT_CORE_EXPORT std::optional<DecisionParameters> parseRuleStatusText(const std::string& text);

class PARKBOT_CORE_EXPORT TrashDecisionRule {
public:
    /// Throws parkbot::Error for parameters outside their ranges (named in the message).
    explicit TrashDecisionRule(const DecisionParameters& parameters = {});
    /// One frame's probability at robot time t_s.
    FrameDecision addFrame(double t_s, double pTrash);
    /// Forget the window (after a pickup, a pause, or a jump in position).
    void reset();
    const DecisionParameters& parameters() const { return p_; }

private:
    DecisionParameters p_;
    std::deque<bool> window_;
    int trashInWindow_ = 0;
    double lastTrigger_s_ = -1e18;
};

} // namespace parkbot::perception
