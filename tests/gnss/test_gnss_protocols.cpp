// Unit tests of the NTRIP protocol functions (URL, request, reply, chunked transfer, source
// table) on hand-built and seeded random input and on gpsd's two NTRIP captures.
#include "gnss_test_util.hpp"
#include "test_data.hpp"

#include "parkbot/comms/gnss/nmea.hpp"
#include "parkbot/comms/gnss/ntrip_protocol.hpp"
#include "parkbot/comms/gnss/rtcm2.hpp"
#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/core/error.hpp"

#include <QTest>

#include <cmath>
#include <random>

using namespace parkbot::gnss;
using namespace parkbot::test;

namespace {

std::string_view view(const QByteArray& b)
{
    return {b.constData(), static_cast<std::size_t>(b.size())};
}

// A gpsd capture without its '#' comment lines.
QByteArray withoutComments(const QByteArray& log)
{
    QByteArray out;
    qsizetype i = 0;
    while (i < log.size() && log[i] == '#') {
        const qsizetype nl = log.indexOf('\n', i);
        i = nl < 0 ? log.size() : nl + 1;
    }
    out = log.mid(i);
    return out;
}

} // namespace

class TestGnssProtocols : public QObject {
    Q_OBJECT
private slots:
    void ntripUrls()
    {
        const NtripRequest a = parseNtripUrl("ntrip://us%40er:p%3Ass@caster.example:2102/MOUNT1");
        QCOMPARE(a.host, std::string("caster.example"));
        QCOMPARE(a.port, std::uint16_t{2102});
        QCOMPARE(a.mountpoint, std::string("MOUNT1"));
        QCOMPARE(a.user, std::string("us@er"));
        QCOMPARE(a.password, std::string("p:ss"));
        const NtripRequest b = parseNtripUrl("http://caster.example");
        QCOMPARE(b.port, std::uint16_t{2101});
        QVERIFY(b.mountpoint.empty());
        QVERIFY(b.user.empty());
        for (const char* bad : {"caster.example/M", "ntrip://:2101/M", "ntrip://h:0/M", "ntrip://h:99999/M",
                                "ntrip://h:x/M", "ntrip://h/M/N", "ntrip://u:%4@h/M"}) {
            try {
                parseNtripUrl(bad);
                QFAIL(bad);
            } catch (const parkbot::Error& e) {
                QVERIFY2(std::string(e.what()).find(bad) != std::string::npos, e.what());
            }
        }
    }

    void requests()
    {
        NtripRequest r;
        r.host = "h";
        r.port = 2101;
        r.mountpoint = "M";
        r.user = "user";
        r.password = "pass";
        r.version = 1;
        const std::string v1 = buildNtripRequest(r);
        QVERIFY(v1.rfind("GET /M HTTP/1.0\r\n", 0) == 0);
        QVERIFY(v1.find("Authorization: Basic dXNlcjpwYXNz\r\n") != std::string::npos);
        QVERIFY(v1.find("Ntrip-Version") == std::string::npos);
        QVERIFY(v1.size() > 4 && v1.substr(v1.size() - 4) == "\r\n\r\n");
        r.version = 2;
        const std::string v2 = buildNtripRequest(r);
        QVERIFY(v2.rfind("GET /M HTTP/1.1\r\nHost: h:2101\r\nNtrip-Version: Ntrip/2.0\r\n", 0) == 0);
        QCOMPARE(base64(""), std::string());
        QCOMPARE(base64("a"), std::string("YQ=="));
        QCOMPARE(base64("ab"), std::string("YWI="));
        QCOMPARE(base64("abc"), std::string("YWJj"));
    }

    // The GGA from makeGga() ends with CRLF; as the Ntrip-GGA header it ended the request early,
    // and the rest of the header reached the caster as stream data.
    void regressionNtripGgaHeaderKeepsRequestWhole()
    {
        NtripRequest r;
        r.host = "h";
        r.mountpoint = "M";
        r.gga = makeGga(35.9, 138.4, 50.0, 12 * 3'600'000);
        const std::string req = buildNtripRequest(r);
        QCOMPARE(req.find("\r\n\r\n"), req.size() - 4);
        const auto at = req.find("Ntrip-GGA: $GPGGA,");
        QVERIFY(at != std::string::npos);
        const std::string line = req.substr(at + 11, req.find("\r\n", at) - at - 11);
        const NmeaResult g = parseNmea(line);
        QVERIFY2(g.sentence && g.sentence->kind == NmeaKind::Gga, g.error.c_str());
    }

