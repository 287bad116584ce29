#pragma once
// Running a real executable from a test (the project's own, or a reference tool such as
// gpsdecode) and collecting what it printed.

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace parkbot::test {

struct ProcessResult {
    int exitCode = -1;      ///< -2 when the process crashed
    QByteArray out, err;
    bool finished = false;  ///< false: it did not start, or was killed at the timeout
};

/// Runs program with args (stdin from stdinFile when given), waiting at most timeout_ms.
/// Blocks this thread's event loop: for a program that talks to this process, use a loop
/// that keeps events running instead.
ProcessResult runProcess(const QString& program, const QStringList& args, int timeout_ms = 60000,
                         const QString& stdinFile = {});
/// runProcess on the built `parkbot` (PARKBOT_BIN_DIR).
ProcessResult runParkbot(const QStringList& args, int timeout_ms = 60000);

} // namespace parkbot::test
