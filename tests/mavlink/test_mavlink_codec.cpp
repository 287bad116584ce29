// MAVLink codec: CRC, framing, truncation, extensions, v1, the byte-stream parser's
// resynchronisation and counters, and tlog files (signing: test_mavlink_signing.cpp).
#include "parkbot/comms/mavlink/crc.hpp"
#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/mavlink/parser.hpp"
#include "parkbot/comms/mavlink/registry.hpp"
#include "parkbot/comms/mavlink/statustext_chunks.hpp"
#include "parkbot/comms/mavlink/tlog.hpp"
#include "parkbot/core/error.hpp"

#include <QTemporaryDir>
#include <QTest>

#include <cstring>
#include <random>

using namespace parkbot::comms::mavlink;

namespace {

std::vector<std::uint8_t> bytesOf(const Frame& f) { return serialize(f); }

std::vector<Parser::Parsed> parseAll(Parser& p, const std::vector<std::uint8_t>& bytes, std::size_t chunk = 7)
{
    std::vector<Parser::Parsed> out;
    for (std::size_t i = 0; i < bytes.size(); i += chunk) {
        p.feed(bytes.data() + i, std::min(chunk, bytes.size() - i), [&](Parser::Parsed&& f) { out.push_back(std::move(f)); });
        if (p.pending() > 2 * kMaxFrameLength) // the buffer stays capped whatever arrives
            qFatal("parser holds %zu bytes", p.pending());
    }
    p.flush([&](Parser::Parsed&& f) { out.push_back(std::move(f)); });
    return out;
}

} // namespace

class TestMavlinkCodec : public QObject {
    Q_OBJECT
private slots:
    // Found looking at the station: robot messages were cut at STATUSTEXT's 50 bytes ("pickup:
    // still trash in view after attempt 1, rakin"). Long texts go in MAVLink 2 chunks now.
    void regressionLongStatusTextsGoInChunks()
    {
        std::mt19937 rng(2026);
        const std::vector<std::string> alphabet{"a", "b", " ", ":", "0", "\u00e4", "\u2026", "\u26a0"}; // 1-3 byte UTF-8
        for (int trial = 0; trial < 300; ++trial) {
            std::string text;
            const int length = std::uniform_int_distribution<int>(0, 330)(rng);
            while (static_cast<int>(text.size()) < length)
                text += alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
            const auto chunks = chunkStatusText(4, text, 77);
            QVERIFY(!chunks.empty());
            if (text.size() <= 50) {
                QCOMPARE(chunks.size(), std::size_t(1));
                QCOMPARE(chunks[0].id, std::uint16_t(0));
            } else {
                QCOMPARE(chunks.size(), text.size() / 50 + 1); // an empty last chunk after a multiple of 50
                for (std::size_t i = 0; i < chunks.size(); ++i) {
                    QCOMPARE(chunks[i].id, std::uint16_t(77));
                    QCOMPARE(chunks[i].chunk_seq, std::uint8_t(i));
                }
            }
            // Through the wire format and back, then joined.
            StatusTextAssembler joiner;
            std::vector<StatusTextAssembler::Text> got;
            Sender sender;
            for (const auto& c : chunks) {
                const auto parsed = decode<msg::Statustext>(encode(c, sender));
                QVERIFY(parsed.has_value());
                for (auto& t : joiner.add(*parsed, 1.0))
                    got.push_back(t);
            }
            QCOMPARE(got.size(), std::size_t(1));
            QCOMPARE(got[0].severity, std::uint8_t(4));
            QCOMPARE(got[0].text, text);
        }
        // A lost middle chunk shows as an ellipsis; a lost last chunk is given up after kStale_s.
        const std::string text(120, 'x');
        auto chunks = chunkStatusText(6, text, 9);
        QCOMPARE(chunks.size(), std::size_t(3));
        StatusTextAssembler joiner;
        QVERIFY(joiner.add(chunks[0], 0.0).empty());
        const auto joined = joiner.add(chunks[2], 0.1);
        QCOMPARE(joined.size(), std::size_t(1));
        QCOMPARE(joined[0].text, std::string(50, 'x') + "\u2026" + std::string(20, 'x'));
        QVERIFY(joiner.add(chunks[0], 1.0).empty());
        msg::Statustext later;
        later.severity = 6;
        std::memcpy(later.text.data(), "next", 4);
        const auto flushed = joiner.add(later, 1.0 + StatusTextAssembler::kStale_s + 0.1);
        QCOMPARE(flushed.size(), std::size_t(2));
        QCOMPARE(flushed[0].text, std::string(50, 'x') + "\u2026");
        QCOMPARE(flushed[1].text, std::string("next"));
    }

