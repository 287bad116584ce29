#pragma once
// NTRIP client (v1 and v2) over QTcpSocket: requests a mountpoint with Basic authentication,
// decodes HTTP chunked transfer (v2), sends the rover's GGA every 10 s when a position is known,
// reconnects with exponential backoff, and hands out CRC-clean RTCM 3 frames.
//
// Threading: create it, moveToThread() a worker thread, then invoke start() there (queued). All
// signals are emitted from that thread; connect them queued. diagnostics() may be read by the
// owner only once the worker thread has stopped; while it runs use diagnosticsUpdated().

#include "parkbot/comms/gnss/ntrip_protocol.hpp"
#include "parkbot/comms/gnss/rtcm_diagnostics.hpp"

#include <QByteArray>
#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QPointer>
#include <QString>

#include <atomic>
#include <optional>

class QTcpSocket;
class QTimer;

namespace parkbot::gnss {

struct NtripClientConfig {
    NtripRequest request;                    ///< host, port, mountpoint, user, password, version
    std::optional<Geodetic> rover;           ///< position for GGA (and the baseline), if known
    int gga_interval_ms = 10'000;            ///< casters expect a GGA about every 10 s
    int reconnect_min_ms = 1'000;            ///< first retry delay; doubles per failed attempt
    int reconnect_max_ms = 30'000;
    int connect_timeout_ms = 10'000;         ///< TCP connect + reply header
    int data_timeout_ms = 20'000;            ///< no stream bytes for this long: reconnect
    int diagnostics_interval_ms = 1'000;
    std::size_t max_header_bytes = 16'384;   ///< a reply header larger than this is refused
    std::size_t max_sourcetable_bytes = 1 << 20;
};

class NtripClient : public QObject {
    Q_OBJECT
public:
    enum class State { Idle, Connecting, AwaitingReply, Streaming, ReadingSourceTable, WaitingToRetry, Failed, Stopped };
    Q_ENUM(State)

    explicit NtripClient(NtripClientConfig config, QObject* parent = nullptr);
    ~NtripClient() override;

    /// Owner thread, after the worker has stopped (see the header comment).
    const RtcmDiagnostics& diagnostics() const { return diag_; }
    double nowS() const { return static_cast<double>(clock_.elapsed()) / 1000.0; }
    State state() const { return state_.load(); }
    int connections() const { return connections_.load(); } ///< stream replies accepted
    int reconnects() const { return reconnects_.load(); }   ///< retries scheduled after a failure
    const QString& lastError() const { return lastError_; }

public slots:
    void start();
    void stop();
    /// The robot's position (e.g. from its fixes): used for GGA and the baseline to the base.
    void setRoverPosition(double lat_deg, double lon_deg, double height_m);

signals:
    void stateChanged(parkbot::gnss::NtripClient::State state, const QString& message);
    /// One CRC-clean RTCM 3 frame (0xD3 .. CRC), in stream order.
    void rtcmFrame(const QByteArray& frame);
    /// Body bytes of the stream as received (after chunked decoding), e.g. to record them.
    void streamData(const QByteArray& bytes);
    /// The raw source-table text the caster sent (parse with parseSourceTable).
    void sourceTableReceived(const QByteArray& text);
    /// Something went wrong; the client retries (a fatal problem comes as failed()).
    void problem(const QString& message);
    /// The client gave up (wrong password, mountpoint not on the caster); it stays stopped.
    void failed(const QString& message);
    /// The source table was asked for (empty mountpoint) and has arrived: nothing more to do.
    void finished();
    void diagnosticsUpdated(const QJsonObject& diagnostics);

private:
    void connectToCaster();
    void onConnected();
    void onReadyRead();
    void onDisconnected();
    void onSocketError();
    void handleHeader();
    void handleBody(const QByteArray& bytes);
    void handleStreamBytes(const QByteArray& bytes);
    void finishSourceTable();
    void sendGga();
    void retry(const QString& why);
    void fail(const QString& why);
    void setState(State s, const QString& message);
    void dropSocket();

    NtripClientConfig cfg_;
    RtcmDiagnostics diag_;
    ChunkedDecoder chunked_;
    NtripReply reply_;
    QByteArray header_, sourceTable_;
    QPointer<QTcpSocket> socket_;
    QTimer* retryTimer_ = nullptr;
    QTimer* ggaTimer_ = nullptr;
    QTimer* watchdog_ = nullptr;
    QTimer* diagTimer_ = nullptr;
    QElapsedTimer clock_, lastData_;
    std::atomic<State> state_{State::Idle};
    int failedAttempts_ = 0;
    std::atomic<int> connections_{0}, reconnects_{0}; ///< read by the owner while running
    bool framesThisConnection_ = false;
    QString lastError_;
};

} // namespace parkbot::gnss
