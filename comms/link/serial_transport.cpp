#include "parkbot/comms/link/serial_transport.hpp"

#include <QSerialPort>
#include <QTimer>

namespace parkbot::comms::link {

namespace {
constexpr int kReopen_ms = 1000;
}

SerialTransport::SerialTransport(QString device, quint32 baud, QObject* parent)
    : Transport(parent), device_(std::move(device)), baud_(baud)
{
}

SerialTransport::~SerialTransport() = default;

QString SerialTransport::describe() const
{
    return QStringLiteral("serial://%1?baud=%2").arg(device_).arg(baud_);
}

void SerialTransport::start()
{
    running_ = true;
    if (!retry_) {
        retry_ = new QTimer(this);
        retry_->setSingleShot(true);
        retry_->setInterval(kReopen_ms);
        connect(retry_, &QTimer::timeout, this, &SerialTransport::open);
    }
    open();
}

void SerialTransport::open()
{
    if (!running_)
        return;
    if (!port_) {
        port_ = new QSerialPort(this);
        connect(port_, &QSerialPort::readyRead, this, [this] { emit received(port_->readAll()); });
        connect(port_, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
            // ResourceError: the device went away (unplugged radio); others are reported only.
            if (e == QSerialPort::ResourceError || e == QSerialPort::PermissionError || e == QSerialPort::DeviceNotFoundError)
                closeAndRetry(port_->errorString());
        });
    }
    port_->setPortName(device_);
    port_->setBaudRate(static_cast<qint32>(baud_));
    port_->setDataBits(QSerialPort::Data8);
    port_->setParity(QSerialPort::NoParity);
    port_->setStopBits(QSerialPort::OneStop);
    port_->setFlowControl(QSerialPort::NoFlowControl);
    if (!port_->open(QIODevice::ReadWrite)) {
        if (!reportedOpenFailure_) // once per outage, not every second
            emit problem(QStringLiteral("%1: cannot open: %2").arg(describe(), port_->errorString()));
        reportedOpenFailure_ = true;
        port_->clearError();
        retry_->start();
        return;
    }
    reportedOpenFailure_ = false;
    setConnected(true);
}

void SerialTransport::closeAndRetry(const QString& why)
{
    if (!port_ || !port_->isOpen())
        return;
    emit problem(QStringLiteral("%1: %2; reopening").arg(describe(), why));
    port_->close();
    port_->clearError();
    setConnected(false);
    if (running_)
        retry_->start();
}

void SerialTransport::stop()
{
    running_ = false;
    if (retry_)
        retry_->stop();
    if (port_ && port_->isOpen())
        port_->close();
    setConnected(false);
}

void SerialTransport::write(const QByteArray& frame)
{
    if (!port_ || !port_->isOpen() || port_->bytesToWrite() + frame.size() > kMaxPendingBytes
        || port_->write(frame) != frame.size())
        emit dropped(frame.size());
}

} // namespace parkbot::comms::link
