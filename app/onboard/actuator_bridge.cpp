#include "actuator_bridge.hpp"

#include "parkbot/core/error.hpp"

#include <QSerialPort>

#include <cmath>

namespace parkbot::onboard {

namespace {

bool isZero(const autonomy::DriveCommand& c) { return c.speed_mps == 0.0 && c.yawRate_radps == 0.0; }

} // namespace

ActuatorBridge::ActuatorBridge(comms::LinkUrl url, std::function<double()> clock_s, BridgeTiming timing, QObject* parent)
    : QObject(parent)
    , url_(std::move(url))
    , clock_(std::move(clock_s))
    , timing_(timing)
{
    driveTimer_.setInterval(timing_.driveInterval_ms);
    connect(&driveTimer_, &QTimer::timeout, this, &ActuatorBridge::driveTick);
    serviceTimer_.setInterval(std::min(timing_.resend_ms, 100));
    connect(&serviceTimer_, &QTimer::timeout, this, &ActuatorBridge::serviceTick);
}

ActuatorBridge::~ActuatorBridge() = default;

QString ActuatorBridge::describe() const { return QStringLiteral("actuator bridge ") + QString::fromStdString(url_.toString()); }

void ActuatorBridge::open()
{
    if (url_.scheme != comms::LinkUrl::Scheme::Serial)
        throw Error(describe().toStdString() + ": the bridge is on a serial port (serial:///dev/ttyUSB1?baud=115200)");
    port_ = new QSerialPort(QString::fromStdString(url_.device), this);
    port_->setBaudRate(static_cast<qint32>(url_.baud));
    port_->setDataBits(QSerialPort::Data8);
    port_->setParity(QSerialPort::NoParity);
    port_->setStopBits(QSerialPort::OneStop);
    port_->setFlowControl(QSerialPort::NoFlowControl);
    if (!port_->open(QIODevice::ReadWrite)) {
        const std::string why = port_->errorString().toStdString();
        delete port_;
        port_ = nullptr;
        throw Error(describe().toStdString() + ": cannot open (" + why + ")");
    }
    connect(port_, &QSerialPort::readyRead, this, &ActuatorBridge::onBytes);
    connect(port_, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
        if (e != QSerialPort::NoError && e != QSerialPort::TimeoutError)
            emit problem(describe() + QStringLiteral(": ") + port_->errorString());
    });
    lastHeard_ms_ = now_ms();
    driveTimer_.start();
    serviceTimer_.start();
    serviceTick(); // first PING now: a bridge that answers is known within one round trip
}

void ActuatorBridge::setDrive(const autonomy::DriveCommand& command)
{
    const autonomy::DriveCommand c = eStopped_ ? autonomy::DriveCommand{} : command;
    const bool stopping = isZero(c) && !isZero(setpoint_);
    setpoint_ = c;
    if (!isZero(c))
        stopLinesLeft_ = timing_.stopLines;
    if (stopping)
        driveTick(); // a stop goes out now, not at the next tick
}

void ActuatorBridge::setEStop(bool engaged)
{
    if (engaged == eStopped_)
        return;
    eStopped_ = engaged;
    if (engaged)
        setDrive({});
    // A newer e-stop state replaces any older one still waiting for its ACK.
    for (auto it = pending_.begin(); it != pending_.end();)
        it = it->first.first == "ESTP" ? pending_.erase(it) : std::next(it);
    const std::uint16_t id = nextId_++;
    sendAcked(bridge::EStop{id, engaged}, id, true);
}

void ActuatorBridge::setBrush(bool on)
{
    const std::uint16_t id = nextId_++;
    sendAcked(bridge::Brush{id, on}, id, false);
}

void ActuatorBridge::start(double t_s, Point2 /*target_m: the rake works the patch under the camera*/)
{
    Cycle c;
    c.id = nextId_++;
    c.started_s = t_s;
    cycle_ = c;
    sendAcked(bridge::RakeStart{c.id}, c.id, false);
}

std::optional<autonomy::PickupOutcome> ActuatorBridge::poll(double t_s)
{
    if (!cycle_)
        return autonomy::PickupOutcome{false, "actuator bridge: no rake cycle was started"};
    if (!cycle_->outcome && t_s - cycle_->started_s > timing_.rakeTimeout_s)
        cycle_->outcome = autonomy::PickupOutcome{
            false, "actuator bridge: no rake result within " + std::to_string(int(timing_.rakeTimeout_s)) + " s"};
    if (!cycle_->outcome)
        return std::nullopt;
    auto outcome = cycle_->outcome;
    cycle_.reset();
    return outcome;
}

void ActuatorBridge::send(const bridge::Message& m)
{
    if (!port_ || !port_->isOpen())
        return;
    const std::string line = bridge::format(m);
    port_->write(line.data(), static_cast<qint64>(line.size()));
}

void ActuatorBridge::sendAcked(const bridge::Message& m, std::uint16_t id, bool unlimited)
{
    Pending p;
    p.line = bridge::format(m);
    p.sends = 1;
    p.lastSent_ms = now_ms();
    p.unlimited = unlimited;
    pending_[{std::string(bridge::typeName(m)), id}] = p;
    if (port_ && port_->isOpen())
        port_->write(p.line.data(), static_cast<qint64>(p.line.size()));
}

void ActuatorBridge::driveTick()
{
    if (isZero(setpoint_)) {
        if (stopLinesLeft_ <= 0)
            return; // holding: the stream pauses and the bridge's watchdog keeps the motors off
        --stopLinesLeft_;
    }
    send(bridge::Drive{driveSeq_++, setpoint_.speed_mps, setpoint_.yawRate_radps});
}