    void crcKnownValue()
    {
        // CRC-16/MCRF4XX check value of "123456789" is 0x6F91.
        const std::string s = "123456789";
        QCOMPARE(crcCalculate(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), std::uint16_t(0x6F91));
    }

    void crcExtraOfEveryMessage()
    {
        for (const MessageInfo* info : knownMessageInfos()) {
            QVERIFY2(computeCrcExtra(*info) == info->crcExtra, info->name.c_str());
            // Wire order: non-extension fields by element size, largest first.
            std::size_t last = 8;
            for (const FieldInfo& f : info->fields) {
                if (f.extension)
                    break;
                QVERIFY2(fieldTypeSize(f.type) <= last, (info->name + "." + f.name).c_str());
                last = fieldTypeSize(f.type);
            }
        }
    }

    void heartbeatBytes()
    {
        // A reference frame: HEARTBEAT from node-mavlink (sysid 42, compid 7, seq 1).
        msg::Heartbeat hb;
        hb.custom_mode = 2693262067u;
        hb.type = 0;
        hb.autopilot = 135;
        hb.base_mode = 251;
        hb.system_status = 247;
        hb.mavlink_version = 71;
        Sender s{42, 7, 0};
        const Frame f = encode(hb, s);
        QCOMPARE(f.seq, std::uint8_t(0));
        std::vector<std::uint8_t> bytes = bytesOf(f);
        QCOMPARE(bytes.size(), std::size_t(10 + 9 + 2));
        // node-mavlink output for these values (from tools/mavlink/interop.js encode 1 0)
        // differs only in seq; compare header+payload and that our CRC validates.
        const std::vector<std::uint8_t> payload = {0xf3, 0xea, 0x87, 0xa0, 0x00, 0x87, 0xfb, 0xf7, 0x47};
        QVERIFY(std::equal(payload.begin(), payload.end(), bytes.begin() + 10));
        const FrameAt r = frameAt(bytes.data(), bytes.size());
        QCOMPARE(int(r.status), int(FrameStatus::Ok));
        auto back = decode<msg::Heartbeat>(r.frame);
        QVERIFY(back);
        QCOMPARE(back->custom_mode, hb.custom_mode);
        QCOMPARE(back->mavlink_version, hb.mavlink_version);
    }

    void truncationAndExtensions()
    {
        msg::SysStatus st;
        st.voltage_battery = 12600;
        Sender s;
        Frame f = encode(st, s);
        // voltage_battery is at offset 14..15; everything after is zero, extensions too.
        QCOMPARE(f.payload.size(), std::size_t(16));
        auto back = decode<msg::SysStatus>(f);
        QCOMPARE(back->voltage_battery, std::uint16_t(12600));
        QCOMPARE(back->onboard_control_sensors_health_extended, 0u);

        st.onboard_control_sensors_health_extended = 0x05000000;
        f = encode(st, s);
        QCOMPARE(f.payload.size(), messageInfo<msg::SysStatus>().maxLength);
        QCOMPARE(decode<msg::SysStatus>(f)->onboard_control_sensors_health_extended, 0x05000000u);

        // All-zero payload keeps one byte.
        f = encode(msg::MissionClearAll{}, s);
        QCOMPARE(f.payload.size(), std::size_t(1));
    }

    void impossibleFramesAreErrors()
    {
        Sender s;
        Frame f = makeFrame(s, 42424, 0, std::vector<std::uint8_t>(256, 1), 256);
        QVERIFY_THROWS_EXCEPTION(parkbot::Error, serialize(f));
        const Frame dialectV1 = encode(msg::ParkbotDetection{}, s, 1);
        try {
            serialize(dialectV1);
            QFAIL("a MAVLink 1 frame of id 52001 was serialised");
        } catch (const parkbot::Error& e) {
            QVERIFY2(std::string(e.what()).find("52001") != std::string::npos, e.what());
        }
    }

