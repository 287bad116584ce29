#pragma once
// COMMAND_LONG / COMMAND_ACK, sending side (the station). Every command ends with exactly
// one outcome for the caller: acked (with its MAV_RESULT), or timed out after maxAttempts.
// An unanswered command is resent every ackTimeout_ms with an incrementing `confirmation`
// (the receiver uses it to execute a resend only once); MAV_RESULT_IN_PROGRESS stops the
// resends and waits up to inProgressTimeout_ms for the final ack. One command per command
// number is in flight per target at a time (acks carry only the number); others queue, and
// the next one with the same number starts only ackTimeout_ms after the previous one's last
// transmission, so a late ack of the previous one cannot complete it.
//
// Defaults: 200 ms x 15 attempts, so a command survives 14 lost round trips within 3 s
// (at 30% loss each way a round trip fails with p = 1 - 0.7^2 = 0.51; 0.51^15 = 4e-5, i.e.
// ~0.04 of 1000 commands unanswered; 250 ms x 12 left 3e-4, too close to the 0.1% target).
// 200 ms is several round trips of a SiK radio at 57,600 baud.

#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <deque>
#include <functional>
#include <map>

class QTimer;

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::comms::vehicle {

struct CommandOutcome {
    std::uint16_t command = 0;
    bool acked = false;             ///< false: no final ack before the attempts ran out
    MavResult result = MavResult::Failed;
    std::uint8_t progress = 0;      ///< last IN_PROGRESS percentage
    std::int32_t resultParam2 = 0;
    int attempts = 0;               ///< transmissions (1 = no resend)
    double elapsed_s = 0;           ///< from the first transmission to the outcome
    bool success() const { return acked && result == MavResult::Accepted; }
    /// One line for the operator: "command 400: accepted after 2 attempts (0.31 s)".
    QString describe() const;
};

class CommandSender : public QObject {
    Q_OBJECT
public:
    struct Options {
        int ackTimeout_ms = 200;
        int maxAttempts = 15;
        int inProgressTimeout_ms = 10000;
    };
    using Callback = std::function<void(const CommandOutcome&)>;

    CommandSender(link::MavlinkLink& link, std::uint8_t targetSystem, std::uint8_t targetComponent, Options options,
                  QObject* parent = nullptr);
    CommandSender(link::MavlinkLink& link, std::uint8_t targetSystem, std::uint8_t targetComponent, QObject* parent = nullptr)
        : CommandSender(link, targetSystem, targetComponent, Options{}, parent)
    {
    }

    /// Queues cmd (its target and confirmation fields are set here); returns its id.
    quint64 send(mavlink::msg::CommandLong cmd, Callback done = {});
    /// Convenience: command number and up to 7 parameters.
    quint64 send(std::uint16_t command, std::initializer_list<float> params, Callback done = {});

    int pending() const { return static_cast<int>(pending_.size()); }

signals:
    void progress(quint64 id, std::uint16_t command, int percent);
    void finished(quint64 id, const parkbot::comms::vehicle::CommandOutcome& outcome);
    /// Each transmission of a command (attempt 1 the first, 2.. the resends), for a display
    /// of retries while the command is pending.
    void transmitted(quint64 id, std::uint16_t command, int attempt);

private:
    struct Pending {
        mavlink::msg::CommandLong cmd;
        Callback done;
        bool inFlight = false;
        bool inProgress = false;
        int attempts = 0;
        std::uint8_t progress = 0;
        QElapsedTimer since;    ///< first transmission
        QElapsedTimer lastSent; ///< latest transmission (or latest IN_PROGRESS)
    };
    void onFrame(const mavlink::Frame& frame);
    void tick();
    void transmit(Pending& p);
    void startNext(std::uint16_t command);
    bool settling(std::uint16_t command);
    void complete(quint64 id, bool acked, MavResult result, std::int32_t param2);

    link::MavlinkLink& link_;
    std::uint8_t targetSystem_, targetComponent_;
    Options options_;
    QTimer* ticker_ = nullptr;
    quint64 nextId_ = 1;
    std::map<quint64, Pending> pending_;
    std::map<std::uint16_t, quint64> inFlight_;              ///< command number -> id
    std::map<std::uint16_t, std::deque<quint64>> waiting_;   ///< command number -> queued ids
    std::map<std::uint16_t, QElapsedTimer> settling_;        ///< command number -> last transmission of the finished one
};

} // namespace parkbot::comms::vehicle
