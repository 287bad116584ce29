#include "parkbot/comms/link/tcp_transport.hpp"

#include <QTcpServer>
#include <algorithm>
#include <QTcpSocket>
#include <QTimer>

namespace parkbot::comms::link {

namespace {
constexpr int kMinBackoff_ms = 500;
constexpr int kMaxBackoff_ms = 5000;
constexpr int kListenRetry_ms = 1000;

// Writes frame unless the socket already holds kMaxPendingBytes; returns false if dropped.
bool cappedWrite(QTcpSocket* s, const QByteArray& frame)
{
    if (s->state() != QAbstractSocket::ConnectedState || s->bytesToWrite() + frame.size() > Transport::kMaxPendingBytes)
        return false;
    return s->write(frame) == frame.size();
}
} // namespace

TcpClientTransport::TcpClientTransport(QString host, quint16 port, QObject* parent)
    : Transport(parent), host_(std::move(host)), port_(port)
{
}

TcpClientTransport::~TcpClientTransport() = default;

QString TcpClientTransport::describe() const
{
    return QStringLiteral("tcp://%1:%2").arg(host_).arg(port_);
}

void TcpClientTransport::start()
{
    running_ = true;
    if (!retry_) {
        retry_ = new QTimer(this);
        retry_->setSingleShot(true);
        connect(retry_, &QTimer::timeout, this, &TcpClientTransport::connectNow);
    }
    connectNow();
}

void TcpClientTransport::connectNow()
{
    if (!running_)
        return;
    if (socket_) {
        socket_->disconnect(this);
        socket_->deleteLater();
    }
    socket_ = new QTcpSocket(this);
    socket_->setSocketOption(QAbstractSocket::LowDelayOption, 1);
    connect(socket_, &QTcpSocket::connected, this, [this] {
        backoff_ms_ = kMinBackoff_ms;
        setConnected(true);
    });
    connect(socket_, &QTcpSocket::readyRead, this, [this] { emit received(socket_->readAll()); });
    connect(socket_, &QTcpSocket::disconnected, this, &TcpClientTransport::scheduleReconnect);
    connect(socket_, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError) {
        emit problem(QStringLiteral("%1: %2").arg(describe(), socket_->errorString()));
        scheduleReconnect();
    });
    socket_->connectToHost(host_, port_);
}

void TcpClientTransport::scheduleReconnect()
{
    setConnected(false);
    if (!running_ || retry_->isActive())
        return;
    retry_->start(backoff_ms_);
    backoff_ms_ = std::min(backoff_ms_ * 2, kMaxBackoff_ms);
}

void TcpClientTransport::stop()
{
    running_ = false;
    if (retry_)
        retry_->stop();
    if (socket_) {
        socket_->disconnect(this);
        socket_->abort();
        socket_->deleteLater();
        socket_ = nullptr;
    }
    setConnected(false);
}

void TcpClientTransport::write(const QByteArray& frame)
{
    if (!socket_ || !cappedWrite(socket_, frame))
        emit dropped(frame.size());
}

TcpServerTransport::TcpServerTransport(quint16 port, QObject* parent) : Transport(parent), port_(port) {}

TcpServerTransport::~TcpServerTransport() = default;

QString TcpServerTransport::describe() const
{
    return QStringLiteral("tcp://:%1").arg(port_);
}

void TcpServerTransport::start()
{
    running_ = true;
    if (!retry_) {
        retry_ = new QTimer(this);
        retry_->setSingleShot(true);
        retry_->setInterval(kListenRetry_ms);
        connect(retry_, &QTimer::timeout, this, &TcpServerTransport::listen);
    }
    listen();
}

void TcpServerTransport::listen()
{
    if (!running_)
        return;
    delete server_;
    server_ = new QTcpServer(this);
    connect(server_, &QTcpServer::newConnection, this, &TcpServerTransport::accept);
    if (!server_->listen(QHostAddress::Any, port_)) {
        emit problem(QStringLiteral("%1: cannot listen: %2").arg(describe(), server_->errorString()));
        retry_->start();
        return;
    }
    localPort_ = server_->serverPort();
}

void TcpServerTransport::accept()
{
    while (QTcpSocket* s = server_->nextPendingConnection()) {
        if (clients_.size() >= kMaxClients) {
            emit problem(QStringLiteral("%1: refusing client %2: already %3 clients")
                             .arg(describe(), s->peerAddress().toString())
                             .arg(kMaxClients));
            s->abort();
            s->deleteLater();
            continue;
        }
        s->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        clients_.push_back(s);
        connect(s, &QTcpSocket::readyRead, this, [this, s] { emit received(s->readAll()); });
        connect(s, &QTcpSocket::disconnected, this, [this, s] {
            clients_.removeOne(s);
            s->deleteLater();
            setConnected(!clients_.isEmpty());
        });
        setConnected(true);
    }
}

void TcpServerTransport::stop()
{
    running_ = false;
    if (retry_)
        retry_->stop();
    for (QTcpSocket* s : clients_) {
        s->disconnect(this);
        s->abort();
        s->deleteLater();
    }
    clients_.clear();
    delete server_;
    server_ = nullptr;
    setConnected(false);
}

void TcpServerTransport::write(const QByteArray& frame)
{
    if (clients_.isEmpty()) {
        emit dropped(frame.size());
        return;
    }
    for (QTcpSocket* s : clients_)
        if (!cappedWrite(s, frame))
            emit dropped(frame.size());
}

} // namespace parkbot::comms::link
