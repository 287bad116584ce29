// The real robot's drivers in parkbot-onboard, piece by piece: the actuator bridge's line
// protocol (pure parser / formatter), the bridge's serial-port class against a test that plays
// the microcontroller on a real pty, and the GNSS fix conversion on a real receiver log.
#include "actuator_bridge.hpp"
#include "bridge_protocol.hpp"
#include "gnss_fix_conversion.hpp"

#include "parkbot/comms/gnss/epoch_assembler.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "pty_pair.hpp"
#include "test_data.hpp"

#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QSocketNotifier>
#include <QTest>

#include <cerrno>
#include <cmath>
#include <fcntl.h>
#include <pty.h>
#include <random>
#include <unistd.h>

using namespace parkbot;
using namespace parkbot::onboard;
namespace br = parkbot::onboard::bridge;

namespace {

/// "$BODY*hh" with a correct checksum (CR LF not included).
std::string line(const std::string& body)
{
    char hh[3];
    std::snprintf(hh, sizeof hh, "%02X", br::checksum(body));
    return '$' + body + '*' + hh;
}

br::Message randomMessage(std::mt19937& rng)
{
    std::uniform_int_distribution<int> id(0, 65535), kind(0, 12);
    std::uniform_real_distribution<double> v(-5, 5), w(-10, 10), pct(0, 100);
    std::uniform_int_distribution<std::int32_t> mm(std::numeric_limits<std::int32_t>::min(),
                                                   std::numeric_limits<std::int32_t>::max());
    std::uniform_int_distribution<std::uint32_t> ms;
    const auto u16 = [&] { return static_cast<std::uint16_t>(id(rng)); };
    // Values on the wire's grid, so a round trip is exact.
    const auto grid = [](double x, double step) { return std::round(x / step) * step; };
    switch (kind(rng)) {
    case 0: return br::Drive{u16(), grid(v(rng), 1e-3), grid(w(rng), 1e-4)};
    case 1: return br::RakeStart{u16()};
    case 2: return br::Brush{u16(), id(rng) % 2 == 0};
    case 3: return br::EStop{u16(), id(rng) % 2 == 0};
    case 4: return br::Ping{u16()};
    case 5: return br::Ack{"RAKE", u16()};
    case 6: return br::Odometry{ms(rng), mm(rng), mm(rng)};
    case 7: return br::Gyro{ms(rng), grid(w(rng) * 3, 1e-5)};
    case 8: return br::Battery{grid(pct(rng) * 0.3, 0.01), grid(pct(rng), 0.1)};
    case 9: return br::RakeResult{u16(), id(rng) % 2 == 0, "bin sensor: item, 2 tries"};
    case 10: return br::EStopButton{u16()};
    case 11: return br::Fault{"MOTOR_L", "overcurrent 14.2 A"};
    default: return br::Pong{u16()};
    }
}

bool sameMessage(const br::Message& a, const br::Message& b)
{
    return br::format(a) == br::format(b); // the wire form holds every field
}

/// A pty whose master side plays the bridge; the robot side opens it by url(). What the robot
/// writes is decoded as it arrives.
class Pty {
public:
    Pty()
    {
        if (!pty_.ok())
            return;
        notifier_ = std::make_unique<QSocketNotifier>(pty_.fd(), QSocketNotifier::Read);
        QObject::connect(notifier_.get(), &QSocketNotifier::activated, [this] {
            const QByteArray bytes = pty_.readAvailable();
            for (const br::Decoded& d : decoder.feed(std::string_view(bytes.constData(), std::size_t(bytes.size()))))
                if (d.ok())
                    received.push_back({clock.elapsed(), d.message});
        });
        clock.start();
    }
    bool ok() const { return pty_.ok(); }
    std::string url() const { return pty_.url().toStdString(); }
    void send(const br::Message& m) { write(br::format(m)); }
    void write(const std::string& bytes) { QVERIFY(pty_.write(QByteArray::fromStdString(bytes), 0)); }
    template <class T> std::vector<std::pair<qint64, T>> all() const
    {
        std::vector<std::pair<qint64, T>> out;
        for (const auto& [t, m] : received)
            if (const T* x = std::get_if<T>(&m))
                out.push_back({t, *x});
        return out;
    }

