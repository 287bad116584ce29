#pragma once
// The decision thresholds recorded with a trial (trials.thresholds_json, `parkbot trial --json`'s
// "rule"): the paper's rule as the robot ran it, {"frame_p","moving_average","window"}.

#include "parkbot/perception/decision_rule.hpp"

#include <QJsonObject>

namespace parkbot::records {

inline QJsonObject thresholdsObject(const perception::DecisionParameters& d)
{
    return {{QStringLiteral("frame_p"), d.frameThreshold},
            {QStringLiteral("moving_average"), d.triggerAbove},
            {QStringLiteral("window"), d.window}};
}

} // namespace parkbot::records