    void replies()
    {
        NtripReply r = parseNtripReply("ICY 200 OK\r\n\xD3\x00");
        QCOMPARE(r.kind, NtripReplyKind::Stream);
        QCOMPARE(r.header_bytes, std::size_t{12});
        QCOMPARE(parseNtripReply("ICY 200").kind, NtripReplyKind::Incomplete);
        r = parseNtripReply("HTTP/1.1 200 OK\r\nNtrip-Version: Ntrip/2.0\r\nContent-Type: gnss/data\r\n"
                            "Transfer-Encoding: chunked\r\n\r\n1\r\nx");
        QCOMPARE(r.kind, NtripReplyKind::Stream);
        QVERIFY(r.chunked);
        QCOMPARE(r.headers.at("ntrip-version"), std::string("Ntrip/2.0"));
        r = parseNtripReply("HTTP/1.1 200 OK\r\nContent-Type: gnss/sourcetable\r\nContent-Length: 16\r\n\r\n");
        QCOMPARE(r.kind, NtripReplyKind::SourceTable);
        QCOMPARE(r.content_length.value_or(0), std::size_t{16});
        QCOMPARE(parseNtripReply("HTTP/1.0 401 Unauthorized\r\n").kind, NtripReplyKind::Unauthorized); // str2str
        QCOMPARE(parseNtripReply("HTTP/1.1 401 Unauthorized\r\nWWW-Authenticate: Basic\r\n\r\n").kind, NtripReplyKind::Unauthorized);
        QCOMPARE(parseNtripReply("HTTP/1.1 404 Not Found\r\n\r\n").kind, NtripReplyKind::NotFound);
        r = parseNtripReply("SSH-2.0-OpenSSH\r\n\r\n");
        QCOMPARE(r.kind, NtripReplyKind::Error);
        QVERIFY(r.message.find("SSH-2.0") != std::string::npos);
        QCOMPARE(parseNtripReply(std::string(5000, 'x')).kind, NtripReplyKind::Error);
    }

    void chunkedTransferRandomised()
    {
        std::mt19937 rng(5);
        for (int round = 0; round < 200; ++round) {
            std::string body, wire;
            const int chunks = std::uniform_int_distribution<int>(0, 12)(rng);
            for (int c = 0; c < chunks; ++c) {
                std::string part(static_cast<std::size_t>(std::uniform_int_distribution<int>(1, 900)(rng)), '\0');
                for (char& ch : part)
                    ch = static_cast<char>(rng());
                char size[16];
                std::snprintf(size, sizeof size, round % 2 ? "%zx" : "%zX;ext=1", part.size());
                wire += std::string(size) + "\r\n" + part + "\r\n";
                body += part;
            }
            wire += "0\r\n\r\n";
            ChunkedDecoder d;
            std::string out;
            for (std::size_t i = 0; i < wire.size();) {
                const std::size_t n = std::min<std::size_t>(wire.size() - i, std::uniform_int_distribution<std::size_t>(1, 300)(rng));
                QVERIFY2(d.feed(std::string_view(wire).substr(i, n), out), d.error().c_str());
                i += n;
            }
            QVERIFY(d.finished());
            QVERIFY(out == body);
        }
        ChunkedDecoder bad;
        std::string out;
        QVERIFY(!bad.feed("zz\r\n", out));
        QVERIFY(bad.error().find("zz") != std::string::npos);
        ChunkedDecoder noCrlf;
        QVERIFY(!noCrlf.feed("2\r\nabXY", out));
    }