    br::LineDecoder decoder;
    std::vector<std::pair<qint64, br::Message>> received;
    QElapsedTimer clock;

private:
    test::PtyPair pty_;
    std::unique_ptr<QSocketNotifier> notifier_;
};

double seconds(const QElapsedTimer& t) { return static_cast<double>(t.nsecsElapsed()) * 1e-9; }

/// Polls the cycle (with the event loop running) until it reports, at most timeout_ms.
std::optional<autonomy::PickupOutcome> waitForOutcome(ActuatorBridge& bridge, const QElapsedTimer& clock, int timeout_ms)
{
    QElapsedTimer waited;
    waited.start();
    while (waited.elapsed() < timeout_ms) {
        if (auto o = bridge.poll(seconds(clock)))
            return o;
        QTest::qWait(10);
    }
    return std::nullopt;
}

} // namespace

class TestOnboardDrivers : public QObject {
    Q_OBJECT
private slots:
    // bridge_protocol
    void checksumIsNmeas();
    void everyMessageRoundTrips();
    void linesSplitAcrossReads();
    void corruptLinesAreRefusedNeverMisread();
    void overlongLinesAreCapped();
    void contentErrorsSayWhatAndWhere();
    void freeTextIsMadeSafe();
    void documentedSessionDecodes();
    // ActuatorBridge on a pty
    void driveStreamStopsAfterAStop();
    void eStopIsResentUntilAcknowledged();
    void rakeCycleAndItsResult();
    void rakeWithoutResultTimesOut();
    void odometryFromCumulativeCounters();
    void cannotOpenSaysWhich();
    // GNSS conversion
    void gnssFixesFromARealLog();
};

void TestOnboardDrivers::checksumIsNmeas()
{
    // Checksums worked out by hand (XOR of the bytes between '$' and '*').
    QCOMPARE(br::format(br::Drive{7, 0.2, -0.15}), std::string("$DRV,7,0.200,-0.1500*40\r\n"));
    QCOMPARE(br::format(br::Odometry{123456, 1500, -20}), std::string("$ODO,123456,1500,-20*44\r\n"));
    QCOMPARE(br::format(br::RakeResult{3, true, "bin sensor: item"}), std::string("$RAKR,3,1,bin sensor: item*78\r\n"));
    // Lower-case hex digits are accepted, as NMEA readers do.
    const br::Decoded d = br::decodeLine("$ODO,123456,1500,-20*44");
    QVERIFY2(d.ok(), d.error.c_str());
    QVERIFY(br::decodeLine("$RAKR,3,1,bin sensor: item*78").ok());
    // A negative zero is written as zero.
    QCOMPARE(br::format(br::Drive{0, -0.0, -0.00001}), std::string("$DRV,0,0.000,0.0000*") +
                                                            line("DRV,0,0.000,0.0000").substr(20) + "\r\n");
}

void TestOnboardDrivers::everyMessageRoundTrips()
{
    std::mt19937 rng(20261213);
    for (int i = 0; i < 2000; ++i) {
        const br::Message m = randomMessage(rng);
        const std::string wire = br::format(m);
        QVERIFY(wire.size() <= br::kMaxLineBytes + 2);
        QVERIFY(wire.ends_with("\r\n"));
        const br::Decoded d = br::decodeLine(std::string_view(wire).substr(0, wire.size() - 2));
        QVERIFY2(d.ok(), (wire + " -> " + d.error).c_str());
        QCOMPARE(d.message.index(), m.index());
        QVERIFY2(sameMessage(d.message, m), wire.c_str());
    }
}

