#pragma once
// One MAVLink link: a transport on its own worker thread (QThread), a frame parser and the
// link statistics on the thread that owns the link. Frames go out encoded with this end's
// system/component id and sequence counter (and signed when a key is set); frames come in
// through frameReceived. Protocol endpoints (comms/vehicle) only talk to a MavlinkLink, so a
// test can give them any transport (injectable: the constructor takes the Transport).

#include "parkbot/comms/link/link_statistics.hpp"
#include "parkbot/comms/link/transport.hpp"
#include "parkbot/comms/link_url.hpp"
#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/mavlink/parser.hpp"
#include "parkbot/comms/mavlink/signing.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>

#include <memory>
#include <optional>

class QThread;
class QTimer;

Q_DECLARE_METATYPE(parkbot::comms::mavlink::Frame)

namespace parkbot::comms::link {

/// The transport a URL names (UDP listen/send, TCP client/server, serial).
std::unique_ptr<Transport> makeTransport(const LinkUrl& url);

class MavlinkLink : public QObject {
    Q_OBJECT
public:
    static constexpr double kRejectionReport_s = 5.0;
    /// sysid/compid: who this end is on the link (robot 1/1, station 255/190 by convention).
    MavlinkLink(std::unique_ptr<Transport> transport, std::uint8_t sysid, std::uint8_t compid, QObject* parent = nullptr);
    /// From a link URL; throws parkbot::Error for a bad URL.
    MavlinkLink(const QString& url, std::uint8_t sysid, std::uint8_t compid, QObject* parent = nullptr);
    ~MavlinkLink() override;

    /// Starts the worker thread and opens the transport.
    void start();
    void stop();

    QString describe() const { return description_; }
    std::uint8_t sysid() const { return sender_.sysid; }
    std::uint8_t compid() const { return sender_.compid; }
    bool isConnected() const { return connected_; }
    /// The transport (owned by the worker thread): only for thread-safe reads such as a
    /// test's UdpTransport::localPort().
    const Transport* transport() const { return transport_; }

    template <class M> void send(const M& message)
    {
        sendFrame(mavlink::encode(message, sender_), M::kCrcExtra);
    }
    /// Sends a frame already built (seq as given); signs it when signing is on.
    void sendFrame(mavlink::Frame frame, std::uint8_t crcExtra);

    /// Signs every outgoing frame with key on linkId; with requireSigned, unsigned or
    /// badly signed incoming frames are dropped (counted in rejectedSignatures).
    void setSigning(const mavlink::SigningKey& key, std::uint8_t linkId, bool requireSigned);
    /// Back to an unsigned link that accepts everything.
    void clearSigning();
    /// Whether outgoing frames are signed (a key is set).
    bool isSigned() const { return signer_.has_value(); }
    /// Whether unsigned incoming frames are refused (signed and not relaxed).
    bool requiresSigned() const { return requireSigned_; }

    LinkStats statistics();
    const mavlink::ParserStats& parserStats() const { return parser_.stats(); }

signals:
    void frameReceived(const parkbot::comms::mavlink::Frame& frame);
    /// Every outgoing frame as it will go on the wire (signed if signing is on), emitted before
    /// it is handed to the transport: a directly connected recorder commits it first.
    void frameSent(const parkbot::comms::mavlink::Frame& frame);
    void connectedChanged(bool connected);
    void problem(const QString& message);
    /// An incoming frame dropped by the signature check: why ("unsigned", "bad signature",
    /// "replayed", "too old") and who sent it. Also summarised through problem(), at most
    /// once every kRejectionReport_s so a flood of rejections does not flood the log.
    void frameRejected(const QString& reason, quint8 sysid, quint8 compid);

private:
    void onBytes(const QByteArray& bytes);
    void onFrame(mavlink::Frame&& frame);
    void onRejected(mavlink::SignatureCheck check, const mavlink::Frame& frame);
    double now_s() const { return static_cast<double>(clock_.nsecsElapsed()) * 1e-9; }

    Transport* transport_ = nullptr; ///< lives on thread_, deleted there
    QThread* thread_ = nullptr;
    QTimer* quiet_ = nullptr; ///< flushes a stream parser after a quiet spell
    QString description_;
    bool datagram_ = false;
    bool connected_ = false;
    mavlink::Sender sender_;
    mavlink::Parser parser_;
    LinkStatistics stats_;
    QElapsedTimer clock_;
    std::optional<mavlink::Signer> signer_;
    std::optional<mavlink::SignatureVerifier> verifier_;
    bool requireSigned_ = false;
    double lastRejectionReport_s_ = -1e9;
};

} // namespace parkbot::comms::link