    void version1Frames()
    {
        msg::SysStatus st;
        st.battery_remaining = 77;
        st.onboard_control_sensors_health_extended = 9; // not carried by MAVLink 1
        Sender s{3, 4, 200};
        const Frame f = encode(st, s, 1);
        const auto bytes = bytesOf(f);
        QCOMPARE(bytes[0], kStxV1);
        QCOMPARE(f.payload.size(), messageInfo<msg::SysStatus>().baseLength);
        Parser p;
        const auto frames = parseAll(p, bytes);
        QCOMPARE(frames.size(), std::size_t(1));
        QVERIFY(frames[0].known);
        QCOMPARE(frames[0].frame.version, std::uint8_t(1));
        QCOMPARE(decode<msg::SysStatus>(frames[0].frame)->battery_remaining, std::int8_t(77));
        QCOMPARE(decode<msg::SysStatus>(frames[0].frame)->onboard_control_sensors_health_extended, 0u);
        QCOMPARE(p.stats().framesV1, std::uint64_t(1));
    }

    void parserResyncsAfterGarbage_data()
    {
        QTest::addColumn<unsigned>("seed");
        for (unsigned seed : {1u, 2u, 3u, 4u, 5u})
            QTest::newRow(qPrintable(QString::number(seed))) << seed;
    }
    void parserResyncsAfterGarbage()
    {
        QFETCH(unsigned, seed);
        std::mt19937 rng(seed);
        Sender s{1, 1, 0};
        std::vector<std::uint8_t> stream;
        int expected = 0;
        int expectedUnknown = 0;
        for (int i = 0; i < 300; ++i) {
            // Garbage rich in STX bytes, with plausible lengths.
            const int garbage = std::uniform_int_distribution<int>(0, 12)(rng);
            for (int g = 0; g < garbage; ++g) {
                const int r = std::uniform_int_distribution<int>(0, 3)(rng);
                stream.push_back(r == 0 ? kStxV2 : r == 1 ? kStxV1 : static_cast<std::uint8_t>(rng()));
            }
            if (i % 10 == 0) {
                // A frame of an id Parkbot does not define (VFR_HUD), right before a known one.
                std::vector<std::uint8_t> payload(20);
                for (auto& b : payload)
                    b = static_cast<std::uint8_t>(rng());
                const auto bytes = bytesOf(makeFrame(s, 74, 20, payload, 20));
                stream.insert(stream.end(), bytes.begin(), bytes.end());
                ++expectedUnknown;
            }
            msg::GlobalPositionInt gp;
            gp.time_boot_ms = static_cast<std::uint32_t>(i);
            gp.lat = static_cast<std::int32_t>(rng());
            const auto bytes = bytesOf(encode(gp, s));
            stream.insert(stream.end(), bytes.begin(), bytes.end());
            ++expected;
        }
        Parser p;
        const auto frames = parseAll(p, stream, 1 + seed * 13);
        // Chunking never changes the result: byte by byte gives the same frames.
        Parser bytewise;
        const auto frames1 = parseAll(bytewise, stream, 1);
        QCOMPARE(frames1.size(), frames.size());
        for (std::size_t i = 0; i < frames.size(); ++i)
            QVERIFY(serialize(frames1[i].frame) == serialize(frames[i].frame));
        // Garbage can swallow a frame only if it forms a valid frame itself (CRC 1 in 65536)
        // or an unknown-id frame long enough to cover it; count the GLOBAL_POSITION_INT ones.
        int good = 0;
        std::uint32_t lastTime = 0;
        for (const auto& f : frames) {
            if (f.known && f.frame.msgid == msg::GlobalPositionInt::kId) {
                const auto gp = decode<msg::GlobalPositionInt>(f.frame);
                QVERIFY(good == 0 || gp->time_boot_ms > lastTime);
                lastTime = gp->time_boot_ms;
                ++good;
            }
        }
        QVERIFY2(good >= expected - 3, qPrintable(QStringLiteral("%1 of %2 frames").arg(good).arg(expected)));
        int unknown = 0;
        for (const auto& f : frames)
            unknown += !f.known && f.frame.msgid == 74 && f.frame.payload.size() == 20;
        QVERIFY2(unknown >= expectedUnknown - 3 && unknown <= expectedUnknown,
                 qPrintable(QStringLiteral("%1 of %2 unknown-id frames").arg(unknown).arg(expectedUnknown)));
        QVERIFY(p.stats().bytesDiscarded > 0);
        QCOMPARE(p.pending(), std::size_t(0));
    }

