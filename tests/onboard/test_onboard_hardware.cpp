// The real parkbot-onboard process without --sim, on real devices played by the test: the GNSS
// receiver and the actuator bridge on real ptys (a real receiver log streamed at its recorded
// rate; the bridge protocol of docs/hardware.md answered by a small kinematic model), the camera
// as an MJPG video written here from real lawn photos, and the station on loopback UDP.
#include "bridge_protocol.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/mavlink/messages_parkbot.hpp"
#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/comms/vehicle/rtcm_relay.hpp"
#include "parkbot/comms/vehicle/vehicle_directory.hpp"
#include "parkbot/comms/vehicle/vehicle_session.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "pty_pair.hpp"
#include "test_data.hpp"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QSocketNotifier>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

using namespace parkbot;
using namespace parkbot::comms;
namespace msg = parkbot::comms::mavlink::msg;
namespace br = parkbot::onboard::bridge;

namespace {

quint16 freeUdpPort() { return comms::link::UdpTransport::freeLoopbackPort(); }

/// A pty: the test holds the master, parkbot-onboard opens the slave (raw from the start, as the
/// robot's QSerialPort sets it: no echo of what the device sends). A full buffer loses bytes, as a
/// real port does when the robot is not reading.
struct Pty : test::PtyPair {
    Pty() : PtyPair(true) {}
    void write(const std::string& bytes) { PtyPair::write(QByteArray::fromStdString(bytes), 0); }
};

/// The actuator bridge as the firmware would be: acknowledges, answers PING, drives a
/// differential-drive model from DRV lines with a 250 ms watchdog, reports cumulative wheel
/// distances and the gyro at 50 Hz and the battery at 1 Hz, runs rake cycles in 0.3 s.
class BridgeDevice : public QObject {
public:
    static constexpr double kTrack_m = 0.5;
    static constexpr int kWatchdog_ms = 250;

    explicit BridgeDevice(Pty& pty) : pty_(pty), notifier_(pty.fd(), QSocketNotifier::Read)
    {
        clock_.start();
        connect(&notifier_, &QSocketNotifier::activated, this, [this] { read(); });
        connect(&timer_, &QTimer::timeout, this, [this] { tick(); });
        timer_.start(20);
    }
    /// Wheels turned by hand (someone pushing the robot): added to what the motors do.
    void push(double speed_mps, double yawRate_radps)
    {
        pushV_ = speed_mps;
        pushW_ = yawRate_radps;
    }

    struct Line {
        qint64 t_ms;
        br::Message m;
    };
    std::vector<Line> received;
    int watchdogTrips = 0; ///< the DRV stream stopped while the motors were commanded to move
    bool eStopped = false;
    int refused = 0;

