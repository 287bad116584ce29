#pragma once
// The classifier parkbot-onboard runs (--model PATH|default|colour), loaded and checked once at
// boot: a model that cannot load stops the daemon with its one-line error before anything
// moves. The runners build a new Autonomy when a plan is adopted, and each needs a classifier of
// its own: make() gives a fresh one from the bytes read at boot (the file may change meanwhile;
// the identity reported is the one that runs).

#include "parkbot/perception/classifier.hpp"
#include "parkbot/perception/decision_rule.hpp"
#include "parkbot/perception/model_card.hpp"
#include "parkbot/perception/model_identity.hpp"

#include <QString>
#include <QStringList>

#include <memory>
#include <string>

namespace parkbot::onboard {

class OnboardClassifier {
public:
    /// Throws parkbot::Error (one line) when spec names no usable model.
    explicit OnboardClassifier(const QString& spec);
    std::unique_ptr<perception::Classifier> make() const;
    const perception::ModelIdentity& identity() const { return identity_; }
    /// "model parkbot-default sha256:0123456789abcdef": the STATUSTEXT the station records (docs/protocol.md).
    QString statusText() const { return QString::fromStdString(perception::modelStatusText(identity_)); }
    /// The paper's rule at this classifier's frame threshold: a learned model's card threshold
    /// (calibrated on val, the operating point `parkbot evaluate` reports), 0.5 for colour.
    perception::DecisionParameters decision() const;
    /// The model's STATUSTEXT and the rule's ("rule p>=0.620 avg>0.90 of 10"), sent at boot and arming.
    QStringList reports() const
    {
        return {statusText(), QString::fromStdString(perception::ruleStatusText(decision()))};
    }

private:
    perception::ModelIdentity identity_;
    std::string path_;      ///< empty: the colour classifier
    std::string onnxBytes_; ///< the model as read at boot
    perception::ModelCard card_;
    double frameThreshold_ = 0.5;
};

} // namespace parkbot::onboard
