#pragma once
// The classifier options shared by `parkbot classify` and `parkbot evaluate`:
//   --model M            a model file (its card beside it), "default" (the shipped model) or "colour"
//   --tiling G[:CROP]    also G x G overlapping crops (side CROP of the frame, default 0.6); p = max; 0: off
//   --shadow-norm MODE   none | luminance (frame_preprocessing.hpp)
//   --threads N          OpenCV threads (default 1: the robot's one core)
// A model's card may switch tiling or shadow normalisation on; the options override it.

#include "parkbot/perception/classifier_factory.hpp"

#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>

#include <optional>

namespace parkbot::cli {

struct ClassifierOptions {
    QCommandLineOption model{QStringLiteral("model"),
                             QStringLiteral("A model file (.onnx with its .card.json beside it), \"default\" (the shipped "
                                            "model) or \"colour\" (the colour classifier)."),
                             QStringLiteral("M")};
    QCommandLineOption tiling{QStringLiteral("tiling"),
                              QStringLiteral("ONNX models: also classify GRID x GRID overlapping crops of side CROP (share "
                                             "of the frame, default 0.6) and take the largest p; 0 turns it off."),
                              QStringLiteral("GRID[:CROP]")};
    QCommandLineOption shadow{QStringLiteral("shadow-norm"),
                              QStringLiteral("ONNX models: shadow normalisation before the network, none or luminance."),
                              QStringLiteral("MODE")};
    QCommandLineOption threads{QStringLiteral("threads"),
                               QStringLiteral("OpenCV threads for the network (default 1, as on the robot)."),
                               QStringLiteral("N"), QStringLiteral("1")};
    void addTo(QCommandLineParser& parser) const { parser.addOptions({model, tiling, shadow, threads}); }
};

struct BuiltClassifier {
    perception::LoadedClassifier loaded;
    double threshold = 0.5; ///< the card's calibrated threshold (0.5 for colour)
    QString preprocessing;  ///< "tiling 2x0.60, shadow luminance" or "none"
};

/// Builds what the options name; on a bad option or a model that cannot load returns nothing
/// and sets *error (one line).
std::optional<BuiltClassifier> buildClassifier(const QCommandLineParser& parser, const ClassifierOptions& o,
                                               QString* error);

/// {"name","hash"} of a model (hash null for the colour classifier).
QJsonObject modelJson(const perception::ModelIdentity& model);

} // namespace parkbot::cli