    void gpsdSourceTableCaptureParses()
    {
        const QString path = sharedData(QStringLiteral("gnss/gpsd-ntrip_sourcetable.log"));
        QVERIFY(!path.isEmpty());
        const QByteArray capture = withoutComments(readWholeFile(path));
        const NtripReply r = parseNtripReply(view(capture));
        QCOMPARE(r.kind, NtripReplyKind::SourceTable);
        QCOMPARE(r.status_line, std::string("SOURCETABLE 200 OK"));
        const QByteArray body = capture.mid(static_cast<qsizetype>(r.header_bytes));
        // The capture keeps LF line ends only; the caster's Content-Length counted CRLF.
        QVERIFY(!body.contains('\r'));
        QCOMPARE(r.content_length.value_or(0), static_cast<std::size_t>(body.size() + body.count('\n')));
        const SourceTable t = parseSourceTable(view(body));
        QVERIFY(t.complete);
        QVERIFY2(t.problems.empty(), t.problems.empty() ? "" : t.problems.front().c_str());
        // Independent count of the records.
        qsizetype str = 0, cas = 0;
        for (const QByteArray& line : body.split('\n')) {
            str += line.startsWith("STR;");
            cas += line.startsWith("CAS;");
        }
        QVERIFY(str > 0);
        QCOMPARE(static_cast<qsizetype>(t.streams.size()), str);
        QCOMPARE(static_cast<qsizetype>(t.casters.size()), cas);
        const SourceTableStream* eps = t.find("EPS");
        QVERIFY(eps);
        QCOMPARE(eps->format, std::string("RTCM2.3"));
        QCOMPARE(eps->nav_system, std::string("GPS+GLO"));
        QVERIFY(eps->nmea_required);
        QCOMPARE(eps->solution, 1);
        QCOMPARE(eps->lat_deg.value_or(0), 52.48);
        QCOMPARE(eps->lon_deg.value_or(0), 13.30);
        QCOMPARE(eps->bitrate.value_or(0), 2000);
        QCOMPARE(t.casters.front().port, std::uint16_t{2101});
    }