    std::vector<Line> drives() const
    {
        std::vector<Line> out;
        for (const Line& l : received)
            if (std::holds_alternative<br::Drive>(l.m))
                out.push_back(l);
        return out;
    }
    qint64 now_ms() const { return clock_.elapsed(); }

private:
    void read()
    {
        char buf[4096];
        ssize_t n;
        while ((n = ::read(pty_.fd(), buf, sizeof buf)) > 0) {
            for (const br::Decoded& d : decoder_.feed(std::string_view(buf, static_cast<std::size_t>(n)))) {
                if (!d.ok()) {
                    ++refused;
                    continue;
                }
                received.push_back({clock_.elapsed(), d.message});
                handle(d.message);
            }
        }
    }
    void handle(const br::Message& m)
    {
        if (const auto* d = std::get_if<br::Drive>(&m)) {
            lastDrive_ms_ = clock_.elapsed();
            v_ = eStopped ? 0.0 : d->speed_mps;
            w_ = eStopped ? 0.0 : d->yawRate_radps;
        } else if (const auto* p = std::get_if<br::Ping>(&m)) {
            send(br::Pong{p->id});
        } else if (const auto* e = std::get_if<br::EStop>(&m)) {
            send(br::Ack{"ESTP", e->id});
            eStopped = e->engaged;
            if (eStopped)
                v_ = w_ = 0.0;
        } else if (const auto* b = std::get_if<br::Brush>(&m)) {
            send(br::Ack{"BRSH", b->id});
        } else if (const auto* r = std::get_if<br::RakeStart>(&m)) {
            send(br::Ack{"RAKE", r->id});
            const std::uint16_t id = r->id;
            QTimer::singleShot(300, this, [this, id] { send(br::RakeResult{id, true, "bin sensor: item"}); });
        }
    }
    void tick()
    {
        const qint64 now = clock_.elapsed();
        if (now - lastDrive_ms_ > kWatchdog_ms && (v_ != 0.0 || w_ != 0.0)) {
            ++watchdogTrips;
            v_ = w_ = 0.0;
        }
        const double dt = (now - lastTick_ms_) * 1e-3;
        lastTick_ms_ = now;
        const double v = v_ + pushV_, w = w_ + pushW_;
        left_mm_ += (v - w * kTrack_m / 2) * dt * 1000;
        right_mm_ += (v + w * kTrack_m / 2) * dt * 1000;
        const auto t = static_cast<std::uint32_t>(now + 1000000); // the bridge's own clock
        send(br::Odometry{t, static_cast<std::int32_t>(std::lround(left_mm_)), static_cast<std::int32_t>(std::lround(right_mm_))});
        send(br::Gyro{t, w});
        if (now - lastBattery_ms_ >= 1000) {
            lastBattery_ms_ = now;
            send(br::Battery{25.1, 88.0});
        }
    }
    void send(const br::Message& m) { pty_.write(br::format(m)); }

    Pty& pty_;
    QSocketNotifier notifier_;
    QTimer timer_;
    QElapsedTimer clock_;
    br::LineDecoder decoder_;
    double v_ = 0, w_ = 0, pushV_ = 0, pushW_ = 0, left_mm_ = 0, right_mm_ = 0;
    qint64 lastDrive_ms_ = -1000000, lastTick_ms_ = 0, lastBattery_ms_ = -1000000;
};

/// A receiver log cut into epochs (lines with the same UTC time) and played at its own rate.
class GnssDevice : public QObject {
public:
    struct Epoch {
        double utc_s;
        std::string bytes;
    };
    GnssDevice(Pty& pty, const QString& logPath) : pty_(pty)
    {
        QFile f(logPath);
        if (!f.open(QIODevice::ReadOnly))
            return;
        for (const QByteArray& raw : f.readAll().split('\n')) {
            const QByteArray l = raw.trimmed();
            if (!l.startsWith('$'))
                continue; // comments of the gpsd log format
            const QList<QByteArray> fields = l.split(',');
            const double utc = fields.size() > 1 ? fields[1].toDouble() : 0.0;
            if (epochs.empty() || epochs.back().utc_s != utc)
                epochs.push_back({utc, {}});
            epochs.back().bytes += l.toStdString() + "\r\n";
        }
        connect(&timer_, &QTimer::timeout, this, [this] { tick(); });
    }
    /// Plays epochs [from, to), looping when loop is set; each at its recorded spacing.
    void play(std::size_t from, std::size_t to, bool loop)
    {
        from_ = next_ = from;
        to_ = to;
        loop_ = loop;
        clock_.start();
        offset_s_ = 0.0;
        timer_.start(5);
    }
    void stop() { timer_.stop(); }
    bool playing() const { return timer_.isActive(); }
    std::vector<Epoch> epochs;
    std::size_t sent = 0;
    std::size_t lastSent = 0;

private:
    static double hhmmss(double utc)
    {
        const double h = std::floor(utc / 10000), m = std::floor((utc - h * 10000) / 100);
        return h * 3600 + m * 60 + (utc - h * 10000 - m * 100);
    }
    void tick()
    {
        const double elapsed = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
        while (timer_.isActive() && next_ < to_ &&
               hhmmss(epochs[next_].utc_s) - hhmmss(epochs[from_].utc_s) + offset_s_ <= elapsed) {
            pty_.write(epochs[next_].bytes);
            lastSent = next_;
            ++sent;
            if (++next_ == to_) {
                if (!loop_) {
                    timer_.stop();
                    return;
                }
                offset_s_ += hhmmss(epochs[to_ - 1].utc_s) - hhmmss(epochs[from_].utc_s) + 0.1;
                next_ = from_;
            }
        }
    }