void TestOnboardDrivers::linesSplitAcrossReads()
{
    std::mt19937 rng(7);
    std::vector<br::Message> sent;
    std::string stream;
    for (int i = 0; i < 300; ++i) {
        sent.push_back(randomMessage(rng));
        std::string l = br::format(sent.back());
        if (i % 3 == 0)
            l.erase(l.size() - 2, 1); // LF alone is a line end too
        stream += l;
    }
    br::LineDecoder decoder;
    std::vector<br::Message> got;
    std::uniform_int_distribution<std::size_t> chunk(1, 17);
    for (std::size_t at = 0; at < stream.size();) {
        const std::size_t n = std::min(chunk(rng), stream.size() - at);
        for (const br::Decoded& d : decoder.feed(std::string_view(stream).substr(at, n))) {
            QVERIFY2(d.ok(), d.error.c_str());
            got.push_back(d.message);
        }
        at += n;
    }
    QCOMPARE(got.size(), sent.size());
    for (std::size_t i = 0; i < got.size(); ++i)
        QVERIFY(sameMessage(got[i], sent[i]));
    QCOMPARE(decoder.stats().lines, std::uint64_t(300));
    QCOMPARE(decoder.stats().checksumErrors + decoder.stats().malformed + decoder.stats().overlong, std::uint64_t(0));
}

void TestOnboardDrivers::corruptLinesAreRefusedNeverMisread()
{
    // One byte of every other line replaced by a random one (noise on the wire): each damaged
    // line is refused, and every undamaged line still comes out, in order.
    std::mt19937 rng(99);
    std::uniform_int_distribution<int> byte(0, 255);
    std::vector<br::Message> intact;
    std::string stream = "\x07garbage before the first line";
    for (int i = 0; i < 1000; ++i) {
        const br::Message m = randomMessage(rng);
        std::string l = br::format(m);
        if (i % 2 == 1) {
            std::uniform_int_distribution<std::size_t> at(1, l.size() - 3);
            const std::size_t k = at(rng);
            char c;
            do
                c = static_cast<char>(byte(rng));
            while (c == l[k] || c == '\n'); // an LF would only end the line early (also refused)
            l[k] = c;
        } else {
            intact.push_back(m);
        }
        stream += l;
    }
    br::LineDecoder decoder;
    std::vector<br::Message> got;
    std::size_t refused = 0;
    for (const br::Decoded& d : decoder.feed(stream)) {
        if (d.ok())
            got.push_back(d.message);
        else
            ++refused;
    }
    QCOMPARE(got.size(), intact.size());
    for (std::size_t i = 0; i < got.size(); ++i)
        QVERIFY(sameMessage(got[i], intact[i]));
    QVERIFY(refused >= 500);
    QVERIFY(decoder.stats().noiseBytes > 0);
    QVERIFY(decoder.stats().checksumErrors >= 480);

    QVERIFY(br::decodeLine("$DRV,7,0.200,-0.1500*41").error.find("checksum 41, computed 40") != std::string::npos);
    QVERIFY(br::decodeLine("$DRV,7,0.200,-0.1500").error.find("no checksum") != std::string::npos);
    QVERIFY(br::decodeLine("$DRV,7,0.200,-0.1500*4G").error.find("two hex digits") != std::string::npos);
}

void TestOnboardDrivers::overlongLinesAreCapped()
{
    br::LineDecoder decoder;
    const std::string good = br::format(br::Ping{5});
    std::vector<br::Decoded> out = decoder.feed("$FLT,X," + std::string(5000, 'A'));
    out.push_back(decoder.feed(std::string(3000, 'B') + "*00\r\n" + good).at(0));
    QCOMPARE(out.size(), std::size_t(2));
    QCOMPARE(out[0].refusal, br::Decoded::Refusal::Overlong);
    QVERIFY2(out[0].error.find("longer than 96 bytes") != std::string::npos, out[0].error.c_str());
    QVERIFY(out[0].error.size() < 120); // the message quotes the start, not the whole flood
    QVERIFY(out[1].ok());
    QCOMPARE(std::get<br::Ping>(out[1].message).id, std::uint16_t(5));
    QCOMPARE(decoder.stats().overlong, std::uint64_t(1));
    // A line of exactly the maximum is accepted.
    std::string body = "FLT,LONG,";
    body += std::string(br::kMaxLineBytes - 4 - body.size(), 'x');
    const std::string l = line(body);
    QCOMPARE(l.size(), br::kMaxLineBytes);
    const auto d = br::LineDecoder().feed(l + "\n");
    QCOMPARE(d.size(), std::size_t(1));
    QVERIFY2(d[0].ok(), d[0].error.c_str());
}

