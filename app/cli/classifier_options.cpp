#include "classifier_options.hpp"

#include "cli_support.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/perception/onnx_classifier.hpp"

#include <opencv2/core/utility.hpp>

namespace parkbot::cli {

std::optional<BuiltClassifier> buildClassifier(const QCommandLineParser& parser, const ClassifierOptions& o,
                                               QString* error)
{
    if (!parser.isSet(o.model) || parser.value(o.model).isEmpty()) {
        *error = QStringLiteral("--model M is required (a model file, \"default\" or \"colour\")");
        return std::nullopt;
    }
    bool ok = false;
    const int threads = parser.value(o.threads).toInt(&ok);
    if (!ok || threads < 1 || threads > 256) {
        *error = QStringLiteral("--threads: '%1' is not a count from 1 to 256").arg(parser.value(o.threads));
        return std::nullopt;
    }
    std::optional<perception::TilingOptions> tiling;
    if (parser.isSet(o.tiling)) {
        const QStringList parts = parser.value(o.tiling).split(QLatin1Char(':'));
        perception::TilingOptions t;
        bool okGrid = false, okCrop = true;
        t.grid = parts[0].toInt(&okGrid);
        if (parts.size() == 2)
            t.crop = toFiniteDouble(parts[1], &okCrop);
        if (parts.size() > 2 || !okGrid || !okCrop || t.grid < 0 || t.grid > 8 || !(t.crop > 0.05 && t.crop < 1.0)) {
            *error = QStringLiteral("--tiling: '%1' is not GRID[:CROP] (GRID 0..8, CROP in (0.05, 1))")
                         .arg(parser.value(o.tiling));
            return std::nullopt;
        }
        tiling = t;
    }
    std::optional<perception::ShadowNormalisation> shadow;
    if (parser.isSet(o.shadow)) {
        const QString mode = parser.value(o.shadow);
        if (mode == QLatin1String("none"))
            shadow = perception::ShadowNormalisation::None;
        else if (mode == QLatin1String("luminance"))
            shadow = perception::ShadowNormalisation::Luminance;
        else {
            *error = QStringLiteral("--shadow-norm: '%1' is neither none nor luminance").arg(mode);
            return std::nullopt;
        }
    }
    cv::setNumThreads(threads);
    BuiltClassifier built;
    try {
        built.loaded = perception::makeClassifier(parser.value(o.model).toStdString());
    } catch (const Error& e) {
        *error = QString::fromUtf8(e.what());
        return std::nullopt;
    }
    auto* onnx = dynamic_cast<perception::OnnxClassifier*>(built.loaded.classifier.get());
    if (!onnx) {
        if (tiling || shadow) {
            *error = QStringLiteral("--tiling and --shadow-norm apply to ONNX models, not to the colour classifier");
            return std::nullopt;
        }
        built.preprocessing = QStringLiteral("none");
        return built;
    }
    if (tiling)
        onnx->setTiling(*tiling);
    if (shadow)
        onnx->setShadowNormalisation(*shadow);
    const auto& card = onnx->card();
    built.threshold = card.threshold;
    QStringList pre;
    if (card.tiling.enabled())
        pre << QStringLiteral("tiling %1x%1 crops of %2").arg(card.tiling.grid).arg(card.tiling.crop, 0, 'f', 2);
    if (card.shadow != perception::ShadowNormalisation::None)
        pre << QStringLiteral("shadow normalisation %1").arg(QLatin1String(perception::shadowNormalisationName(card.shadow)));
    built.preprocessing = pre.isEmpty() ? QStringLiteral("none") : pre.join(QStringLiteral(", "));
    return built;
}

QJsonObject modelJson(const perception::ModelIdentity& model)
{
    return {{QStringLiteral("name"), QString::fromStdString(model.name)},
            {QStringLiteral("hash"), model.hash.empty() ? QJsonValue(QJsonValue::Null)
                                                        : QJsonValue(QString::fromStdString(model.hash))}};
}

} // namespace parkbot::cli