    void gpsdNtripStreamCaptureParses()
    {
        // The capture holds gpsd's request, the caster's "ICY 200 OK" and RTCM 2 data.
        const QString path = sharedData(QStringLiteral("gnss/gpsd-naujoks-ntrip.log"));
        QVERIFY(!path.isEmpty());
        const QByteArray capture = withoutComments(readWholeFile(path));
        const qsizetype requestEnd = capture.indexOf("\n\n");
        QVERIFY(requestEnd > 0);
        QVERIFY(capture.startsWith("GET /EPS_NI HTTP/1.1\n"));
        const QByteArray reply = capture.mid(requestEnd + 2);
        const NtripReply r = parseNtripReply(view(reply));
        QCOMPARE(r.kind, NtripReplyKind::Stream);
        QCOMPARE(r.message, std::string("stream accepted (NTRIP v1)"));
        // The body starts right after the empty line that follows "ICY 200 OK" and is RTCM 2.3
        // (the source table says EPS is RTCM2.3): the messages must be gpsd's, field for field.
        QCOMPARE(static_cast<qsizetype>(r.header_bytes), qsizetype(12));
        const QByteArray body = reply.mid(static_cast<qsizetype>(r.header_bytes));
        Rtcm2Framer framer;
        const auto messages = framer.feed(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(body.constData()),
                                                                        static_cast<std::size_t>(body.size())));
        QCOMPARE(framer.stats().parity_losses, std::uint64_t{0});
        QList<QJsonObject> gpsd;
        for (const QJsonObject& o : jsonLines(readWholeFile(path + QStringLiteral(".chk"))))
            if (o.value(QStringLiteral("class")) == QLatin1String("RTCM2"))
                gpsd.append(o);
        QCOMPARE(gpsd.size(), qsizetype(11));
        // gpsd needs one message to lock on; Parkbot also decodes that first one (type 3).
        QCOMPARE(messages.size(), std::size_t{12});
        for (qsizetype i = 0; i < gpsd.size(); ++i) {
            const Rtcm2Message& m = messages[static_cast<std::size_t>(i) + 1];
            QCOMPARE(m.type, gpsd[i].value(QStringLiteral("type")).toInt());
            QCOMPARE(m.station_id, gpsd[i].value(QStringLiteral("station_id")).toInt());
            QCOMPARE(m.sequence, gpsd[i].value(QStringLiteral("seqnum")).toInt());
            QCOMPARE(static_cast<int>(m.data_words.size()), gpsd[i].value(QStringLiteral("length")).toInt());
            QVERIFY(std::abs(m.zcount_s - gpsd[i].value(QStringLiteral("zcount")).toDouble()) < 1e-6);
        }
        // The first: type 3, the reference station's ECEF position (3 x 32 bits, 0.01 m): the
        // SAPOS station EPS_NI must be in Lower Saxony.
        const Rtcm2Message& m3 = messages.front();
        QCOMPARE(m3.type, 3);
        QCOMPARE(m3.data_words.size(), std::size_t{4});
        std::uint8_t bits[12];
        for (std::size_t w = 0; w < 4; ++w)
            for (std::size_t b = 0; b < 3; ++b)
                bits[w * 3 + b] = static_cast<std::uint8_t>(m3.data_words[w] >> (16 - 8 * b));
        const std::span<const std::uint8_t> all(bits, 12);
        const Geodetic g = ecefToGeodetic(rtcmSignedBits(all, 0, 32) * 0.01, rtcmSignedBits(all, 32, 32) * 0.01,
                                          rtcmSignedBits(all, 64, 32) * 0.01);
        QVERIFY2(g.lat_deg > 51.2 && g.lat_deg < 54.0 && g.lon_deg > 6.5 && g.lon_deg < 11.7,
                 qPrintable(QStringLiteral("%1, %2").arg(g.lat_deg).arg(g.lon_deg)));
    }

    void rtcm2ParityMatchesTheIcdAndResynchronises()
    {
        // Seeded random RTCM 2 messages, encoded here with the library's parity and the 6-of-8
        // byte packing, behind random non-data garbage: every message comes back.
        std::mt19937 rng(2);
        std::vector<std::uint8_t> wire(37, 0x00); // garbage that is never a data byte
        std::vector<Rtcm2Message> sent;
        std::uint32_t prev = 0; // previous word (for D29*, D30*)
        std::uint64_t bitbuf = 0;
        int nbits = 0;
        auto emitWord = [&](std::uint32_t data) {
            std::uint32_t w = ((prev & 3u) << 30) | (data & 0xFFFFFFu) << 6;
            w |= rtcm2Parity(w);
            const std::uint32_t onWire = (w & 0x40000000u) ? (w ^ 0x3FFFFFC0u) : w; // D30* set: data inverted
            prev = w;
            for (int i = 29; i >= 0; --i) {
                bitbuf = (bitbuf << 1) | ((onWire >> i) & 1u);
                if (++nbits == 6) {
                    std::uint8_t b = 0;
                    for (int k = 0; k < 6; ++k) // least significant bit first on the wire
                        b |= static_cast<std::uint8_t>(((bitbuf >> (5 - k)) & 1u) << k);
                    wire.push_back(0x40 | b);
                    nbits = 0;
                    bitbuf = 0;
                }
            }
        };
        for (int i = 0; i < 40; ++i) {
            Rtcm2Message m;
            m.type = std::uniform_int_distribution<int>(1, 63)(rng);
            m.station_id = std::uniform_int_distribution<int>(0, 1023)(rng);
            m.sequence = i % 8;
            const int n = std::uniform_int_distribution<int>(0, 31)(rng);
            for (int k = 0; k < n; ++k)
                m.data_words.push_back(static_cast<std::uint32_t>(rng()) & 0xFFFFFF);
            emitWord(0x66u << 16 | static_cast<std::uint32_t>(m.type) << 10 | static_cast<std::uint32_t>(m.station_id));
            emitWord(static_cast<std::uint32_t>(i * 7) << 11 | static_cast<std::uint32_t>(m.sequence) << 8 |
                     static_cast<std::uint32_t>(n) << 3);
            for (std::uint32_t d : m.data_words)
                emitWord(d);
            sent.push_back(m);
        }
        Rtcm2Framer framer;
        const auto got = framer.feed(wire);
        QCOMPARE(got.size(), sent.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
            QCOMPARE(got[i].type, sent[i].type);
            QCOMPARE(got[i].station_id, sent[i].station_id);
            QCOMPARE(got[i].sequence, sent[i].sequence);
            QVERIFY(got[i].data_words == sent[i].data_words);
        }
        QCOMPARE(framer.stats().non_data_bytes, std::uint64_t{37});
    }
};

QTEST_GUILESS_MAIN(TestGnssProtocols)
#include "test_gnss_protocols.moc"
