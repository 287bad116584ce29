// The RTCM relay over MAVLink GPS_RTCM_DATA: fragmentation round trip for every message size
// 1..720 bytes (exact multiples of 180 included) through Parkbot's MAVLink codec, agreement with
// node-mavlink (ArduPilot's implementation, tools/gnss/rtcm_relay.js) in both directions,
// oversize messages and the bandwidth budget.
#include "gnss_test_util.hpp"
#include "test_data.hpp"

#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/comms/gnss/rtcm_relay.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/mavlink/parser.hpp"

#include <QProcess>
#include <QStandardPaths>
#include <QTest>

#include <random>

using namespace parkbot::gnss;
using namespace parkbot::test;
namespace mav = parkbot::comms::mavlink;

namespace {

std::vector<std::uint8_t> randomMessage(std::mt19937& rng, std::size_t n)
{
    std::vector<std::uint8_t> m(n);
    for (auto& b : m)
        b = static_cast<std::uint8_t>(rng());
    return m;
}

std::size_t expectedPackets(std::size_t n)
{
    if (n <= kRtcmFragmentBytes)
        return 1;
    const std::size_t full = (n + kRtcmFragmentBytes - 1) / kRtcmFragmentBytes;
    return full + (n % kRtcmFragmentBytes == 0 && full < kRtcmMaxFragments ? 1 : 0);
}

// Parses MAVLink bytes with Parkbot's codec and joins the GPS_RTCM_DATA fragments.
std::vector<std::string> receive(const std::vector<std::uint8_t>& wire, RtcmReassembler& r, std::uint64_t* crcErrors)
{
    std::vector<std::string> out;
    mav::Parser parser;
    auto sink = [&](mav::Parser::Parsed&& p) {
        if (const auto m = mav::decode<mav::msg::GpsRtcmData>(p.frame))
            if (auto whole = r.add(m->flags, std::span<const std::uint8_t>(m->data.data(), m->len)))
                out.push_back(*whole);
    };
    parser.feed(wire, sink);
    parser.flush(sink);
    *crcErrors = parser.stats().crcErrors;
    return out;
}

QByteArray runNode(const QStringList& args, const QByteArray& input)
{
    const QString node = QStandardPaths::findExecutable(QStringLiteral("node"));
    if (node.isEmpty()) {
        QTest::qFail("node is not installed (scripts/bootstrap installs it)", __FILE__, __LINE__);
        return {};
    }
    QProcess p;
    p.start(node, QStringList{sourceFile(QStringLiteral("tools/gnss/rtcm_relay.js"))} + args);
    if (!p.waitForStarted(5000))
        return {};
    p.write(input);
    p.closeWriteChannel();
    if (!p.waitForFinished(60000) || p.exitCode() != 0) {
        QTest::qFail(qPrintable(QStringLiteral("node rtcm_relay.js failed: ") + QString::fromUtf8(p.readAllStandardError())),
                     __FILE__, __LINE__);
        return {};
    }
    return p.readAllStandardOutput();
}

} // namespace

class TestGnssRelay : public QObject {
    Q_OBJECT
    std::vector<std::vector<std::uint8_t>> messages_; // sizes 1..720
private slots:
    void initTestCase()
    {
        std::mt19937 rng(233);
        for (std::size_t n = 1; n <= kRtcmMaxReassembled; ++n)
            messages_.push_back(randomMessage(rng, n));
    }

