#include "parkbot/comms/link/mavlink_link.hpp"

#include "parkbot/comms/link/serial_transport.hpp"
#include "parkbot/comms/link/tcp_transport.hpp"
#include "parkbot/comms/link/udp_transport.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/core/error.hpp"

#include <QThread>
#include <QTimer>

namespace parkbot::comms::link {

namespace {
constexpr int kQuietFlush_ms = 100; ///< a stream silent this long has no frame in flight
}

std::unique_ptr<Transport> makeTransport(const LinkUrl& url)
{
    switch (url.scheme) {
    case LinkUrl::Scheme::Udp:
        return std::make_unique<UdpTransport>(QString::fromStdString(url.host), url.port);
    case LinkUrl::Scheme::Tcp:
        if (url.listens())
            return std::make_unique<TcpServerTransport>(url.port);
        return std::make_unique<TcpClientTransport>(QString::fromStdString(url.host), url.port);
    case LinkUrl::Scheme::Serial:
        return std::make_unique<SerialTransport>(QString::fromStdString(url.device), url.baud);
    }
    throw Error("link '" + url.toString() + "': unsupported scheme");
}

MavlinkLink::MavlinkLink(const QString& url, std::uint8_t sysid, std::uint8_t compid, QObject* parent)
    : MavlinkLink(makeTransport(LinkUrl::parse(url.toStdString())), sysid, compid, parent)
{
}

MavlinkLink::MavlinkLink(std::unique_ptr<Transport> transport, std::uint8_t sysid, std::uint8_t compid, QObject* parent)
    : QObject(parent), transport_(transport.release())
{
    qRegisterMetaType<parkbot::comms::mavlink::Frame>();
    sender_.sysid = sysid;
    sender_.compid = compid;
    description_ = transport_->describe();
    datagram_ = transport_->isDatagram();
    clock_.start();

    thread_ = new QThread(this);
    thread_->setObjectName(QStringLiteral("link ") + description_);
    transport_->moveToThread(thread_);
    connect(thread_, &QThread::finished, transport_, &QObject::deleteLater);
    // Auto connections: the transport emits on the worker thread, so these are queued.
    connect(transport_, &Transport::received, this, &MavlinkLink::onBytes);
    connect(transport_, &Transport::connectedChanged, this, [this](bool c) {
        connected_ = c;
        emit connectedChanged(c);
    });
    connect(transport_, &Transport::problem, this, &MavlinkLink::problem);
    connect(transport_, &Transport::dropped, this, [this](qint64 n) { stats_.onDropped(static_cast<std::uint64_t>(n)); });

    quiet_ = new QTimer(this);
    quiet_->setSingleShot(true);
    quiet_->setInterval(kQuietFlush_ms);
    connect(quiet_, &QTimer::timeout, this, [this] {
        parser_.flush([this](mavlink::Parser::Parsed&& p) { onFrame(std::move(p.frame)); });
    });
}

MavlinkLink::~MavlinkLink()
{
    if (thread_->isRunning()) {
        // Closed on its own thread; deleted there when the thread finishes (see constructor).
        QMetaObject::invokeMethod(transport_, &Transport::stop, Qt::BlockingQueuedConnection);
        thread_->quit();
        thread_->wait();
    } else {
        delete transport_;
    }
}

void MavlinkLink::start()
{
    if (!thread_->isRunning())
        thread_->start();
    QMetaObject::invokeMethod(transport_, &Transport::start, Qt::QueuedConnection);
}

void MavlinkLink::stop()
{
    QMetaObject::invokeMethod(transport_, &Transport::stop, Qt::QueuedConnection);
}

void MavlinkLink::setSigning(const mavlink::SigningKey& key, std::uint8_t linkId, bool requireSigned)
{
    signer_.emplace(key, linkId);
    verifier_.emplace(key);
    verifier_->setAcceptUnsigned(!requireSigned);
    requireSigned_ = requireSigned;
}

void MavlinkLink::clearSigning()
{
    signer_.reset();
    verifier_.reset();
    requireSigned_ = false;
}

void MavlinkLink::sendFrame(mavlink::Frame frame, std::uint8_t crcExtra)
{
    if (signer_)
        signer_->sign(frame, crcExtra);
    emit frameSent(frame);
    const std::vector<std::uint8_t> bytes = mavlink::serialize(frame);
    QByteArray data(reinterpret_cast<const char*>(bytes.data()), static_cast<qsizetype>(bytes.size()));
    stats_.onBytesOut(bytes.size(), now_s());
    stats_.onFrameOut();
    Transport* t = transport_;
    QMetaObject::invokeMethod(t, [t, data] { t->write(data); }, Qt::QueuedConnection);
}

void MavlinkLink::onBytes(const QByteArray& bytes)
{
    stats_.onBytesIn(static_cast<std::uint64_t>(bytes.size()), now_s());
    const auto sink = [this](mavlink::Parser::Parsed&& p) { onFrame(std::move(p.frame)); };
    parser_.feed(reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size()), sink);
    if (datagram_)
        parser_.flush(sink); // a datagram never continues in the next one
    else if (parser_.pending() > 0)
        quiet_->start();
    stats_.setCrcErrors(parser_.stats().crcErrors);
}

