// libFuzzer target: NMEA sentences, through the splitter and the epoch assembler.
#include "parkbot/comms/gnss/epoch_assembler.hpp"
#include "parkbot/comms/gnss/nmea.hpp"

#include <algorithm>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // The seeds are whole receiver logs: their first 16 KiB keep each run fast.
    size = std::min<std::size_t>(size, 16384);
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    (void)parkbot::gnss::parseNmea(text);
    // The same bytes as a stream: split into lines/frames and assembled into fixes.
    (void)parkbot::gnss::decodeGnssStream(text);
    return 0;
}