void TestOnboardDrivers::contentErrorsSayWhatAndWhere()
{
    const auto error = [](const std::string& body) {
        const br::Decoded d = br::decodeLine(line(body));
        return d.ok() ? std::string("accepted") : d.error;
    };
    const auto expect = [&](const std::string& body, const std::string& part) {
        const std::string e = error(body);
        QVERIFY2(e.find(part) != std::string::npos, (body + " -> " + e).c_str());
        QVERIFY2(e.find(body.substr(0, 3)) != std::string::npos, e.c_str()); // quotes the line
    };
    expect("DRV,1,abc,0", "speed_mps 'abc' is not a number");
    expect("DRV,1,6.0,0", "speed_mps '6.0' is beyond +-5");
    expect("DRV,1,0.1", "DRV needs 3 fields, got 2");
    expect("DRV,70000,0,0", "seq '70000' is out of range 0..65535");
    expect("XYZ,1", "unknown message type 'XYZ'");
    expect("ODO,-5,0,0", "t_ms '-5' is out of range");
    expect("BAT,24.1,120", "percent '120' is out of range 0..100");
    expect("ESTP,4,2", "engaged '2' is not 0 or 1");
    expect("FLT,motor,hot", "code 'motor' is not a fault code");
    expect("GYR,10,nan", "yawRate_radps 'nan' is not a number");
    br::LineDecoder decoder;
    decoder.feed(line("DRV,1,abc,0") + "\r\n");
    QCOMPARE(decoder.stats().malformed, std::uint64_t(1));
    // A line cut by the next '$' is reported, and the next line is read.
    const auto cut = br::LineDecoder().feed("$ODO,1,2" + br::format(br::Pong{1}));
    QCOMPARE(cut.size(), std::size_t(2));
    QVERIFY(cut[0].error.find("cut short") != std::string::npos);
    QVERIFY(cut[1].ok());
}

void TestOnboardDrivers::freeTextIsMadeSafe()
{
    const std::string wire = br::format(br::RakeResult{9, false, "jammed $ * \r\n, again"});
    const br::Decoded d = br::decodeLine(wire.substr(0, wire.size() - 2));
    QVERIFY2(d.ok(), d.error.c_str());
    QCOMPARE(std::get<br::RakeResult>(d.message).detail, std::string("jammed ? ? ??, again"));
    const std::string longText(300, 'z');
    const std::string cut = br::format(br::Fault{"JAM", longText});
    QCOMPARE(cut.size(), br::kMaxLineBytes + 2);
    QVERIFY(br::decodeLine(cut.substr(0, cut.size() - 2)).ok());
}

void TestOnboardDrivers::documentedSessionDecodes()
{
    // Every line of docs/hardware.md's example session is a valid line.
    QFile doc(test::sourceFile(QStringLiteral("docs/hardware.md")));
    QVERIFY2(doc.open(QIODevice::ReadOnly), qPrintable(doc.fileName()));
    const QString text = QString::fromUtf8(doc.readAll());
    const qsizetype from = text.indexOf(QStringLiteral("### Example session"));
    QVERIFY(from >= 0);
    const QString session = text.mid(from, text.indexOf(QStringLiteral("## Tests"), from) - from);
    int lines = 0;
    for (const QString& l : session.split(QLatin1Char('\n'))) {
        const qsizetype dollar = l.indexOf(QLatin1Char('$'));
        if (dollar < 0 || !(l.startsWith(QStringLiteral("robot")) || l.startsWith(QStringLiteral("bridge"))))
            continue;
        // A RAKR detail holds spaces: the line runs up to its checksum.
        const qsizetype star = l.indexOf(QLatin1Char('*'), dollar);
        QVERIFY2(star > dollar, qPrintable(l));
        const std::string wire = l.mid(dollar, star + 3 - dollar).toStdString();
        const br::Decoded d = br::decodeLine(wire);
        QVERIFY2(d.ok(), (wire + ": " + d.error).c_str());
        ++lines;
    }
    QVERIFY2(lines >= 15, qPrintable(QString::number(lines)));
}

