#include "parkbot/comms/mavlink/crc.hpp"

namespace parkbot::comms::mavlink {

std::uint16_t crcCalculate(const std::uint8_t* data, std::size_t n, std::uint16_t crc)
{
    for (std::size_t i = 0; i < n; ++i)
        crc = crcAccumulate(data[i], crc);
    return crc;
}

} // namespace parkbot::comms::mavlink