    void fragmentsRoundTripEverySize()
    {
        RtcmRelay relay;
        RtcmReassembler r;
        std::vector<std::uint8_t> wire;
        for (const auto& m : messages_) {
            const RtcmFragmentResult f = fragmentRtcm(m, 7);
            QCOMPARE(f.packets.size(), expectedPackets(m.size()));
            QVERIFY(!f.oversize);
            for (const RtcmPacket& p : f.packets) {
                QVERIFY(p.data.size() <= kRtcmFragmentBytes);
                QCOMPARE(rtcmSequenceId(p.flags), 7u);
                QCOMPARE(rtcmIsFragmented(p.flags), m.size() > kRtcmFragmentBytes);
            }
            for (const auto& frame : relay.relay(m, 0.0))
                wire.insert(wire.end(), frame.begin(), frame.end());
        }
        std::uint64_t crcErrors = 0;
        const auto got = receive(wire, r, &crcErrors);
        QCOMPARE(crcErrors, std::uint64_t{0});
        QCOMPARE(got.size(), messages_.size());
        for (std::size_t i = 0; i < got.size(); ++i)
            QVERIFY2(got[i] == std::string(messages_[i].begin(), messages_[i].end()), qPrintable(QString::number(i + 1)));
        QCOMPARE(r.droppedIncomplete(), std::uint64_t{0});
        QCOMPARE(relay.stats().messages, std::uint64_t{messages_.size()});
        QCOMPARE(relay.stats().link_bytes, std::uint64_t{wire.size()});
        QCOMPARE(relay.stats().oversize, std::uint64_t{0});
    }

    void nodeMavlinkDecodesParkbotFrames()
    {
        RtcmRelay relay;
        QByteArray wire;
        for (const auto& m : messages_)
            for (const auto& frame : relay.relay(m, 0.0))
                wire.append(reinterpret_cast<const char*>(frame.data()), static_cast<qsizetype>(frame.size()));
        const QList<QJsonObject> lines = jsonLines(runNode({QStringLiteral("decode")}, wire));
        QCOMPARE(lines.size(), static_cast<qsizetype>(messages_.size()) + 1);
        const QJsonObject summary = lines.back();
        QCOMPARE(summary.value(QStringLiteral("bad_frames")).toInt(), 0);
        QCOMPARE(summary.value(QStringLiteral("packets")).toInteger(), static_cast<qint64>(relay.stats().packets));
        for (std::size_t i = 0; i < messages_.size(); ++i) {
            const QByteArray expected = QByteArray(reinterpret_cast<const char*>(messages_[i].data()),
                                                   static_cast<qsizetype>(messages_[i].size())).toHex();
            QVERIFY2(lines[static_cast<qsizetype>(i)].value(QStringLiteral("hex")).toString().toLatin1() == expected,
                     qPrintable(QStringLiteral("message of %1 bytes").arg(i + 1)));
        }
    }

    void nodeMavlinkFramesMatchByteForByte()
    {
        // node-mavlink fragments the same messages by the same rule, with the same sender ids
        // (255/190) and sequence numbers from 0: the frames must be identical.
        QByteArray hexLines;
        for (const auto& m : messages_)
            hexLines += QByteArray(reinterpret_cast<const char*>(m.data()), static_cast<qsizetype>(m.size())).toHex() + '\n';
        const QList<QByteArray> theirs = runNode({QStringLiteral("encode")}, hexLines).trimmed().split('\n');
        RtcmRelay relay;
        QList<QByteArray> ours;
        for (const auto& m : messages_)
            for (const auto& frame : relay.relay(m, 0.0))
                ours.append(QByteArray(reinterpret_cast<const char*>(frame.data()), static_cast<qsizetype>(frame.size())).toHex());
        QCOMPARE(ours.size(), theirs.size());
        for (qsizetype i = 0; i < ours.size(); ++i)
            QVERIFY2(ours[i] == theirs[i], qPrintable(QStringLiteral("frame %1:\n ours   %2\n theirs %3").arg(i).arg(ours[i], theirs[i])));
        // And Parkbot's receiver rebuilds the messages from node-mavlink's frames.
        std::vector<std::uint8_t> wire;
        for (const QByteArray& h : theirs) {
            const QByteArray b = QByteArray::fromHex(h);
            wire.insert(wire.end(), b.begin(), b.end());
        }
        RtcmReassembler r;
        std::uint64_t crcErrors = 0;
        const auto got = receive(wire, r, &crcErrors);
        QCOMPARE(got.size(), messages_.size());
        for (std::size_t i = 0; i < got.size(); ++i)
            QVERIFY(got[i] == std::string(messages_[i].begin(), messages_[i].end()));
    }

