// MAVLink 2 message signing: timestamps, deterministic signatures, accept / replay / too old
// / wrong key / tampered / signed-only, restarts (persisted state), key and state files.
#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/mavlink/parser.hpp"
#include "parkbot/comms/mavlink/registry.hpp"
#include "parkbot/comms/mavlink/signing.hpp"
#include "parkbot/core/error.hpp"

#include <QTemporaryDir>
#include <QTest>

#include <filesystem>
#include <fstream>

using namespace parkbot::comms::mavlink;

namespace {

std::vector<std::uint8_t> bytesOf(const Frame& f) { return serialize(f); }

std::vector<Parser::Parsed> parseAll(Parser& p, const std::vector<std::uint8_t>& bytes)
{
    std::vector<Parser::Parsed> out;
    const auto sink = [&](Parser::Parsed&& f) { out.push_back(std::move(f)); };
    p.feed(bytes, sink);
    p.flush(sink);
    return out;
}

} // namespace

class TestMavlinkSigning : public QObject {
    Q_OBJECT
private slots:
    void regressionClockBefore2015GivesZeroTimestamp()
    {
        // Bug: a clock before 2015 (a robot without RTC boots in 1970) wrapped the unsigned
        // subtraction to a huge timestamp: every frame then looked over a minute old.
        QCOMPARE(signingTimestampFromUnix(0), std::uint64_t(0));
        QCOMPARE(signingTimestampFromUnix(static_cast<std::int64_t>(kSigningEpochUnixS) * 1000000 - 1), std::uint64_t(0));
        QCOMPARE(signingTimestampFromUnix(static_cast<std::int64_t>(kSigningEpochUnixS) * 1000000 + 12345670),
                 std::uint64_t(1234567));
        // 2026-01-01 00:00 UTC (Unix 1767225600) is 11 years (3 leap days) after 2015.
        QCOMPARE(signingTimestampFromUnix(1767225600LL * 1000000), std::uint64_t((4018ULL * 86400) * kSigningTicksPerSecond));
    }

    void signingBytesAreDeterministic()
    {
        // signAt reproduces a frame exactly; the signature covers header, payload, CRC,
        // link id and timestamp (mavlink.io message signing), not the key alone.
        const SigningKey key = keyFromPassphrase("parkbot test");
        Sender s{1, 1, 9};
        Frame a = encode(msg::Heartbeat{}, s);
        s.seq = 9;
        Frame b = encode(msg::Heartbeat{}, s);
        Signer(key, 4).signAt(a, msg::Heartbeat::kCrcExtra, 0x0000123456789ABCULL);
        Signer(key, 4).signAt(b, msg::Heartbeat::kCrcExtra, 0x0000123456789ABCULL);
        QVERIFY(serialize(a) == serialize(b));
        QCOMPARE(a.signatureTimestamp(), 0x0000123456789ABCULL);
        QCOMPARE(a.signatureLinkId(), std::uint8_t(4));
        // By hand: SHA-256(key + frame up to the timestamp), first 6 bytes.
        const auto bytes = serialize(a);
        std::vector<std::uint8_t> input(key.begin(), key.end());
        input.insert(input.end(), bytes.begin(), bytes.end() - 6);
        const SigningKey digest = sha256(input.data(), input.size());
        QVERIFY(std::equal(digest.begin(), digest.begin() + 6, bytes.end() - 6));
        Signer(key, 5).signAt(b, msg::Heartbeat::kCrcExtra, 0x0000123456789ABCULL);
        QVERIFY(serialize(a) != serialize(b)); // the link id is signed
    }

