// The decoders against real receiver logs and independent decoders:
//  - `parkbot gnss decode` agrees with gpsd's regression output (.chk) on every epoch;
//  - `parkbot rtcm stats` counts the same RTCM 3 types and numbers as gpsd's gpsdecode, as gpsd's
//    .chk and as a minimal scanner written here;
//  - 1005 station positions agree with gpsdecode's.
#include "gnss_test_util.hpp"
#include "test_data.hpp"

#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/comms/gnss/stream_splitter.hpp"

#include <QJsonArray>
#include <QMap>
#include <QStandardPaths>
#include <QTest>

using namespace parkbot::test;

namespace {

// type -> count of the CRC-clean frames the independent scanner (gnss_test_util) finds.
QMap<int, qint64> scanRtcm3(const QByteArray& data)
{
    QMap<int, qint64> counts;
    const auto* p = reinterpret_cast<const unsigned char*>(data.constData());
    for (const auto& [i, length] : scanRtcm3Frames(data))
        if (length >= 8) // a payload of at least the 12-bit type
            ++counts[(p[i + 3] << 4) | (p[i + 4] >> 4)];
    return counts;
}

QMap<int, qint64> countsFromJson(const QJsonObject& messages)
{
    QMap<int, qint64> out;
    for (auto it = messages.begin(); it != messages.end(); ++it)
        out[it.key().toInt()] = it.value().toInteger();
    return out;
}

QString describe(const QMap<int, qint64>& m)
{
    QStringList parts;
    for (auto it = m.begin(); it != m.end(); ++it)
        parts << QStringLiteral("%1:%2").arg(it.key()).arg(it.value());
    return parts.join(QLatin1Char(' '));
}

QString expectedFix(const QJsonObject& tpv)
{
    if (tpv.value(QStringLiteral("mode")).toInt() <= 1)
        return QStringLiteral("none");
    switch (tpv.value(QStringLiteral("status")).toInt(1)) {
    case 2: return QStringLiteral("dgps");
    case 3: return QStringLiteral("rtk-fixed");
    case 4: return QStringLiteral("rtk-float");
    default: return QStringLiteral("single");
    }
}

} // namespace

