#pragma once
// Helpers shared by the gnss tests: read files and JSON lines, an independent RTCM 3 scanner.
#include "process_run.hpp"

#include <QByteArray>
#include <QJsonObject>
#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>

namespace parkbot::test {

QByteArray readWholeFile(const QString& path);
/// CRC-24Q with a lookup table, written apart from the library's bitwise one.
quint32 crc24qTable(const unsigned char* p, qsizetype n);
/// (offset, length) of every CRC-clean RTCM 3 frame, scanning byte by byte for 0xD3.
QList<QPair<qsizetype, qsizetype>> scanRtcm3Frames(const QByteArray& data);
/// Every line of text that parses as a JSON object.
QList<QJsonObject> jsonLines(const QByteArray& text);

} // namespace parkbot::test
