// Interop with node-mavlink (ArduPilot's implementation, a real node subprocess): for every
// message Parkbot defines, the layout and CRC_EXTRA agree, frames node-mavlink encodes decode
// field for field in Parkbot and Parkbot re-encodes them byte for byte, Parkbot's frames
// decode in node-mavlink, MAVLink 1 frames from node parse, and signed frames verify both
// ways; node-mavlink as a ground station on a real UDP socket reads Parkbot's heartbeat and
// telemetry. Also `parkbot mavlink decode` on tlog and raw files node-mavlink wrote.
#include "node_peer.hpp"

#include "parkbot/comms/mavlink/message_json.hpp"
#include "parkbot/comms/mavlink/parser.hpp"
#include "parkbot/comms/mavlink/registry.hpp"
#include "parkbot/comms/mavlink/signing.hpp"

#include "process_run.hpp"
#include "test_data.hpp"

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QUdpSocket>
#include <QTest>

#include <random>

using namespace parkbot::comms::mavlink;
using parkbot::test::jsonLines;
using parkbot::test::runNodeScript;

namespace {

QString idList(bool v1Only = false)
{
    QStringList ids;
    for (const MessageInfo* info : knownMessageInfos())
        if (!v1Only || info->id < 256)
            ids << QString::number(info->id);
    return ids.join(QLatin1Char(','));
}

std::string hexOf(const std::vector<std::uint8_t>& bytes)
{
    static const char* d = "0123456789abcdef";
    std::string s;
    for (std::uint8_t b : bytes) {
        s += d[b >> 4];
        s += d[b & 0xF];
    }
    return s;
}

std::vector<std::uint8_t> bytesOfHex(const std::string& hex)
{
    std::vector<std::uint8_t> out;
    for (std::size_t i = 0; i + 1 < hex.size(); i += 2)
        out.push_back(static_cast<std::uint8_t>(std::stoul(hex.substr(i, 2), nullptr, 16)));
    return out;
}

const SigningKey& testKey()
{
    static const SigningKey key = keyFromPassphrase("parkbot interop");
    return key;
}
QString testKeyHex()
{
    return QString::fromStdString(hexOf(std::vector<std::uint8_t>(testKey().begin(), testKey().end())));
}

/// Fills every field with seeded random values (printable strings of random length).
struct RandomVisitor {
    std::mt19937_64* rng;
    void extensions() {}
    template <class T> T value()
    {
        if constexpr (std::is_floating_point_v<T>)
            return static_cast<T>(std::uniform_real_distribution<double>(-1e6, 1e6)(*rng));
        else
            return static_cast<T>((*rng)());
    }
    template <class T> void operator()(const char*, T& v, FieldFlag = FieldFlag::None) { v = value<T>(); }
    template <class T, std::size_t N> void operator()(const char*, std::array<T, N>& v, FieldFlag = FieldFlag::None)
    {
        if constexpr (std::is_same_v<T, char>) {
            v.fill('\0');
            const std::size_t n = (*rng)() % (N + 1);
            for (std::size_t i = 0; i < n; ++i)
                v[i] = static_cast<char>(32 + (*rng)() % 95);
        } else {
            for (T& e : v)
                e = value<T>();
        }
    }
};

/// Re-encodes a decoded frame with Parkbot (same ids, seq, link id and signature timestamp)
/// and compares the bytes. False (nothing compared) for MAVLink 1 frames of messages with
/// extensions: node-mavlink puts the extension fields into MAVLink 1 frames, the MAVLink C
/// library (and Parkbot) sends the base fields only.
bool sameBytesAsNode(const Frame& f, const std::vector<std::uint8_t>& nodeBytes, const std::string& where)
{
    bool compared = false;
    withMessageType(f.msgid, [&](auto m) {
        using M = decltype(m);
        if (f.version == 1 && messageInfo<M>().baseLength != messageInfo<M>().maxLength)
            return;
        Sender again{f.sysid, f.compid, f.seq};
        Frame g = encode(*decode<M>(f), again, f.version);
        if (f.isSigned())
            Signer(testKey(), f.signatureLinkId()).signAt(g, M::kCrcExtra, f.signatureTimestamp());
        const std::string ours = hexOf(serialize(g));
        QVERIFY2(ours == hexOf(nodeBytes), (where + ": Parkbot encodes " + ours).c_str());
        compared = true;
    });
    return compared;
}

/// Parses one node-encoded frame and compares Parkbot's decoding with node's values.
void checkNodeFrame(const nlohmann::json& line, bool expectSigned, SignatureVerifier* verifier, int* sameBytes)
{
    const auto id = line.at("id").get<std::uint32_t>();
    const auto bytes = bytesOfHex(line.at("hex").get<std::string>());
    Parser parser;
    std::vector<Parser::Parsed> frames;
    parser.feed(bytes, [&](Parser::Parsed&& p) { frames.push_back(std::move(p)); });
    const std::string where = "message " + std::to_string(id) + " " + line.at("hex").get<std::string>();
    QVERIFY2(frames.size() == 1, where.c_str());
    QVERIFY2(frames[0].known, where.c_str());
    QCOMPARE(parser.stats().crcErrors, std::uint64_t(0));
    const Frame& f = frames[0].frame;
    QCOMPARE(f.msgid, id);
    QCOMPARE(f.sysid, std::uint8_t(42));
    QCOMPARE(f.compid, std::uint8_t(7));
    QCOMPARE(f.isSigned(), expectSigned);
    if (verifier)
        QVERIFY2(verifier->check(f) == SignatureCheck::Accepted, where.c_str());
    const nlohmann::json ours = payloadJson(f.msgid, f.payload);
    const nlohmann::json& theirs = line.at("fields");
    for (auto it = theirs.begin(); it != theirs.end(); ++it) {
        QVERIFY2(ours.contains(it.key()), (where + ": Parkbot has no field " + it.key()).c_str());
        QVERIFY2(ours.at(it.key()) == it.value(),
                 (where + ": " + it.key() + " node " + it.value().dump() + " Parkbot " + ours.at(it.key()).dump()).c_str());
    }
    QCOMPARE(ours.size(), theirs.size());
    if (sameBytesAsNode(f, bytes, where))
        ++*sameBytes;
}

using Run = parkbot::test::ProcessResult;

/// Runs the real `parkbot` executable; a start failure or a timeout fails the test.
Run runParkbot(const QStringList& args)
{
    Run r = parkbot::test::runParkbot(args, 30000);
    if (!r.finished)
        QTest::qFail("parkbot did not start or timed out", __FILE__, __LINE__);
    return r;
}

} // namespace

