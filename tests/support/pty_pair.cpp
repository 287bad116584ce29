#include "pty_pair.hpp"

#include <QElapsedTimer>
#include <QTest>

#include <cerrno>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace parkbot::test {

PtyPair::PtyPair(bool raw)
{
    char name[256] = {};
    if (openpty(&master_, &slave_, name, nullptr, nullptr) != 0) {
        master_ = slave_ = -1;
        return;
    }
    name_ = QString::fromLocal8Bit(name);
    fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
    if (raw) {
        termios t{};
        tcgetattr(slave_, &t);
        cfmakeraw(&t);
        tcsetattr(slave_, TCSANOW, &t);
    }
}

PtyPair::~PtyPair()
{
    if (master_ >= 0)
        ::close(master_);
    if (slave_ >= 0)
        ::close(slave_);
}

QString PtyPair::url(int baud) const { return QStringLiteral("serial://%1?baud=%2").arg(name_).arg(baud); }

bool PtyPair::write(const QByteArray& data, int wait_ms)
{
    qsizetype done = 0;
    QElapsedTimer waited;
    waited.start();
    while (done < data.size()) {
        const ssize_t n = ::write(master_, data.constData() + done, static_cast<size_t>(data.size() - done));
        if (n > 0)
            done += n;
        else if ((n < 0 && errno != EAGAIN) || waited.elapsed() >= wait_ms)
            return false;
        else
            QTest::qWait(2);
    }
    return true;
}

QByteArray PtyPair::readAvailable()
{
    QByteArray out;
    char buf[4096];
    ssize_t n;
    while ((n = ::read(master_, buf, sizeof buf)) > 0)
        out.append(buf, n);
    return out;
}

} // namespace parkbot::test
