// Unit tests of the pure GNSS parsers: NMEA, UBX, RTCM 3, the mixed-stream splitter and the
// epoch assembler, on hand-built and seeded random input.
#include "parkbot/comms/gnss/epoch_assembler.hpp"
#include "parkbot/comms/gnss/nmea.hpp"
#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/comms/gnss/rtcm_diagnostics.hpp"
#include "parkbot/comms/gnss/stream_splitter.hpp"
#include "parkbot/comms/gnss/ubx.hpp"

#include <QTest>

#include <cstdio>
#include <cstring>
#include <random>

using namespace parkbot::gnss;

namespace {

std::string withChecksum(const std::string& body)
{
    char tail[8];
    std::snprintf(tail, sizeof tail, "*%02X", nmeaChecksum(body));
    return "$" + body + tail;
}

void put32(std::vector<std::uint8_t>& p, std::size_t o, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        p[o + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

std::vector<std::uint8_t> navPvtPayload(std::uint32_t itow, int sec, std::uint8_t fixType, std::uint8_t flags,
                                        std::int32_t lat_e7, std::int32_t lon_e7, std::uint32_t hacc_mm)
{
    std::vector<std::uint8_t> p(92, 0);
    put32(p, 0, itow);
    p[4] = 0xE9; // 2025
    p[5] = 0x07;
    p[6] = 4;
    p[7] = 11;
    p[8] = 23;
    p[9] = 14;
    p[10] = static_cast<std::uint8_t>(sec);
    p[11] = 0x07;
    p[20] = fixType;
    p[21] = flags;
    p[23] = 17;
    put32(p, 24, static_cast<std::uint32_t>(lon_e7));
    put32(p, 28, static_cast<std::uint32_t>(lat_e7));
    put32(p, 40, hacc_mm);
    put32(p, 48, static_cast<std::uint32_t>(-1500)); // velN -1.5 m/s
    put32(p, 52, 2000);                              // velE 2 m/s
    put32(p, 60, 2500);                              // gSpeed
    put32(p, 64, 12345678);                          // headMot 123.45678 deg
    return p;
}

} // namespace

class TestGnssParsers : public QObject {
    Q_OBJECT
private slots:
    void ggaQualities_data()
    {
        QTest::addColumn<QString>("talker");
        QTest::addColumn<int>("quality");
        QTest::addColumn<QString>("fix");
        QTest::newRow("GP 0") << "GP" << 0 << "none";
        QTest::newRow("GN 1") << "GN" << 1 << "single";
        QTest::newRow("GL 2") << "GL" << 2 << "dgps";
        QTest::newRow("GA 4") << "GA" << 4 << "rtk-fixed";
        QTest::newRow("GB 5") << "GB" << 5 << "rtk-float";
        QTest::newRow("GQ 6 estimated") << "GQ" << 6 << "none";
    }
    void ggaQualities()
    {
        QFETCH(QString, talker);
        QFETCH(int, quality);
        QFETCH(QString, fix);
        const std::string line = withChecksum(talker.toStdString() + "GGA,123519.25,4807.038,N,01131.000,W," +
                                              std::to_string(quality) + ",08,0.9,545.4,M,46.9,M,1.5,0031") + "\r\n";
        const NmeaResult r = parseNmea(line);
        QVERIFY2(r.sentence, r.error.c_str());
        QCOMPARE(QString::fromStdString(r.sentence->talker), talker);
        QCOMPARE(r.sentence->kind, NmeaKind::Gga);
        const Gga& g = r.sentence->gga;
        QCOMPARE(*g.time, TimeOfDayMs{12 * 3600000 + 35 * 60000 + 19250});
        QVERIFY(std::abs(*g.lat_deg - (48 + 7.038 / 60)) < 1e-12);
        QVERIFY(std::abs(*g.lon_deg + (11 + 31.0 / 60)) < 1e-12);
        QCOMPARE(g.quality, quality);
        QCOMPARE(*g.satellites, 8);
        QCOMPARE(*g.correction_age_s, 1.5);
        QCOMPARE(*g.station_id, 31);
        QCOMPARE(QString::fromLatin1(fixClassName(fixClassFromGgaQuality(quality)).data()), fix);
    }

    void modeLetters_data()
    {
        QTest::addColumn<char>("mode");
        QTest::addColumn<QString>("fix");
        QTest::newRow("A") << 'A' << "single";
        QTest::newRow("D") << 'D' << "dgps";
        QTest::newRow("F") << 'F' << "rtk-float";
        QTest::newRow("R") << 'R' << "rtk-fixed";
        QTest::newRow("N") << 'N' << "none";
        QTest::newRow("E") << 'E' << "none";
    }
    void modeLetters()
    {
        QFETCH(char, mode);
        QFETCH(QString, fix);
        const std::string m(1, mode);
        const auto rmc = parseNmea(withChecksum("GNRMC,003956.00,A,4552.65403,S,17030.00668,E,0.025,,120419,,," + m + ",V"));
        QVERIFY2(rmc.sentence, rmc.error.c_str());
        QCOMPARE(rmc.sentence->rmc.mode, mode);
        QVERIFY(rmc.sentence->rmc.valid);
        QCOMPARE(rmc.sentence->rmc.date->year, 2019);
        QCOMPARE(rmc.sentence->rmc.date->month, 4);
        QCOMPARE(rmc.sentence->rmc.date->day, 12);
        QVERIFY(std::abs(*rmc.sentence->rmc.lat_deg + (45 + 52.65403 / 60)) < 1e-12);
        const auto vtg = parseNmea(withChecksum("GPVTG,54.7,T,34.4,M,005.5,N,010.2,K," + m));
        QVERIFY2(vtg.sentence, vtg.error.c_str());
        QCOMPARE(vtg.sentence->vtg.mode, mode);
        QCOMPARE(*vtg.sentence->vtg.course_deg, 54.7);
        QVERIFY(std::abs(*vtg.sentence->vtg.speed_mps - 10.2 / 3.6) < 1e-12);
        QCOMPARE(QString::fromLatin1(fixClassName(*fixClassFromModeLetter(mode)).data()), fix);
        // The assembler takes an RMC-only epoch's class from its mode letter.
        GnssEpochAssembler a;
        QVERIFY(a.add(*rmc.sentence).empty());
        const auto f = a.finish();
        QVERIFY(f);
        QCOMPARE(QString::fromLatin1(fixClassName(f->fix).data()), fix);
        QCOMPARE(QString::fromStdString(isoTime(*f)), QStringLiteral("2019-04-12T00:39:56.000Z"));
    }

    void gstGsaGns()
    {
        const auto gst = parseNmea(withChecksum("GNGST,231408.00,32,0.19,0.12,97,0.049,0.078,0.088"));
        QVERIFY(gst.sentence);
        QCOMPARE(*gst.sentence->gst.lat_sigma_m, 0.049);
        QCOMPARE(*gst.sentence->gst.lon_sigma_m, 0.078);
        QCOMPARE(*gst.sentence->gst.alt_sigma_m, 0.088);
        const auto gsa = parseNmea(withChecksum("GNGSA,A,3,30,11,09,07,05,13,20,,,,,,1.42,0.82,1.17,1"));
        QVERIFY(gsa.sentence);
        QCOMPARE(gsa.sentence->gsa.fix_type, 3);
        QCOMPARE(gsa.sentence->gsa.satellites.size(), std::size_t{7});
        QCOMPARE(*gsa.sentence->gsa.hdop, 0.82);
        QCOMPARE(*gsa.sentence->gsa.system_id, 1);
        const auto gns = parseNmea(withChecksum("GNGNS,112257.00,3844.24011,N,00908.43828,W,RRNN,12,0.6,60.0,50.5,1.2,0041"));
        QVERIFY2(gns.sentence, gns.error.c_str());
        QCOMPARE(gns.sentence->kind, NmeaKind::Gns);
        QCOMPARE(QString::fromStdString(gns.sentence->gns.modes), QStringLiteral("RRNN"));
        QCOMPARE(*fixClassFromGnsModes(gns.sentence->gns.modes), FixClass::RtkFixed);
        QCOMPARE(*gns.sentence->gns.satellites, 12);
        QCOMPARE(*gns.sentence->gns.station_id, 41);
    }

    void badSentences_data()
    {
        QTest::addColumn<QString>("line");
        QTest::addColumn<QString>("error");
        QTest::newRow("checksum") << "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*48" << "mismatch";
        QTest::newRow("no checksum") << "$GPGGA,123519,4807.038,N" << "no '*HH'";
        QTest::newRow("no dollar") << "GPGGA,1*00" << "'$'";
        QTest::newRow("hex") << "$GPGGA,1*G0" << "hex";
    }
    void badSentences()
    {
        QFETCH(QString, line);
        QFETCH(QString, error);
        const NmeaResult r = parseNmea(line.toStdString());
        QVERIFY(!r.sentence);
        QVERIFY2(QString::fromStdString(r.error).contains(error), r.error.c_str());
    }

    void malformedFieldsAreUnknown()
    {
        // Regression (found by a bad-input audit): RMC speed 1e308 kn came out as 5.1e307 m/s.
        const auto fast = parseNmea(withChecksum("GPRMC,123519,A,4807.038,N,01131.000,E,1e308,084.4,230394,003.1,W"));
        QVERIFY2(fast.sentence, fast.error.c_str());
        QVERIFY(fast.sentence->rmc.lat_deg);
        QVERIFY(!fast.sentence->rmc.speed_mps);
        const auto normal = parseNmea(withChecksum("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"));
        QVERIFY(normal.sentence && normal.sentence->rmc.speed_mps);
        QVERIFY(std::abs(*normal.sentence->rmc.speed_mps - 22.4 * 0.514444) < 1e-3);
        // A garbled latitude does not invent a position.
        const auto r = parseNmea(withChecksum("GPGGA,123519,48x7.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"));
        QVERIFY(r.sentence);
        QVERIFY(!r.sentence->gga.lat_deg);
        QVERIFY(!r.sentence->gga.lon_deg);
        const auto gga = makeGga(-45.5, 170.25, 12.5, 3600000);
        const auto back = parseNmea(gga);
        QVERIFY2(back.sentence, back.error.c_str());
        QVERIFY(std::abs(*back.sentence->gga.lat_deg + 45.5) < 1e-9);
        QVERIFY(std::abs(*back.sentence->gga.lon_deg - 170.25) < 1e-9);
        QCOMPARE(*back.sentence->gga.time, TimeOfDayMs{3600000});
    }

    void ubxNavPvt()
    {
        // flags: gnssFixOK | diffSoln | carrSoln=2 (fixed)
        const auto payload = navPvtPayload(515666000, 8, 3, 0x01 | 0x02 | 0x80, 450657720, 76590613, 14);
        const std::string frame = ubxFrame(1, 7, payload);
        const auto v = decodeNavPvt(payload);
        QVERIFY(v);
        QCOMPARE(v->itow_ms, 515666000u);
        QCOMPARE(v->fix_type, 3);
        QVERIFY(v->gnss_fix_ok);
        QVERIFY(v->diff_soln);
        QCOMPARE(v->carr_soln, 2);
        QCOMPARE(fixClassOf(*v), FixClass::RtkFixed);
        QVERIFY(std::abs(v->lat_deg - 45.065772) < 1e-12);
        QCOMPARE(v->hacc_m, 0.014);
        QCOMPARE(v->vel_n_mps, -1.5);
        QCOMPARE(v->vel_e_mps, 2.0);
        QVERIFY(std::abs(v->head_mot_deg - 123.45678) < 1e-9);
        auto p2 = payload;
        p2[21] = 0x01 | 0x02 | 0x40;
        QCOMPARE(fixClassOf(*decodeNavPvt(p2)), FixClass::RtkFloat);
        p2[21] = 0x01 | 0x02;
        QCOMPARE(fixClassOf(*decodeNavPvt(p2)), FixClass::Dgps);
        p2[21] = 0x00;
        QCOMPARE(fixClassOf(*decodeNavPvt(p2)), FixClass::None);
        std::string error;
        QVERIFY(!decodeNavPvt(std::span(payload).first(91), &error));
        QVERIFY(error.find("92") != std::string::npos);
        // Regression (found by a bad-input audit): a well-framed NAV-PVT with 200 deg of latitude
        // decoded as a DGPS fix there.
        QVERIFY(!decodeNavPvt(navPvtPayload(515666000, 8, 3, 0x03, 2000000000, 2000000000, 14), &error));
        QVERIFY2(error.find("outside the earth's range") != std::string::npos, error.c_str());
        // The frame checksum, as the splitter checks it.
        GnssStreamSplitter s;
        auto frames = s.feed(frame);
        QCOMPARE(frames.size(), std::size_t{1});
        std::string corrupt = frame;
        corrupt[20] ^= 0x01;
        GnssStreamSplitter s2;
        QVERIFY(s2.feed(corrupt).empty());
        QCOMPARE(s2.stats().ubx_errors, std::uint64_t{1});
    }

    void ubxHpposllhAndRelposned()
    {
        std::vector<std::uint8_t> hp(36, 0);
        put32(hp, 4, 163179000);
        put32(hp, 8, 1705001328);
        put32(hp, 12, static_cast<std::uint32_t>(-458775252));
        hp[24] = static_cast<std::uint8_t>(-40);
        hp[25] = 21;
        put32(hp, 28, 143600);
        const auto v = decodeNavHpposllh(hp);
        QVERIFY(v);
        QVERIFY(std::abs(v->lat_deg - -45.877525179) < 1e-12);
        QVERIFY(std::abs(v->lon_deg - 170.500132760) < 1e-12);
        QCOMPARE(v->hacc_m, 14.36);
        std::vector<std::uint8_t> rel(64, 0);
        rel[0] = 1;
        rel[2] = 7;
        put32(rel, 8, 1234);                             // 12.34 m north
        rel[32] = 56;                                    // + 5.6 mm
        put32(rel, 12, static_cast<std::uint32_t>(-50)); // -0.5 m east
        put32(rel, 60, 0x01 | 0x02 | 0x04 | 0x10);       // fixed
        const auto r = decodeNavRelposned(rel);
        QVERIFY(r);
        QCOMPARE(r->ref_station_id, 7);
        QVERIFY(std::abs(r->n_m - 12.3456) < 1e-9);
        QVERIFY(std::abs(r->e_m + 0.5) < 1e-9);
        QCOMPARE(r->carr_soln, 2);
        QVERIFY(r->rel_pos_valid);
        rel[0] = 0;
        std::string error;
        QVERIFY(!decodeNavRelposned(rel, &error));
        QVERIFY(error.find("version") != std::string::npos);
    }

    void rtcmCrcAndStationPosition()
    {
        // CRC-24Q check value of the standard test string "123456789".
        const std::string check = "123456789";
        QCOMPARE(crc24q({reinterpret_cast<const std::uint8_t*>(check.data()), check.size()}), 0xCDE703u);
        // A 1005 message: type 1005, station 2003, GPS+GLO, ECEF of a point near Tokyo.
        std::vector<std::uint8_t> p(19, 0);
        auto setBits = [&](std::size_t pos, unsigned bits, std::int64_t value) {
            for (unsigned i = 0; i < bits; ++i) {
                const bool b = (static_cast<std::uint64_t>(value) >> (bits - 1 - i)) & 1u;
                const std::size_t bit = pos + i;
                if (b)
                    p[bit / 8] |= static_cast<std::uint8_t>(0x80 >> (bit % 8));
            }
        };
        setBits(0, 12, 1005);
        setBits(12, 12, 2003);
        setBits(30, 1, 1);
        setBits(31, 1, 1);
        setBits(34, 38, -39578261234);
        setBits(74, 38, 33249211234);
        setBits(114, 38, 37075301234);
        const auto pos = decodeStationPosition(p);
        QVERIFY(pos);
        QCOMPARE(pos->station_id, 2003);
        QCOMPARE(*rtcm3StationId(p), 2003);
        QVERIFY(pos->gps && pos->glonass && !pos->galileo);
        QVERIFY(std::abs(pos->ecef_x_m - -3957826.1234) < 1e-6);
        QVERIFY(std::abs(pos->ecef_y_m - 3324921.1234) < 1e-6);
        QVERIFY(std::abs(pos->ecef_z_m - 3707530.1234) < 1e-6);
        const Geodetic g = ecefToGeodetic(pos->ecef_x_m, pos->ecef_y_m, pos->ecef_z_m);
        double x = 0, y = 0, z = 0;
        geodeticToEcef(g, &x, &y, &z);
        QVERIFY(std::abs(x - pos->ecef_x_m) < 1e-4 && std::abs(y - pos->ecef_y_m) < 1e-4 &&
                std::abs(z - pos->ecef_z_m) < 1e-4);
        // Diagnostics: base position, a robot 12 km away triggers the warning.
        RtcmDiagnostics d;
        const std::string frame = rtcm3Frame(p);
        d.addBytes(frame, 0.0);
        d.addBytes(frame, 1.0);
        QCOMPARE(d.types().at(1005).count, std::uint64_t{2});
        QCOMPARE(*d.age_s(1005, 3.0), 2.0);
        QVERIFY(d.basePosition());
        d.setRobotPosition(g.lat_deg, g.lon_deg, g.height_m);
        QVERIFY(*d.baselineM() < 1e-3);
        QVERIFY(d.warning(1.5).empty());
        d.setRobotPosition(g.lat_deg + 12000.0 / 111000.0, g.lon_deg, g.height_m);
        QVERIFY(*d.baselineM() > 11000);
        QVERIFY(QString::fromStdString(d.warning(1.5)).contains(QStringLiteral("more than 10 km")));
    }

    void splitterResynchronises()
    {
        // Seeded: random garbage, comment lines and valid frames of the three kinds, fed in random
        // chunks; every valid frame comes out once, in order, and nothing else.
        std::mt19937 rng(20261213);
        for (int round = 0; round < 50; ++round) {
            std::string stream = "# gpsd-style header\n#\n";
            std::vector<std::pair<FrameKind, std::string>> expected;
            for (int i = 0; i < 40; ++i) {
                const int what = static_cast<int>(rng() % 4);
                if (what == 0) {
                    const std::string s = withChecksum("GNGGA,2314" + std::to_string(10 + i) +
                                                       ".00,4503.94632,N,00739.54368,E,5,12,0.82,257.4,M,47.2,M,0.0,0041");
                    stream += s + "\r\n";
                    expected.push_back({FrameKind::Nmea, s});
                } else if (what == 1) {
                    std::vector<std::uint8_t> payload(rng() % 200);
                    for (auto& b : payload)
                        b = static_cast<std::uint8_t>(rng());
                    const std::string f = ubxFrame(1, static_cast<std::uint8_t>(rng()), payload);
                    stream += f;
                    expected.push_back({FrameKind::Ubx, f});
                } else if (what == 2) {
                    std::vector<std::uint8_t> payload(2 + rng() % 400);
                    for (auto& b : payload)
                        b = static_cast<std::uint8_t>(rng());
                    const std::string f = rtcm3Frame(payload);
                    stream += f;
                    expected.push_back({FrameKind::Rtcm3, f});
                } else {
                    // Garbage without sync characters, so it cannot hide a frame start.
                    const std::size_t n = 1 + rng() % 30;
                    for (std::size_t k = 0; k < n; ++k) {
                        char c = static_cast<char>(rng());
                        if (c == '$' || c == '#' || c == static_cast<char>(0xB5) || c == static_cast<char>(0xD3))
                            c = 'x';
                        stream += c;
                    }
                }
            }
            GnssStreamSplitter s;
            std::vector<GnssFrame> got;
            std::size_t pos = 0;
            while (pos < stream.size()) {
                const std::size_t n = std::min<std::size_t>(1 + rng() % 64, stream.size() - pos);
                for (auto& f : s.feed(std::string_view(stream).substr(pos, n)))
                    got.push_back(std::move(f));
                pos += n;
            }
            for (auto& f : s.finish())
                got.push_back(std::move(f));
            std::vector<GnssFrame> frames;
            for (auto& f : got)
                if (f.kind != FrameKind::Comment)
                    frames.push_back(f);
            QCOMPARE(frames.size(), expected.size());
            for (std::size_t k = 0; k < frames.size(); ++k) {
                QCOMPARE(frames[k].kind, expected[k].first);
                QVERIFY(frames[k].bytes == expected[k].second);
            }
            QCOMPARE(s.stats().bytes, std::uint64_t(stream.size()));
        }
    }

    void splitterStartsMidMessage()
    {
        std::vector<std::uint8_t> payload(300);
        for (std::size_t i = 0; i < payload.size(); ++i)
            payload[i] = static_cast<std::uint8_t>(i * 7 + 0xD3);
        const std::string f = rtcm3Frame(payload);
        const std::string stream = f.substr(150) + f + f;
        const Rtcm3Counts c = countRtcm3(stream);
        QCOMPARE(c.messages.size(), std::size_t{1});
        QCOMPARE(c.messages.begin()->second, std::uint64_t{2});
        QCOMPARE(c.bytes, std::uint64_t(stream.size()));
        QCOMPARE(c.frame_bytes, std::uint64_t(2 * f.size()));
    }

    void assemblerMergesUbxAndNmea()
    {
        GnssEpochAssembler a;
        std::vector<GnssFix> out;
        auto feed = [&](const std::vector<GnssFix>& v) { out.insert(out.end(), v.begin(), v.end()); };
        for (int sec = 8; sec < 11; ++sec) {
            const auto pvt = navPvtPayload(515658000u + static_cast<std::uint32_t>(sec) * 1000u, sec, 3, 0x43,
                                           450657720, 76590613, 92);
            GnssFrame ubx{FrameKind::Ubx, ubxFrame(1, 7, pvt), 0};
            feed(a.add(ubx));
            const std::string t = "2314" + std::to_string(sec < 10 ? 0 : 1) + std::to_string(sec % 10) + ".00";
            feed(a.add(*parseNmea(withChecksum("GNGGA," + t + ",4503.94632,N,00739.54368,E,5,12,0.82,257.4,M,47.2,M,0.0,0041")).sentence));
            feed(a.add(*parseNmea(withChecksum("GNGST," + t + ",32,0.19,0.12,97,0.049,0.078,0.088")).sentence));
        }
        if (auto f = a.finish())
            out.push_back(*f);
        QCOMPARE(out.size(), std::size_t{3});
        QCOMPARE(QString::fromStdString(isoTime(out[0])), QStringLiteral("2025-04-11T23:14:08.000Z"));
        QCOMPARE(out[0].fix, FixClass::RtkFloat);
        QCOMPARE(*out[0].hacc_m, 0.092); // UBX hAcc beats GST
        QVERIFY(std::abs(*out[0].lat_deg - (45 + 3.94632 / 60)) < 1e-12); // the last position wins
        QVERIFY(out[0].from_ubx && out[0].from_nmea);
    }
};

QTEST_GUILESS_MAIN(TestGnssParsers)
#include "test_gnss_parsers.moc"
