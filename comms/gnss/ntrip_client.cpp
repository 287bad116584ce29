#include "parkbot/comms/gnss/ntrip_client.hpp"

#include "parkbot/comms/gnss/nmea.hpp"
#include "parkbot/comms/gnss/rtcm_json.hpp"

#include <QDateTime>
#include <QTcpSocket>
#include <QTimer>

#include <algorithm>

namespace parkbot::gnss {
namespace {

QString casterName(const NtripRequest& r)
{
    return QStringLiteral("%1:%2").arg(QString::fromStdString(r.host)).arg(r.port);
}

// One line per stream: "MOUNT (RTCM 3.2, 52.48,13.30, GGA needed)".
QString describeStreams(const SourceTable& t)
{
    QStringList parts;
    for (const SourceTableStream& s : t.streams) {
        QString d = QString::fromStdString(s.mountpoint);
        QStringList about;
        if (!s.format.empty())
            about << QString::fromStdString(s.format);
        if (s.lat_deg && s.lon_deg)
            about << QStringLiteral("%1,%2").arg(*s.lat_deg).arg(*s.lon_deg);
        if (s.nmea_required)
            about << QStringLiteral("GGA needed");
        if (!about.isEmpty())
            d += QStringLiteral(" (") + about.join(QStringLiteral(", ")) + QLatin1Char(')');
        parts << d;
    }
    return parts.isEmpty() ? QStringLiteral("no streams") : parts.join(QStringLiteral("; "));
}

} // namespace

NtripClient::NtripClient(NtripClientConfig config, QObject* parent) : QObject(parent), cfg_(std::move(config))
{
    clock_.start();
    if (cfg_.rover)
        diag_.setRobotPosition(cfg_.rover->lat_deg, cfg_.rover->lon_deg, cfg_.rover->height_m);
}

NtripClient::~NtripClient() = default;

void NtripClient::start()
{
    // Timers are created here so they live in the worker thread the client was moved to.
    if (!retryTimer_) {
        retryTimer_ = new QTimer(this);
        retryTimer_->setSingleShot(true);
        connect(retryTimer_, &QTimer::timeout, this, &NtripClient::connectToCaster);
        ggaTimer_ = new QTimer(this);
        connect(ggaTimer_, &QTimer::timeout, this, &NtripClient::sendGga);
        watchdog_ = new QTimer(this);
        watchdog_->setInterval(250);
        connect(watchdog_, &QTimer::timeout, this, [this] {
            if ((state_ == State::Connecting || state_ == State::AwaitingReply) &&
                lastData_.elapsed() > cfg_.connect_timeout_ms)
                retry(QStringLiteral("no answer from caster %1 within %2 s")
                          .arg(casterName(cfg_.request))
                          .arg(cfg_.connect_timeout_ms / 1000.0));
            else if (state_ == State::Streaming && lastData_.elapsed() > cfg_.data_timeout_ms)
                retry(QStringLiteral("no data from %1/%2 for %3 s")
                          .arg(casterName(cfg_.request), QString::fromStdString(cfg_.request.mountpoint))
                          .arg(cfg_.data_timeout_ms / 1000.0));
        });
        diagTimer_ = new QTimer(this);
        diagTimer_->setInterval(cfg_.diagnostics_interval_ms);
        connect(diagTimer_, &QTimer::timeout, this, [this] {
            QJsonObject o = rtcmDiagnosticsJson(diag_, nowS());
            o.insert(QStringLiteral("connections"), connections_.load());
            o.insert(QStringLiteral("reconnects"), reconnects_.load());
            if (!lastError_.isEmpty())
                o.insert(QStringLiteral("last_error"), lastError_);
            emit diagnosticsUpdated(o);
        });
    }
    failedAttempts_ = 0;
    watchdog_->start();
    diagTimer_->start();
    connectToCaster();
}

void NtripClient::stop()
{
    dropSocket();
    if (retryTimer_) {
        retryTimer_->stop();
        ggaTimer_->stop();
        watchdog_->stop();
        diagTimer_->stop();
    }
    if (state_ != State::Failed)
        setState(State::Stopped, QStringLiteral("stopped"));
}

void NtripClient::setRoverPosition(double lat_deg, double lon_deg, double height_m)
{
    const bool first = !cfg_.rover;
    cfg_.rover = Geodetic{lat_deg, lon_deg, height_m};
    diag_.setRobotPosition(lat_deg, lon_deg, height_m);
    // A stream that started before the rover's first fix gets its GGA from now on.
    if (first && state_ == State::Streaming && ggaTimer_ && !ggaTimer_->isActive()) {
        sendGga();
        ggaTimer_->start(cfg_.gga_interval_ms);
    }
}

void NtripClient::setState(State s, const QString& message)
{
    state_ = s;
    emit stateChanged(s, message);
}

void NtripClient::dropSocket()
{
    if (!socket_)
        return;
    QTcpSocket* s = socket_;
    socket_ = nullptr;
    s->disconnect(this);
    s->abort();
    s->deleteLater();
}

void NtripClient::connectToCaster()
{
    dropSocket();
    header_.clear();
    sourceTable_.clear();
    reply_ = NtripReply{};
    chunked_ = ChunkedDecoder{};
    // A new connection starts mid-stream; the diagnostics' splitter resynchronises on its own
    // (a partial frame left from the old connection fails its CRC and is skipped byte by byte).
    framesThisConnection_ = false;
    socket_ = new QTcpSocket(this);
    connect(socket_, &QTcpSocket::connected, this, &NtripClient::onConnected);
    connect(socket_, &QTcpSocket::readyRead, this, &NtripClient::onReadyRead);
    connect(socket_, &QTcpSocket::disconnected, this, &NtripClient::onDisconnected);
    connect(socket_, &QTcpSocket::errorOccurred, this, &NtripClient::onSocketError);
    lastData_.start();
    setState(State::Connecting, QStringLiteral("connecting to %1").arg(casterName(cfg_.request)));
    socket_->connectToHost(QString::fromStdString(cfg_.request.host), cfg_.request.port);
}

void NtripClient::onConnected()
{
    NtripRequest r = cfg_.request;
    if (cfg_.rover && r.version >= 2 && !r.mountpoint.empty())
        r.gga = makeGga(cfg_.rover->lat_deg, cfg_.rover->lon_deg, cfg_.rover->height_m,
                        QDateTime::currentDateTimeUtc().time().msecsSinceStartOfDay());
    socket_->write(QByteArray::fromStdString(buildNtripRequest(r)));
    lastData_.start();
    setState(State::AwaitingReply, QStringLiteral("connected to %1, request sent").arg(casterName(cfg_.request)));
}

void NtripClient::onReadyRead()
{
    if (!socket_)
        return;
    const QByteArray bytes = socket_->readAll();
    if (bytes.isEmpty())
        return;
    lastData_.start();
    if (state_ == State::AwaitingReply) {
        header_ += bytes;
        handleHeader();
    } else if (state_ == State::Streaming || state_ == State::ReadingSourceTable) {
        handleBody(bytes);
    }
}

void NtripClient::handleHeader()
{
    reply_ = parseNtripReply(std::string_view(header_.constData(), static_cast<std::size_t>(header_.size())));
    if (reply_.kind == NtripReplyKind::Incomplete) {
        if (static_cast<std::size_t>(header_.size()) > cfg_.max_header_bytes)
            retry(QStringLiteral("caster %1 sent a reply header longer than %2 bytes")
                      .arg(casterName(cfg_.request))
                      .arg(cfg_.max_header_bytes));
        return;
    }
    const QString where = casterName(cfg_.request) + QLatin1Char('/') + QString::fromStdString(cfg_.request.mountpoint);
    const QByteArray body = header_.mid(static_cast<qsizetype>(reply_.header_bytes));
    header_.clear();
    switch (reply_.kind) {
    case NtripReplyKind::Stream:
        if (cfg_.request.mountpoint.empty()) {
            fail(QStringLiteral("caster %1 sent a stream although the source table was asked for").arg(where));
            return;
        }
        ++connections_;
        setState(State::Streaming, QString::fromStdString(reply_.message) + QStringLiteral(" from ") + where);
        if (cfg_.rover) {
            sendGga(); // v1 casters learn the position only from the stream
            ggaTimer_->start(cfg_.gga_interval_ms);
        }
        if (!body.isEmpty())
            handleBody(body);
        return;
    case NtripReplyKind::SourceTable:
        setState(State::ReadingSourceTable, QStringLiteral("reading the source table of %1").arg(casterName(cfg_.request)));
        if (!body.isEmpty())
            handleBody(body);
        return;
    case NtripReplyKind::Unauthorized:
        fail(QStringLiteral("%1: %2 (user '%3')")
                 .arg(where, QString::fromStdString(reply_.message), QString::fromStdString(cfg_.request.user)));
        return;
    case NtripReplyKind::NotFound:
        fail(where + QStringLiteral(": ") + QString::fromStdString(reply_.message));
        return;
    case NtripReplyKind::Error:
    case NtripReplyKind::Incomplete:
        retry(where + QStringLiteral(": ") + QString::fromStdString(reply_.message));
        return;
    }
}

void NtripClient::handleBody(const QByteArray& bytes)
{
    QByteArray data = bytes;
    if (reply_.chunked) {
        std::string out;
        if (!chunked_.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), out)) {
            retry(QStringLiteral("caster %1: broken chunked transfer (%2)")
                      .arg(casterName(cfg_.request), QString::fromStdString(chunked_.error())));
            return;
        }
        data = QByteArray::fromStdString(out);
    }
    if (state_ == State::ReadingSourceTable) {
        sourceTable_ += data;
        if (static_cast<std::size_t>(sourceTable_.size()) > cfg_.max_sourcetable_bytes) {
            fail(QStringLiteral("source table of %1 is larger than %2 bytes")
                     .arg(casterName(cfg_.request))
                     .arg(cfg_.max_sourcetable_bytes));
            return;
        }
        const bool complete = (reply_.content_length && static_cast<std::size_t>(sourceTable_.size()) >= *reply_.content_length) ||
            (reply_.chunked && chunked_.finished()) || sourceTable_.contains("ENDSOURCETABLE");
        if (complete)
            finishSourceTable();
        return;
    }
    if (reply_.chunked && chunked_.finished()) {
        handleStreamBytes(data);
        retry(QStringLiteral("caster %1 ended the stream").arg(casterName(cfg_.request)));
        return;
    }
    handleStreamBytes(data);
}