    void lostFragmentDropsOnlyThatMessage()
    {
        std::mt19937 rng(9);
        const auto a = randomMessage(rng, 500), b = randomMessage(rng, 400);
        const auto fa = fragmentRtcm(a, 1), fb = fragmentRtcm(b, 2);
        RtcmReassembler r;
        auto add = [&](const RtcmPacket& p) {
            return r.add(p.flags, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(p.data.data()), p.data.size()));
        };
        QVERIFY(!add(fa.packets[0]));
        QVERIFY(!add(fa.packets[2])); // fragment 1 lost
        QVERIFY(!add(fb.packets[0]));
        QVERIFY(!add(fb.packets[1]));
        const auto whole = add(fb.packets[2]);
        QVERIFY(whole && *whole == std::string(b.begin(), b.end()));
        QCOMPARE(r.droppedIncomplete(), std::uint64_t{1});
    }

    void oversizeIsReportedNotCut()
    {
        // A 1023-byte payload (RTCM's maximum) in a frame: 1029 bytes, more than 4 fragments.
        std::vector<std::uint8_t> payload(1023, 0x55);
        payload[0] = static_cast<std::uint8_t>(1077 >> 4);
        payload[1] = static_cast<std::uint8_t>((1077 & 0xF) << 4);
        const std::string frame = rtcm3Frame(payload);
        RtcmRelay relay;
        const auto frames = relay.relay(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(frame.data()), frame.size()), 0.0);
        QCOMPARE(frames.size(), std::size_t{6}); // ceil(1029 / 180)
        QCOMPARE(relay.stats().oversize, std::uint64_t{1});
        QCOMPARE(relay.stats().rtcm_bytes, std::uint64_t{1029});
        QVERIFY2(relay.stats().last_problem.find("1077") != std::string::npos &&
                     relay.stats().last_problem.find("1029 bytes") != std::string::npos,
                 relay.stats().last_problem.c_str());
        // Every byte arrives: the packets pass through unfragmented, in order.
        RtcmReassembler r;
        std::string joined;
        for (const auto& f : frames) {
            mav::Parser parser;
            parser.feed(f, [&](mav::Parser::Parsed&& p) {
                const auto m = mav::decode<mav::msg::GpsRtcmData>(p.frame);
                QVERIFY(m && !rtcmIsFragmented(m->flags));
                joined += *r.add(m->flags, std::span<const std::uint8_t>(m->data.data(), m->len));
            });
        }
        QVERIFY(joined == frame);
    }

    void bandwidthBudget()
    {
        std::mt19937 rng(4);
        const auto m = randomMessage(rng, 300); // 10 Hz x 300 B = 3 KB/s of RTCM
        RtcmRelay tight(1000.0), roomy(10'000.0);
        for (int i = 0; i < 30; ++i) {
            tight.relay(m, i * 0.1);
            roomy.relay(m, i * 0.1);
        }
        const double rate = roomy.linkBytesPerSecond(2.9);
        // 10 messages a second of 2 packets each, 12 bytes MAVLink 2 overhead per packet.
        QVERIFY2(rate > 3000 && rate < 3300, qPrintable(QString::number(rate)));
        QVERIFY(roomy.stats().last_problem.empty());
        QCOMPARE(roomy.stats().over_budget_s, std::uint64_t{0});
        QVERIFY(tight.stats().over_budget_s >= 2);
        QVERIFY2(tight.stats().last_problem.find("budget of 1000 B/s") != std::string::npos, tight.stats().last_problem.c_str());
    }
};

QTEST_GUILESS_MAIN(TestGnssRelay)
#include "test_gnss_relay.moc"
