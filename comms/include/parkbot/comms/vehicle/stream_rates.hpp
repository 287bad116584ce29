#pragma once
// Telemetry stream rates on the robot, set by the station with MAV_CMD_SET_MESSAGE_INTERVAL
// (param1 message id, param2 interval in microseconds: -1 off, 0 back to the default) so
// the operator can fit telemetry into a 57,600 baud radio. Pure C++; times are seconds on
// any monotonic clock.

#include <cstdint>
#include <map>

namespace parkbot::comms::vehicle {

class StreamRates {
public:
    /// The robot's default interval for a message id (microseconds; -1 off).
    void setDefault(std::uint32_t msgid, std::int64_t interval_us);
    /// Applies a request; false (with nothing changed) for an id without a default
    /// (the robot does not produce it) or an interval below -1.
    bool request(std::uint32_t msgid, std::int64_t interval_us);
    /// Current interval, -1 when off or unknown.
    std::int64_t interval_us(std::uint32_t msgid) const;
    /// Whether msgid should go out now; when true, marks it sent at now_s.
    bool due(std::uint32_t msgid, double now_s);

private:
    struct Stream {
        std::int64_t default_us = -1;
        std::int64_t current_us = -1;
        double last_s = -1e300;
    };
    std::map<std::uint32_t, Stream> streams_;
};

} // namespace parkbot::comms::vehicle
