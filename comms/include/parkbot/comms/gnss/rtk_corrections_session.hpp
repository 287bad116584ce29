#pragma once
// One RTK correction session for the station's RTK panel: the NTRIP client on a worker thread
// (source table for the mountpoint browser, then the chosen stream), the per-message table
// (count, rate, age, CRC errors by message type), the RTCM bytes/s handed to the robot's relay,
// the rover position for GGA, and the debounced "corrections stopped" alarm. All socket work
// stays here; the panel only calls these functions and reads these signals. The owner wires
// corrections() to the robot's RtcmSender::send (comms/vehicle/rtcm_relay.hpp).

#include "parkbot/comms/gnss/corrections_alarm.hpp"
#include "parkbot/comms/gnss/ntrip_client.hpp"
#include "parkbot/comms/gnss/ntrip_protocol.hpp"
#include "parkbot/comms/gnss/rtcm_diagnostics.hpp"

#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QPointer>
#include <QString>

#include <map>
#include <optional>
#include <vector>

class QThread;
class QTimer;

Q_DECLARE_METATYPE(parkbot::gnss::SourceTable)

namespace parkbot::gnss {

/// One row of the per-message table.
struct RtcmMessageRow {
    int type = 0;                 ///< RTCM 3 message number, e.g. 1005, 1077
    std::uint64_t count = 0;      ///< CRC-clean messages
    double rate_hz = 0;           ///< over the last RtcmDiagnostics::kWindowS
    std::optional<double> age_s;  ///< since the last clean one (none yet: nullopt)
    std::uint64_t crcErrors = 0;  ///< frames of this type (as their header says) whose CRC failed
};

/// Counts CRC failures per message type in a raw RTCM 3 byte stream (the clean frames are
/// counted by RtcmDiagnostics): a frame whose CRC-24Q fails is attributed to the type its
/// payload starts with when that is a real message number (1001-1300, 4001-4095; anything else
/// is a stray 0xD3), and scanning resumes one byte after its preamble.
class RtcmCrcScanner {
public:
    void feed(std::string_view bytes);
    const std::map<int, std::uint64_t>& byType() const { return byType_; }
    std::uint64_t total() const { return total_; }

private:
    std::string buffer_;
    std::map<int, std::uint64_t> byType_;
    std::uint64_t total_ = 0;
};

class RtkCorrectionsSession : public QObject {
    Q_OBJECT
public:
    struct Settings {
        QString host;
        quint16 port = 2101;
        QString user, password;
        QString mountpoint;
        int ntripVersion = 2;          ///< 1 or 2 (casters answer either; str2str speaks 1)
        bool sendGga = true;           ///< send the rover position (many network casters need it)
        CorrectionsAlarm::Options alarm;
        int reconnectMin_ms = 1000, reconnectMax_ms = 10000;
        int sourceTableTimeout_ms = 10000;
    };
    enum class Phase { Idle, FetchingSourceTable, Connecting, Streaming, Retrying, Failed };
    Q_ENUM(Phase)

    explicit RtkCorrectionsSession(QObject* parent = nullptr);
    ~RtkCorrectionsSession() override;

    /// Asks the caster for its source table (GET /); answers with sourceTableReady or
    /// sourceTableFailed. Does not touch a running stream.
    void fetchSourceTable(const Settings& settings);
    /// Connects to settings.mountpoint; an empty one is refused (problem()). Restarts a running
    /// session with the new settings; the message table starts over.
    void start(const Settings& settings);
    /// Disconnects; the alarm is disarmed (a deliberate stop is not an outage).
    void stop();
    bool running() const { return !client_.isNull(); }
    Phase phase() const { return phase_; }
    /// The phase and what the caster last said, in words for the status line.
    QString phaseText() const { return phaseText_; }

    std::vector<RtcmMessageRow> messageRows() const;
    /// RTCM bytes per second handed out through corrections() (over RtcmDiagnostics::kWindowS).
    double relayedBytesPerSecond() const;
    std::uint64_t relayedBytes() const { return relayedBytes_; }
    std::uint64_t relayedMessages() const { return relayedMessages_; }
    std::uint64_t crcErrors() const { return crc_.total(); }
    const CorrectionsAlarm& alarm() const { return alarm_; }
    /// Seconds since the last correction message (nullopt before the first).
    std::optional<double> correctionAge_s() const;
    /// The base station (from 1005/1006) and the distance to the rover, when known.
    std::optional<Geodetic> basePosition() const { return diag_.baseGeodetic(); }
    std::optional<double> baseline_m() const { return diag_.baselineM(); }
    /// Seconds on this session's monotonic clock (the alarm's time base).
    double now_s() const { return static_cast<double>(clock_.nsecsElapsed()) * 1e-9; }

public slots:
    /// The robot's position (WGS84, ellipsoidal height): sent as GGA when sendGga, and used for
    /// the baseline. The station feeds it from the robot's GNSS fixes.
    void setRoverPosition(double lat_deg, double lon_deg, double height_m);

signals:
    void sourceTableReady(const parkbot::gnss::SourceTable& table);
    void sourceTableFailed(const QString& message);
    /// One CRC-clean RTCM 3 message for the robot (connect to RtcmSender::send).
    void corrections(const QByteArray& rtcmFrame);
    void phaseChanged(parkbot::gnss::RtkCorrectionsSession::Phase phase, const QString& text);
    /// raised: corrections stopped (after the debounce); false: steady again.
    void alarmChanged(bool raised, const QString& text);
    /// About once a second while running (table, rates, ages changed).
    void updated();
    void problem(const QString& message);

private:
    NtripClientConfig configFor(const Settings& s, const QString& mountpoint) const;
    void onFrame(const QByteArray& frame);
    void onTick();
    void setPhase(Phase phase, const QString& text);
    void stopClient(QPointer<NtripClient>& client);

    QThread* worker_ = nullptr;
    QTimer* tick_ = nullptr;
    QTimer* sourceTableTimer_ = nullptr;
    QPointer<NtripClient> client_, tableClient_;
    Settings settings_;
    RtcmDiagnostics diag_;
    RtcmCrcScanner crc_;
    CorrectionsAlarm alarm_;
    QElapsedTimer clock_;
    Phase phase_ = Phase::Idle;
    QString phaseText_;
    std::optional<Geodetic> rover_;
    std::uint64_t relayedBytes_ = 0, relayedMessages_ = 0;
    double lastFrame_s_ = -1;
};

} // namespace parkbot::gnss