class TestGnssGpsd : public QObject {
    Q_OBJECT
private slots:
    void decodeAgreesWithGpsd_data()
    {
        QTest::addColumn<QString>("log");
        QTest::addColumn<int>("minEpochs"); // what gpsd reports, so an empty comparison cannot pass
        QTest::newRow("nmea-rtk") << "gpsd-nmea-rtk.log" << 122;
        QTest::newRow("zed-f9p-hp") << "gpsd-ublox-zed-f9p-hp.log" << 28;
        QTest::newRow("zed-f9p-nmea") << "gpsd-ublox-zed-f9p-nmea.log" << 29;
        QTest::newRow("zed-f9r") << "gpsd-ublox-zed-f9r.log" << 29;
        QTest::newRow("rtcm3.2 (no fixes)") << "gpsd-rtcm3.2.log" << 0;
        QTest::newRow("naujoks-ntrip (no fixes)") << "gpsd-naujoks-ntrip.log" << 0;
        QTest::newRow("ntrip_sourcetable (no fixes)") << "gpsd-ntrip_sourcetable.log" << 0;
    }
    void decodeAgreesWithGpsd()
    {
        QFETCH(QString, log);
        QFETCH(int, minEpochs);
        const QString path = sharedData(QStringLiteral("gnss/") + log);
        const QString chk = sharedData(QStringLiteral("gnss/") + log + QStringLiteral(".chk"));
        const QString parkbot = binary(QStringLiteral("parkbot"));
        if (path.isEmpty() || chk.isEmpty() || parkbot.isEmpty())
            return;
        // gpsd's epochs: the last TPV of each time is its final word on that epoch.
        QMap<QString, QJsonObject> gpsd;
        for (const QJsonObject& o : jsonLines(readWholeFile(chk)))
            if (o.value(QStringLiteral("class")) == QLatin1String("TPV") && o.contains(QStringLiteral("time")))
                gpsd[o.value(QStringLiteral("time")).toString()] = o;
        QCOMPARE(gpsd.size(), minEpochs);

        const ProcessResult r = runProcess(parkbot, {QStringLiteral("gnss"), QStringLiteral("decode"), path});
        QVERIFY2(r.finished, "parkbot gnss decode did not finish");
        QMap<QString, QJsonObject> mine;
        for (const QJsonObject& o : jsonLines(r.out))
            mine[o.value(QStringLiteral("t")).toString()] = o;
        if (minEpochs == 0) {
            QVERIFY2(mine.isEmpty(), qPrintable(QStringLiteral("fixes from a log without positions: %1").arg(mine.size())));
            return;
        }
        QCOMPARE(r.exitCode, 0);
        for (auto it = gpsd.begin(); it != gpsd.end(); ++it) {
            QVERIFY2(mine.contains(it.key()), qPrintable(QStringLiteral("%1: no epoch at %2").arg(log, it.key())));
            const QJsonObject& m = mine[it.key()];
            const double dlat = std::abs(m.value(QStringLiteral("lat")).toDouble() - it->value(QStringLiteral("lat")).toDouble());
            const double dlon = std::abs(m.value(QStringLiteral("lon")).toDouble() - it->value(QStringLiteral("lon")).toDouble());
            QVERIFY2(dlat <= 1e-7 && dlon <= 1e-7,
                     qPrintable(QStringLiteral("%1 %2: lat/lon differ by %3 / %4 deg").arg(log, it.key()).arg(dlat).arg(dlon)));
            QCOMPARE(m.value(QStringLiteral("fix")).toString(), expectedFix(*it));
        }
        // gpsd needs one cycle to learn the receiver's epoch, so it may skip the very first one.
        QVERIFY2(mine.size() - gpsd.size() <= 1, qPrintable(QStringLiteral("%1 epochs, gpsd %2").arg(mine.size()).arg(gpsd.size())));
        for (auto it = mine.begin(); it != mine.end(); ++it)
            if (!gpsd.contains(it.key()))
                QVERIFY2(it.key() < gpsd.firstKey(), qPrintable(QStringLiteral("extra epoch %1").arg(it.key())));
    }

