#pragma once
// The motor / rake microcontroller on a serial port, speaking bridge_protocol.hpp
// (docs/hardware.md). Streams the drive setpoint (the bridge's watchdog stops the motors when
// the stream stops), resends acknowledged commands (RAKE, BRSH, ESTP) until they are
// acknowledged, pings, and turns what the bridge sends into samples on the robot's clock:
// odometry and gyro for the localisation, battery, rake results (as the autonomy's
// PickupActuator), the e-stop button and faults.

#include "bridge_protocol.hpp"

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/autonomy/pickup_actuator.hpp"
#include "parkbot/comms/link_url.hpp"
#include "parkbot/localization/sensor_samples.hpp"

#include <QObject>
#include <QString>
#include <QTimer>

#include <functional>
#include <map>
#include <optional>

class QSerialPort;

namespace parkbot::onboard {

struct BridgeTiming {
    int driveInterval_ms = 50;   ///< DRV lines while the setpoint is not zero (20 Hz)
    int stopLines = 5;           ///< zero-speed DRV lines after a stop, then the stream pauses
    int resend_ms = 200;         ///< an unacknowledged RAKE/BRSH/ESTP goes again after this
    int maxSends = 5;            ///< RAKE and BRSH give up after this many (ESTP never does)
    int ping_ms = 500;
    int silentAfter_ms = 1500;   ///< nothing valid from the bridge for this long: it is silent
    double rakeTimeout_s = 20.0; ///< a cycle without a result after this long has failed
};

class ActuatorBridge : public QObject, public autonomy::PickupActuator {
    Q_OBJECT
public:
    /// url: serial:///dev/ttyUSB1?baud=115200. clock_s: the robot's time (stamps the samples).
    ActuatorBridge(comms::LinkUrl url, std::function<double()> clock_s, BridgeTiming timing = {},
                   QObject* parent = nullptr);
    ~ActuatorBridge() override;

    /// Opens the port and starts the timers; throws parkbot::Error naming the port.
    void open();
    QString describe() const;

    /// The latest setpoint (called every control step); zero speed ends the stream after stopLines.
    void setDrive(const autonomy::DriveCommand& command);
    void setEStop(bool engaged);
    void setBrush(bool on);
    bool silent() const { return silent_; }
    const bridge::DecoderStats& stats() const { return decoder_.stats(); }

    // autonomy::PickupActuator
    void start(double t_s, Point2 target_m) override;
    std::optional<autonomy::PickupOutcome> poll(double t_s) override;

signals:
    void odometry(const parkbot::localization::OdometrySample& sample);
    void gyro(const parkbot::localization::GyroSample& sample);
    void battery(double percent, double voltage_V);
    void eStopPressed();
    void fault(const QString& code, const QString& text);
    /// Port errors, refused lines (at most one a second), silence and its end.
    void problem(const QString& message);

private:
    struct Pending {
        std::string line;
        int sends = 0;
        qint64 lastSent_ms = 0;
        bool unlimited = false;
    };
    void onBytes();
    void handle(const bridge::Message& m);
    void send(const bridge::Message& m);
    void sendAcked(const bridge::Message& m, std::uint16_t id, bool unlimited);
    void driveTick();
    void serviceTick();
    qint64 now_ms() const { return static_cast<qint64>(clock_() * 1000.0); }

    comms::LinkUrl url_;
    std::function<double()> clock_;
    BridgeTiming timing_;
    QSerialPort* port_ = nullptr;
    QTimer driveTimer_, serviceTimer_;
    bridge::LineDecoder decoder_;

    autonomy::DriveCommand setpoint_;
    std::uint16_t driveSeq_ = 0;
    int stopLinesLeft_ = 0;
    bool eStopped_ = false;

    std::uint16_t nextId_ = 1;
    std::map<std::pair<std::string, std::uint16_t>, Pending> pending_; ///< (type, id) awaiting ACK
    qint64 lastPing_ms_ = -1000000;
    qint64 lastHeard_ms_ = 0;
    bool silent_ = false;
    qint64 lastRefusalReport_ms_ = -1000000;
    std::uint64_t refusedSinceReport_ = 0;

    std::optional<bridge::Odometry> lastOdo_;
    std::optional<std::uint16_t> lastButton_;

    struct Cycle {
        std::uint16_t id = 0;
        double started_s = 0.0;
        std::optional<autonomy::PickupOutcome> outcome;
    };
    std::optional<Cycle> cycle_;
};

} // namespace parkbot::onboard