    Pty& pty_;
    QTimer timer_;
    QElapsedTimer clock_;
    std::size_t from_ = 0, to_ = 0, next_ = 0;
    bool loop_ = false;
    double offset_s_ = 0.0;
};

/// A square field of side_m metres centred on (lat, lon), as GeoJSON.
bool writeSquareField(const QString& path, double lat, double lon, double side_m)
{
    const LocalFrame frame(GeoPoint{lat, lon, 0.0});
    const double h = side_m / 2;
    QString ring;
    for (const Point2 p : {Point2{-h, -h}, Point2{h, -h}, Point2{h, h}, Point2{-h, h}, Point2{-h, -h}}) {
        const GeoPoint g = frame.toGeo2(p);
        ring += QStringLiteral("%1[%2, %3]").arg(ring.isEmpty() ? "" : ", ").arg(g.lon_deg, 0, 'f', 9).arg(g.lat_deg, 0, 'f', 9);
    }
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return false;
    f.write(QStringLiteral(R"({"type": "FeatureCollection", "properties": {"name": "log-lawn"}, "features": [
 {"type": "Feature", "properties": {"role": "boundary", "name": "lawn"},
  "geometry": {"type": "Polygon", "coordinates": [[%1]]}}]})")
                .arg(ring)
                .toUtf8());
    return true;
}

/// An MJPG .avi of `frames` frames cycling through the first real lawn photos.
bool writeCameraVideo(const QString& path, int frames)
{
    const QDir dir(test::sharedData(QStringLiteral("images/grass-objects/images")));
    const QStringList photos = dir.entryList({QStringLiteral("*.jpg")}, QDir::Files, QDir::Name).mid(0, 40);
    if (photos.isEmpty())
        return false;
    std::vector<cv::Mat> images;
    for (const QString& p : photos) {
        cv::Mat m = cv::imread(dir.filePath(p).toStdString(), cv::IMREAD_COLOR);
        if (m.empty())
            return false;
        cv::resize(m, m, {320, 320}, 0, 0, cv::INTER_AREA);
        images.push_back(m);
    }
    cv::VideoWriter writer(path.toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, {320, 320});
    if (!writer.isOpened())
        return false;
    for (int i = 0; i < frames; ++i)
        writer.write(images[static_cast<std::size_t>(i / 5) % images.size()]); // each photo for 0.5 s
    return true;
}

struct Station {
    explicit Station(quint16 port)
        : link(QStringLiteral("udp://:%1").arg(port), vehicle::kStationSysid, vehicle::kStationCompid)
        , directory(link)
    {
        QObject::connect(&directory, &vehicle::VehicleDirectory::vehicleAppeared, [this](vehicle::VehicleSession* v) {
            QObject::connect(v, &vehicle::VehicleSession::frameFromVehicle, [this](const mavlink::Frame& f) {
                if (auto p = mavlink::decode<msg::GlobalPositionInt>(f))
                    position = p;
                else if (auto g = mavlink::decode<msg::GpsRawInt>(f))
                    gps = g;
                else if (mavlink::decode<msg::ParkbotFrameClassification>(f))
                    ++verdicts;
                else if (auto h = mavlink::decode<msg::Heartbeat>(f))
                    mode = int(h->custom_mode);
            });
            QObject::connect(v, &vehicle::VehicleSession::statusText,
                             [this](std::uint8_t, const QString& text) { texts << text; });
        });
        link.start();
        directory.start();
    }
    link::MavlinkLink link;
    vehicle::VehicleDirectory directory;
    std::optional<msg::GlobalPositionInt> position;
    std::optional<msg::GpsRawInt> gps;
    int verdicts = 0;
    int mode = -1; ///< heartbeat custom_mode: the mission state (0 idle, 2 running, 6 holding, 7 e-stopped)
    QStringList texts;
};

