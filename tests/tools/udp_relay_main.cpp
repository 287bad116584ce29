// parkbot-udp-relay: the seeded test relay as a program, to put impairments between a real
// parkbot-onboard and a station by hand (tc netem is not available here).
//   parkbot-udp-relay --listen PORT --to HOST:PORT [--loss P] [--duplicate P] [--reorder P]
//                     [--corrupt P] [--delay MIN_MS,MAX_MS] [--seed N]
// The robot sends to 127.0.0.1:PORT; the relay forwards to the station at HOST:PORT. The same
// impairments apply in both directions. Ctrl-C prints the counts.
#include "udp_relay.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QHostInfo>

#include <csignal>
#include <cstdio>

namespace {
bool probability(const QCommandLineParser& p, const QString& name, double* out)
{
    if (!p.isSet(name))
        return true;
    bool ok = false;
    *out = p.value(name).toDouble(&ok);
    if (!ok || *out < 0 || *out > 1) {
        std::fprintf(stderr, "parkbot-udp-relay: --%s '%s' is not a probability from 0 to 1\n", qPrintable(name),
                     qPrintable(p.value(name)));
        return false;
    }
    return true;
}
} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Seeded UDP relay with loss, duplication, reordering, delay, corruption."));
    p.addHelpOption();
    p.addOption({QStringLiteral("listen"), QStringLiteral("Local UDP port the client sends to."), QStringLiteral("PORT")});
    p.addOption({QStringLiteral("to"), QStringLiteral("Server address."), QStringLiteral("HOST:PORT")});
    p.addOption({QStringLiteral("loss"), QStringLiteral("Drop probability."), QStringLiteral("P")});
    p.addOption({QStringLiteral("duplicate"), QStringLiteral("Duplication probability."), QStringLiteral("P")});
    p.addOption({QStringLiteral("reorder"), QStringLiteral("Probability of an extra 20 ms hold-back."), QStringLiteral("P")});
    p.addOption({QStringLiteral("corrupt"), QStringLiteral("Probability of one flipped bit."), QStringLiteral("P")});
    p.addOption({QStringLiteral("delay"), QStringLiteral("Uniform delay range, ms."), QStringLiteral("MIN,MAX")});
    p.addOption({QStringLiteral("seed"), QStringLiteral("Random seed (default 1)."), QStringLiteral("N")});
    p.process(app);
    const auto fail = [](const QString& m) {
        std::fprintf(stderr, "parkbot-udp-relay: %s\n", qPrintable(m));
        return 2;
    };
    bool ok = false;
    const uint listen = p.value(QStringLiteral("listen")).toUInt(&ok);
    if (!ok || listen == 0 || listen > 65535)
        return fail(QStringLiteral("--listen '%1' is not a port from 1 to 65535").arg(p.value(QStringLiteral("listen"))));
    const QString to = p.value(QStringLiteral("to"));
    const int colon = to.lastIndexOf(QLatin1Char(':'));
    const uint toPort = colon > 0 ? to.mid(colon + 1).toUInt(&ok) : 0;
    if (colon <= 0 || !ok || toPort == 0 || toPort > 65535)
        return fail(QStringLiteral("--to '%1' is not HOST:PORT").arg(to));
    QHostAddress host(to.left(colon));
    if (host.isNull()) {
        const QHostInfo info = QHostInfo::fromName(to.left(colon));
        if (info.addresses().isEmpty())
            return fail(QStringLiteral("--to: cannot resolve '%1'").arg(to.left(colon)));
        host = info.addresses().front();
    }
    parkbot::test::Impairments imp;
    if (!probability(p, QStringLiteral("loss"), &imp.loss) || !probability(p, QStringLiteral("duplicate"), &imp.duplicate)
        || !probability(p, QStringLiteral("reorder"), &imp.reorder) || !probability(p, QStringLiteral("corrupt"), &imp.corrupt))
        return 2;
    if (p.isSet(QStringLiteral("delay"))) {
        const QStringList d = p.value(QStringLiteral("delay")).split(QLatin1Char(','));
        bool a = false, b = false;
        if (d.size() == 2) {
            imp.minDelay_ms = d[0].toInt(&a);
            imp.maxDelay_ms = d[1].toInt(&b);
        }
        if (!a || !b || imp.minDelay_ms < 0 || imp.maxDelay_ms < imp.minDelay_ms)
            return fail(QStringLiteral("--delay '%1' is not MIN,MAX milliseconds").arg(p.value(QStringLiteral("delay"))));
    }
    const quint64 seed = p.isSet(QStringLiteral("seed")) ? p.value(QStringLiteral("seed")).toULongLong(&ok) : 1;
    if (!ok)
        return fail(QStringLiteral("--seed '%1' is not a number").arg(p.value(QStringLiteral("seed"))));
    parkbot::test::RelayThread relay(static_cast<quint16>(listen), host, static_cast<quint16>(toPort), imp, imp, seed);
    if (!relay.started())
        return fail(QStringLiteral("cannot listen on UDP port %1").arg(listen));
    std::signal(SIGINT, [](int) { QCoreApplication::quit(); });
    std::fprintf(stderr, "parkbot-udp-relay: 127.0.0.1:%u -> %s, seed %llu\n", listen, qPrintable(to),
                 static_cast<unsigned long long>(seed));
    const int rc = app.exec();
    for (int dir = 0; dir < 2; ++dir) {
        const auto& c = dir == 0 ? relay.relay().toServerCounts() : relay.relay().toClientCounts();
        std::fprintf(stderr, "%s: %llu in, %llu delivered, %llu dropped, %llu duplicated, %llu reordered, %llu corrupted\n",
                     dir == 0 ? "to server" : "to client", static_cast<unsigned long long>(c.in.load()),
                     static_cast<unsigned long long>(c.delivered.load()), static_cast<unsigned long long>(c.dropped.load()),
                     static_cast<unsigned long long>(c.duplicated.load()), static_cast<unsigned long long>(c.reordered.load()),
                     static_cast<unsigned long long>(c.corrupted.load()));
    }
    return rc;
}
