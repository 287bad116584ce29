#include "parkbot/comms/station/onboard_process.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace parkbot::comms::station {

namespace {
constexpr int kMaxLine = 4096; ///< a line longer than this is passed on in pieces
}

OnboardProcess::OnboardProcess(OnboardSimOptions options, QObject* parent)
    : QObject(parent)
    , options_(std::move(options))
{
    process_.setProcessChannelMode(QProcess::SeparateChannels);
    process_.setStandardOutputFile(QProcess::nullDevice());
    connect(&process_, &QProcess::readyReadStandardError, this, [this] { readStderr(false); });
    connect(&process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
        if (e != QProcess::FailedToStart || reported_)
            return;
        reported_ = true;
        emit exited(-1, tr("cannot start %1: %2").arg(commandLine_, process_.errorString()));
    });
    connect(&process_, &QProcess::finished, this, [this](int code, QProcess::ExitStatus status) {
        readStderr(true);
        if (reported_)
            return;
        reported_ = true;
        if (status == QProcess::CrashExit)
            emit exited(-1, tr("parkbot-onboard crashed (%1)").arg(process_.errorString()));
        else
            emit exited(code, tr("parkbot-onboard exited with code %1").arg(code));
    });
}

OnboardProcess::~OnboardProcess()
{
    if (running()) {
        process_.kill();
        process_.waitForFinished(1000);
    }
}

QString OnboardProcess::findOnboardExecutable()
{
    const QString fromEnv = qEnvironmentVariable("PARKBOT_ONBOARD");
    if (!fromEnv.isEmpty())
        return fromEnv;
    const QString beside = QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("parkbot-onboard"));
    if (QFileInfo(beside).isExecutable())
        return beside;
    return QStandardPaths::findExecutable(QStringLiteral("parkbot-onboard"));
}

void OnboardProcess::start(quint16 stationPort)
{
    QString program = options_.executable.isEmpty() ? findOnboardExecutable() : options_.executable;
    QStringList args = {QStringLiteral("--sim"),
                        QStringLiteral("--field"), options_.fieldPath,
                        QStringLiteral("--trash"), QString::number(options_.trash),
                        QStringLiteral("--distractors"), QString::number(options_.distractors),
                        QStringLiteral("--seed"), QString::number(options_.seed),
                        QStringLiteral("--speed-up"), QString::number(options_.speedUp),
                        QStringLiteral("--link"), QStringLiteral("udp://127.0.0.1:%1").arg(stationPort)};
    if (options_.exitWhenDone)
        args << QStringLiteral("--exit-when-done");
    args += options_.extraArguments;
    commandLine_ = (program.isEmpty() ? QStringLiteral("parkbot-onboard") : program) + QLatin1Char(' ') + args.join(QLatin1Char(' '));
    if (program.isEmpty()) {
        reported_ = true;
        emit exited(-1, QStringLiteral("parkbot-onboard not found (beside this program, on PATH, or $PARKBOT_ONBOARD)"));
        return;
    }
    process_.start(program, args);
}

void OnboardProcess::stop(int grace_ms)
{
    if (!running())
        return;
    process_.terminate();
    if (!process_.waitForFinished(grace_ms))
        process_.kill();
}

void OnboardProcess::readStderr(bool flush)
{
    partialLine_ += process_.readAllStandardError();
    for (;;) {
        int nl = partialLine_.indexOf('\n');
        if (nl < 0 && partialLine_.size() > kMaxLine)
            nl = kMaxLine;
        if (nl < 0)
            break;
        emit stderrLine(QString::fromUtf8(partialLine_.left(nl)).trimmed());
        partialLine_.remove(0, nl + 1);
    }
    if (flush && !partialLine_.isEmpty()) {
        emit stderrLine(QString::fromUtf8(partialLine_).trimmed());
        partialLine_.clear();
    }
}

} // namespace parkbot::comms::station
