#include "parkbot/comms/link/udp_transport.hpp"

#include <QHostInfo>
#include <algorithm>
#include <QNetworkDatagram>
#include <QTimer>
#include <QUdpSocket>

namespace parkbot::comms::link {

namespace {
constexpr int kRetry_ms = 1000;
}

UdpTransport::UdpTransport(QString host, quint16 port, QObject* parent)
    : Transport(parent), host_(std::move(host)), port_(port)
{
}

UdpTransport::~UdpTransport() = default;

QString UdpTransport::describe() const
{
    return QStringLiteral("udp://%1:%2").arg(host_).arg(port_);
}

void UdpTransport::start()
{
    running_ = true;
    if (!retry_) {
        // Created here, on the worker thread, so the timer belongs to it.
        retry_ = new QTimer(this);
        retry_->setSingleShot(true);
        retry_->setInterval(kRetry_ms);
        connect(retry_, &QTimer::timeout, this, &UdpTransport::open);
    }
    open();
}

void UdpTransport::open()
{
    if (!running_)
        return;
    delete socket_;
    socket_ = new QUdpSocket(this);
    connect(socket_, &QUdpSocket::readyRead, this, &UdpTransport::readPending);
    if (host_.isEmpty()) {
        if (!socket_->bind(QHostAddress::Any, port_)) {
            emit problem(QStringLiteral("%1: cannot listen: %2").arg(describe(), socket_->errorString()));
            retry_->start();
            return;
        }
    } else {
        target_ = QHostAddress(host_);
        if (target_.isNull()) {
            const QHostInfo info = QHostInfo::fromName(host_); // blocking, but on the worker thread
            if (info.addresses().isEmpty()) {
                emit problem(QStringLiteral("%1: cannot resolve host '%2': %3").arg(describe(), host_, info.errorString()));
                retry_->start();
                return;
            }
            target_ = info.addresses().front();
        }
        const QHostAddress any = target_.protocol() == QAbstractSocket::IPv6Protocol ? QHostAddress::AnyIPv6 : QHostAddress::AnyIPv4;
        if (!socket_->bind(any, 0)) {
            emit problem(QStringLiteral("%1: cannot bind a local port: %2").arg(describe(), socket_->errorString()));
            retry_->start();
            return;
        }
        setConnected(true); // a sender can always send; loss shows in the heartbeat monitor
    }
    localPort_ = socket_->localPort();
}

void UdpTransport::stop()
{
    running_ = false;
    if (retry_)
        retry_->stop();
    delete socket_;
    socket_ = nullptr;
    peers_.clear();
    setConnected(false);
}

void UdpTransport::notePeer(const QHostAddress& address, quint16 port)
{
    for (Peer& p : peers_) {
        if (p.port == port && p.address.isEqual(address)) {
            p.heard.restart();
            return;
        }
    }
    if (peers_.size() >= kMaxPeers) {
        // Forget the longest-silent peer rather than refusing a new one.
        auto oldest = std::max_element(peers_.begin(), peers_.end(),
                                       [](const Peer& a, const Peer& b) { return a.heard.elapsed() < b.heard.elapsed(); });
        peers_.erase(oldest);
    }
    Peer p{address, port, {}};
    p.heard.start();
    peers_.push_back(p);
    setConnected(true);
}

void UdpTransport::readPending()
{
    while (socket_ && socket_->hasPendingDatagrams()) {
        const QNetworkDatagram d = socket_->receiveDatagram();
        if (!d.isValid())
            break;
        if (host_.isEmpty())
            notePeer(d.senderAddress(), static_cast<quint16>(d.senderPort()));
        emit received(d.data());
    }
}

void UdpTransport::write(const QByteArray& frame)
{
    if (!socket_) {
        emit dropped(frame.size());
        return;
    }
    if (!host_.isEmpty()) {
        if (socket_->writeDatagram(frame, target_, port_) < 0)
            emit dropped(frame.size());
        return;
    }
    peers_.erase(std::remove_if(peers_.begin(), peers_.end(), [](const Peer& p) { return p.heard.elapsed() > kPeerTimeout_ms; }),
                 peers_.end());
    if (peers_.isEmpty()) {
        setConnected(false);
        emit dropped(frame.size()); // nobody has talked to us yet: nowhere to answer
        return;
    }
    for (const Peer& p : peers_)
        if (socket_->writeDatagram(frame, p.address, p.port) < 0)
            emit dropped(frame.size());
}

quint16 UdpTransport::freeLoopbackPort()
{
    QUdpSocket s;
    if (!s.bind(QHostAddress::LocalHost, 0))
        return 0;
    return s.localPort();
}

} // namespace parkbot::comms::link