void TestOnboardDrivers::driveStreamStopsAfterAStop()
{
    Pty pty;
    QVERIFY(pty.ok());
    QElapsedTimer clock;
    clock.start();
    ActuatorBridge bridge(comms::LinkUrl::parse(pty.url()), [&] { return seconds(clock); });
    bridge.open();
    bridge.setDrive({0.2, 0.1});
    QTest::qWait(1000);
    const auto moving = pty.all<br::Drive>();
    QVERIFY2(moving.size() >= 12 && moving.size() <= 22, qPrintable(QString::number(moving.size()))); // 20 Hz
    for (std::size_t i = 1; i < moving.size(); ++i)
        QCOMPARE(moving[i].second.seq, std::uint16_t(moving[i - 1].second.seq + 1));
    QCOMPARE(moving.back().second.speed_mps, 0.2);
    bridge.setDrive({});
    QTest::qWait(800);
    const auto after = pty.all<br::Drive>();
    const std::size_t stops = after.size() - moving.size();
    QVERIFY2(stops >= 5 && stops <= 7, qPrintable(QString::number(stops)));
    QCOMPARE(after.back().second.speed_mps, 0.0);
    QVERIFY2(pty.clock.elapsed() - after.back().first >= 400, "the DRV stream goes on while holding");
    // PINGs go out on their own, about two a second.
    QVERIFY(pty.all<br::Ping>().size() >= 3);
}

void TestOnboardDrivers::eStopIsResentUntilAcknowledged()
{
    Pty pty;
    QVERIFY(pty.ok());
    QElapsedTimer clock;
    clock.start();
    ActuatorBridge bridge(comms::LinkUrl::parse(pty.url()), [&] { return seconds(clock); });
    bridge.open();
    bridge.setDrive({0.2, 0.0});
    QTest::qWait(200);
    bridge.setEStop(true);
    QTest::qWait(1500); // never acknowledged: sent again every 200 ms, beyond maxSends
    const auto estops = pty.all<br::EStop>();
    QVERIFY2(estops.size() >= 6, qPrintable(QString::number(estops.size())));
    QVERIFY(estops.front().second.engaged);
    QCOMPARE(pty.all<br::Drive>().back().second.speed_mps, 0.0); // the motors were told to stop too
    pty.send(br::Ack{"ESTP", estops.front().second.id});
    QTest::qWait(300);
    const std::size_t acked = pty.all<br::EStop>().size();
    QTest::qWait(600);
    QCOMPARE(pty.all<br::EStop>().size(), acked);
    // While e-stopped, a drive setpoint is not passed on.
    const std::size_t drives = pty.all<br::Drive>().size();
    bridge.setDrive({0.3, 0.0});
    QTest::qWait(300);
    QCOMPARE(pty.all<br::Drive>().size(), drives);
}

void TestOnboardDrivers::rakeCycleAndItsResult()
{
    Pty pty;
    QVERIFY(pty.ok());
    QElapsedTimer clock;
    clock.start();
    ActuatorBridge bridge(comms::LinkUrl::parse(pty.url()), [&] { return seconds(clock); });
    bridge.open();
    bridge.start(seconds(clock), {1.0, 2.0});
    QTRY_VERIFY_WITH_TIMEOUT(!pty.all<br::RakeStart>().empty(), 2000);
    const std::uint16_t id = pty.all<br::RakeStart>().front().second.id;
    pty.send(br::Ack{"RAKE", id});
    QVERIFY(!bridge.poll(seconds(clock)).has_value());
    pty.send(br::RakeResult{std::uint16_t(id + 1), true, "not this cycle"});
    pty.send(br::RakeResult{id, true, "bin sensor: item"});
    const std::optional<autonomy::PickupOutcome> outcome = waitForOutcome(bridge, clock, 2000);
    QVERIFY(outcome.has_value());
    QVERIFY(outcome->success);
    QCOMPARE(outcome->detail, std::string("bin sensor: item"));
    // Every result line is acknowledged, so the bridge stops repeating it.
    QTRY_COMPARE_WITH_TIMEOUT(pty.all<br::Ack>().size(), std::size_t(2), 2000);
    QCOMPARE(pty.all<br::Ack>().back().second.type, std::string("RAKR"));
    QCOMPARE(pty.all<br::Ack>().back().second.id, id);
}