void MavlinkLink::onFrame(mavlink::Frame&& frame)
{
    if (frame.isSigned())
        stats_.onSignedFrameIn();
    if (verifier_) {
        const mavlink::SignatureCheck check = verifier_->check(frame);
        const bool accepted = check == mavlink::SignatureCheck::Accepted
                           || (check == mavlink::SignatureCheck::Unsigned
                               && (!requireSigned_ || verifier_->unsignedAllowed().count(frame.msgid) > 0));
        if (!accepted) {
            onRejected(check, frame);
            return;
        }
    }
    stats_.onFrame(frame.sysid, frame.compid, frame.seq);
    if (const auto radio = mavlink::decode<mavlink::msg::RadioStatus>(frame)) {
        RadioReport r;
        r.rssi = radio->rssi;
        r.remrssi = radio->remrssi;
        r.noise = radio->noise;
        r.remnoise = radio->remnoise;
        r.txbuf_pct = radio->txbuf;
        r.rxerrors = radio->rxerrors;
        r.fixed = radio->fixed;
        stats_.onRadioStatus(r);
    }
    emit frameReceived(frame);
}

void MavlinkLink::onRejected(mavlink::SignatureCheck check, const mavlink::Frame& frame)
{
    switch (check) {
    case mavlink::SignatureCheck::Unsigned: stats_.onRejectedUnsigned(); break;
    case mavlink::SignatureCheck::BadSignature: stats_.onRejectedBadSignature(); break;
    default: stats_.onRejectedReplayed(); break;
    }
    const QString reason = QString::fromLatin1(mavlink::signatureCheckName(check));
    emit frameRejected(reason, frame.sysid, frame.compid);
    const double t = now_s();
    if (t - lastRejectionReport_s_ < kRejectionReport_s)
        return;
    lastRejectionReport_s_ = t;
    const LinkStats s = stats_.snapshot(t);
    emit problem(QStringLiteral("signing: rejected a %1 frame (id %2) from %3/%4; %5 rejected so far (%6 unsigned, "
                                "%7 bad signature, %8 replayed or too old)")
                     .arg(reason)
                     .arg(frame.msgid)
                     .arg(frame.sysid)
                     .arg(frame.compid)
                     .arg(s.rejectedSignatures)
                     .arg(s.rejectedUnsigned)
                     .arg(s.rejectedBadSignature)
                     .arg(s.rejectedReplayed));
}

LinkStats MavlinkLink::statistics()
{
    return stats_.snapshot(now_s());
}

} // namespace parkbot::comms::link
