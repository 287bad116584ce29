#pragma once
// Corrections straight from a base station, without a caster: a serial port, a TCP connection
// (client or one-client server) or UDP datagrams, addressed with a LinkUrl. Splits the bytes
// into CRC-clean RTCM 3 frames with diagnostics, and reopens a link that fails (backoff 1..30 s).
//
// Threading as NtripClient: moveToThread() a worker, invoke start() there, connect queued.

#include "parkbot/comms/gnss/rtcm_diagnostics.hpp"
#include "parkbot/comms/link_url.hpp"

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QPointer>

class QIODevice;
class QTcpServer;
class QTimer;

namespace parkbot::gnss {

class BaseStationSource : public QObject {
    Q_OBJECT
public:
    explicit BaseStationSource(comms::LinkUrl url, QObject* parent = nullptr);
    ~BaseStationSource() override;

    /// Owner thread, after the worker has stopped.
    const RtcmDiagnostics& diagnostics() const { return diag_; }
    double nowS() const { return static_cast<double>(clock_.elapsed()) / 1000.0; }
    int connections() const { return connections_; }
    int reconnects() const { return reconnects_; }
    const QString& lastError() const { return lastError_; }

public slots:
    void start();
    void stop();
    void setRoverPosition(double lat_deg, double lon_deg, double height_m);

signals:
    void rtcmFrame(const QByteArray& frame);
    void streamData(const QByteArray& bytes);
    void opened(const QString& message);
    void problem(const QString& message);

private:
    void open();
    void onBytes(const QByteArray& bytes);
    void retry(const QString& why);
    void closeDevice();

    comms::LinkUrl url_;
    RtcmDiagnostics diag_;
    QPointer<QIODevice> device_;
    QPointer<QTcpServer> server_;
    QTimer* retryTimer_ = nullptr;
    QElapsedTimer clock_;
    int failedAttempts_ = 0, connections_ = 0, reconnects_ = 0;
    QString lastError_;
    bool running_ = false;
};

} // namespace parkbot::gnss
