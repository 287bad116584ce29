// libFuzzer target: UBX NAV payload decoders and the splitter on binary input.
#include "parkbot/comms/gnss/epoch_assembler.hpp"
#include "parkbot/comms/gnss/ubx.hpp"

#include <algorithm>
#include <cstdint>
#include <span>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // The seeds are whole receiver logs: their first 16 KiB keep each run fast.
    size = std::min<std::size_t>(size, 16384);
    const std::span<const std::uint8_t> bytes(data, size);
    (void)parkbot::gnss::decodeNavPvt(bytes);
    (void)parkbot::gnss::decodeNavHpposllh(bytes);
    (void)parkbot::gnss::decodeNavRelposned(bytes);
    // Wrapped in a valid frame, so the assembler sees it as NAV-PVT / HPPOSLLH.
    if (size > 0) {
        const std::uint8_t id = (data[0] & 1) ? parkbot::gnss::kUbxNavPvt : parkbot::gnss::kUbxNavHpposllh;
        const std::string frame = parkbot::gnss::ubxFrame(parkbot::gnss::kUbxClassNav, id, bytes.subspan(1));
        (void)parkbot::gnss::decodeGnssStream(frame + frame);
    }
    (void)parkbot::gnss::decodeGnssStream(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
