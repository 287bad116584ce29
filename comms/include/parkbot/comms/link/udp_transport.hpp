#pragma once
// UDP transport. Listening (udp://:PORT, the station's default 14550): binds the port and
// answers whoever talks to it — every peer heard in the last kPeerTimeout_ms gets each frame,
// as QGroundControl does. Sending (udp://HOST:PORT, the robot): binds an ephemeral port and
// sends to HOST:PORT, receiving the replies on the same socket.

#include "parkbot/comms/link/transport.hpp"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QList>

#include <atomic>

class QUdpSocket;
class QTimer;

namespace parkbot::comms::link {

class UdpTransport : public Transport {
    Q_OBJECT
public:
    static constexpr qint64 kPeerTimeout_ms = 30000;
    static constexpr int kMaxPeers = 16;

    /// A UDP port on 127.0.0.1 free at the time of the call (0 when none could be bound): for a
    /// station that listens where a robot it starts will send.
    static quint16 freeLoopbackPort();

    /// host empty: listen on port; else send to host:port. localPort 0 = ephemeral.
    UdpTransport(QString host, quint16 port, QObject* parent = nullptr);
    ~UdpTransport() override;

    QString describe() const override;
    bool isDatagram() const override { return true; }
    /// The bound local port (after start), e.g. for tests that listen on port 0.
    quint16 localPort() const { return localPort_.load(); }

public slots:
    void start() override;
    void stop() override;
    void write(const QByteArray& frame) override;

private:
    struct Peer {
        QHostAddress address;
        quint16 port = 0;
        QElapsedTimer heard;
    };
    void readPending();
    void open();
    void notePeer(const QHostAddress& address, quint16 port);

    QString host_;
    quint16 port_;
    QUdpSocket* socket_ = nullptr;
    QTimer* retry_ = nullptr;
    QHostAddress target_; ///< resolved host (sending mode)
    QList<Peer> peers_;   ///< listening mode
    bool running_ = false;
    std::atomic<quint16> localPort_{0};
};

} // namespace parkbot::comms::link
