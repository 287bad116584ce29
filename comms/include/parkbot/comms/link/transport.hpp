#pragma once
// A byte transport under a MAVLink link (UDP, TCP, serial). A transport lives on its link's
// worker thread (LinkWorker moves it there); everything crosses threads through queued
// signals and slots, so no transport state is shared. Each transport reconnects by itself
// and caps what it buffers: a frame that does not fit is dropped and counted, never queued
// without bound (a slow radio must not grow memory).

#include <QByteArray>
#include <QObject>
#include <QString>

namespace parkbot::comms::link {

class Transport : public QObject {
    Q_OBJECT
public:
    /// Most bytes a stream transport (TCP, serial) holds waiting to be written.
    static constexpr qint64 kMaxPendingBytes = 64 * 1024;

    explicit Transport(QObject* parent = nullptr) : QObject(parent) {}
    ~Transport() override = default;

    /// Human-readable address ("udp://:14550", "serial:///dev/ttyUSB0?baud=57600").
    virtual QString describe() const = 0;
    /// Datagram transports deliver whole frames per read: the link parser is flushed after
    /// each datagram so a corrupted one cannot hold back the next.
    virtual bool isDatagram() const { return false; }

public slots:
    /// Opens (and from then on keeps reopening) the transport.
    virtual void start() = 0;
    /// Closes and stops reconnecting.
    virtual void stop() = 0;
    /// Writes one MAVLink frame (one datagram on UDP).
    virtual void write(const QByteArray& frame) = 0;

signals:
    void received(const QByteArray& bytes);
    /// connected: a peer can be reached (TCP connected, serial open, UDP bound with a peer).
    void connectedChanged(bool connected);
    /// A problem worth showing (open failed, peer lost, frame dropped): one line.
    void problem(const QString& message);
    /// Bytes of outgoing frames dropped because the buffer was full or nobody listens.
    void dropped(qint64 bytes);

protected:
    void setConnected(bool connected)
    {
        if (connected == connected_)
            return;
        connected_ = connected;
        emit connectedChanged(connected);
    }
    bool connected() const { return connected_; }

private:
    bool connected_ = false;
};

} // namespace parkbot::comms::link