void TestOnboardDrivers::rakeWithoutResultTimesOut()
{
    Pty pty;
    QVERIFY(pty.ok());
    QElapsedTimer clock;
    clock.start();
    BridgeTiming timing;
    timing.rakeTimeout_s = 0.5;
    ActuatorBridge bridge(comms::LinkUrl::parse(pty.url()), [&] { return seconds(clock); }, timing);
    QSignalSpy problems(&bridge, &ActuatorBridge::problem);
    bridge.open();
    bridge.start(seconds(clock), {});
    const std::optional<autonomy::PickupOutcome> outcome = waitForOutcome(bridge, clock, 3000);
    QVERIFY(outcome.has_value());
    QVERIFY(!outcome->success);
    QVERIFY2(outcome->detail.find("no rake result within") != std::string::npos, outcome->detail.c_str());
    // Never acknowledged: given up after maxSends, and said so.
    QTRY_VERIFY_WITH_TIMEOUT(pty.all<br::RakeStart>().size() == 5, 3000);
    bool told = false, silent = false;
    QTRY_VERIFY_WITH_TIMEOUT(problems.count() >= 2, 4000);
    for (const auto& p : problems) {
        told = told || p.at(0).toString().contains(QStringLiteral("no ACK for RAKE"));
        silent = silent || p.at(0).toString().contains(QStringLiteral("silent for"));
    }
    QVERIFY(told);
    QVERIFY(silent); // the test never answered anything
}

void TestOnboardDrivers::odometryFromCumulativeCounters()
{
    Pty pty;
    QVERIFY(pty.ok());
    QElapsedTimer clock;
    clock.start();
    ActuatorBridge bridge(comms::LinkUrl::parse(pty.url()), [&] { return seconds(clock); });
    std::vector<localization::OdometrySample> odo;
    std::vector<localization::GyroSample> gyro;
    std::vector<double> battery;
    connect(&bridge, &ActuatorBridge::odometry, this, [&](const localization::OdometrySample& s) { odo.push_back(s); });
    connect(&bridge, &ActuatorBridge::gyro, this, [&](const localization::GyroSample& s) { gyro.push_back(s); });
    connect(&bridge, &ActuatorBridge::battery, this, [&](double p, double) { battery.push_back(p); });
    QSignalSpy button(&bridge, &ActuatorBridge::eStopPressed);
    QSignalSpy faults(&bridge, &ActuatorBridge::fault);
    bridge.open();
    // Counters and the bridge clock near their wrap: the differences still come out right.
    pty.send(br::Odometry{4294967290u, 2147483600, -2147483600});
    pty.send(br::Odometry{14u, -2147483596, 2147483596}); // +20 ms, left +100 mm, right -100 mm (both wrap)
    pty.send(br::Odometry{14u, 0, 0});                   // repeated time: ignored
    pty.send(br::Odometry{34u, -2147483586, 2147483586});
    pty.send(br::Gyro{34u, 0.25});
    pty.send(br::Battery{24.6, 81.5});
    pty.send(br::EStopButton{11});
    pty.send(br::EStopButton{11}); // a repeat (our ACK was lost) is one press
    pty.send(br::Fault{"MOTOR_L", "overcurrent 14.2 A"});
    QTRY_COMPARE_WITH_TIMEOUT(faults.count(), 1, 2000);
    QCOMPARE(odo.size(), std::size_t(2));
    QCOMPARE(odo[0].left_m, 0.1);
    QCOMPARE(odo[0].right_m, -0.1);
    QCOMPARE(odo[0].dt_s, 0.02);
    QVERIFY(odo[0].t_s > 0 && odo[0].t_s <= seconds(clock));
    // regression: a repeated line (same bridge time) once became the baseline, so the next
    // sample jumped by the whole counter value.
    QCOMPARE(odo[1].left_m, 0.010);
    QCOMPARE(odo[1].right_m, -0.010);
    QCOMPARE(odo[1].dt_s, 0.02);
    QCOMPARE(gyro.size(), std::size_t(1));
    QCOMPARE(gyro[0].yawRate_radps, 0.25);
    QCOMPARE(battery, std::vector<double>{81.5});
    QCOMPARE(button.count(), 1);
    QCOMPARE(faults.at(0).at(0).toString(), QStringLiteral("MOTOR_L"));
    QTRY_VERIFY_WITH_TIMEOUT(pty.all<br::Ack>().size() >= 2, 2000); // BTN acknowledged, every copy
    QCOMPARE(pty.all<br::Ack>().front().second.type, std::string("BTN"));
}

