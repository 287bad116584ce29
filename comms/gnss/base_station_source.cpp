#include "parkbot/comms/gnss/base_station_source.hpp"

#include <QHostAddress>
#include <QNetworkDatagram>
#include <QSerialPort>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>
#include <QUdpSocket>

#include <algorithm>

namespace parkbot::gnss {

BaseStationSource::BaseStationSource(comms::LinkUrl url, QObject* parent) : QObject(parent), url_(std::move(url))
{
    clock_.start();
}

BaseStationSource::~BaseStationSource() = default;

void BaseStationSource::start()
{
    if (!retryTimer_) {
        retryTimer_ = new QTimer(this);
        retryTimer_->setSingleShot(true);
        connect(retryTimer_, &QTimer::timeout, this, &BaseStationSource::open);
    }
    running_ = true;
    open();
}

void BaseStationSource::stop()
{
    running_ = false;
    if (retryTimer_)
        retryTimer_->stop();
    closeDevice();
    if (server_) {
        server_->close();
        server_->deleteLater();
    }
}

void BaseStationSource::setRoverPosition(double lat_deg, double lon_deg, double height_m)
{
    diag_.setRobotPosition(lat_deg, lon_deg, height_m);
}

void BaseStationSource::closeDevice()
{
    if (!device_)
        return;
    QIODevice* d = device_;
    device_ = nullptr;
    d->disconnect(this);
    d->close();
    d->deleteLater();
}

void BaseStationSource::open()
{
    if (!running_)
        return;
    closeDevice();
    const QString where = QString::fromStdString(url_.toString());
    switch (url_.scheme) {
    case comms::LinkUrl::Scheme::Serial: {
        auto* port = new QSerialPort(QString::fromStdString(url_.device), this);
        port->setBaudRate(static_cast<qint32>(url_.baud));
        device_ = port;
        connect(port, &QSerialPort::readyRead, this, [this, port] { onBytes(port->readAll()); });
        connect(port, &QSerialPort::errorOccurred, this, [this, port, where](QSerialPort::SerialPortError e) {
            if (e != QSerialPort::NoError && e != QSerialPort::TimeoutError)
                retry(where + QStringLiteral(": ") + port->errorString());
        });
        if (!port->open(QIODevice::ReadWrite)) {
            retry(where + QStringLiteral(": cannot open (") + port->errorString() + QLatin1Char(')'));
            return;
        }
        ++connections_;
        emit opened(where + QStringLiteral(" open"));
        return;
    }
    case comms::LinkUrl::Scheme::Udp: {
        auto* udp = new QUdpSocket(this);
        device_ = udp;
        connect(udp, &QUdpSocket::readyRead, this, [this, udp] {
            while (udp->hasPendingDatagrams())
                onBytes(udp->receiveDatagram().data());
        });
        if (!udp->bind(QHostAddress::Any, url_.port)) {
            retry(where + QStringLiteral(": cannot listen on UDP port %1 (%2)").arg(url_.port).arg(udp->errorString()));
            return;
        }
        ++connections_;
        emit opened(QStringLiteral("listening on UDP port %1").arg(url_.port));
        return;
    }
    case comms::LinkUrl::Scheme::Tcp: {
        if (url_.listens()) {
            // Server: one base station connects; a second connection replaces the first.
            if (!server_) {
                server_ = new QTcpServer(this);
                connect(server_, &QTcpServer::newConnection, this, [this, where] {
                    while (QTcpSocket* s = server_->nextPendingConnection()) {
                        closeDevice();
                        device_ = s;
                        ++connections_;
                        connect(s, &QTcpSocket::readyRead, this, [this, s] { onBytes(s->readAll()); });
                        connect(s, &QTcpSocket::disconnected, this, [this, where] {
                            lastError_ = where + QStringLiteral(": base station disconnected");
                            diag_.setError(lastError_.toStdString());
                            emit problem(lastError_);
                        });
                        emit opened(where + QStringLiteral(": base station connected from ") + s->peerAddress().toString());
                    }
                });
                if (!server_->listen(QHostAddress::Any, url_.port)) {
                    const QString e = server_->errorString();
                    server_->deleteLater();
                    retry(where + QStringLiteral(": cannot listen on TCP port %1 (%2)").arg(url_.port).arg(e));
                }
            }
            return;
        }
        auto* s = new QTcpSocket(this);
        device_ = s;
        connect(s, &QTcpSocket::connected, this, [this, where] {
            ++connections_;
            failedAttempts_ = 0;
            emit opened(where + QStringLiteral(" connected"));
        });
        connect(s, &QTcpSocket::readyRead, this, [this, s] { onBytes(s->readAll()); });
        connect(s, &QTcpSocket::errorOccurred, this, [this, s, where] { retry(where + QStringLiteral(": ") + s->errorString()); });
        s->connectToHost(QString::fromStdString(url_.host), url_.port);
        return;
    }
    }
}

void BaseStationSource::onBytes(const QByteArray& bytes)
{
    if (bytes.isEmpty())
        return;
    emit streamData(bytes);
    for (const GnssFrame& f : diag_.addBytes(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), nowS()))
        emit rtcmFrame(QByteArray::fromStdString(f.bytes));
}

void BaseStationSource::retry(const QString& why)
{
    if (!running_ || (retryTimer_ && retryTimer_->isActive()))
        return;
    lastError_ = why;
    diag_.setError(why.toStdString());
    emit problem(why);
    closeDevice();
    const int delay = static_cast<int>(std::min<qint64>(30'000, qint64{1'000} << std::min(failedAttempts_, 5)));
    ++failedAttempts_;
    ++reconnects_;
    retryTimer_->start(delay);
}

} // namespace parkbot::gnss
