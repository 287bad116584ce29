#pragma once
// Serial transport (QSerialPort, any baud, 8N1, no flow control — what SiK telemetry radios
// use). Reopens every second after the device disappears (a radio unplugged and plugged
// back in) and caps the bytes waiting to be written (at 57,600 baud ~5.7 KB/s, so a full
// buffer is ~11 s of backlog: better dropped than delivered late).

#include "parkbot/comms/link/transport.hpp"

class QSerialPort;
class QTimer;

namespace parkbot::comms::link {

class SerialTransport : public Transport {
    Q_OBJECT
public:
    SerialTransport(QString device, quint32 baud, QObject* parent = nullptr);
    ~SerialTransport() override;
    QString describe() const override;

public slots:
    void start() override;
    void stop() override;
    void write(const QByteArray& frame) override;

private:
    void open();
    void closeAndRetry(const QString& why);

    QString device_;
    quint32 baud_;
    QSerialPort* port_ = nullptr;
    QTimer* retry_ = nullptr;
    bool running_ = false;
    bool reportedOpenFailure_ = false;
};

} // namespace parkbot::comms::link