/// Metres between two GLOBAL_POSITION_INT positions (small distances).
double distance_m(const msg::GlobalPositionInt& a, double lat_deg, double lon_deg)
{
    const LocalFrame f(GeoPoint{lat_deg, lon_deg, 0.0});
    const Point2 p = f.toLocal2(GeoPoint{a.lat * 1e-7, a.lon * 1e-7, 0.0});
    return std::hypot(p.x, p.y);
}

double nmeaDegrees(const QByteArray& field, int degreeDigits)
{
    return field.left(degreeDigits).toDouble() + field.mid(degreeDigits).toDouble() / 60.0;
}

/// Latitude / longitude of an epoch's GGA sentence.
std::pair<double, double> ggaPosition(const std::string& epoch)
{
    for (const QByteArray& l : QByteArray::fromStdString(epoch).split('\n'))
        if (l.mid(3, 3) == "GGA") {
            const QList<QByteArray> f = l.split(',');
            const double lat = nmeaDegrees(f[2], 2) * (f[3] == "S" ? -1 : 1);
            const double lon = nmeaDegrees(f[4], 3) * (f[5] == "W" ? -1 : 1);
            return {lat, lon};
        }
    return {0, 0};
}

/// Waits with the event loop running (the test's own sockets and ptys keep being served).
bool waitFor(const std::function<bool()>& condition, int timeout_ms)
{
    QElapsedTimer t;
    t.start();
    while (!condition()) {
        if (t.elapsed() > timeout_ms)
            return false;
        QTest::qWait(20);
    }
    return true;
}

} // namespace

class TestOnboardHardware : public QObject {
    Q_OBJECT
private slots:
    void missionOnRealDevices();
    void deadDevicesAreClearErrors();
    void badCommandLinesAreRefused();
};

