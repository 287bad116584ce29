#pragma once
// TCP transports. Client (tcp://HOST:PORT): connects and reconnects after a loss with a
// back-off from 0.5 s to 5 s. Server (tcp://:PORT): accepts any number of clients (capped),
// sends every frame to all of them. Both cap the bytes waiting to be written per socket.

#include "parkbot/comms/link/transport.hpp"

#include <QList>

#include <atomic>

class QTcpServer;
class QTcpSocket;
class QTimer;

namespace parkbot::comms::link {

class TcpClientTransport : public Transport {
    Q_OBJECT
public:
    TcpClientTransport(QString host, quint16 port, QObject* parent = nullptr);
    ~TcpClientTransport() override;
    QString describe() const override;

public slots:
    void start() override;
    void stop() override;
    void write(const QByteArray& frame) override;

private:
    void connectNow();
    void scheduleReconnect();

    QString host_;
    quint16 port_;
    QTcpSocket* socket_ = nullptr;
    QTimer* retry_ = nullptr;
    int backoff_ms_ = 500;
    bool running_ = false;
};

class TcpServerTransport : public Transport {
    Q_OBJECT
public:
    static constexpr int kMaxClients = 8;
    explicit TcpServerTransport(quint16 port, QObject* parent = nullptr);
    ~TcpServerTransport() override;
    QString describe() const override;
    quint16 localPort() const { return localPort_.load(); }

public slots:
    void start() override;
    void stop() override;
    void write(const QByteArray& frame) override;

private:
    void listen();
    void accept();

    quint16 port_;
    QTcpServer* server_ = nullptr;
    QTimer* retry_ = nullptr;
    QList<QTcpSocket*> clients_;
    bool running_ = false;
    std::atomic<quint16> localPort_{0};
};

} // namespace parkbot::comms::link
