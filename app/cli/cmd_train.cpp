// parkbot train DATASET --arch compact|mobilenetv2|resnet50|efficientnet_b0 --out M.onnx [--epochs N] [--seed S]
// A thin wrapper: runs tools/train/train.py (PyTorch from Debian's python3-torch) with the same
// arguments and passes its output and exit code through. Training only: inference is OpenCV dnn in
// core/perception and never needs Python.
#include "cli_support.hpp"
#include "command_registry.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QTextStream>

namespace parkbot::cli {
namespace {

// The script: $PARKBOT_TRAIN_SCRIPT, then the installed copy, then the source tree this was built from.
QString trainScript()
{
    const QString env = qEnvironmentVariable("PARKBOT_TRAIN_SCRIPT");
    if (!env.isEmpty())
        return env;
    const QString installed =
        QDir(QCoreApplication::applicationDirPath()).absoluteFilePath(QStringLiteral("../share/parkbot/train/train.py"));
    if (QFileInfo::exists(installed))
        return installed;
    return QStringLiteral(PARKBOT_TRAIN_SCRIPT_SOURCE);
}

// Debian's python3-torch lives under /usr/bin/python3; a python3 earlier on PATH (pyenv, venv)
// usually lacks it. $PARKBOT_PYTHON overrides.
QString python()
{
    const QString env = qEnvironmentVariable("PARKBOT_PYTHON");
    if (!env.isEmpty())
        return env;
    if (QFileInfo::exists(QStringLiteral("/usr/bin/python3")))
        return QStringLiteral("/usr/bin/python3");
    return QStandardPaths::findExecutable(QStringLiteral("python3"));
}

int train(const QStringList& args)
{
    const QString command = QStringLiteral("train");
    if (args.contains(QStringLiteral("--help")) || args.contains(QStringLiteral("-h")) || args.isEmpty()) {
        // The script's own help is the reference for its options; say how it is run first.
        QTextStream(stdout) << "Usage: parkbot train DATASET --arch compact|mobilenetv2|resnet50|efficientnet_b0 --out M.onnx "
                               "[--epochs N] [--seed S] [--input PX] [--time-budget MIN] [--threads N]\n"
                               "Runs "
                            << trainScript() << " with " << python()
                            << " (needs Debian's python3-torch, python3-torchvision, python3-onnx: "
                               "scripts/bootstrap --training).\n\n";
        if (args.isEmpty())
            return kExitUsage;
    }
    const QString script = trainScript(), interpreter = python();
    if (!QFileInfo::exists(script))
        return fail(command, QStringLiteral("%1: the training script is missing").arg(script));
    if (interpreter.isEmpty())
        return fail(command, QStringLiteral("python3 not found (install python3-torch with scripts/bootstrap --training)"));
    QProcess process;
    process.setProcessChannelMode(QProcess::ForwardedChannels);
    process.setProgram(interpreter);
    // The card records the command as the operator typed it.
    QStringList scriptArgs{script};
    scriptArgs << args << QStringLiteral("--command") << (QStringLiteral("parkbot train ") + args.join(QLatin1Char(' ')));
    if (args.contains(QStringLiteral("--help")) || args.contains(QStringLiteral("-h")))
        scriptArgs = QStringList{script, QStringLiteral("--help")};
    process.setArguments(scriptArgs);
    process.start();
    if (!process.waitForStarted(10000))
        return fail(command, QStringLiteral("%1: cannot start: %2").arg(interpreter, process.errorString()));
    process.waitForFinished(-1);
    if (process.exitStatus() != QProcess::NormalExit)
        return fail(command, QStringLiteral("%1 %2 crashed").arg(interpreter, script));
    return process.exitCode();
}

const CommandRegistration registration("train", train);

} // namespace
} // namespace parkbot::cli
