#include "trial_model.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/perception/classifier_factory.hpp"

#include <QFileInfo>
#include <QJsonValue>

namespace parkbot::cli {

QCommandLineOption trialModelOption()
{
    return QCommandLineOption(QStringLiteral("model"),
                              QStringLiteral("Simulated robot: its trash classifier, an ONNX model file (its .card.json "
                                             "beside it), default (the shipped learned model; the default) or colour (the colour classifier)."),
                              QStringLiteral("PATH|default|colour"));
}

std::optional<perception::ModelIdentity> applyTrialModel(const QCommandLineParser& parser, const QCommandLineOption& model,
                                                         bool simulated, QStringList* robotArguments, QString* error,
                                                         double* frameThreshold)
{
    QString spec = parser.isSet(model) ? parser.value(model) : QStringLiteral("default");
    if (!simulated) {
        if (parser.isSet(model))
            *error = QStringLiteral("--model is for the simulated robot; a robot on --link runs (and reports) its own");
        return std::nullopt;
    }
    if (spec != QLatin1String("default") && spec != QLatin1String("colour"))
        spec = QFileInfo(spec).absoluteFilePath(); // the robot runs in a directory of its own choosing
    try {
        // Loaded here once: a model the robot would refuse fails the trial before anything starts.
        const perception::LoadedClassifier loaded = perception::makeClassifier(spec.toStdString());
        *robotArguments << QStringLiteral("--model") << spec;
        *frameThreshold = loaded.frameThreshold;
        return loaded.identity;
    } catch (const Error& e) {
        *error = QStringLiteral("--model: ") + QString::fromUtf8(e.what());
        return std::nullopt;
    }
}

QJsonObject trialModelJson(const QStringList& statusTexts, const std::optional<perception::ModelIdentity>& expected,
                           QString* warning)
{
    std::optional<perception::ModelIdentity> heard;
    for (const QString& text : statusTexts)
        if (auto m = perception::parseModelStatusText(text.toStdString()))
            heard = m; // the last one: a robot restarted with another model says so again
    const auto json = [](const perception::ModelIdentity& m, bool reported) {
        return QJsonObject{{QStringLiteral("name"), QString::fromStdString(m.name)},
                           {QStringLiteral("hash"), m.hash.empty() ? QJsonValue(QJsonValue::Null)
                                                                   : QJsonValue(QString::fromStdString(m.hash))},
                           {QStringLiteral("reported"), reported}};
    };
    if (heard) {
        const bool matches = expected && heard->name == expected->name && expected->hash.rfind(heard->hash, 0) == 0;
        if (matches)
            return json(*expected, true);
        if (expected)
            *warning = QStringLiteral("the robot reported model %1, not the %2 it was started with")
                           .arg(QString::fromStdString(heard->describe()), QString::fromStdString(expected->describe()));
        return json(*heard, true);
    }
    if (expected)
        return json(*expected, false);
    return {{QStringLiteral("name"), QJsonValue(QJsonValue::Null)},
            {QStringLiteral("hash"), QJsonValue(QJsonValue::Null)},
            {QStringLiteral("reported"), false}};
}

} // namespace parkbot::cli
