#include "parkbot/comms/gnss/rtk_corrections_session.hpp"

#include "parkbot/comms/gnss/rtcm3.hpp"

#include <QThread>
#include <QTimer>

namespace parkbot::gnss {

void RtcmCrcScanner::feed(std::string_view bytes)
{
    buffer_.append(bytes);
    std::size_t i = 0;
    while (i < buffer_.size()) {
        if (static_cast<std::uint8_t>(buffer_[i]) != kRtcm3Preamble) {
            ++i;
            continue;
        }
        if (buffer_.size() - i < 3)
            break; // the length is not here yet
        const auto* p = reinterpret_cast<const std::uint8_t*>(buffer_.data() + i);
        if ((p[1] & 0xFC) != 0) { // reserved bits set: not a frame start
            ++i;
            continue;
        }
        const std::size_t len = (static_cast<std::size_t>(p[1] & 0x03) << 8) | p[2];
        if (buffer_.size() - i < len + 6)
            break; // wait for the whole frame
        const std::uint32_t want = (static_cast<std::uint32_t>(p[3 + len]) << 16) | (static_cast<std::uint32_t>(p[4 + len]) << 8)
                                 | p[5 + len];
        if (crc24q({p, len + 3}) == want) {
            i += len + 6;
            continue;
        }
        // Only a candidate whose header names a real message number counts: a stray 0xD3 inside
        // a corrupted frame is garbage, not a second CRC error.
        const auto type = rtcm3MessageType({p + 3, len});
        if (type && ((*type >= 1001 && *type <= 1300) || (*type >= 4001 && *type <= 4095))) {
            ++total_;
            ++byType_[*type];
        }
        ++i; // the real frame may start inside this one
    }
    buffer_.erase(0, i);
    if (buffer_.size() > 4 * (kRtcm3MaxPayload + 6)) // never grows without bound on garbage
        buffer_.erase(0, buffer_.size() - (kRtcm3MaxPayload + 6));
}

RtkCorrectionsSession::RtkCorrectionsSession(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<parkbot::gnss::SourceTable>();
    clock_.start();
    worker_ = new QThread(this);
    worker_->setObjectName(QStringLiteral("ntrip"));
    worker_->start();
    tick_ = new QTimer(this);
    tick_->setInterval(1000);
    connect(tick_, &QTimer::timeout, this, &RtkCorrectionsSession::onTick);
    sourceTableTimer_ = new QTimer(this);
    sourceTableTimer_->setSingleShot(true);
    connect(sourceTableTimer_, &QTimer::timeout, this, [this] {
        stopClient(tableClient_);
        emit sourceTableFailed(QStringLiteral("no source table from %1:%2 within %3 s")
                                   .arg(settings_.host)
                                   .arg(settings_.port)
                                   .arg(settings_.sourceTableTimeout_ms / 1000.0));
    });
}

RtkCorrectionsSession::~RtkCorrectionsSession()
{
    stopClient(client_);
    stopClient(tableClient_);
    worker_->quit();
    worker_->wait();
}

NtripClientConfig RtkCorrectionsSession::configFor(const Settings& s, const QString& mountpoint) const
{
    NtripClientConfig c;
    c.request.host = s.host.toStdString();
    c.request.port = s.port;
    c.request.mountpoint = mountpoint.toStdString();
    c.request.user = s.user.toStdString();
    c.request.password = s.password.toStdString();
    c.request.version = s.ntripVersion;
    c.reconnect_min_ms = s.reconnectMin_ms;
    c.reconnect_max_ms = s.reconnectMax_ms;
    if (s.sendGga)
        c.rover = rover_;
    return c;
}

void RtkCorrectionsSession::stopClient(QPointer<NtripClient>& client)
{
    if (!client)
        return;
    NtripClient* c = client.data();
    client.clear();
    disconnect(c, nullptr, this, nullptr);
    // Stopped on its own thread (its socket lives there), then deleted there.
    QMetaObject::invokeMethod(c, &NtripClient::stop, Qt::BlockingQueuedConnection);
    c->deleteLater();
}

void RtkCorrectionsSession::fetchSourceTable(const Settings& settings)
{
    stopClient(tableClient_);
    if (settings.host.trimmed().isEmpty()) {
        emit sourceTableFailed(QStringLiteral("no caster host given"));
        return;
    }
    settings_.host = settings.host;
    settings_.port = settings.port;
    settings_.sourceTableTimeout_ms = settings.sourceTableTimeout_ms;
    auto* c = new NtripClient(configFor(settings, QString()));
    c->moveToThread(worker_);
    tableClient_ = c;
    connect(c, &NtripClient::sourceTableReceived, this, [this](const QByteArray& text) {
        sourceTableTimer_->stop();
        stopClient(tableClient_);
        const SourceTable t = parseSourceTable(std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
        emit sourceTableReady(t);
    });
    connect(c, &NtripClient::failed, this, [this](const QString& why) {
        sourceTableTimer_->stop();
        stopClient(tableClient_);
        emit sourceTableFailed(why);
    });
    sourceTableTimer_->start(settings.sourceTableTimeout_ms);
    QMetaObject::invokeMethod(c, &NtripClient::start, Qt::QueuedConnection);
}

void RtkCorrectionsSession::start(const Settings& settings)
{
    stop();
    if (settings.mountpoint.trimmed().isEmpty()) {
        emit problem(QStringLiteral("choose a mountpoint first (fetch the caster's source table)"));
        return;
    }
    if (settings.host.trimmed().isEmpty()) {
        emit problem(QStringLiteral("no caster host given"));
        return;
    }
    settings_ = settings;
    diag_ = RtcmDiagnostics();
    if (rover_)
        diag_.setRobotPosition(rover_->lat_deg, rover_->lon_deg, rover_->height_m);
    crc_ = RtcmCrcScanner();
    relayedBytes_ = relayedMessages_ = 0;
    lastFrame_s_ = -1;
    alarm_ = CorrectionsAlarm(settings.alarm);
    alarm_.arm(now_s());

    auto* c = new NtripClient(configFor(settings, settings.mountpoint.trimmed()));
    c->moveToThread(worker_);
    client_ = c;
    connect(c, &NtripClient::rtcmFrame, this, &RtkCorrectionsSession::onFrame);
    connect(c, &NtripClient::streamData, this,
            [this](const QByteArray& b) { crc_.feed(std::string_view(b.constData(), static_cast<std::size_t>(b.size()))); });
    connect(c, &NtripClient::stateChanged, this, [this](NtripClient::State s, const QString& text) {
        switch (s) {
        case NtripClient::State::Connecting:
        case NtripClient::State::AwaitingReply: setPhase(Phase::Connecting, text); break;
        case NtripClient::State::Streaming: setPhase(Phase::Streaming, text); break;
        case NtripClient::State::WaitingToRetry: setPhase(Phase::Retrying, text); break;
        case NtripClient::State::Failed: setPhase(Phase::Failed, text); break;
        default: break;
        }
    });
    connect(c, &NtripClient::problem, this, &RtkCorrectionsSession::problem);
    connect(c, &NtripClient::failed, this, [this](const QString& why) {
        alarm_.disarm(); // a refused login is its own visible failure, not an outage to debounce
        emit alarmChanged(false, QString());
        emit problem(why);
    });
    tick_->start();
    QMetaObject::invokeMethod(c, &NtripClient::start, Qt::QueuedConnection);
}

void RtkCorrectionsSession::stop()
{
    const bool wasRunning = running();
    stopClient(client_);
    tick_->stop();
    const bool wasRaised = alarm_.raised();
    alarm_.disarm();
    if (wasRaised)
        emit alarmChanged(false, QString());
    if (wasRunning)
        setPhase(Phase::Idle, QStringLiteral("disconnected"));
}

void RtkCorrectionsSession::setRoverPosition(double lat_deg, double lon_deg, double height_m)
{
    rover_ = Geodetic{lat_deg, lon_deg, height_m};
    diag_.setRobotPosition(lat_deg, lon_deg, height_m);
    if (client_ && settings_.sendGga)
        QMetaObject::invokeMethod(client_.data(), [c = client_.data(), lat_deg, lon_deg, height_m] {
            c->setRoverPosition(lat_deg, lon_deg, height_m);
        }, Qt::QueuedConnection);
}

void RtkCorrectionsSession::onFrame(const QByteArray& frame)
{
    const double t = now_s();
    diag_.addFrame(std::string_view(frame.constData(), static_cast<std::size_t>(frame.size())), t);
    relayedBytes_ += static_cast<std::uint64_t>(frame.size());
    ++relayedMessages_;
    lastFrame_s_ = t;
    alarm_.onData(t);
    emit corrections(frame);
}

void RtkCorrectionsSession::onTick()
{
    const double t = now_s();
    if (alarm_.update(t)) {
        if (alarm_.raised())
            emit alarmChanged(true, QStringLiteral("no corrections for %1 s").arg(alarm_.silence_s(t), 0, 'f', 0));
        else
            emit alarmChanged(false, QStringLiteral("corrections steady again"));
    }
    emit updated();
}

void RtkCorrectionsSession::setPhase(Phase phase, const QString& text)
{
    phase_ = phase;
    phaseText_ = text;
    emit phaseChanged(phase, text);
}

std::vector<RtcmMessageRow> RtkCorrectionsSession::messageRows() const
{
    const double t = now_s();
    std::map<int, RtcmMessageRow> rows;
    for (const auto& [type, stats] : diag_.types()) {
        RtcmMessageRow& r = rows[type];
        r.type = type;
        r.count = stats.count;
        r.rate_hz = diag_.rate_hz(type, t);
        r.age_s = diag_.age_s(type, t);
    }
    for (const auto& [type, n] : crc_.byType()) {
        RtcmMessageRow& r = rows[type];
        r.type = type;
        r.crcErrors = n;
    }
    std::vector<RtcmMessageRow> out;
    out.reserve(rows.size());
    for (const auto& [type, r] : rows)
        out.push_back(r);
    return out;
}

double RtkCorrectionsSession::relayedBytesPerSecond() const
{
    return diag_.bytesPerSecond(now_s());
}

std::optional<double> RtkCorrectionsSession::correctionAge_s() const
{
    if (lastFrame_s_ < 0)
        return std::nullopt;
    return now_s() - lastFrame_s_;
}

} // namespace parkbot::gnss