    void signingAcceptsAndRejects()
    {
        const SigningKey key = keyFromPassphrase("parkbot test");
        Signer signer(key, 2);
        SignatureVerifier verifier(key);
        Sender s{1, 1, 0};
        msg::CommandLong cmd;
        cmd.command = 400;
        Frame f = encode(cmd, s);
        signer.sign(f, msg::CommandLong::kCrcExtra);
        QVERIFY(f.isSigned());
        const auto bytes = bytesOf(f);
        QCOMPARE(bytes.size(), 10 + f.payload.size() + 2 + kSignatureLength);
        // Through the parser: the CRC covers the signed flag.
        Parser p;
        const auto parsed = parseAll(p, bytes);
        QCOMPARE(parsed.size(), std::size_t(1));
        QVERIFY(parsed[0].known);
        QCOMPARE(p.stats().signedFrames, std::uint64_t(1));
        const Frame& g = parsed[0].frame;
        QCOMPARE(g.signatureLinkId(), std::uint8_t(2));
        const std::uint64_t now = signingTimestampNow();
        QCOMPARE(int(verifier.check(g, now)), int(SignatureCheck::Accepted));
        QCOMPARE(int(verifier.check(g, now)), int(SignatureCheck::Replayed));

        // Wrong key.
        SignatureVerifier other(keyFromPassphrase("not the key"));
        QCOMPARE(int(other.check(g, now)), int(SignatureCheck::BadSignature));
        // Tampered payload (with CRC fixed up): signature fails.
        Frame t = g;
        t.payload[0] ^= 1;
        t.checksum = computeChecksum(t, msg::CommandLong::kCrcExtra);
        QCOMPARE(int(SignatureVerifier(key).check(t, now)), int(SignatureCheck::BadSignature));
        // Older than one minute.
        Frame old = encode(cmd, s);
        signer.setLastTimestamp(0);
        Signer oldSigner(key, 2);
        oldSigner.sign(old, msg::CommandLong::kCrcExtra);
        SignatureVerifier fresh(key);
        QCOMPARE(int(fresh.check(old, old.signatureTimestamp() + 61 * kSigningTicksPerSecond)), int(SignatureCheck::TooOld));
        QCOMPARE(int(fresh.check(old, old.signatureTimestamp() + 59 * kSigningTicksPerSecond)), int(SignatureCheck::Accepted));
        // Signed-only mode rejects unsigned frames; the permissive mode lets them through.
        const Frame plain = encode(cmd, s);
        QVERIFY(!fresh.accepts(plain));
        QCOMPARE(fresh.rejected(), std::uint64_t(1));
        // ... except RADIO_STATUS, which SiK radios inject unsigned, unless that is refused too.
        Sender radio{51, 68, 0};
        const Frame radioStatus = encode(msg::RadioStatus{}, radio);
        QVERIFY(fresh.accepts(radioStatus));
        fresh.setUnsignedAllowed({});
        QVERIFY(!fresh.accepts(radioStatus));
        fresh.setAcceptUnsigned(true);
        QVERIFY(fresh.accepts(plain));
        QVERIFY(fresh.accepts(radioStatus));
        // A bad signature stays rejected in the permissive mode.
        QVERIFY(!fresh.accepts(t));
    }

    void restartCannotBeReplayed()
    {
        // A robot records the signed traffic of two streams for two minutes, saves its
        // replay state, restarts with no clock (1970: signing time 0) and an attacker plays
        // the recording back: every frame is rejected, as too old or as a replay.
        QTemporaryDir dir;
        const std::string state = dir.filePath(QStringLiteral("signing.state")).toStdString();
        const SigningKey key = keyFromPassphrase("k");
        Signer linkA(key, 0), linkB(key, 1);
        Sender s;
        std::vector<Frame> recording;
        const std::uint64_t t0 = 400000000000ULL;
        SignatureVerifier before(key);
        for (int i = 0; i < 120; ++i) {
            Frame f = encode(msg::Heartbeat{}, s);
            (i % 2 ? linkB : linkA).signAt(f, msg::Heartbeat::kCrcExtra, t0 + static_cast<std::uint64_t>(i) * kSigningTicksPerSecond);
            QCOMPARE(int(before.check(f, t0 + static_cast<std::uint64_t>(i) * kSigningTicksPerSecond)), int(SignatureCheck::Accepted));
            recording.push_back(f);
        }
        before.saveState(state);
        QVERIFY(!std::filesystem::exists(state + ".tmp"));

        SignatureVerifier after(key);
        after.loadState(state);
        QCOMPARE(after.newestTimestamp(), before.newestTimestamp());
        QCOMPARE(after.streamTimestamp(s.sysid, s.compid, 1), t0 + 119 * kSigningTicksPerSecond);
        int tooOld = 0, replayed = 0;
        for (const Frame& f : recording) {
            const SignatureCheck c = after.check(f, 0);
            tooOld += c == SignatureCheck::TooOld;
            replayed += c == SignatureCheck::Replayed;
        }
        QCOMPARE(tooOld + replayed, 120);
        QVERIFY(replayed > 0 && tooOld > 0);
        // Without the saved state the last minute of the recording would have been accepted.
        SignatureVerifier amnesic(key);
        int accepted = 0;
        for (const Frame& f : recording)
            accepted += amnesic.check(f, 0) == SignatureCheck::Accepted;
        QVERIFY(accepted >= 60);
        // New frames of the same streams go on being accepted.
        Frame fresh = encode(msg::Heartbeat{}, s);
        linkA.sign(fresh, msg::Heartbeat::kCrcExtra);
        QCOMPARE(int(after.check(fresh)), int(SignatureCheck::Accepted));

        // The signer's own timestamp file: a restart continues above it.
        const std::string stamp = dir.filePath(QStringLiteral("signer.timestamp")).toStdString();
        QCOMPARE(loadTimestamp(stamp), std::uint64_t(0)); // absent: first start
        saveTimestamp(stamp, linkA.lastTimestamp() + 1000000);
        Signer restarted(key, 0);
        restarted.setLastTimestamp(loadTimestamp(stamp));
        Frame next = encode(msg::Heartbeat{}, s);
        restarted.sign(next, msg::Heartbeat::kCrcExtra);
        QVERIFY(next.signatureTimestamp() > linkA.lastTimestamp() + 1000000);
    }