    void parserCountsCrcErrorsUnknownIdsAndDrops()
    {
        Sender s{9, 1, 0};
        std::vector<std::uint8_t> stream;
        msg::Attitude att;
        att.roll = 0.5f;
        auto add = [&](const Frame& f) {
            const auto b = bytesOf(f);
            stream.insert(stream.end(), b.begin(), b.end());
        };
        add(encode(att, s)); // seq 0
        auto corrupted = bytesOf(encode(att, s)); // seq 1, corrupted
        corrupted[12] ^= 0x40;
        stream.insert(stream.end(), corrupted.begin(), corrupted.end());
        s.seq = 5; // seq 2..4 never sent
        add(encode(att, s)); // seq 5
        // An id nobody defines: passed on raw.
        Frame unknown = makeFrame(s, 42424, 0, {1, 2, 3, 0, 0}, 5); // seq 6
        add(unknown);
        Parser p;
        const auto frames = parseAll(p, stream);
        QCOMPARE(frames.size(), std::size_t(3));
        QCOMPARE(p.stats().crcErrors, std::uint64_t(1));
        QCOMPARE(p.stats().unknownIds, std::uint64_t(1));
        QVERIFY(!frames[2].known);
        QCOMPARE(frames[2].frame.msgid, 42424u);
        QCOMPARE(frames[2].frame.payload, (std::vector<std::uint8_t>{1, 2, 3}));
        QVERIFY(payloadIsRawFor(frames[2]));
        // seq 1 (corrupt) + 2,3,4 missing.
        QCOMPARE(p.stats().seqDrops, std::uint64_t(4));
        QCOMPARE(p.stats().byId.at(msg::Attitude::kId), std::uint64_t(2));
    }

    void unknownIncompatFlagsAreNotFrames()
    {
        Sender s;
        auto b = bytesOf(encode(msg::Heartbeat{}, s));
        b[2] = 0x02;
        Parser p;
        QCOMPARE(parseAll(p, b).size(), std::size_t(0));
    }

    void regressionUnknownCandidateSwallowedSplitFrame()
    {
        // Bug: garbage that looks like an unknown-id frame (STX, length 32, id 0xCCBBAA) was
        // accepted as soon as its 44 bytes were in, although a HEARTBEAT starts inside it
        // whose tail was still on the way; the HEARTBEAT was lost. Now the parser waits.
        Sender s{1, 1, 0};
        msg::Heartbeat hb;
        hb.custom_mode = 7;
        hb.mavlink_version = 3; // the last byte is set: a 21-byte frame, bytes 30..50
        const auto frame = bytesOf(encode(hb, s));
        QCOMPARE(frame.size(), std::size_t(21));
        std::vector<std::uint8_t> stream = {kStxV2, 32, 0, 0, 0, 9, 9, 0xAA, 0xBB, 0xCC};
        stream.resize(30, 0x11);
        stream.insert(stream.end(), frame.begin(), frame.end());
        Parser p;
        std::vector<Parser::Parsed> out;
        const auto sink = [&](Parser::Parsed&& f) { out.push_back(std::move(f)); };
        p.feed(stream.data(), 44, sink); // the candidate is complete, the HEARTBEAT is not
        QVERIFY(out.empty());
        p.feed(stream.data() + 44, stream.size() - 44, sink);
        p.flush(sink);
        QCOMPARE(out.size(), std::size_t(1));
        QVERIFY(out[0].known);
        QCOMPARE(decode<msg::Heartbeat>(out[0].frame)->custom_mode, 7u);
        QCOMPARE(p.stats().unknownIds, std::uint64_t(0));
        QCOMPARE(p.stats().bytesDiscarded, std::uint64_t(30));

        // At the end of a stream the same candidate, with nothing known inside, is delivered raw.
        std::vector<std::uint8_t> lone(stream.begin(), stream.begin() + 44);
        Parser q;
        out.clear();
        q.feed(lone, sink);
        q.flush(sink);
        QCOMPARE(out.size(), std::size_t(1));
        QVERIFY(!out[0].known);
        QCOMPARE(out[0].frame.msgid, 0xCCBBAAu);
    }

