#pragma once
// Robot side: a GNSS receiver (u-blox ZED-F9P or any NMEA / UBX receiver) on a serial port or
// TCP port. Decodes its mixed NMEA / UBX stream into one fix per epoch (position, accuracy, fix
// class) for the localisation, and writes the RTCM corrections that arrive over the link to
// the same port. Worker object: moveToThread(), invoke start() there, connect queued.
//
// Latency: an epoch is complete when the next one starts, or after kQuietFlushMs without bytes
// (receivers send an epoch's sentences in one burst), so a 1 Hz fix is out ~0.1 s after the burst.

#include "parkbot/comms/gnss/epoch_assembler.hpp"
#include "parkbot/comms/link_url.hpp"

#include <QByteArray>
#include <QObject>
#include <QPointer>
#include <QString>

#include <atomic>
#include <optional>

class QIODevice;
class QTimer;

Q_DECLARE_METATYPE(parkbot::gnss::GnssFix)

namespace parkbot::gnss {

struct GnssReceiverStats {
    std::uint64_t bytes_in = 0, fixes = 0;
    std::uint64_t corrections_written = 0, correction_bytes = 0;
    std::uint64_t corrections_dropped = 0; ///< not written: the port's write backlog was full
    std::uint64_t decode_errors = 0;       ///< NMEA / UBX checksum errors
};

class GnssReceiver : public QObject {
    Q_OBJECT
public:
    static constexpr int kQuietFlushMs = 100;
    /// Before start(): a longer quiet spell for links that stall (and for tests under load).
    void setQuietFlushMs(int ms) { quietMs_ = ms; }
    /// Corrections older than what the port can write are dropped (fresh RTCM is what counts).
    static constexpr qint64 kMaxWriteBacklog = 8192;

    /// url: serial:///dev/ttyACM0?baud=115200 or tcp://HOST:PORT (a receiver's network port).
    explicit GnssReceiver(comms::LinkUrl url, QObject* parent = nullptr);
    /// Injected transport (already open or openable ReadWrite); the receiver does not own it.
    explicit GnssReceiver(QIODevice* device, QObject* parent = nullptr);
    ~GnssReceiver() override;

    /// Owner thread: read only once the worker has stopped.
    GnssReceiverStats stats() const;

public slots:
    void start();
    void stop();
    /// One RTCM 3 message (or any bytes) for the receiver, e.g. from GPS_RTCM_DATA.
    void writeCorrections(const QByteArray& rtcm);

signals:
    void fixReceived(const parkbot::gnss::GnssFix& fix);
    void opened(const QString& message);
    void problem(const QString& message);

private:
    void onBytes(const QByteArray& bytes);
    void emitFixes(std::vector<GnssFix> fixes);
    void flushQuiet();

    std::optional<comms::LinkUrl> url_;
    QPointer<QIODevice> device_;
    bool ownsDevice_ = false;
    QTimer* quiet_ = nullptr;
    int quietMs_ = kQuietFlushMs;
    GnssStreamSplitter splitter_;
    GnssEpochAssembler assembler_;
    std::optional<TimeOfDayMs> lastEmitted_;
    std::atomic<std::uint64_t> bytesIn_{0}, fixes_{0}, written_{0}, writtenBytes_{0}, dropped_{0};
};

} // namespace parkbot::gnss
