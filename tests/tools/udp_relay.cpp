#include "udp_relay.hpp"

#include <QNetworkDatagram>
#include <QTimer>
#include <QUdpSocket>

namespace parkbot::test {

UdpRelay::UdpRelay(quint16 listenPort, QHostAddress target, quint16 targetPort, Impairments toServer, Impairments toClient,
                   std::uint64_t seed)
    : listenPort_(listenPort), target_(std::move(target)), targetPort_(targetPort), imp_{toServer, toClient}, rng_(seed)
{
}

UdpRelay::~UdpRelay() = default;

bool UdpRelay::start()
{
    clock_.start();
    front_ = new QUdpSocket(this);
    back_ = new QUdpSocket(this);
    if (!front_->bind(QHostAddress::LocalHost, listenPort_) || !back_->bind(QHostAddress::LocalHost, 0))
        return false;
    port_ = front_->localPort();
    timer_ = new QTimer(this);
    timer_->setSingleShot(true);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &UdpRelay::deliverDue);
    connect(front_, &QUdpSocket::readyRead, this, &UdpRelay::onFront);
    connect(back_, &QUdpSocket::readyRead, this, &UdpRelay::onBack);
    return true;
}

void UdpRelay::onFront()
{
    while (front_->hasPendingDatagrams()) {
        const QNetworkDatagram d = front_->receiveDatagram();
        client_ = d.senderAddress();
        clientPort_ = static_cast<quint16>(d.senderPort());
        impair(0, d.data());
    }
}

void UdpRelay::onBack()
{
    while (back_->hasPendingDatagrams())
        impair(1, back_->receiveDatagram().data());
}

void UdpRelay::impair(int direction, QByteArray data)
{
    const Impairments& imp = imp_[direction];
    RelayCounts& c = counts_[direction];
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ++c.in;
    // Draw every decision every time, so one seed gives one sequence of decisions.
    const bool lose = u(rng_) < imp.loss;
    const bool dup = u(rng_) < imp.duplicate;
    const bool late = u(rng_) < imp.reorder;
    const bool corrupt = u(rng_) < imp.corrupt;
    const std::size_t corruptAt = static_cast<std::size_t>(u(rng_) * static_cast<double>(std::max<qsizetype>(1, data.size())));
    const std::uint8_t corruptBit = static_cast<std::uint8_t>(1u << static_cast<unsigned>(u(rng_) * 8.0));
    std::uniform_int_distribution<int> delay(imp.minDelay_ms, std::max(imp.minDelay_ms, imp.maxDelay_ms));
    const int d1 = delay(rng_);
    const int d2 = delay(rng_);
    if (lose) {
        ++c.dropped;
        return;
    }
    if (corrupt && !data.isEmpty()) {
        data[static_cast<qsizetype>(corruptAt)] = static_cast<char>(data[static_cast<qsizetype>(corruptAt)] ^ corruptBit);
        ++c.corrupted;
    }
    const qint64 now = clock_.nsecsElapsed();
    const qint64 extra = late ? static_cast<qint64>(imp.reorderDelay_ms) * 1000000 : 0;
    if (late)
        ++c.reordered;
    queue_.push({now + static_cast<qint64>(d1) * 1000000 + extra, order_++, direction, data});
    if (dup) {
        ++c.duplicated;
        queue_.push({now + static_cast<qint64>(d2) * 1000000 + extra, order_++, direction, data});
    }
    schedule();
}

void UdpRelay::schedule()
{
    if (queue_.empty())
        return;
    const qint64 wait_ns = queue_.top().due_ns - clock_.nsecsElapsed();
    const int wait_ms = wait_ns <= 0 ? 0 : static_cast<int>((wait_ns + 999999) / 1000000);
    if (!timer_->isActive() || timer_->remainingTime() > wait_ms)
        timer_->start(wait_ms);
}

void UdpRelay::deliverDue()
{
    const qint64 now = clock_.nsecsElapsed();
    while (!queue_.empty() && queue_.top().due_ns <= now) {
        const Packet p = queue_.top();
        queue_.pop();
        if (p.direction == 0)
            back_->writeDatagram(p.data, target_, targetPort_);
        else if (clientPort_ != 0)
            front_->writeDatagram(p.data, client_, clientPort_);
        ++counts_[p.direction].delivered;
    }
    schedule();
}

RelayThread::RelayThread(quint16 listenPort, QHostAddress target, quint16 targetPort, Impairments toServer,
                         Impairments toClient, std::uint64_t seed)
    : relay_(new UdpRelay(listenPort, std::move(target), targetPort, toServer, toClient, seed))
{
    relay_->moveToThread(&thread_);
    QObject::connect(&thread_, &QThread::finished, relay_, &QObject::deleteLater);
    thread_.start();
    QMetaObject::invokeMethod(relay_, &UdpRelay::start, Qt::BlockingQueuedConnection, &started_);
}

RelayThread::~RelayThread()
{
    thread_.quit();
    thread_.wait();
}

} // namespace parkbot::test