void TestOnboardHardware::missionOnRealDevices()
{
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    Pty gnssPty, bridgePty;
    QVERIFY2(gnssPty.ok() && bridgePty.ok(), "openpty failed");
    // Trimble NMEA: 10 s of DGPS while moving, then 1.7 s of RTK fixed standing still.
    GnssDevice gnss(gnssPty, test::sharedData(QStringLiteral("gnss/gpsd-nmea-rtk.log")));
    QVERIFY(gnss.epochs.size() > 100);
    std::size_t firstRtk = 0;
    while (firstRtk < gnss.epochs.size() && gnss.epochs[firstRtk].bytes.find(",4,") == std::string::npos)
        ++firstRtk;
    QVERIFY2(firstRtk > 50 && firstRtk + 10 < gnss.epochs.size(), "the log's RTK part was not found");
    const auto [rtkLat, rtkLon] = ggaPosition(gnss.epochs[firstRtk].bytes);
    const QString fieldPath = tmp.filePath(QStringLiteral("lawn.geojson"));
    // The field's centre 8 m east and 8 m north of the log: before its first fix the robot
    // reports a position well away from the log's.
    const GeoPoint centre = LocalFrame(GeoPoint{rtkLat, rtkLon, 0.0}).toGeo2({8.0, 8.0});
    QVERIFY(writeSquareField(fieldPath, centre.lat_deg, centre.lon_deg, 40.0));
    const QString video = tmp.filePath(QStringLiteral("camera.avi"));
    QVERIFY2(writeCameraVideo(video, 900), "cannot write the MJPG video");
    BridgeDevice bridge(bridgePty);

    const quint16 port = freeUdpPort();
    Station station(port);
    QProcess robot;
    robot.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    robot.start(test::binary(QStringLiteral("parkbot-onboard")),
                {QStringLiteral("--gnss"), gnssPty.url(), QStringLiteral("--camera"), video, QStringLiteral("--actuator"),
                 bridgePty.url(), QStringLiteral("--field"), fieldPath, QStringLiteral("--link"),
                 QStringLiteral("udp://127.0.0.1:%1").arg(port)});
    QVERIFY(robot.waitForStarted(5000));
    QVERIFY2(waitFor([&] { return station.directory.vehicle(vehicle::kRobotSysid) != nullptr; }, 15000),
             "no heartbeat from parkbot-onboard");
    vehicle::VehicleSession* v = station.directory.vehicle(vehicle::kRobotSysid);

    // 1. The GNSS log's DGPS part at its own 10 Hz: telemetry shows the log's positions.
    QVERIFY(waitFor([&] { return station.position.has_value(); }, 5000));
    const msg::GlobalPositionInt noFix = *station.position;
    gnss.play(0, firstRtk, false);
    QVERIFY(waitFor([&] { return !gnss.playing(); }, 20000));
    QTest::qWait(400);
    QVERIFY(station.gps.has_value());
    QCOMPARE(int(station.gps->fix_type), 4); // DGPS, as GGA quality 2
    QVERIFY(station.position.has_value());
    // The bridge says the wheels stand still while the log moves at ~0.5 m/s, so the estimate
    // trails the last fixes a little: it lies on the log's track of the last 3 s.
    double offTrack_m = 1e9;
    for (std::size_t i = firstRtk - 30; i < firstRtk; ++i) {
        const auto [lat, lon] = ggaPosition(gnss.epochs[i].bytes);
        offTrack_m = std::min(offTrack_m, distance_m(*station.position, lat, lon));
    }
    const auto [lastLat, lastLon] = ggaPosition(gnss.epochs[firstRtk - 1].bytes);
    const double offLast_m = distance_m(*station.position, lastLat, lastLon);
    const double fromNoFix_m = distance_m(*station.position, noFix.lat * 1e-7, noFix.lon * 1e-7);
    qInfo("after the DGPS part: estimate %.2f m from the log's track of the last 3 s, %.2f m from its last fix, "
          "%.2f m from the position reported before the first fix",
          offTrack_m, offLast_m, fromNoFix_m);
    QVERIFY2(offTrack_m < 2.5, qPrintable(QString::number(offTrack_m)));
    QVERIFY2(offLast_m < 3.5, qPrintable(QString::number(offLast_m)));
    QVERIFY2(fromNoFix_m > 6.0, qPrintable(QString::number(fromNoFix_m)));

    // 2. No GNSS: the robot's wheels are pushed 1 m straight, then turned by the gyro.
    QTest::qWait(1000);
    const msg::GlobalPositionInt before = *station.position;
    bridge.push(0.5, 0.0);
    QTest::qWait(2000);
    bridge.push(0.0, 0.5);
    QTest::qWait(2000);
    bridge.push(0.0, 0.0);
    QTest::qWait(600);
    const msg::GlobalPositionInt after = *station.position;
    const double moved_m = distance_m(after, before.lat * 1e-7, before.lon * 1e-7);
    double turned_deg = (double(before.hdg) - double(after.hdg)) / 100.0; // compass heading: CCW is down
    turned_deg = std::fmod(turned_deg + 540.0, 360.0) - 180.0;
    qInfo("dead reckoning on the bridge's odometry and gyro: moved %.2f m (pushed 1.00), turned %.1f deg (gyro 57.3)",
          moved_m, turned_deg);
    // Up to ~30 % more than pushed: in part 1 the wheels stood still while the log moved, so the
    // filter learnt an odometry scale below 1 and now stretches what the wheels say.
    QVERIFY2(moved_m > 0.7 && moved_m < 1.6, qPrintable(QString::number(moved_m)));
    QVERIFY2(turned_deg > 45 && turned_deg < 70, qPrintable(QString::number(turned_deg)));

    // The rake and brush by hand (MAV_CMD_USER_2) go to the bridge as RAKE and BRSH lines; the
    // idle robot's cycle is answered in progress, then with the bridge's result.
    const auto bridgeGot = [&bridge](auto sample) {
        return std::any_of(bridge.received.begin(), bridge.received.end(),
                           [](const BridgeDevice::Line& l) { return std::holds_alternative<decltype(sample)>(l.m); });
    };
    std::optional<vehicle::CommandOutcome> raked, brushed;
    v->commands().send(std::uint16_t(vehicle::cmd::kUser1 + 1), {1.0f}, [&](const vehicle::CommandOutcome& o) { raked = o; });
    QVERIFY(waitFor([&] { return raked.has_value(); }, 5000));
    QVERIFY2(raked->success() && raked->resultParam2 == 1, qPrintable(raked->describe())); // "bin sensor: item"
    QVERIFY(bridgeGot(br::RakeStart{}));
    v->commands().send(std::uint16_t(vehicle::cmd::kUser1 + 1), {2.0f}, [&](const vehicle::CommandOutcome& o) { brushed = o; });
    QVERIFY(waitFor([&] { return brushed.has_value(); }, 5000));
    QVERIFY2(brushed->success(), qPrintable(brushed->describe()));
    QVERIFY(waitFor([&] { return bridgeGot(br::Brush{}); }, 2000));

    // 3. RTK fixed (the log's last part, looped): armed and started, the robot runs and looks.
    gnss.play(firstRtk, gnss.epochs.size(), true);
    QTest::qWait(1500);
    std::optional<vehicle::CommandOutcome> armed, started;
    v->arm(true, [&](const vehicle::CommandOutcome& o) { armed = o; });
    QVERIFY(waitFor([&] { return armed.has_value(); }, 5000));
    QVERIFY2(armed->success(), qPrintable(armed->describe()));
    v->startMission([&](const vehicle::CommandOutcome& o) { started = o; });
    QVERIFY(waitFor([&] { return started.has_value(); }, 5000));
    QVERIFY2(started->success(), qPrintable(started->describe()));
    const bool verdicts = waitFor([&] { return station.verdicts >= 10; }, 30000);
    for (const QString& t : station.texts)
        qInfo("robot said: %s", qPrintable(t));
    QVERIFY2(verdicts, qPrintable(QStringLiteral("%1 frame verdicts, mode %2").arg(station.verdicts).arg(station.mode)));
    QVERIFY(station.gps.has_value());
    QCOMPARE(int(station.gps->fix_type), 6); // RTK fixed
    QVERIFY2(station.gps->satellites_visible >= 4 && station.gps->satellites_visible != 255, // from the log's GGA
             qPrintable(QString::number(station.gps->satellites_visible)));
    // A rake cycle by hand is refused while the mission drives.
    std::optional<vehicle::CommandOutcome> refusedRake;
    v->commands().send(std::uint16_t(vehicle::cmd::kUser1 + 1), {1.0f}, [&](const vehicle::CommandOutcome& o) { refusedRake = o; });
    QVERIFY(waitFor([&] { return refusedRake.has_value(); }, 5000));
    QCOMPARE(refusedRake->result, vehicle::MavResult::Denied);
    const std::size_t moving = std::count_if(bridge.received.begin(), bridge.received.end(), [](const BridgeDevice::Line& l) {
        const auto* d = std::get_if<br::Drive>(&l.m);
        return d && (d->speed_mps != 0.0 || d->yawRate_radps != 0.0);
    });
    QVERIFY2(moving >= 10, qPrintable(QString::number(moving)));

    // RTCM the station relays (GPS_RTCM_DATA) is written to the receiver's port as it came.
    std::vector<std::uint8_t> payload(19, 0);
    payload[0] = 0x3E; // message 1005 in the first 12 bits
    payload[1] = 0xD0;
    const std::string rtcm = gnss::rtcm3Frame(payload);
    std::string toReceiver;
    QSocketNotifier fromRobot(gnssPty.fd(), QSocketNotifier::Read);
    connect(&fromRobot, &QSocketNotifier::activated, this, [&] {
        char buf[1024];
        ssize_t n;
        while ((n = ::read(gnssPty.fd(), buf, sizeof buf)) > 0)
            toReceiver.append(buf, static_cast<std::size_t>(n));
    });
    vehicle::RtcmSender relay(station.link);
    relay.send(QByteArray(rtcm.data(), static_cast<qsizetype>(rtcm.size())));
    QVERIFY2(waitFor([&] { return toReceiver.find(rtcm) != std::string::npos; }, 3000),
             qPrintable(QStringLiteral("%1 bytes reached the receiver").arg(toReceiver.size())));

    // 4. The GNSS goes quiet: the robot holds, says a last few stops, and the DRV stream ends.
    gnss.stop();
    QVERIFY2(waitFor([&] { return station.mode == 6; }, 10000), qPrintable(QString::number(station.mode)));
    QTest::qWait(1500);
    const auto drives = bridge.drives();
    QVERIFY(drives.size() >= 3);
    const qint64 quietFor_ms = bridge.now_ms() - drives.back().t_ms;
    qInfo("holding: last DRV line %lld ms ago; %d watchdog trips", static_cast<long long>(quietFor_ms), bridge.watchdogTrips);
    QVERIFY2(quietFor_ms >= 1000, qPrintable(QString::number(quietFor_ms)));
    for (std::size_t i = drives.size() - 3; i < drives.size(); ++i) {
        const auto& d = std::get<br::Drive>(drives[i].m);
        QCOMPARE(d.speed_mps, 0.0);
        QCOMPARE(d.yawRate_radps, 0.0);
    }
    QCOMPARE(bridge.watchdogTrips, 0); // every stop was said, none left to the watchdog
    QCOMPARE(bridge.refused, 0);

    // 5. The operator's e-stop reaches the bridge as an ESTP line.
    std::optional<vehicle::CommandOutcome> estop;
    v->commands().send(vehicle::cmd::kComponentArmDisarm, {0.0f, 21196.0f}, [&](const vehicle::CommandOutcome& o) { estop = o; });
    QVERIFY(waitFor([&] { return estop.has_value(); }, 5000));
    QVERIFY2(estop->success(), qPrintable(estop->describe()));
    QVERIFY2(waitFor([&] { return bridge.eStopped; }, 3000), "no ESTP,1 line reached the bridge");
    QVERIFY(waitFor([&] { return station.mode == 7; }, 3000));
    robot.kill();
    robot.waitForFinished(5000);
}