void ActuatorBridge::serviceTick()
{
    const qint64 now = now_ms();
    if (now - lastPing_ms_ >= timing_.ping_ms) {
        lastPing_ms_ = now;
        send(bridge::Ping{nextId_++});
    }
    for (auto it = pending_.begin(); it != pending_.end();) {
        Pending& p = it->second;
        if (now - p.lastSent_ms < timing_.resend_ms) {
            ++it;
            continue;
        }
        if (!p.unlimited && p.sends >= timing_.maxSends) {
            const auto [type, id] = it->first;
            emit problem(describe() + QStringLiteral(": no ACK for %1 %2 after %3 sends")
                                          .arg(QString::fromStdString(type))
                                          .arg(id)
                                          .arg(p.sends));
            if (type == "RAKE" && cycle_ && cycle_->id == id && !cycle_->outcome)
                cycle_->outcome = autonomy::PickupOutcome{false, "actuator bridge did not acknowledge the rake cycle"};
            it = pending_.erase(it);
            continue;
        }
        ++p.sends;
        p.lastSent_ms = now;
        if (port_ && port_->isOpen())
            port_->write(p.line.data(), static_cast<qint64>(p.line.size()));
        ++it;
    }
    const bool silentNow = now - lastHeard_ms_ > timing_.silentAfter_ms;
    if (silentNow != silent_) {
        silent_ = silentNow;
        emit problem(silent_ ? describe() + QStringLiteral(": silent for %1 s (no odometry, no PONG)").arg(timing_.silentAfter_ms / 1000.0)
                             : describe() + QStringLiteral(": talking again"));
    }
    if (refusedSinceReport_ > 0 && now - lastRefusalReport_ms_ >= 1000) {
        emit problem(describe() + QStringLiteral(": %1 more lines refused").arg(refusedSinceReport_));
        refusedSinceReport_ = 0;
        lastRefusalReport_ms_ = now;
    }
}

void ActuatorBridge::onBytes()
{
    const QByteArray bytes = port_->readAll();
    const qint64 now = now_ms();
    for (const bridge::Decoded& d : decoder_.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())))) {
        if (!d.ok()) {
            // A noisy line must not flood the station: the first refusal a second is told in full.
            if (now - lastRefusalReport_ms_ >= 1000) {
                lastRefusalReport_ms_ = now;
                emit problem(describe() + QStringLiteral(": refused ") + QString::fromStdString(d.error));
            } else {
                ++refusedSinceReport_;
            }
            continue;
        }
        lastHeard_ms_ = now;
        handle(d.message);
    }
}

void ActuatorBridge::handle(const bridge::Message& m)
{
    const double t = clock_();
    if (const auto* o = std::get_if<bridge::Odometry>(&m)) {
        if (!lastOdo_) {
            lastOdo_ = *o;
            return;
        }
        // Unsigned / two's-complement differences: the counters may wrap.
        const std::uint32_t dt_ms = o->t_ms - lastOdo_->t_ms;
        if (dt_ms == 0 || dt_ms >= 0x80000000u)
            return; // a repeated or older line says nothing new (and must not move the baseline)
        if (dt_ms <= 2000) {
            // Lost lines in between still count: the counters are cumulative.
            const auto dl = static_cast<std::int32_t>(static_cast<std::uint32_t>(o->left_mm) -
                                                      static_cast<std::uint32_t>(lastOdo_->left_mm));
            const auto dr = static_cast<std::int32_t>(static_cast<std::uint32_t>(o->right_mm) -
                                                      static_cast<std::uint32_t>(lastOdo_->right_mm));
            emit odometry(localization::OdometrySample{t, dl * 1e-3, dr * 1e-3, dt_ms * 1e-3});
        }
        lastOdo_ = *o; // after a long gap (or a bridge restart) the counting starts again here
    } else if (const auto* g = std::get_if<bridge::Gyro>(&m)) {
        emit gyro(localization::GyroSample{t, g->yawRate_radps});
    } else if (const auto* b = std::get_if<bridge::Battery>(&m)) {
        emit battery(b->percent, b->voltage_V);
    } else if (const auto* r = std::get_if<bridge::RakeResult>(&m)) {
        send(bridge::Ack{"RAKR", r->id}); // every copy is acknowledged: the bridge repeats until it hears one
        if (cycle_ && cycle_->id == r->id && !cycle_->outcome)
            cycle_->outcome = autonomy::PickupOutcome{r->success, r->detail};
    } else if (const auto* btn = std::get_if<bridge::EStopButton>(&m)) {
        send(bridge::Ack{"BTN", btn->id});
        if (lastButton_ != btn->id) {
            lastButton_ = btn->id;
            emit eStopPressed();
        }
    } else if (const auto* f = std::get_if<bridge::Fault>(&m)) {
        emit fault(QString::fromStdString(f->code), QString::fromStdString(f->text));
    } else if (const auto* a = std::get_if<bridge::Ack>(&m)) {
        pending_.erase({a->type, a->id});
    } else if (std::holds_alternative<bridge::Pong>(m)) {
        // liveness only (lastHeard_ms_)
    } else {
        emit problem(describe() + QStringLiteral(": unexpected %1 from the bridge (a robot-to-bridge message)")
                                      .arg(QString::fromLatin1(bridge::typeName(m).data(), qsizetype(bridge::typeName(m).size()))));
    }
}

} // namespace parkbot::onboard