    void signingStateFileErrors()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("state")).toStdString();
        SignatureVerifier v(keyFromPassphrase("k"));
        v.loadState(path + ".absent"); // first start: nothing to restore
        QCOMPARE(v.newestTimestamp(), std::uint64_t(0));
        const auto expectError = [&](const std::string& text, const std::string& needle) {
            std::ofstream(path, std::ios::trunc) << text;
            try {
                v.loadState(path);
                QFAIL(("accepted: " + text).c_str());
            } catch (const parkbot::Error& e) {
                QVERIFY2(std::string(e.what()).find(needle) != std::string::npos, e.what());
                QVERIFY2(std::string(e.what()).find(path) != std::string::npos, e.what());
            }
        };
        expectError("", "empty file");
        expectError("hello\n", "line 1: not a Parkbot signing state file");
        expectError("parkbot-signing-state 1\nnewest 5\nstream 1 2 300 7\n", "line 3: expected 'stream");
        expectError("parkbot-signing-state 1\nnewest x\n", "line 2: expected 'newest");
        expectError("parkbot-signing-state 1\nother 1\n", "line 2: unknown entry 'other'");
        std::ofstream(path, std::ios::trunc) << "1234x\n";
        QVERIFY_THROWS_EXCEPTION(parkbot::Error, loadTimestamp(path));
    }

    void keyFiles()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("key")).toStdString();
        const SigningKey key = keyFromPassphrase("secret");
        saveKeyFile(path, key);
        const auto perms = std::filesystem::status(path).permissions();
        QCOMPARE(perms & (std::filesystem::perms::group_all | std::filesystem::perms::others_all),
                 std::filesystem::perms::none);
        QVERIFY(loadKeyFile(path) == key);
        std::filesystem::permissions(path, std::filesystem::perms::group_read, std::filesystem::perm_options::add);
        QVERIFY_THROWS_EXCEPTION(parkbot::Error, loadKeyFile(path));
        try {
            loadKeyFile(path);
        } catch (const parkbot::Error& e) {
            QVERIFY(std::string(e.what()).find("group or others") != std::string::npos);
        }
        QVERIFY_THROWS_EXCEPTION(parkbot::Error, loadKeyFile(path + ".missing"));
        const auto badKey = [&](const std::string& text, const std::string& needle) {
            std::filesystem::remove(path);
            std::ofstream(path) << text;
            std::filesystem::permissions(path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write,
                                         std::filesystem::perm_options::replace);
            try {
                loadKeyFile(path);
                QFAIL(("accepted key file: " + text).c_str());
            } catch (const parkbot::Error& e) {
                QVERIFY2(std::string(e.what()).find(needle) != std::string::npos, e.what());
            }
        };
        badKey(std::string(63, 'a'), "expected 64 hex digits, found 63");
        badKey(std::string(10, 'a') + "zz" + std::string(52, 'a'), "'zz' at character 11 is not hex");
        badKey(std::string(64, 'a') + " more", "found more after them");
    }
};

QTEST_GUILESS_MAIN(TestMavlinkSigning)
#include "test_mavlink_signing.moc"