class TestMavlinkInterop : public QObject {
    Q_OBJECT
private slots:
    void layoutsMatchNodeMavlink()
    {
        const auto lines = jsonLines(runNodeScript(QStringLiteral("interop.js"), {QStringLiteral("layout"), idList()}));
        QCOMPARE(lines.size(), knownMessageInfos().size());
        for (const auto& l : lines) {
            const MessageInfo* info = findMessageInfo(l.at("id").get<std::uint32_t>());
            QVERIFY(info);
            QVERIFY2(!l.contains("missing"), info->name.c_str());
            QCOMPARE(QString::fromStdString(l.at("name").get<std::string>()), QString::fromStdString(info->name));
            QVERIFY2(l.at("crc_extra").get<int>() == info->crcExtra, info->name.c_str());
            QVERIFY2(l.at("length").get<std::size_t>() == info->maxLength, info->name.c_str());
            // Standard messages are node-mavlink's own; dialect ids must be unused by all of
            // node-mavlink's dialects (common, ardupilotmega, ...).
            QVERIFY2(l.at("standard_id").get<bool>() == (info->id < 52000 || info->id > 52009), info->name.c_str());
            const auto& fields = l.at("fields");
            QVERIFY2(fields.size() == info->fields.size(), info->name.c_str());
            for (std::size_t i = 0; i < fields.size(); ++i) {
                const FieldInfo& f = info->fields[i];
                const std::string where = info->name + "." + f.name;
                QCOMPARE(QString::fromStdString(fields[i].at("name").get<std::string>()), QString::fromStdString(f.name));
                QVERIFY2(fields[i].at("type").get<std::string>() == fieldTypeName(f.type), where.c_str());
                QVERIFY2(fields[i].at("array_length").get<std::size_t>() == f.arrayLength, where.c_str());
                QVERIFY2(fields[i].at("offset").get<std::size_t>() == f.offset, where.c_str());
                QVERIFY2(fields[i].at("extension").get<bool>() == f.extension, where.c_str());
            }
        }
    }

