#pragma once
// A seeded userspace UDP relay for tests (tc netem is not available): sits between a UDP
// client (the robot, which sends to the relay's port) and a UDP server (the station), and
// impairs each direction independently — loss, duplication, reordering, delay, corruption —
// from one seed, so a failing run can be repeated exactly (same seed, same decisions; the
// timing of real sockets still varies a little).
//
// Runs on its own thread (RelayThread) so the test's event loop does not delay its packets.

#include <QElapsedTimer>
#include <QHostAddress>
#include <QObject>
#include <QThread>

#include <atomic>
#include <cstdint>
#include <memory>
#include <queue>
#include <random>
#include <vector>

class QTimer;
class QUdpSocket;

namespace parkbot::test {

struct Impairments {
    double loss = 0;       ///< probability a datagram is dropped
    double duplicate = 0;  ///< probability it is delivered twice
    double reorder = 0;    ///< probability it is held back by an extra reorderDelay_ms
    double corrupt = 0;    ///< probability one random byte is flipped
    int minDelay_ms = 0;   ///< each datagram waits uniform [min, max] ms
    int maxDelay_ms = 0;
    int reorderDelay_ms = 20;
};

struct RelayCounts {
    std::atomic<std::uint64_t> in{0}, delivered{0}, dropped{0}, duplicated{0}, reordered{0}, corrupted{0};
};

class UdpRelay : public QObject {
    Q_OBJECT
public:
    /// Listens on listenPort (0: any free port) for the client; forwards to target:targetPort.
    UdpRelay(quint16 listenPort, QHostAddress target, quint16 targetPort, Impairments toServer, Impairments toClient,
             std::uint64_t seed);
    ~UdpRelay() override;

    quint16 port() const { return port_.load(); }
    const RelayCounts& toServerCounts() const { return counts_[0]; }
    const RelayCounts& toClientCounts() const { return counts_[1]; }

public slots:
    /// Binds the sockets; false when the listen port is taken.
    bool start();

private:
    struct Packet {
        qint64 due_ns;
        std::uint64_t order; ///< tie-break: equal due times keep arrival order
        int direction;       ///< 0 to server, 1 to client
        QByteArray data;
        bool operator>(const Packet& o) const { return due_ns != o.due_ns ? due_ns > o.due_ns : order > o.order; }
    };
    void onFront();
    void onBack();
    void impair(int direction, QByteArray data);
    void schedule();
    void deliverDue();

    quint16 listenPort_;
    QHostAddress target_;
    quint16 targetPort_;
    Impairments imp_[2];
    std::mt19937_64 rng_;
    QUdpSocket* front_ = nullptr;
    QUdpSocket* back_ = nullptr;
    QTimer* timer_ = nullptr;
    QHostAddress client_;
    quint16 clientPort_ = 0;
    QElapsedTimer clock_;
    std::priority_queue<Packet, std::vector<Packet>, std::greater<>> queue_;
    std::uint64_t order_ = 0;
    std::atomic<quint16> port_{0};
    RelayCounts counts_[2];
};

/// Owns a relay running on its own thread.
class RelayThread {
public:
    RelayThread(quint16 listenPort, QHostAddress target, quint16 targetPort, Impairments toServer, Impairments toClient,
                std::uint64_t seed);
    ~RelayThread();
    /// False when the relay could not bind its port.
    bool started() const { return started_; }
    UdpRelay& relay() { return *relay_; }

private:
    QThread thread_;
    UdpRelay* relay_;
    bool started_ = false;
};

} // namespace parkbot::test
