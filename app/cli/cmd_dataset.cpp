// parkbot dataset build SRC OUT [--seed S] [--size PX] ... [--json]
// Patch crops of labelled grass photos in the paper's trash/ no-trash/ layout, split by photo
// (app/dataset/dataset_builder.hpp says what is written).
#include "cli_support.hpp"
#include "cmd_dataset_capture.hpp"
#include "command_registry.hpp"

#include "dataset_builder.hpp"

#include "parkbot/core/error.hpp"

#include <QJsonObject>

namespace parkbot::cli {
namespace {

bool intOption(const QCommandLineParser& parser, const QCommandLineOption& option, int lo, int hi, int* value,
               QString* error)
{
    bool ok = false;
    const int v = parser.value(option).toInt(&ok);
    if (!ok || v < lo || v > hi) {
        *error = QStringLiteral("--%1: '%2' is not an integer in %3..%4")
                     .arg(option.names().first(), parser.value(option))
                     .arg(lo)
                     .arg(hi);
        return false;
    }
    *value = v;
    return true;
}

int build(const QStringList& args)
{
    const QString command = QStringLiteral("dataset build");
    const dataset::BuildOptions defaults;
    const auto number = [](int v) { return QString::number(v); };
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Builds a classifier dataset from photos of objects on grass (SRC/images/*.jpg|png with YOLO boxes in "
        "SRC/labels/NAME.txt): square patch crops the size of the robot's 0.3 m camera view (at the photos' "
        "nominal 1 px/mm), positives with a whole object, negatives touching no object (shadowed grass tagged), "
        "synthetic positives (cut-outs and rendered litter pasted with shadows onto grass crops; training set "
        "only). Split by photo into train/val/test, written to OUT/split.csv; every crop in OUT/manifest.csv."));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Seed of the split and the crops (default 1)."),
                                  QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption size(QStringLiteral("size"), QStringLiteral("Side of the written crops, px (default 300)."),
                                  QStringLiteral("PX"), QStringLiteral("300"));
    const QCommandLineOption minSide(QStringLiteral("min-side"),
                                     QStringLiteral("Smallest crop side in the photos' pixels (default %1).").arg(defaults.sampler.minSide_px),
                                     QStringLiteral("PX"), number(defaults.sampler.minSide_px));
    const QCommandLineOption maxSide(QStringLiteral("max-side"),
                                     QStringLiteral("Largest crop side in the photos' pixels (default %1).").arg(defaults.sampler.maxSide_px),
                                     QStringLiteral("PX"), number(defaults.sampler.maxSide_px));
    const QCommandLineOption positives(QStringLiteral("positives-per-object"),
                                       QStringLiteral("Crops per labelled object (default %1).").arg(defaults.sampler.positivesPerObject),
                                       QStringLiteral("N"), number(defaults.sampler.positivesPerObject));
    const QCommandLineOption negatives(QStringLiteral("negatives-per-photo"),
                                       QStringLiteral("Grass crops per photo, plus up to %1 more when shadowed (default %2).")
                                           .arg(defaults.sampler.extraShadowNegativesPerPhoto)
                                           .arg(defaults.sampler.negativesPerPhoto),
                                       QStringLiteral("N"), number(defaults.sampler.negativesPerPhoto));
    const QCommandLineOption syntheticSets(QStringLiteral("synthetic-sets"),
                                           QStringLiteral("Sets that get synthetic positives: comma-separated train, val, "
                                                          "test, or none (default train)."),
                                           QStringLiteral("LIST"), QStringLiteral("train"));
    const QCommandLineOption valShare(QStringLiteral("val-share"), QStringLiteral("Share of photos for val (default 0.15)."),
                                      QStringLiteral("F"), QStringLiteral("0.15"));
    const QCommandLineOption testShare(QStringLiteral("test-share"),
                                       QStringLiteral("Share of photos for test (default 0.15)."), QStringLiteral("F"),
                                       QStringLiteral("0.15"));
    const QCommandLineOption maxPhotos(QStringLiteral("max-photos"),
                                       QStringLiteral("Use only the first N photos by name (default: all)."),
                                       QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption replace(QStringLiteral("replace"),
                                     QStringLiteral("Replace OUT when it holds a dataset built before."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object with the counts."));
    parser.addOptions({seed, size, minSide, maxSide, positives, negatives, syntheticSets, valShare, testShare, maxPhotos,
                       replace, json});
    parser.addPositionalArgument(QStringLiteral("SRC"), QStringLiteral("Folder with images/ and labels/."));
    parser.addPositionalArgument(QStringLiteral("OUT"), QStringLiteral("Folder to create (must be empty or absent)."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 2)
        return fail(command, QStringLiteral("expected SRC and OUT (see --help)"), kExitUsage);

    dataset::BuildOptions o;
    QString error;
    bool ok = false;
    o.seed = parser.value(seed).toULongLong(&ok);
    if (!ok)
        return fail(command, QStringLiteral("--seed: '%1' is not a non-negative integer").arg(parser.value(seed)), kExitUsage);
    if (!intOption(parser, size, 16, 1024, &o.size_px, &error) ||
        !intOption(parser, minSide, 32, 4096, &o.sampler.minSide_px, &error) ||
        !intOption(parser, maxSide, 32, 4096, &o.sampler.maxSide_px, &error) ||
        !intOption(parser, positives, 0, 50, &o.sampler.positivesPerObject, &error) ||
        !intOption(parser, negatives, 0, 50, &o.sampler.negativesPerPhoto, &error) ||
        !intOption(parser, maxPhotos, 0, 1000000, &o.maxPhotos, &error))
        return fail(command, error, kExitUsage);
    if (o.sampler.maxSide_px < o.sampler.minSide_px)
        return fail(command, QStringLiteral("--max-side %1 is below --min-side %2").arg(o.sampler.maxSide_px).arg(o.sampler.minSide_px),
                    kExitUsage);
    const double val = toFiniteDouble(parser.value(valShare), &ok);
    bool okTest = false;
    const double test = toFiniteDouble(parser.value(testShare), &okTest);
    if (!ok || !okTest || val < 0 || test < 0 || val + test >= 1)
        return fail(command, QStringLiteral("--val-share and --test-share must be numbers >= 0 with a sum below 1"), kExitUsage);
    if (parser.isSet(valShare) || parser.isSet(testShare)) { // else the library's exact defaults
        o.fractions.val = val;
        o.fractions.train = 1 - val - test;
    }
    o.syntheticSets.clear();
    for (const QString& s : parser.value(syntheticSets).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        if (s == QLatin1String("train"))
            o.syntheticSets.push_back(dataset::Subset::Train);
        else if (s == QLatin1String("val"))
            o.syntheticSets.push_back(dataset::Subset::Val);
        else if (s == QLatin1String("test"))
            o.syntheticSets.push_back(dataset::Subset::Test);
        else if (s != QLatin1String("none"))
            return fail(command, QStringLiteral("--synthetic-sets: '%1' is not train, val, test or none").arg(s), kExitUsage);
    }
    o.replace = parser.isSet(replace);

    const QString src = parser.positionalArguments()[0], out = parser.positionalArguments()[1];
    try {
        const dataset::BuildSummary s = dataset::buildDataset(src.toStdString(), out.toStdString(), o,
                                                              [](const std::string& line) { progress(QString::fromStdString(line)); });
        if (parser.isSet(json)) {
            QJsonObject crops, photos;
            for (const auto& [k, v] : s.crops)
                crops.insert(QString::fromStdString(k), v);
            for (const auto& [k, v] : s.photosPerSet)
                photos.insert(QString::fromStdString(k), v);
            printJson({{QStringLiteral("photos"), s.photos},
                       {QStringLiteral("photos_per_set"), photos},
                       {QStringLiteral("crops"), crops},
                       {QStringLiteral("shadow_negatives"), s.shadowNegatives},
                       {QStringLiteral("small_positives"), s.smallPositives},
                       {QStringLiteral("synthetic_positives"), s.syntheticPositives},
                       {QStringLiteral("synthetic_negatives"), s.syntheticNegatives}});
        }
    } catch (const Error& e) {
        return fail(command, QString::fromStdString(e.what()));
    } catch (const std::exception& e) { // OpenCV or the file system: still one line, never a crash
        return fail(command, QString::fromStdString(e.what()));
    }
    return kExitOk;
}

int dataset(const QStringList& args)
{
    return dispatchSubcommand(QStringLiteral("dataset"), args,
                              {{"build", "parkbot dataset build SRC OUT [--seed S] [--size PX] [--replace] [--json]", build},
                               {"capture",
                                "parkbot dataset capture --link URL --label trash|no-trash|off [--every N] [--still S] [--seconds S] [--keep] [--json]",
                                datasetCapture},
                               {"split", "parkbot dataset split CAPTURE OUT [--seed S] [--block-s S] [--guard-s S] [--replace] [--json]",
                                datasetSplit}});
}

const CommandRegistration registration("dataset", dataset);

} // namespace
} // namespace parkbot::cli
