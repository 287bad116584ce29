// parkbot classify --model M [--tiling G[:CROP]] [--shadow-norm MODE] [--json] IMAGE...
// p(trash) of each image (DESIGN.md §8): one line per image, "PATH p_trash=0.9731", in the
// order given. Each image is resized to the robot's 300 x 300 frame first. With --json one
// object: {"model":{"name","hash"},"threshold","images":[{"path","p_trash","trash"}]}.
#include "classifier_options.hpp"
#include "cli_support.hpp"
#include "command_registry.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/perception/evaluation.hpp"

#include <QJsonArray>
#include <QTextStream>

namespace parkbot::cli {
namespace {

int classifyCommand(const QStringList& args)
{
    const QString command = QStringLiteral("classify");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Prints p(trash) for each image, one line per image: PATH p_trash=P. Images of any size are resized to the "
        "300 x 300 frame the robot's camera gives."));
    const ClassifierOptions classifierOptions;
    classifierOptions.addTo(parser);
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOption(json);
    parser.addPositionalArgument(QStringLiteral("IMAGE"), QStringLiteral("Image files (JPEG, PNG, ...)."), QStringLiteral("IMAGE..."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    const QStringList images = parser.positionalArguments();
    if (images.isEmpty())
        return fail(command, QStringLiteral("expected at least one IMAGE (see --help)"), kExitUsage);
    QString error;
    auto built = buildClassifier(parser, classifierOptions, &error);
    if (!built)
        return fail(command, error);
    QTextStream out(stdout);
    QJsonArray rows;
    for (const QString& image : images) {
        double p = 0;
        try {
            p = built->loaded.classifier->trashProbability(perception::readFrame(image.toStdString()));
        } catch (const Error& e) {
            out.flush();
            return fail(command, QString::fromUtf8(e.what()));
        }
        if (parser.isSet(json))
            rows.append(QJsonObject{{QStringLiteral("path"), image},
                                    {QStringLiteral("p_trash"), p},
                                    {QStringLiteral("trash"), p >= built->threshold}});
        else
            out << image << " p_trash=" << QString::number(p, 'f', 4) << '\n';
    }
    if (parser.isSet(json))
        printJson({{QStringLiteral("model"), modelJson(built->loaded.identity)},
                   {QStringLiteral("threshold"), built->threshold},
                   {QStringLiteral("images"), rows}});
    return kExitOk;
}

const CommandRegistration registration("classify", classifyCommand);

} // namespace
} // namespace parkbot::cli