    void nodeFramesDecodeInParkbot_data()
    {
        QTest::addColumn<int>("seed");
        QTest::addColumn<int>("version");
        QTest::addColumn<bool>("signedFrames");
        for (int seed : {1, 2, 3}) {
            QTest::newRow(qPrintable(QStringLiteral("v2 seed %1").arg(seed))) << seed << 2 << false;
            QTest::newRow(qPrintable(QStringLiteral("v2 signed seed %1").arg(seed))) << seed << 2 << true;
        }
        QTest::newRow("v1 seed 4") << 4 << 1 << false;
    }
    void nodeFramesDecodeInParkbot()
    {
        QFETCH(int, seed);
        QFETCH(int, version);
        QFETCH(bool, signedFrames);
        QStringList args{QStringLiteral("encode"), QString::number(seed), idList(version == 1)};
        if (signedFrames)
            args << QStringLiteral("--key") << testKeyHex();
        if (version == 1)
            args << QStringLiteral("--v1");
        const auto lines = jsonLines(runNodeScript(QStringLiteral("interop.js"), args));
        QVERIFY(!lines.empty());
        std::size_t expectedLines = 0;
        for (const MessageInfo* info : knownMessageInfos())
            expectedLines += version == 2 || info->id < 256;
        QCOMPARE(lines.size(), expectedLines);
        SignatureVerifier verifier(testKey());
        int sameBytes = 0;
        for (const auto& l : lines) {
            checkNodeFrame(l, signedFrames, signedFrames ? &verifier : nullptr, &sameBytes);
            if (QTest::currentTestFailed())
                return;
        }
        // Byte for byte: every v2 frame; v1 frames of messages without extensions.
        if (version == 2)
            QCOMPARE(sameBytes, int(lines.size()));
        else
            QVERIFY2(sameBytes >= 10, qPrintable(QString::number(sameBytes)));
    }