void NtripClient::handleStreamBytes(const QByteArray& bytes)
{
    if (bytes.isEmpty())
        return;
    emit streamData(bytes);
    const double now = nowS();
    for (const GnssFrame& f : diag_.addBytes(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), now)) {
        if (!framesThisConnection_) {
            framesThisConnection_ = true;
            failedAttempts_ = 0; // a working stream resets the backoff
        }
        emit rtcmFrame(QByteArray::fromStdString(f.bytes));
    }
}

void NtripClient::finishSourceTable()
{
    const QByteArray text = sourceTable_;
    sourceTable_.clear();
    dropSocket();
    emit sourceTableReceived(text);
    if (cfg_.request.mountpoint.empty()) {
        setState(State::Stopped, QStringLiteral("source table received"));
        emit finished();
        return;
    }
    // A caster answers an unknown mountpoint with its source table (NTRIP 1 and most v2 casters).
    const SourceTable t = parseSourceTable(std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
    fail(QStringLiteral("mountpoint '%1' is not on caster %2; it offers: %3")
             .arg(QString::fromStdString(cfg_.request.mountpoint), casterName(cfg_.request), describeStreams(t)));
}

void NtripClient::sendGga()
{
    if (!socket_ || state_ != State::Streaming || !cfg_.rover)
        return;
    const std::string gga = makeGga(cfg_.rover->lat_deg, cfg_.rover->lon_deg, cfg_.rover->height_m,
                                    QDateTime::currentDateTimeUtc().time().msecsSinceStartOfDay());
    socket_->write(gga.data(), static_cast<qint64>(gga.size()));
}

void NtripClient::onDisconnected()
{
    if (state_ == State::AwaitingReply && !header_.isEmpty()) {
        // str2str answers a wrong password with a bare status line and closes at once.
        handleHeader();
        if (state_ != State::AwaitingReply)
            return;
    }
    if (state_ == State::ReadingSourceTable) {
        finishSourceTable();
        return;
    }
    if (state_ == State::Streaming || state_ == State::AwaitingReply || state_ == State::Connecting)
        retry(QStringLiteral("caster %1 closed the connection").arg(casterName(cfg_.request)));
}

void NtripClient::onSocketError()
{
    if (!socket_)
        return;
    if (socket_->error() == QAbstractSocket::RemoteHostClosedError) {
        onDisconnected();
        return;
    }
    if (state_ == State::Connecting || state_ == State::AwaitingReply || state_ == State::Streaming)
        retry(QStringLiteral("caster %1: %2").arg(casterName(cfg_.request), socket_->errorString()));
}

void NtripClient::retry(const QString& why)
{
    dropSocket();
    ggaTimer_->stop();
    lastError_ = why;
    diag_.setError(why.toStdString());
    emit problem(why);
    // 1 s, 2 s, 4 s ... capped, so a caster that is down is not hammered.
    const int shift = std::min(failedAttempts_, 16);
    const int delay = static_cast<int>(std::min<qint64>(cfg_.reconnect_max_ms, qint64{cfg_.reconnect_min_ms} << shift));
    ++failedAttempts_;
    ++reconnects_;
    setState(State::WaitingToRetry, QStringLiteral("%1; retrying in %2 s").arg(why).arg(delay / 1000.0));
    retryTimer_->start(delay);
}

void NtripClient::fail(const QString& why)
{
    dropSocket();
    retryTimer_->stop();
    ggaTimer_->stop();
    watchdog_->stop();
    lastError_ = why;
    diag_.setError(why.toStdString());
    setState(State::Failed, why);
    emit failed(why);
}

} // namespace parkbot::gnss
