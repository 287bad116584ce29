// MAVLink 2 signing end to end: the key helpers (random key, passphrase form, key file), then
// the real `parkbot-onboard --sim` child with --signing-key against a station MavlinkLink +
// VehicleDirectory on loopback UDP: the same key talks both ways; no key or a wrong key is
// refused and counted on the side that checks, and `parkbot trial` says why it failed;
// --signing-allow-unsigned lets an unsigned station in.
#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/signing_keys.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/station/onboard_process.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/comms/vehicle/vehicle_directory.hpp"
#include "parkbot/core/error.hpp"
#include "process_run.hpp"
#include "test_data.hpp"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>

#include <memory>
#include <optional>

using namespace parkbot;
using namespace parkbot::comms;

namespace {

/// The simulated robot on the paper field sending to 127.0.0.1:port, its stderr collected.
struct Robot {
    std::unique_ptr<station::OnboardProcess> process;
    QStringList lines;

    Robot(quint16 port, const QStringList& signingArgs)
    {
        station::OnboardSimOptions o;
        o.fieldPath = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
        o.speedUp = 1.0;
        o.exitWhenDone = false;
        o.executable = test::binary(QStringLiteral("parkbot-onboard"));
        o.extraArguments = signingArgs;
        process = std::make_unique<station::OnboardProcess>(o);
        QObject::connect(process.get(), &station::OnboardProcess::stderrLine, [this](const QString& l) { lines << l; });
        process->start(port);
    }
    ~Robot() { process->stop(1000); }
    bool said(const QString& part) const
    {
        for (const QString& l : lines)
            if (l.contains(part))
                return true;
        return false;
    }
};

/// The station: a listening link (signed with key when given) and its robot directory.
struct Station {
    quint16 port = link::UdpTransport::freeLoopbackPort();
    std::unique_ptr<link::MavlinkLink> mav;
    std::unique_ptr<vehicle::VehicleDirectory> directory;

    explicit Station(std::optional<mavlink::SigningKey> key)
    {
        mav = std::make_unique<link::MavlinkLink>(QStringLiteral("udp://:%1").arg(port), vehicle::kStationSysid,
                                                  vehicle::kStationCompid);
        link::applySigning(*mav, {key, true}, link::kStationSigningLinkId);
        directory = std::make_unique<vehicle::VehicleDirectory>(*mav);
        mav->start();
        directory->start();
    }
    vehicle::VehicleSession* robot() const { return directory->vehicle(vehicle::kRobotSysid); }
    /// Sends SET_MESSAGE_INTERVAL and waits for its outcome (acked or attempts run out).
    std::optional<vehicle::CommandOutcome> command()
    {
        std::optional<vehicle::CommandOutcome> outcome;
        robot()->setMessageInterval(33, 200000, [&](const vehicle::CommandOutcome& o) { outcome = o; });
        (void)QTest::qWaitFor([&] { return outcome.has_value(); }, 10000);
        return outcome;
    }
};

QString writeKey(const QTemporaryDir& dir, const QString& name, const mavlink::SigningKey& key)
{
    const QString path = dir.filePath(name);
    link::saveSigningKeyFile(path, key);
    return path;
}

} // namespace

class TestLinkSigningE2e : public QObject {
    Q_OBJECT
private slots:
    void randomKeysDiffer();
    void passphraseFormIsSha256OfAscii();
    void keyFileRoundTripAndErrors();
    void hexParsing();
    void sameKeyTalksBothWays();
    void signedTrialRunsToTheEnd();
    void stationWithoutKeyIsRefusedByTheRobot();
    void wrongKeyIsRejectedAndTheTrialSaysWhy();
    void allowUnsignedLetsAnUnsignedStationIn();
    void onboardRefusesBadSigningOptions();
};

void TestLinkSigningE2e::randomKeysDiffer()
{
    const auto a = link::generateSigningKey(), b = link::generateSigningKey();
    QVERIFY(a != b);
    QVERIFY(a != mavlink::SigningKey{});
    const QString p = link::generatePassphrase();
    QCOMPARE(p.size(), 6 * 5 + 5);
    QVERIFY(p != link::generatePassphrase());
    for (QChar c : p)
        QVERIFY2(c == QLatin1Char('-') || (c.isLetterOrNumber() && c.unicode() < 128 && c != QLatin1Char('0')
                                           && c != QLatin1Char('o') && c != QLatin1Char('l') && c != QLatin1Char('1')),
                 qPrintable(p));
}