void TestOnboardHardware::deadDevicesAreClearErrors()
{
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    Pty gnssPty, bridgePty;
    QVERIFY(gnssPty.ok() && bridgePty.ok());
    const QString field = test::sharedData(QStringLiteral("fields/paper-trial-field.geojson"));
    const QString video = tmp.filePath(QStringLiteral("short.avi"));
    QVERIFY(writeCameraVideo(video, 8));
    const QString notVideo = tmp.filePath(QStringLiteral("notes.avi"));
    {
        QFile f(notVideo);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not a video\n");
    }
    const auto run = [&](const QString& gnss, const QString& camera, const QString& actuator) {
        QProcess p;
        p.start(test::binary(QStringLiteral("parkbot-onboard")),
                {QStringLiteral("--gnss"), gnss, QStringLiteral("--camera"), camera, QStringLiteral("--actuator"), actuator,
                 QStringLiteral("--field"), field, QStringLiteral("--link"), QStringLiteral("udp://127.0.0.1:%1").arg(freeUdpPort())});
        const bool finished = p.waitForFinished(15000);
        return std::make_tuple(finished ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardError()));
    };
    // A GNSS port that does not exist.
    auto [code, err] = run(QStringLiteral("serial:///dev/parkbot-no-gnss?baud=115200"), video, bridgePty.url());
    QCOMPARE(code, 1);
    QVERIFY2(err.contains(QStringLiteral("GNSS serial:///dev/parkbot-no-gnss?baud=115200: cannot open")), qPrintable(err));
    // A bridge port that does not exist.
    std::tie(code, err) = run(gnssPty.url(), video, QStringLiteral("serial:///dev/parkbot-no-bridge?baud=115200"));
    QCOMPARE(code, 1);
    QVERIFY2(err.contains(QStringLiteral("actuator bridge serial:///dev/parkbot-no-bridge?baud=115200: cannot open")),
             qPrintable(err));
    // A camera file that is no video, one that is not there, and a device that is not there.
    std::tie(code, err) = run(gnssPty.url(), notVideo, bridgePty.url());
    QCOMPARE(code, 1);
    QVERIFY2(err.contains(QStringLiteral("camera %1: cannot open (not a video file OpenCV can decode)").arg(notVideo)),
             qPrintable(err));
    std::tie(code, err) = run(gnssPty.url(), tmp.filePath(QStringLiteral("missing.avi")), bridgePty.url());
    QCOMPARE(code, 1);
    QVERIFY2(err.contains(QStringLiteral("missing.avi: no such file")), qPrintable(err));
    std::tie(code, err) = run(gnssPty.url(), QStringLiteral("63"), bridgePty.url());
    QCOMPARE(code, 1);
    QVERIFY2(err.contains(QStringLiteral("camera 63: cannot open")), qPrintable(err));

    // Devices that open and then go quiet: a GNSS receiver that sends nothing, a video that ends.
    QProcess robot;
    QString text;
    connect(&robot, &QProcess::readyReadStandardError, this, [&] { text += QString::fromUtf8(robot.readAllStandardError()); });
    robot.start(test::binary(QStringLiteral("parkbot-onboard")),
                {QStringLiteral("--gnss"), gnssPty.url(), QStringLiteral("--camera"), video, QStringLiteral("--actuator"),
                 bridgePty.url(), QStringLiteral("--field"), field, QStringLiteral("--link"),
                 QStringLiteral("udp://127.0.0.1:%1").arg(freeUdpPort())});
    QVERIFY(robot.waitForStarted(5000));
    const bool told = waitFor(
        [&] {
            return text.contains(QStringLiteral("no data for 5 s")) && text.contains(QStringLiteral("the video ended after 8 frames")) &&
                   text.contains(QStringLiteral("actuator bridge")) && text.contains(QStringLiteral("silent"));
        },
        15000);
    QVERIFY2(told, qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("GNSS %1: no data for 5 s").arg(gnssPty.url())));
    QCOMPARE(robot.state(), QProcess::Running); // quiet devices are reported, not fatal
    robot.kill();
    robot.waitForFinished(5000);
}

