#include "gnss_test_util.hpp"

#include <QFile>
#include <QJsonDocument>

#include <array>

namespace parkbot::test {

QByteArray readWholeFile(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

QList<QJsonObject> jsonLines(const QByteArray& text)
{
    QList<QJsonObject> out;
    for (const QByteArray& line : text.split('\n')) {
        if (!line.startsWith('{'))
            continue;
        const QJsonDocument d = QJsonDocument::fromJson(line);
        if (d.isObject())
            out.append(d.object());
    }
    return out;
}

quint32 crc24qTable(const unsigned char* p, qsizetype n)
{
    static const auto table = [] {
        std::array<quint32, 256> t{};
        for (quint32 i = 0; i < 256; ++i) {
            quint32 c = i << 16;
            for (int k = 0; k < 8; ++k)
                c = (c & 0x800000) ? ((c << 1) ^ 0x864CFB) : (c << 1);
            t[i] = c & 0xFFFFFF;
        }
        return t;
    }();
    quint32 crc = 0;
    for (qsizetype i = 0; i < n; ++i)
        crc = ((crc << 8) ^ table[((crc >> 16) ^ p[i]) & 0xFF]) & 0xFFFFFF;
    return crc;
}

QList<QPair<qsizetype, qsizetype>> scanRtcm3Frames(const QByteArray& data)
{
    QList<QPair<qsizetype, qsizetype>> out;
    const auto* p = reinterpret_cast<const unsigned char*>(data.constData());
    qsizetype i = 0;
    while (i + 6 <= data.size()) {
        const qsizetype len = ((p[i + 1] & 3) << 8) | p[i + 2];
        if (p[i] != 0xD3 || (p[i + 1] & 0xFC) || i + len + 6 > data.size()) {
            ++i;
            continue;
        }
        const quint32 want = (quint32(p[i + len + 3]) << 16) | (quint32(p[i + len + 4]) << 8) | p[i + len + 5];
        if (crc24qTable(p + i, len + 3) != want) {
            ++i;
            continue;
        }
        out.append({i, len + 6});
        i += len + 6;
    }
    return out;
}

} // namespace parkbot::test
