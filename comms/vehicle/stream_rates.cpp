#include "parkbot/comms/vehicle/stream_rates.hpp"

namespace parkbot::comms::vehicle {

void StreamRates::setDefault(std::uint32_t msgid, std::int64_t interval_us)
{
    Stream& s = streams_[msgid];
    s.default_us = interval_us;
    s.current_us = interval_us;
}

bool StreamRates::request(std::uint32_t msgid, std::int64_t interval_us)
{
    const auto it = streams_.find(msgid);
    if (it == streams_.end() || interval_us < -1)
        return false;
    it->second.current_us = interval_us == 0 ? it->second.default_us : interval_us;
    return true;
}

std::int64_t StreamRates::interval_us(std::uint32_t msgid) const
{
    const auto it = streams_.find(msgid);
    return it == streams_.end() ? -1 : it->second.current_us;
}

bool StreamRates::due(std::uint32_t msgid, double now_s)
{
    const auto it = streams_.find(msgid);
    if (it == streams_.end() || it->second.current_us < 0)
        return false;
    Stream& s = it->second;
    if (now_s - s.last_s < static_cast<double>(s.current_us) * 1e-6)
        return false;
    // Keep the cadence (no drift from late calls) unless we fell a whole period behind.
    const double period = static_cast<double>(s.current_us) * 1e-6;
    s.last_s = (now_s - s.last_s < 2 * period) ? s.last_s + period : now_s;
    return true;
}

} // namespace parkbot::comms::vehicle