void TestOnboardHardware::badCommandLinesAreRefused()
{
    const auto run = [](const QStringList& args) {
        QProcess p;
        p.start(test::binary(QStringLiteral("parkbot-onboard")), args);
        p.waitForFinished(10000);
        return std::make_pair(p.exitCode(), QString::fromUtf8(p.readAllStandardError()));
    };
    auto [code, err] = run({QStringLiteral("--gnss"), QStringLiteral("serial:///dev/ttyACM0"), QStringLiteral("--field"),
                            QStringLiteral("f.geojson")});
    QCOMPARE(code, 2);
    QVERIFY2(err.contains(QStringLiteral("missing: --camera, --actuator")), qPrintable(err));
    std::tie(code, err) = run({QStringLiteral("--gnss"), QStringLiteral("serial:///dev/ttyACM0"), QStringLiteral("--camera"),
                               QStringLiteral("0"), QStringLiteral("--actuator"), QStringLiteral("tcp://robot:5000"),
                               QStringLiteral("--field"), QStringLiteral("f.geojson")});
    QCOMPARE(code, 2);
    QVERIFY2(err.contains(QStringLiteral("--actuator tcp://robot:5000: expected serial:///dev/ttyUSB1?baud=115200")),
             qPrintable(err));
    std::tie(code, err) = run({QStringLiteral("--gnss"), QStringLiteral("serial:///dev/ttyACM0?baud=fast"), QStringLiteral("--camera"),
                               QStringLiteral("0"), QStringLiteral("--actuator"), QStringLiteral("serial:///dev/ttyUSB1"),
                               QStringLiteral("--field"), QStringLiteral("f.geojson")});
    QCOMPARE(code, 2);
    QVERIFY2(err.contains(QStringLiteral("--gnss serial:///dev/ttyACM0?baud=fast:")), qPrintable(err));
    std::tie(code, err) = run({QStringLiteral("--sim"), QStringLiteral("--field"), QStringLiteral("f.geojson"),
                               QStringLiteral("--camera"), QStringLiteral("0")});
    QCOMPARE(code, 2);
    QVERIFY2(err.contains(QStringLiteral("--camera is for the real robot")), qPrintable(err));
    std::tie(code, err) = run({QStringLiteral("--speed-up"), QStringLiteral("2")});
    QCOMPARE(code, 2);
    QVERIFY2(err.contains(QStringLiteral("--speed-up only applies with --sim")), qPrintable(err));
}

QTEST_GUILESS_MAIN(TestOnboardHardware)
#include "test_onboard_hardware.moc"