void TestLinkSigningE2e::passphraseFormIsSha256OfAscii()
{
    // FIPS 180-2 test vector: SHA-256("abc"), the key MAVProxy's passphrase_to_key gives for "abc".
    QCOMPARE(link::keyToHex(link::keyFromPassphrase(QStringLiteral("abc"))),
             QStringLiteral("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
    QVERIFY_THROWS_EXCEPTION(Error, link::keyFromPassphrase(QString()));
    QVERIFY_THROWS_EXCEPTION(Error, link::keyFromPassphrase(QStringLiteral("gr\u00fcn")));
}

void TestLinkSigningE2e::keyFileRoundTripAndErrors()
{
    QTemporaryDir dir;
    const auto key = link::generateSigningKey();
    const QString path = writeKey(dir, QStringLiteral("robot.key"), key);
    struct stat st {};
    QCOMPARE(::stat(path.toLocal8Bit().constData(), &st), 0);
    QCOMPARE(st.st_mode & 0777, 0600u);
    QCOMPARE(link::loadSigningKeyFile(path), key);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), link::keyToHex(key).toLatin1() + '\n');
    f.close();

    // A wrong size names the file and the size found.
    const QString shortKey = dir.filePath(QStringLiteral("short.key"));
    {
        QFile s(shortKey);
        QVERIFY(s.open(QIODevice::WriteOnly));
        s.write("abcdef\n");
    }
    QFile::setPermissions(shortKey, QFile::ReadOwner | QFile::WriteOwner);
    try {
        link::loadSigningKeyFile(shortKey);
        QFAIL("a 3-byte key was accepted");
    } catch (const Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(shortKey) && QString::fromUtf8(e.what()).contains(QStringLiteral("64 hex")),
                 e.what());
    }
    // Readable by others: refused like ssh refuses a private key.
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner | QFile::ReadOther);
    QVERIFY_THROWS_EXCEPTION(Error, link::loadSigningKeyFile(path));
    QVERIFY_THROWS_EXCEPTION(Error, link::loadSigningKeyFile(dir.filePath(QStringLiteral("missing.key"))));
}

void TestLinkSigningE2e::hexParsing()
{
    const auto key = link::generateSigningKey();
    QCOMPARE(link::keyFromHex(QStringLiteral("  ") + link::keyToHex(key) + QStringLiteral("\n"), QStringLiteral("t")), key);
    try {
        link::keyFromHex(QString(62, QLatin1Char('a')) + QStringLiteral("zz"), QStringLiteral("the key field"));
        QFAIL("non-hex accepted");
    } catch (const Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).startsWith(QStringLiteral("the key field: 'zz' at character 63")), e.what());
    }
    QVERIFY_THROWS_EXCEPTION(Error, link::keyFromHex(QStringLiteral("abcd"), QStringLiteral("t")));
    QCOMPARE(link::keyFingerprint(key).size(), 8);
}

void TestLinkSigningE2e::sameKeyTalksBothWays()
{
    QTemporaryDir dir;
    const auto key = link::keyFromPassphrase(link::generatePassphrase());
    const QString file = writeKey(dir, QStringLiteral("robot.key"), key);
    Station station(key);
    QVERIFY(station.mav->isSigned() && station.mav->requiresSigned());
    Robot robot(station.port, {QStringLiteral("--signing-key"), file});
    QVERIFY2(QTest::qWaitFor([&] { return station.robot() != nullptr; }, 15000), qPrintable(robot.lines.join('\n')));
    const auto outcome = station.command();
    QVERIFY(outcome.has_value());
    QVERIFY2(outcome->acked, qPrintable(outcome->describe()));
    qInfo("signed both ways: %s", qPrintable(outcome->describe()));
    const link::LinkStats s = station.mav->statistics();
    QCOMPARE(s.rejectedSignatures, std::uint64_t(0));
    QVERIFY(s.signedFramesIn >= s.framesIn && s.framesIn > 0);
    QVERIFY(robot.said(QStringLiteral("MAVLink signing on")));
    QVERIFY2(!robot.said(QStringLiteral("signing: rejected")), qPrintable(robot.lines.join('\n')));
    QVERIFY(link::describeSigningTrouble(s, true).isEmpty());
}

void TestLinkSigningE2e::signedTrialRunsToTheEnd()
{
    // The whole paper-field trial with --signing-key: the simulated child gets the same key.
    QTemporaryDir dir;
    const QString key = writeKey(dir, QStringLiteral("robot.key"), link::generateSigningKey());
    const auto r = test::runParkbot({QStringLiteral("trial"), test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")),
                                     QStringLiteral("--signing-key"), key, QStringLiteral("--db"),
                                     dir.filePath(QStringLiteral("r.db")), QStringLiteral("--json")},
                                    150000);
    QVERIFY2(r.finished && r.exitCode == 0, r.err.right(3000).constData());
    QVERIFY(r.err.contains("MAVLink signing on"));
    QVERIFY2(!r.err.contains("signing: rejected"), r.err.right(3000).constData());
    QVERIFY(r.out.contains("\"ok\":true"));
}

