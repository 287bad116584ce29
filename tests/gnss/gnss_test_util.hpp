#pragma once
// Helpers shared by the gnss tests: run a built executable, read files and JSON lines.
#include <QByteArray>
#include <QJsonObject>
#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>

namespace parkbot::test {

struct ProcessResult {
    int exitCode = -1;
    QByteArray out, err;
    bool finished = false;
};

/// Runs program with args (stdin from stdinFile when given), waiting at most timeout_ms.
ProcessResult runProcess(const QString& program, const QStringList& args, int timeout_ms = 20000,
                         const QString& stdinFile = {});
QByteArray readWholeFile(const QString& path);
/// CRC-24Q with a lookup table, written apart from the library's bitwise one.
quint32 crc24qTable(const unsigned char* p, qsizetype n);
/// (offset, length) of every CRC-clean RTCM 3 frame, scanning byte by byte for 0xD3.
QList<QPair<qsizetype, qsizetype>> scanRtcm3Frames(const QByteArray& data);
/// Every line of text that parses as a JSON object.
QList<QJsonObject> jsonLines(const QByteArray& text);

} // namespace parkbot::test