    void parkbotFramesDecodeInNode_data()
    {
        QTest::addColumn<int>("seed");
        QTest::addColumn<bool>("signedFrames");
        for (int seed : {11, 12, 13}) {
            QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed))) << seed << false;
            QTest::newRow(qPrintable(QStringLiteral("signed seed %1").arg(seed))) << seed << true;
        }
    }
    void parkbotFramesDecodeInNode()
    {
        QFETCH(int, seed);
        QFETCH(bool, signedFrames);
        std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
        Sender sender{1, 190, 0};
        Signer signer(testKey(), 5);
        QByteArray input;
        int count = 0;
        forEachMessageType([&](auto m) {
            using M = decltype(m);
            for (int variant = 0; variant < 3; ++variant) {
                M message{};
                RandomVisitor v{&rng};
                message.visit(v);
                if (variant == 2)
                    message = M{}; // all zero: the one-byte payload
                Frame f = encode(message, sender);
                if (signedFrames)
                    signer.sign(f, M::kCrcExtra);
                nlohmann::json line{{"id", M::kId}, {"hex", hexOf(serialize(f))}, {"fields", toJson(message)}};
                input += QByteArray::fromStdString(line.dump()) + '\n';
                ++count;
            }
        });
        QStringList args{QStringLiteral("decode")};
        if (signedFrames)
            args << QStringLiteral("--key") << testKeyHex();
        const auto results = jsonLines(runNodeScript(QStringLiteral("interop.js"), args, input));
        QCOMPARE(int(results.size()), count);
        for (const auto& r : results) {
            const std::string where = r.dump();
            QVERIFY2(r.at("crc_ok").get<bool>(), where.c_str());
            QVERIFY2(r.at("mismatches").empty(), where.c_str());
            QVERIFY2(r.at("signed").get<bool>() == signedFrames, where.c_str());
            if (signedFrames)
                QVERIFY2(r.at("signature_ok").get<bool>(), where.c_str());
        }
    }

    // `parkbot mavlink decode` (the real executable) on files node-mavlink wrote: a tlog and
    // a raw stream with garbage, v1, signed, corrupted and unknown-id frames.
    void decodeCommandOnNodeSample_data()
    {
        QTest::addColumn<bool>("tlog");
        QTest::newRow("tlog") << true;
        QTest::newRow("raw stream") << false;
    }
    void decodeCommandOnNodeSample()
    {
        QFETCH(bool, tlog);
        QTemporaryDir dir;
        const auto expected = jsonLines(runNodeScript(
            QStringLiteral("interop.js"),
            {QStringLiteral("sample"), QStringLiteral("21"), QStringLiteral("300"), idList(), dir.path(), QStringLiteral("--key"), testKeyHex()}));
        QCOMPARE(expected.size(), std::size_t(1));
        const QString file = dir.filePath(tlog ? QStringLiteral("sample.tlog") : QStringLiteral("sample.bin"));
        QStringList args{QStringLiteral("mavlink"), QStringLiteral("decode"), file, QStringLiteral("--json")};
        if (tlog)
            args << QStringLiteral("--tlog");
        const Run r = runParkbot(args);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const auto summary = jsonLines(r.out);
        QCOMPARE(summary.size(), std::size_t(1));
        for (const char* key : {"frames", "by_id", "crc_errors", "unknown_ids", "signed"})
            QVERIFY2(summary[0].at(key) == expected[0].at(key),
                     (std::string(key) + ": Parkbot " + summary[0].at(key).dump() + ", node wrote " + expected[0].at(key).dump()).c_str());
        QCOMPARE(summary[0].at("crc_errors").get<int>(), 1);
        QVERIFY(summary[0].at("unknown_ids").get<int>() > 0);

        // --frames: every known frame's fields as node-mavlink put them in, in order.
        const Run f = runParkbot(args << QStringLiteral("--frames"));
        QCOMPARE(f.exitCode, 0);
        const auto lines = jsonLines(f.out);
        QFile values(dir.filePath(QStringLiteral("sample.jsonl")));
        QVERIFY(values.open(QIODevice::ReadOnly));
        const auto sent = jsonLines(values.readAll());
        std::size_t next = 0;
        for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
            if (!lines[i].at("known").get<bool>())
                continue;
            QVERIFY(next < sent.size());
            const std::string where = "frame " + std::to_string(i) + " " + lines[i].dump();
            QVERIFY2(lines[i].at("msgid") == sent[next].at("id"), where.c_str());
            QVERIFY2(lines[i].at("fields") == sent[next].at("fields"), (where + " node " + sent[next].dump()).c_str());
            ++next;
        }
        QCOMPARE(next, sent.size());
        QVERIFY(lines.back() == summary[0]); // the summary comes last
    }

    void decodeCommandErrors()
    {
        QTemporaryDir dir;
        Run r = runParkbot({QStringLiteral("mavlink"), QStringLiteral("decode"), dir.filePath(QStringLiteral("absent.tlog"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.out.isEmpty());
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY2(r.err.contains("absent.tlog") && r.err.contains("cannot be read"), r.err.constData());

        QFile text(dir.filePath(QStringLiteral("notes.txt")));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.write("no MAVLink in here\n");
        text.close();
        r = runParkbot({QStringLiteral("mavlink"), QStringLiteral("decode"), text.fileName(), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.out.isEmpty());
        QVERIFY2(r.err.contains("notes.txt: no MAVLink frame in 19 bytes"), r.err.constData());

        r = runParkbot({QStringLiteral("mavlink"), QStringLiteral("decode")});
        QCOMPARE(r.exitCode, 2);
        r = runParkbot({QStringLiteral("mavlink"), QStringLiteral("encode")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("unknown subcommand 'encode'"));
        r = runParkbot({QStringLiteral("mavlink"), QStringLiteral("decode"), QStringLiteral("--help")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("--tlog") && r.out.contains("--frames"));
        r = runParkbot({QStringLiteral("mavlink"), QStringLiteral("--help")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("mavlink decode FILE"));
        r = runParkbot({QStringLiteral("--help")});
        bool listed = false;
        for (const QByteArray& line : r.out.split('\n'))
            if (line.contains("mavlink decode FILE")) {
                listed = true;
                QVERIFY2(!line.contains("[planned]"), line.constData());
            }
        QVERIFY(listed);
    }

    // node-mavlink as a ground station on a real UDP socket (tools/mavlink/gcs.js): it reads
    // Parkbot's heartbeat and telemetry field for field, and its heartbeat decodes in Parkbot.
    void nodeGroundStationOverUdp_data()
    {
        QTest::addColumn<bool>("signedFrames");
        QTest::newRow("unsigned") << false;
        QTest::newRow("signed") << true;
    }
    void nodeGroundStationOverUdp()
    {
        QFETCH(bool, signedFrames);
        const QString script = parkbot::test::sourceFile(QStringLiteral("tools/mavlink/gcs.js"));
        QVERIFY(!script.isEmpty());
        QStringList args{script, QStringLiteral("--count"), QStringLiteral("6"), QStringLiteral("--seconds"), QStringLiteral("20")};
        if (signedFrames)
            args << QStringLiteral("--key") << testKeyHex();
        QProcess node;
        node.start(QStringLiteral("node"), args);
        QVERIFY2(node.waitForStarted(10000), "cannot start node");
        while (!node.canReadLine() && node.waitForReadyRead(10000)) {
        }
        const auto listening = nlohmann::json::parse(node.readLine().toStdString());
        const auto port = listening.at("listening").get<quint16>();

        QUdpSocket robot;
        QVERIFY(robot.bind(QHostAddress::LocalHost, 0));
        Sender sender{1, 1, 0};
        Signer signer(testKey(), 1);
        std::vector<nlohmann::json> sent;
        const auto send = [&](const auto& message) {
            using M = std::decay_t<decltype(message)>;
            Frame f = encode(message, sender);
            if (signedFrames)
                signer.sign(f, M::kCrcExtra);
            const auto bytes = serialize(f);
            robot.writeDatagram(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()),
                                QHostAddress::LocalHost, port);
            sent.push_back({{"msgid", M::kId}, {"fields", toJson(message)}});
        };
        msg::Heartbeat hb;
        hb.type = 10; // MAV_TYPE_GROUND_ROVER
        hb.autopilot = 8; // MAV_AUTOPILOT_INVALID: not an ArduPilot
        hb.base_mode = 1;
        hb.system_status = 4; // MAV_STATE_ACTIVE
        hb.mavlink_version = 3;
        send(hb);
        msg::GlobalPositionInt gp;
        gp.time_boot_ms = 123456;
        gp.lat = 487654321;
        gp.lon = 92345678;
        gp.hdg = 27000;
        send(gp);
        msg::GpsRawInt gps;
        gps.fix_type = 6; // RTK fixed
        gps.lat = gp.lat;
        gps.lon = gp.lon;
        gps.h_acc = 12;
        send(gps);
        msg::NavControllerOutput nav;
        nav.xtrack_error = 0.031f;
        send(nav);
        msg::ParkbotDetection det;
        det.detection_id = 3;
        det.lat = gp.lat;
        det.lon = gp.lon;
        det.confidence = 0.93f;
        send(det);
        msg::Statustext text;
        text.severity = 6;
        setString(text.text, "Parkbot over UDP");
        send(text);

        QVERIFY2(node.waitForFinished(25000), "node gcs.js did not finish");
        QVERIFY2(node.exitCode() == 0, node.readAllStandardError().constData());
        const auto lines = jsonLines(node.readAllStandardOutput());
        QCOMPARE(lines.size(), sent.size());
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const std::string where = lines[i].dump();
            QVERIFY2(lines[i].at("msgid") == sent[i].at("msgid"), where.c_str());
            QVERIFY2(lines[i].at("fields") == sent[i].at("fields"), (where + " sent " + sent[i].dump()).c_str());
            QVERIFY2(lines[i].at("sysid").get<int>() == 1, where.c_str());
            QVERIFY2(lines[i].at("signed").get<bool>() == signedFrames, where.c_str());
            QVERIFY2(lines[i].at("signature_ok").get<bool>() == signedFrames, where.c_str());
        }

        // node's GCS heartbeats came back to the robot's socket.
        Parser parser;
        SignatureVerifier verifier(testKey());
        int heartbeats = 0;
        while (robot.hasPendingDatagrams()) {
            QByteArray d(static_cast<qsizetype>(robot.pendingDatagramSize()), '\0');
            robot.readDatagram(d.data(), d.size());
            const auto sink = [&](Parser::Parsed&& p) {
                const auto h = decode<msg::Heartbeat>(p.frame);
                QVERIFY(h);
                QCOMPARE(h->type, std::uint8_t(6)); // MAV_TYPE_GCS
                QCOMPARE(p.frame.sysid, std::uint8_t(255));
                QCOMPARE(p.frame.compid, std::uint8_t(190));
                QCOMPARE(p.frame.isSigned(), signedFrames);
                if (signedFrames)
                    QVERIFY(verifier.accepts(p.frame));
                ++heartbeats;
            };
            parser.feed(reinterpret_cast<const std::uint8_t*>(d.constData()), static_cast<std::size_t>(d.size()), sink);
            parser.flush(sink);
        }
        QVERIFY2(heartbeats >= 1, qPrintable(QString::number(heartbeats)));
    }

    void nodeRejectsParkbotSignatureWithWrongKey()
    {
        Sender sender{1, 190, 0};
        Signer signer(keyFromPassphrase("another key"), 5);
        Frame f = encode(msg::Heartbeat{}, sender);
        signer.sign(f, msg::Heartbeat::kCrcExtra);
        nlohmann::json line{{"id", 0}, {"hex", hexOf(serialize(f))}, {"fields", toJson(msg::Heartbeat{})}};
        const auto r = jsonLines(runNodeScript(QStringLiteral("interop.js"), {QStringLiteral("decode"), QStringLiteral("--key"), testKeyHex()},
                                               QByteArray::fromStdString(line.dump()) + '\n'));
        QCOMPARE(r.size(), std::size_t(1));
        QVERIFY(r[0].at("signed").get<bool>());
        QVERIFY(!r[0].at("signature_ok").get<bool>());
    }
};

QTEST_GUILESS_MAIN(TestMavlinkInterop)
#include "test_mavlink_interop.moc"
