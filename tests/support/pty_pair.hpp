#pragma once
// A pseudo-terminal for tests that play a serial device (GNSS receiver, actuator bridge): the
// test holds the non-blocking master side, the code under test opens the slave by name as a
// real serial port.
#include <QByteArray>
#include <QString>

namespace parkbot::test {

class PtyPair {
public:
    /// raw: put the line in raw mode at once (as QSerialPort will), so nothing the device sends is
    /// echoed back to it before the port is opened.
    explicit PtyPair(bool raw = false);
    ~PtyPair();
    PtyPair(const PtyPair&) = delete;
    PtyPair& operator=(const PtyPair&) = delete;

    bool ok() const { return master_ >= 0; }
    int fd() const { return master_; }
    const QString& slaveName() const { return name_; }
    /// serial://SLAVE?baud=B, as the project's link URLs name a serial port.
    QString url(int baud = 115200) const;
    /// Writes data to the device side. While the pty buffer is full it waits (running the event
    /// loop) up to wait_ms; with 0 it drops the rest, as a real port would. True when all went out.
    bool write(const QByteArray& data, int wait_ms = 10000);
    /// What the code under test wrote to the device, so far.
    QByteArray readAvailable();

private:
    int master_ = -1, slave_ = -1;
    QString name_;
};

} // namespace parkbot::test
