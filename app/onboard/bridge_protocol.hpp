#pragma once
// The actuator bridge's line protocol (docs/hardware.md): ASCII lines "$TYPE,field,...*hh\r\n"
// between the robot and the motor / rake microcontroller, hh being the XOR of the bytes between
// '$' and '*' in two upper-case hex digits, as in NMEA 0183. Pure C++ (no Qt, no I/O): a decoder
// that turns bytes as they arrive into checked messages, and a formatter for every message. The
// serial-port side is actuator_bridge.hpp.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace parkbot::onboard::bridge {

/// Longest line accepted, from '$' to the checksum's last digit (CR LF not counted).
inline constexpr std::size_t kMaxLineBytes = 96;

// --- robot -> bridge ------------------------------------------------------------------------
/// DRV: the drive setpoint; the bridge stops the motors when none arrives for its watchdog time.
struct Drive {
    std::uint16_t seq = 0;       ///< wraps at 65536; lets the bridge count lost lines
    double speed_mps = 0.0;      ///< forward, |v| <= 5
    double yawRate_radps = 0.0;  ///< counter-clockwise positive, |w| <= 10
};
/// RAKE: start one rake cycle (acknowledged, answered by RakeResult with the same id).
struct RakeStart {
    std::uint16_t id = 0;
};
/// BRSH: brush motor on / off (acknowledged).
struct Brush {
    std::uint16_t id = 0;
    bool on = false;
};
/// ESTP: e-stop engaged (motors off and latched) or released (acknowledged).
struct EStop {
    std::uint16_t id = 0;
    bool engaged = false;
};
/// PING: the bridge answers PONG with the same id.
struct Ping {
    std::uint16_t id = 0;
};

// --- both directions ------------------------------------------------------------------------
/// ACK: "I got your TYPE line with this id" (bridge: RAKE/BRSH/ESTP; robot: RAKR/BTN).
struct Ack {
    std::string type; ///< the acknowledged message's type, e.g. "RAKE"
    std::uint16_t id = 0;
};

// --- bridge -> robot ------------------------------------------------------------------------
/// ODO: cumulative wheel distances (signed, wrapping at 2^31 mm) at the bridge's clock.
struct Odometry {
    std::uint32_t t_ms = 0;     ///< bridge milliseconds (wraps at 2^32)
    std::int32_t left_mm = 0;
    std::int32_t right_mm = 0;
};
/// GYR: the bridge's gyro, z axis (up).
struct Gyro {
    std::uint32_t t_ms = 0;
    double yawRate_radps = 0.0; ///< counter-clockwise positive, |w| <= 35
};
/// BAT: the battery.
struct Battery {
    double voltage_V = 0.0;     ///< 0 .. 100
    double percent = 0.0;       ///< remaining charge, 0 .. 100
};
/// RAKR: the result of rake cycle `id` (repeated until the robot acknowledges it).
struct RakeResult {
    std::uint16_t id = 0;
    bool success = false;
    std::string detail; ///< e.g. "bin sensor: item", "jammed" (no '$', '*', CR, LF)
};
/// BTN: the e-stop button on the robot was pressed (repeated until acknowledged).
struct EStopButton {
    std::uint16_t id = 0;
};
/// FLT: a fault, e.g. FLT,MOTOR_L,overcurrent 14.2 A.
struct Fault {
    std::string code;   ///< upper-case letters, digits, '_' (1..16)
    std::string text;
};
/// PONG: the answer to PING.
struct Pong {
    std::uint16_t id = 0;
};

using Message =
    std::variant<Drive, RakeStart, Brush, EStop, Ping, Ack, Odometry, Gyro, Battery, RakeResult, EStopButton, Fault, Pong>;

/// "DRV", "RAKE", ... (the TYPE field).
std::string_view typeName(const Message& m);
/// The whole line, "$...*hh\r\n". Free text (RAKR detail, FLT text) is made safe ('$', '*', CR,
/// LF and non-printable bytes become '?') and cut so the line fits kMaxLineBytes.
std::string format(const Message& m);
/// XOR of the bytes (as NMEA 0183).
std::uint8_t checksum(std::string_view body);

/// One line out of the decoder: a message, or the reason it was refused.
struct Decoded {
    /// Framing or checksum (the bytes are damaged), content (a good line saying something invalid),
    /// or longer than kMaxLineBytes.
    enum class Refusal { None, Checksum, Content, Overlong };
    bool ok() const { return refusal == Refusal::None; }
    Message message;
    Refusal refusal = Refusal::None;
    std::string error; ///< what is wrong, quoting the line: "'$DRV,1,x,0*3A': speed_mps 'x' is not a number"
};

struct DecoderStats {
    std::uint64_t lines = 0;          ///< good lines
    std::uint64_t checksumErrors = 0; ///< no, malformed or wrong checksum
    std::uint64_t malformed = 0;      ///< good checksum, bad content (type, field count, numbers, ranges)
    std::uint64_t overlong = 0;       ///< longer than kMaxLineBytes: dropped up to the next line end
    std::uint64_t noiseBytes = 0;     ///< bytes outside any line (before a '$')
};

/// Bytes in, lines out. Lines may arrive split across any number of feeds; a '$' inside a line
/// starts a new one (the cut line is reported); CR before LF is optional.
class LineDecoder {
public:
    std::vector<Decoded> feed(std::string_view bytes);
    const DecoderStats& stats() const { return stats_; }

private:
    void endLine(std::vector<Decoded>& out);

    std::string line_;
    bool inLine_ = false;
    bool dropping_ = false; ///< an overlong line is being skipped
    DecoderStats stats_;
};

/// Parses one line without its CR LF ("$...*hh"); throws nothing: the error says what is wrong.
Decoded decodeLine(std::string_view line);

} // namespace parkbot::onboard::bridge
