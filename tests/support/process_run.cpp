#include "process_run.hpp"

#include "test_data.hpp"

#include <QProcess>

namespace parkbot::test {

ProcessResult runProcess(const QString& program, const QStringList& args, int timeout_ms, const QString& stdinFile)
{
    QProcess p;
    if (!stdinFile.isEmpty())
        p.setStandardInputFile(stdinFile);
    p.start(program, args);
    ProcessResult r;
    if (!p.waitForStarted(10000))
        return r;
    r.finished = p.waitForFinished(timeout_ms);
    if (!r.finished) {
        p.kill();
        p.waitForFinished(2000);
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

ProcessResult runParkbot(const QStringList& args, int timeout_ms)
{
    return runProcess(binary(QStringLiteral("parkbot")), args, timeout_ms);
}

} // namespace parkbot::test