    void regressionUnknownFrameBeforeDamagedFrameKept()
    {
        // Bug (found by the node-mavlink sample in test_mavlink_interop): an unknown-id frame
        // directly followed by a frame with a CRC error was thrown away as garbage, although
        // the damaged frame shows exactly where the next frame starts.
        Sender s{1, 1, 0};
        msg::Attitude att;
        att.roll = 0.25f;
        Frame unknown = makeFrame(s, 74, 20, {1, 2, 3, 4, 5, 6, 7, 8}, 8); // VFR_HUD, not Parkbot's
        auto damaged = bytesOf(encode(att, s));
        damaged[12] ^= 0x01;
        std::vector<std::uint8_t> stream = bytesOf(unknown);
        stream.insert(stream.end(), damaged.begin(), damaged.end());
        const auto good = bytesOf(encode(att, s));
        stream.insert(stream.end(), good.begin(), good.end());
        Parser p;
        const auto frames = parseAll(p, stream);
        QCOMPARE(frames.size(), std::size_t(2));
        QCOMPARE(frames[0].frame.msgid, 74u);
        QVERIFY(!frames[0].known);
        QCOMPARE(frames[1].frame.msgid, msg::Attitude::kId);
        QCOMPARE(p.stats().crcErrors, std::uint64_t(1));
        // The same in a tlog.
        std::vector<std::uint8_t> tlog;
        const auto addRecord = [&](const std::vector<std::uint8_t>& frame) {
            tlog.insert(tlog.end(), 8, 0x01);
            tlog.insert(tlog.end(), frame.begin(), frame.end());
        };
        addRecord(bytesOf(unknown));
        addRecord(damaged);
        addRecord(good);
        const TlogContents c = parseTlog(tlog);
        QCOMPARE(c.records.size(), std::size_t(2));
        QCOMPARE(c.stats.unknownIds, std::uint64_t(1));
        QCOMPARE(c.stats.crcErrors, std::uint64_t(1));
    }

    void tlogRoundTrip()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("t.tlog")).toStdString();
        Sender s{1, 1, 0};
        {
            TlogWriter w(path);
            for (int i = 0; i < 50; ++i) {
                msg::GlobalPositionInt gp;
                gp.time_boot_ms = static_cast<std::uint32_t>(i);
                // Timestamps rich in STX bytes, which a naive stream scan would mistake for frames.
                w.write(0xFDFEFDFE00000000ULL + static_cast<std::uint64_t>(i), bytesOf(encode(gp, s)));
            }
        }
        const TlogContents c = readTlog(path);
        QCOMPARE(c.records.size(), std::size_t(50));
        QCOMPARE(c.stats.crcErrors, std::uint64_t(0));
        QCOMPARE(c.records[7].unixTime_us, 0xFDFEFDFE00000007ULL);
        QCOMPARE(decode<msg::GlobalPositionInt>(c.records[7].parsed.frame)->time_boot_ms, 7u);
        QVERIFY_THROWS_EXCEPTION(parkbot::Error, readTlog(path + ".missing"));

        // Damage: a corrupted record, garbage between records, a truncated last record.
        std::vector<std::uint8_t> bytes;
        const auto record = [&](std::uint64_t t, std::vector<std::uint8_t> frame) {
            for (int i = 7; i >= 0; --i)
                bytes.push_back(static_cast<std::uint8_t>(t >> (8 * i)));
            bytes.insert(bytes.end(), frame.begin(), frame.end());
        };
        msg::Attitude att;
        att.yaw = 1.5f;
        record(1000, bytesOf(encode(att, s)));
        auto bad = bytesOf(encode(att, s));
        bad[14] ^= 0xFF;
        record(2000, bad);
        bytes.insert(bytes.end(), {0xFD, 0x01, 0x02});
        record(3000, bytesOf(encode(att, s)));
        auto cut = bytesOf(encode(att, s));
        cut.resize(cut.size() - 3);
        record(4000, cut);
        const TlogContents d = parseTlog(bytes);
        QCOMPARE(d.records.size(), std::size_t(2));
        QCOMPARE(d.records[0].unixTime_us, std::uint64_t(1000));
        QCOMPARE(d.records[1].unixTime_us, std::uint64_t(3000));
        QCOMPARE(d.stats.crcErrors, std::uint64_t(1));
        QVERIFY(d.stats.bytesDiscarded >= bad.size() + 3 + cut.size());
    }

private:
    static bool payloadIsRawFor(const Parser::Parsed& p) { return !p.known && findMessageInfo(p.frame.msgid) == nullptr; }
};

QTEST_GUILESS_MAIN(TestMavlinkCodec)
#include "test_mavlink_codec.moc"
