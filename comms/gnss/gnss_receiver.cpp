#include "parkbot/comms/gnss/gnss_receiver.hpp"

#include <QSerialPort>
#include <QTcpSocket>
#include <QTimer>

namespace parkbot::gnss {

GnssReceiver::GnssReceiver(comms::LinkUrl url, QObject* parent) : QObject(parent), url_(std::move(url))
{
    qRegisterMetaType<GnssFix>();
}

GnssReceiver::GnssReceiver(QIODevice* device, QObject* parent) : QObject(parent), device_(device)
{
    qRegisterMetaType<GnssFix>();
}

GnssReceiver::~GnssReceiver() = default;

GnssReceiverStats GnssReceiver::stats() const
{
    GnssReceiverStats s;
    s.bytes_in = bytesIn_;
    s.fixes = fixes_;
    s.corrections_written = written_;
    s.correction_bytes = writtenBytes_;
    s.corrections_dropped = dropped_;
    s.decode_errors = splitter_.stats().nmea_errors + splitter_.stats().ubx_errors;
    return s;
}

void GnssReceiver::start()
{
    if (!quiet_) {
        quiet_ = new QTimer(this);
        quiet_->setSingleShot(true);
        quiet_->setInterval(quietMs_);
        connect(quiet_, &QTimer::timeout, this, &GnssReceiver::flushQuiet);
    }
    if (url_) {
        const QString where = QString::fromStdString(url_->toString());
        if (url_->scheme == comms::LinkUrl::Scheme::Serial) {
            auto* port = new QSerialPort(QString::fromStdString(url_->device), this);
            port->setBaudRate(static_cast<qint32>(url_->baud));
            if (!port->open(QIODevice::ReadWrite)) {
                emit problem(where + QStringLiteral(": cannot open (") + port->errorString() + QLatin1Char(')'));
                delete port;
                return;
            }
            connect(port, &QSerialPort::errorOccurred, this, [this, port, where](QSerialPort::SerialPortError e) {
                if (e != QSerialPort::NoError && e != QSerialPort::TimeoutError)
                    emit problem(where + QStringLiteral(": ") + port->errorString());
            });
            device_ = port;
        } else if (url_->scheme == comms::LinkUrl::Scheme::Tcp && !url_->listens()) {
            auto* s = new QTcpSocket(this);
            connect(s, &QTcpSocket::errorOccurred, this, [this, s, where] { emit problem(where + QStringLiteral(": ") + s->errorString()); });
            s->connectToHost(QString::fromStdString(url_->host), url_->port);
            device_ = s;
        } else {
            emit problem(where + QStringLiteral(": a GNSS receiver is on serial:// or tcp://HOST:PORT"));
            return;
        }
        ownsDevice_ = true;
    }
    if (!device_)
        return;
    if (!device_->isOpen() && !device_->open(QIODevice::ReadWrite)) {
        emit problem(QStringLiteral("GNSS receiver: cannot open the device (") + device_->errorString() + QLatin1Char(')'));
        return;
    }
    connect(device_, &QIODevice::readyRead, this, [this] { onBytes(device_->readAll()); });
    emit opened(url_ ? QString::fromStdString(url_->toString()) + QStringLiteral(" open") : QStringLiteral("GNSS receiver open"));
}

void GnssReceiver::stop()
{
    if (quiet_)
        quiet_->stop();
    if (device_) {
        device_->disconnect(this);
        if (ownsDevice_) {
            device_->close();
            device_->deleteLater();
        }
    }
    device_ = nullptr;
}

void GnssReceiver::writeCorrections(const QByteArray& rtcm)
{
    if (!device_ || !device_->isOpen())
        return;
    if (device_->bytesToWrite() + rtcm.size() > kMaxWriteBacklog) {
        ++dropped_;
        return;
    }
    if (device_->write(rtcm) == rtcm.size()) {
        ++written_;
        writtenBytes_ += static_cast<std::uint64_t>(rtcm.size());
    } else {
        ++dropped_;
        emit problem(QStringLiteral("GNSS receiver: writing corrections failed (") + device_->errorString() + QLatin1Char(')'));
    }
}

void GnssReceiver::onBytes(const QByteArray& bytes)
{
    if (bytes.isEmpty())
        return;
    bytesIn_ += static_cast<std::uint64_t>(bytes.size());
    std::vector<GnssFix> fixes;
    for (const GnssFrame& f : splitter_.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())))) {
        auto done = assembler_.add(f);
        fixes.insert(fixes.end(), done.begin(), done.end());
    }
    emitFixes(std::move(fixes));
    quiet_->start();
}

void GnssReceiver::flushQuiet()
{
    if (auto f = assembler_.finish())
        emitFixes({*f});
}

void GnssReceiver::emitFixes(std::vector<GnssFix> fixes)
{
    for (GnssFix& f : fixes) {
        // A sentence that trails the quiet flush re-opens its epoch: the fix is already out.
        if (lastEmitted_ && *lastEmitted_ == f.time_ms)
            continue;
        lastEmitted_ = f.time_ms;
        ++fixes_;
        emit fixReceived(f);
    }
}

} // namespace parkbot::gnss