void TestOnboardDrivers::cannotOpenSaysWhich()
{
    ActuatorBridge bridge(comms::LinkUrl::parse("serial:///dev/parkbot-no-such-port?baud=115200"), [] { return 0.0; });
    try {
        bridge.open();
        QFAIL("opened a port that does not exist");
    } catch (const Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("/dev/parkbot-no-such-port")), e.what());
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("cannot open")), e.what());
    }
}

void TestOnboardDrivers::gnssFixesFromARealLog()
{
    QFile f(test::sharedData(QStringLiteral("gnss/gpsd-nmea-rtk.log")));
    QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(f.fileName()));
    const QByteArray bytes = f.readAll();
    const std::vector<gnss::GnssFix> fixes = gnss::decodeGnssStream(std::string_view(bytes.constData(), std::size_t(bytes.size())));
    QVERIFY(fixes.size() > 100);
    const gnss::GnssFix& first = fixes.front();
    QVERIFY(first.lat_deg && first.speed_mps && first.course_deg);
    const LocalFrame frame(GeoPoint{41.5749, -93.7506, 0.0});
    const auto local = toLocalizationFix(first, frame, 12.5);
    QVERIFY(local.has_value());
    QCOMPARE(local->t_s, 12.5);
    QCOMPARE(local->type, localization::FixType::Dgps); // GGA quality 2
    const Point2 expected = frame.toLocal2(GeoPoint{*first.lat_deg, *first.lon_deg, 0.0});
    QCOMPARE(local->antenna_m.x, expected.x);
    QCOMPARE(local->antenna_m.y, expected.y);
    // 41.57496591 N is ~7.3 m north of the origin, 93.750571901 W ~2.3 m east.
    QVERIFY2(std::abs(local->antenna_m.y - 7.32) < 0.05 && std::abs(local->antenna_m.x - 2.34) < 0.05,
             qPrintable(QStringLiteral("%1 %2").arg(local->antenna_m.x).arg(local->antenna_m.y)));
    // No GST in this log: the accuracy is HDOP (0.9) times the DGPS class's typical error.
    QVERIFY(!first.hacc_m);
    QCOMPARE(local->hAcc_m, 0.9 * typicalError_m(localization::FixType::Dgps));
    // Course over ground clockwise from north -> velocity east / north.
    QVERIFY(local->velocity_mps.has_value());
    const double c = *first.course_deg * M_PI / 180.0;
    QVERIFY(std::abs(local->velocity_mps->x - *first.speed_mps * std::sin(c)) < 1e-12);
    QVERIFY(std::abs(local->velocity_mps->y - *first.speed_mps * std::cos(c)) < 1e-12);
    QVERIFY(std::abs(std::hypot(local->velocity_mps->x, local->velocity_mps->y) - *first.speed_mps) < 1e-12);
    // The last epochs are RTK fixed (GGA quality 4).
    const auto last = toLocalizationFix(fixes.back(), frame, 20.0);
    QVERIFY(last.has_value());
    QCOMPARE(last->type, localization::FixType::RtkFixed);
    // An epoch without a position gives nothing.
    gnss::GnssFix empty;
    empty.fix = gnss::FixClass::Single;
    QVERIFY(!toLocalizationFix(empty, frame, 1.0).has_value());
}

QTEST_GUILESS_MAIN(TestOnboardDrivers)
#include "test_onboard_drivers.moc"
