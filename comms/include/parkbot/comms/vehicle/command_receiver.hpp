#pragma once
// COMMAND_LONG / COMMAND_ACK, receiving side (the robot). Each command number has a
// handler; its reply goes back as COMMAND_ACK. A command is executed once: a resend
// (confirmation > 0), a duplicated frame (same sequence number) or a late copy of a
// command executed in the last kRepeatWindow_ms is answered with the remembered reply and
// not executed again. Unknown command numbers are answered MAV_RESULT_UNSUPPORTED.
// A handler may answer InProgress and send the final result later through finish().
//
// Limit (MAVLink's, not ours): a deliberate repeat of the same command with the same
// parameters within the window, after the first one needed resends, counts as a copy.

#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"

#include <QElapsedTimer>
#include <QObject>

#include <array>
#include <deque>
#include <functional>
#include <map>

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::comms::vehicle {

struct CommandReply {
    MavResult result = MavResult::Accepted;
    std::uint8_t progress = 0; ///< percent, for InProgress
    std::int32_t resultParam2 = 0;
};

struct CommandSource {
    std::uint8_t sysid = 0;
    std::uint8_t compid = 0;
};

class CommandReceiver : public QObject {
    Q_OBJECT
public:
    static constexpr int kRepeatWindow_ms = 5000;
    static constexpr std::size_t kHistoryPerCommand = 8;
    using Handler = std::function<CommandReply(const mavlink::msg::CommandLong&, CommandSource)>;

    explicit CommandReceiver(link::MavlinkLink& link, QObject* parent = nullptr);

    void setHandler(std::uint16_t command, Handler handler) { handlers_[command] = std::move(handler); }
    /// Final ack of a command that was answered InProgress.
    void finish(CommandSource to, std::uint16_t command, CommandReply reply);

    quint64 executed() const { return executed_; }
    quint64 repeatsAnswered() const { return repeats_; }

signals:
    /// After a handler ran (not for repeats).
    void commandExecuted(std::uint16_t command, const parkbot::comms::vehicle::CommandReply& reply);

private:
    struct Seen {
        std::array<float, 7> params{};
        std::uint8_t confirmation = 0;
        std::uint8_t seq = 0; ///< frame sequence number of the executed copy
        CommandReply reply;
        QElapsedTimer when;
    };
    void onFrame(const mavlink::Frame& frame);
    void ack(CommandSource to, std::uint16_t command, const CommandReply& reply);
    Seen* findRepeat(std::deque<Seen>& history, const std::array<float, 7>& params, std::uint8_t confirmation,
                     std::uint8_t seq);

    link::MavlinkLink& link_;
    std::map<std::uint16_t, Handler> handlers_;
    std::map<std::uint32_t, std::deque<Seen>> history_; ///< sysid<<24 | compid<<16 | command
    quint64 executed_ = 0, repeats_ = 0;
};

} // namespace parkbot::comms::vehicle