    void rtcmStatsAgree_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<bool>("hasChk");
        QTest::newRow("rtklib-testglo") << "rtklib-testglo.rtcm3" << false;
        QTest::newRow("zed-f9r mixed") << "gpsd-ublox-zed-f9r.log" << true;
        QTest::newRow("rtcm3.2") << "gpsd-rtcm3.2.log" << true;
    }
    void rtcmStatsAgree()
    {
        QFETCH(QString, file);
        QFETCH(bool, hasChk);
        const QString path = sharedData(QStringLiteral("gnss/") + file);
        const QString parkbot = binary(QStringLiteral("parkbot"));
        if (path.isEmpty() || parkbot.isEmpty())
            return;
        const QByteArray data = readWholeFile(path);
        const ProcessResult r = runProcess(parkbot, {QStringLiteral("rtcm"), QStringLiteral("stats"), path, QStringLiteral("--json")});
        QVERIFY(r.finished);
        QCOMPARE(r.exitCode, 0);
        const auto objects = jsonLines(r.out);
        QCOMPARE(objects.size(), 1);
        const QJsonObject stats = objects.front();
        QCOMPARE(stats.value(QStringLiteral("crc_errors")).toInteger(), qint64{0});
        QCOMPARE(stats.value(QStringLiteral("bytes")).toInteger(), qint64(data.size()));
        const QMap<int, qint64> ours = countsFromJson(stats.value(QStringLiteral("messages")).toObject());
        QVERIFY(!ours.isEmpty());

        // 1. The scanner above.
        QCOMPARE(describe(ours), describe(scanRtcm3(data)));

        // 2. gpsd's own decoder.
        const QString gpsdecode = QStandardPaths::findExecutable(QStringLiteral("gpsdecode"));
        QVERIFY2(!gpsdecode.isEmpty(), "gpsdecode (Debian gpsd-clients) is not installed");
        const ProcessResult g = runProcess(gpsdecode, {QStringLiteral("-j")}, 20000, path);
        QVERIFY(g.finished);
        QMap<int, qint64> byGpsdecode;
        for (const QJsonObject& o : jsonLines(g.out))
            if (o.value(QStringLiteral("class")) == QLatin1String("RTCM3"))
                ++byGpsdecode[o.value(QStringLiteral("type")).toInt()];
        QCOMPARE(describe(ours), describe(byGpsdecode));

        // 3. gpsd's regression output (it repeats a message when the next packet is not RTCM: drop
        //    a report identical to the previous RTCM3 report).
        if (hasChk) {
            QMap<int, qint64> byChk;
            QByteArray previous;
            for (const QByteArray& line : readWholeFile(path + QStringLiteral(".chk")).split('\n')) {
                if (!line.startsWith("{\"class\":\"RTCM3\""))
                    continue;
                if (line == previous)
                    continue;
                previous = line;
                ++byChk[jsonLines(line).front().value(QStringLiteral("type")).toInt()];
            }
            QCOMPARE(describe(ours), describe(byChk));
        }
    }

    void stationPositionMatchesGpsdecode()
    {
        const QString path = sharedData(QStringLiteral("gnss/rtklib-testglo.rtcm3"));
        if (path.isEmpty())
            return;
        const QString gpsdecode = QStandardPaths::findExecutable(QStringLiteral("gpsdecode"));
        QVERIFY2(!gpsdecode.isEmpty(), "gpsdecode (Debian gpsd-clients) is not installed");
        QList<QJsonObject> theirs;
        for (const QJsonObject& o : jsonLines(runProcess(gpsdecode, {QStringLiteral("-j")}, 20000, path).out))
            if (o.value(QStringLiteral("type")).toInt() == 1005)
                theirs.append(o);
        const QByteArray data = readWholeFile(path);
        parkbot::gnss::GnssStreamSplitter s;
        auto frames = s.feed(std::string_view(data.constData(), static_cast<std::size_t>(data.size())));
        QList<parkbot::gnss::RtcmStationPosition> ours;
        for (const auto& f : frames) {
            const std::span<const std::uint8_t> payload(reinterpret_cast<const std::uint8_t*>(f.bytes.data()) + 3, f.bytes.size() - 6);
            if (f.kind == parkbot::gnss::FrameKind::Rtcm3 && parkbot::gnss::rtcm3MessageType(payload) == 1005)
                ours.append(*parkbot::gnss::decodeStationPosition(payload));
        }
        QCOMPARE(ours.size(), 19);
        QCOMPARE(theirs.size(), ours.size());
        for (qsizetype i = 0; i < ours.size(); ++i) {
            QCOMPARE(ours[i].station_id, theirs[i].value(QStringLiteral("station_id")).toInt());
            QVERIFY(std::abs(ours[i].ecef_x_m - theirs[i].value(QStringLiteral("x")).toDouble()) < 1e-4);
            QVERIFY(std::abs(ours[i].ecef_y_m - theirs[i].value(QStringLiteral("y")).toDouble()) < 1e-4);
            QVERIFY(std::abs(ours[i].ecef_z_m - theirs[i].value(QStringLiteral("z")).toDouble()) < 1e-4);
        }
    }

    void badInputIsAClearError()
    {
        const QString parkbot = binary(QStringLiteral("parkbot"));
        const ProcessResult r = runProcess(parkbot, {QStringLiteral("rtcm"), QStringLiteral("stats"), QStringLiteral("/nonexistent.rtcm3")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("/nonexistent.rtcm3") && r.err.contains("cannot open"), r.err.constData());
        const ProcessResult d = runProcess(parkbot, {QStringLiteral("gnss"), QStringLiteral("decode")});
        QCOMPARE(d.exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestGnssGpsd)
#include "test_gnss_gpsd.moc"
