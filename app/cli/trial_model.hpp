#pragma once
// `parkbot trial --model PATH|default|colour`: the simulated robot's classifier, checked here
// before the robot starts (one-line error) and passed on to parkbot-onboard --sim; and the
// trial's "model" (DESIGN.md §8) from what the robot reported in its model STATUSTEXT
// (docs/protocol.md "Model report").

#include "parkbot/perception/model_identity.hpp"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QJsonObject>
#include <QStringList>

#include <optional>

namespace parkbot::cli {

QCommandLineOption trialModelOption();

/// Checks --model (a simulated robot only: a robot on a link runs its own) and appends it to
/// the robot's arguments. Returns the identity the robot should report (nothing for a robot on
/// a link), or sets *error.
/// *frameThreshold: the model's frame threshold (its card's; 0.5 for colour), which the robot's
/// rule runs at (unchanged for a robot on a link).
std::optional<perception::ModelIdentity> applyTrialModel(const QCommandLineParser& parser, const QCommandLineOption& model,
                                                         bool simulated, QStringList* robotArguments, QString* error,
                                                         double* frameThreshold);

/// {"name","hash","reported"}: the robot's report when it came (with the full hash where it
/// matches the expected model), else the expected model (reported false), else name and hash null.
/// A report that contradicts the expected model wins, and *warning says so.
QJsonObject trialModelJson(const QStringList& statusTexts, const std::optional<perception::ModelIdentity>& expected,
                           QString* warning);

} // namespace parkbot::cli
