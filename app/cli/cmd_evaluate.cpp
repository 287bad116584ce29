// parkbot evaluate --model M|default|colour DATASET [--threshold P] [--tiling G[:CROP]] [--shadow-norm MODE] [--json]
// A classifier measured on a labelled folder (DESIGN.md §8; layout and tags in
// core/include/parkbot/perception/evaluation.hpp). With --json one object:
//   {"n","accuracy","balanced_accuracy","precision","recall","f1","auc","confusion":[[tn,fp],[fn,tp]],
//    "ms_per_image", "specificity","false_positive_rate","threshold","model":{"name","hash"},
//    "preprocessing","intervals":{"accuracy":[lo,hi],...},"majority_baseline":{...},"subsets":{TAG:{...}}}
// The text output gives the same with 95 % Wilson intervals and the majority-class baseline.
#include "classifier_options.hpp"
#include "cli_support.hpp"
#include "command_registry.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/perception/evaluation.hpp"

#include <QJsonArray>
#include <QTextStream>

namespace parkbot::cli {
namespace {

using perception::BinaryMetrics;
using perception::wilsonInterval;

QJsonArray intervalJson(int successes, int n)
{
    const perception::Interval i = wilsonInterval(successes, n);
    return {i.low, i.high};
}

/// The figures of one set; intervals only where their denominator is not empty.
QJsonObject metricsJson(const BinaryMetrics& m)
{
    QJsonObject intervals{{QStringLiteral("accuracy"), intervalJson(m.tp + m.tn, m.n())}};
    if (m.positives())
        intervals.insert(QStringLiteral("recall"), intervalJson(m.tp, m.positives()));
    if (m.negatives()) {
        intervals.insert(QStringLiteral("specificity"), intervalJson(m.tn, m.negatives()));
        intervals.insert(QStringLiteral("false_positive_rate"), intervalJson(m.fp, m.negatives()));
    }
    if (m.tp + m.fp)
        intervals.insert(QStringLiteral("precision"), intervalJson(m.tp, m.tp + m.fp));
    return {{QStringLiteral("n"), m.n()},
            {QStringLiteral("positives"), m.positives()},
            {QStringLiteral("negatives"), m.negatives()},
            {QStringLiteral("accuracy"), m.accuracy()},
            {QStringLiteral("balanced_accuracy"), m.balancedAccuracy()},
            {QStringLiteral("precision"), m.precision()},
            {QStringLiteral("recall"), m.recall()},
            {QStringLiteral("specificity"), m.specificity()},
            {QStringLiteral("false_positive_rate"), m.falsePositiveRate()},
            {QStringLiteral("f1"), m.f1()},
            {QStringLiteral("auc"), m.auc},
            {QStringLiteral("confusion"), QJsonArray{QJsonArray{m.tn, m.fp}, QJsonArray{m.fn, m.tp}}},
            {QStringLiteral("intervals"), intervals}};
}

QString percent(double share) { return QString::number(100.0 * share, 'f', 1) + QStringLiteral(" %"); }

QString withInterval(int successes, int n)
{
    const perception::Interval i = wilsonInterval(successes, n);
    return QStringLiteral("%1  (%2/%3; 95 % CI %4-%5)")
        .arg(percent(n ? double(successes) / n : 0.0))
        .arg(successes)
        .arg(n)
        .arg(QString::number(100.0 * i.low, 'f', 1), QString::number(100.0 * i.high, 'f', 1) + QStringLiteral(" %"));
}

void printText(QTextStream& out, const perception::Evaluation& e, const BuiltClassifier& b, const QString& dataset,
               int threads)
{
    const BinaryMetrics& m = e.all;
    out << "model              " << QString::fromStdString(b.loaded.identity.describe()) << "  (threshold "
        << QString::number(e.threshold, 'f', 3) << ", preprocessing " << b.preprocessing << ")\n";
    out << "dataset            " << dataset << ": " << m.n() << " images (" << m.positives() << " trash, "
        << m.negatives() << " no-trash)\n";
    out << "accuracy           " << withInterval(m.tp + m.tn, m.n()) << '\n';
    out << "balanced accuracy  " << percent(m.balancedAccuracy()) << "  (mean of recall and specificity)\n";
    out << "recall (trash)     " << withInterval(m.tp, m.positives()) << '\n';
    out << "specificity        " << withInterval(m.tn, m.negatives()) << '\n';
    out << "precision          " << withInterval(m.tp, m.tp + m.fp) << '\n';
    out << "F1                 " << QString::number(m.f1(), 'f', 4) << "    AUC " << QString::number(m.auc, 'f', 4) << '\n';
    out << "confusion          tn " << m.tn << "  fp " << m.fp << "  |  fn " << m.fn << "  tp " << m.tp << '\n';
    const bool trashMajority = m.positives() > m.negatives();
    out << "majority baseline  always \"" << (trashMajority ? "trash" : "no-trash") << "\": accuracy "
        << withInterval(trashMajority ? m.positives() : m.negatives(), m.n()) << ", balanced accuracy 50.0 %\n";
    for (const auto& [tag, s] : e.byTag) {
        out << "subset " << QString::fromStdString(tag) << " (" << s.n() << " images: " << s.positives() << " trash, "
            << s.negatives() << " no-trash):";
        if (s.negatives())
            out << " false positives " << withInterval(s.fp, s.negatives()) << ';';
        if (s.positives())
            out << " recall " << withInterval(s.tp, s.positives()) << ';';
        out << '\n';
    }
    out << "ms per image       " << QString::number(e.msPerImage, 'f', 2) << "  (" << threads
        << " OpenCV thread(s); decoding the files excluded)\n";
}

int evaluateCommand(const QStringList& args)
{
    const QString command = QStringLiteral("evaluate");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Measures a classifier on DATASET, a folder with trash/ and no-trash/ subfolders of images (the paper's "
        "layout). Subfolders below them, and the \"tags\" column of an optional DATASET/manifest.csv, mark subsets "
        "(e.g. no-trash/shadow/, trash/small/) that are reported separately. Images are resized to the robot's "
        "300 x 300 frame."));
    const ClassifierOptions classifierOptions;
    classifierOptions.addTo(parser);
    const QCommandLineOption threshold(QStringLiteral("threshold"),
                                       QStringLiteral("p(trash) at or above which an image counts as trash (default: "
                                                      "the model card's calibrated threshold; 0.5 for colour)."),
                                       QStringLiteral("P"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({threshold, json});
    parser.addPositionalArgument(QStringLiteral("DATASET"), QStringLiteral("Folder with trash/ and no-trash/."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one DATASET folder (see --help)"), kExitUsage);
    const QString dataset = parser.positionalArguments()[0];
    QString error;
    auto built = buildClassifier(parser, classifierOptions, &error);
    if (!built)
        return fail(command, error);
    double cut = built->threshold;
    if (parser.isSet(threshold)) {
        bool ok = false;
        cut = toFiniteDouble(parser.value(threshold), &ok);
        if (!ok || !(cut > 0.0 && cut <= 1.0))
            return fail(command, QStringLiteral("--threshold: '%1' is not a probability in (0, 1]").arg(parser.value(threshold)),
                        kExitUsage);
    }
    perception::Evaluation e;
    try {
        const auto images = perception::loadLabelledFolder(dataset.toStdString());
        progress(QStringLiteral("evaluating %1 on %2 images").arg(QString::fromStdString(built->loaded.identity.describe())).arg(images.size()));
        e = perception::evaluateClassifier(*built->loaded.classifier, images, cut, [](int done, int total) {
            if (done % 1000 == 0 && done < total)
                progress(QStringLiteral("%1 of %2 images").arg(done).arg(total));
        });
    } catch (const Error& ex) {
        return fail(command, QString::fromUtf8(ex.what()));
    }
    const int threads = parser.value(classifierOptions.threads).toInt();
    if (parser.isSet(json)) {
        QJsonObject o = metricsJson(e.all);
        o.insert(QStringLiteral("ms_per_image"), e.msPerImage);
        o.insert(QStringLiteral("threads"), threads);
        o.insert(QStringLiteral("threshold"), e.threshold);
        o.insert(QStringLiteral("model"), modelJson(built->loaded.identity));
        o.insert(QStringLiteral("preprocessing"), built->preprocessing);
        o.insert(QStringLiteral("dataset"), dataset);
        const bool trashMajority = e.all.positives() > e.all.negatives();
        const int majority = trashMajority ? e.all.positives() : e.all.negatives();
        o.insert(QStringLiteral("majority_baseline"),
                 QJsonObject{{QStringLiteral("class"), trashMajority ? QStringLiteral("trash") : QStringLiteral("no-trash")},
                             {QStringLiteral("accuracy"), e.all.n() ? double(majority) / e.all.n() : 0.0},
                             {QStringLiteral("accuracy_interval"), intervalJson(majority, e.all.n())},
                             {QStringLiteral("balanced_accuracy"), 0.5}});
        QJsonObject subsets;
        for (const auto& [tag, m] : e.byTag)
            subsets.insert(QString::fromStdString(tag), metricsJson(m));
        o.insert(QStringLiteral("subsets"), subsets);
        printJson(o);
    } else {
        QTextStream out(stdout);
        printText(out, e, *built, dataset, threads);
    }
    return kExitOk;
}

const CommandRegistration registration("evaluate", evaluateCommand);

} // namespace
} // namespace parkbot::cli