void TestLinkSigningE2e::stationWithoutKeyIsRefusedByTheRobot()
{
    QTemporaryDir dir;
    const QString file = writeKey(dir, QStringLiteral("robot.key"), link::generateSigningKey());
    Station station(std::nullopt);
    Robot robot(station.port, {QStringLiteral("--signing-key"), file});
    // The robot's signed heartbeats reach an unsigned station (it checks nothing) ...
    QVERIFY(QTest::qWaitFor([&] { return station.robot() != nullptr; }, 15000));
    // ... but the robot refuses the unsigned command, every attempt, and says so.
    const auto outcome = station.command();
    QVERIFY(outcome.has_value());
    QVERIFY2(!outcome->acked, qPrintable(outcome->describe()));
    QVERIFY2(QTest::qWaitFor([&] { return robot.said(QStringLiteral("signing: rejected a unsigned frame")); }, 3000),
             qPrintable(robot.lines.join('\n')));
    const QString why = link::describeSigningTrouble(station.mav->statistics(), station.mav->isSigned());
    QVERIFY2(why.contains(QStringLiteral("no signing key")), qPrintable(why));
    qInfo("unsigned station: %s; robot: %s", qPrintable(outcome->describe()),
          qPrintable(robot.lines.filter(QStringLiteral("signing: rejected")).value(0)));
}

void TestLinkSigningE2e::wrongKeyIsRejectedAndTheTrialSaysWhy()
{
    QTemporaryDir dir;
    const QString robotKey = writeKey(dir, QStringLiteral("robot.key"), link::generateSigningKey());
    const QString otherKey = writeKey(dir, QStringLiteral("other.key"), link::generateSigningKey());
    {
        Station station(link::generateSigningKey());
        Robot robot(station.port, {QStringLiteral("--signing-key"), robotKey});
        // Every robot frame fails the check: no robot appears, the rejections are counted.
        QVERIFY(QTest::qWaitFor([&] { return station.mav->statistics().rejectedBadSignature >= 3; }, 15000));
        QVERIFY(station.robot() == nullptr);
        const link::LinkStats s = station.mav->statistics();
        QCOMPARE(s.framesIn, std::uint64_t(0));
        QCOMPARE(s.rejectedSignatures, s.rejectedBadSignature);
        // The station's signed heartbeats, signed with the other key, are refused by the robot.
        QVERIFY2(QTest::qWaitFor([&] { return robot.said(QStringLiteral("signing: rejected a bad signature frame")); }, 5000),
                 qPrintable(robot.lines.join('\n')));
    }
    // `parkbot trial` against a running robot with another key: fails and says it is the key.
    const quint16 port = link::UdpTransport::freeLoopbackPort();
    Robot robot(port, {QStringLiteral("--signing-key"), robotKey});
    const auto r = test::runParkbot({QStringLiteral("trial"), test::sharedData(QStringLiteral("fields/paper-trial-field.geojson")),
                                     QStringLiteral("--link"), QStringLiteral("udp://:%1").arg(port), QStringLiteral("--db"),
                                     dir.filePath(QStringLiteral("r.db")), QStringLiteral("--robot-wait"), QStringLiteral("4"),
                                     QStringLiteral("--signing-key"), otherKey},
                                    40000);
    QVERIFY(r.finished);
    QVERIFY(r.exitCode != 0);
    QVERIFY2(r.err.contains("bad signature: its signing key differs"), r.err.right(2000).constData());
    qInfo("parkbot trial with another key: exit %d, %s", r.exitCode, r.err.trimmed().split('\n').last().constData());
}

void TestLinkSigningE2e::allowUnsignedLetsAnUnsignedStationIn()
{
    QTemporaryDir dir;
    const QString file = writeKey(dir, QStringLiteral("robot.key"), link::generateSigningKey());
    Station station(std::nullopt);
    Robot robot(station.port, {QStringLiteral("--signing-key"), file, QStringLiteral("--signing-allow-unsigned")});
    QVERIFY(QTest::qWaitFor([&] { return station.robot() != nullptr; }, 15000));
    const auto outcome = station.command();
    QVERIFY(outcome.has_value());
    QVERIFY2(outcome->acked, qPrintable(outcome->describe()));
    QVERIFY(robot.said(QStringLiteral("unsigned frames accepted")));
    QVERIFY(!robot.said(QStringLiteral("signing: rejected")));
}

void TestLinkSigningE2e::onboardRefusesBadSigningOptions()
{
    QTemporaryDir dir;
    const QString field = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    const QString onboard = test::binary(QStringLiteral("parkbot-onboard"));
    auto r = test::runProcess(onboard, {QStringLiteral("--sim"), QStringLiteral("--field"), field,
                                        QStringLiteral("--signing-allow-unsigned")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--signing-allow-unsigned needs --signing-key"), r.err.constData());
    const QString bad = dir.filePath(QStringLiteral("bad.key"));
    {
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("0123\n");
    }
    QFile::setPermissions(bad, QFile::ReadOwner | QFile::WriteOwner);
    r = test::runProcess(onboard, {QStringLiteral("--sim"), QStringLiteral("--field"), field, QStringLiteral("--signing-key"), bad});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(bad.toUtf8()) && r.err.contains("64 hex digits"), r.err.constData());
    r = test::runParkbot({QStringLiteral("trial"), field, QStringLiteral("--signing-key"), bad});
    QVERIFY(r.exitCode != 0);
    QVERIFY2(r.err.contains(bad.toUtf8()), r.err.constData());
}

QTEST_GUILESS_MAIN(TestLinkSigningE2e)
#include "test_link_signing_e2e.moc"
