// libFuzzer target: the actuator bridge's line protocol (app/onboard/bridge_protocol.hpp).
// Bytes go through the decoder in two chunks (lines split across reads); every line it accepts
// must survive format -> decode unchanged, and no refusal may come without a reason.
#include "bridge_protocol.hpp"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    namespace br = parkbot::onboard::bridge;
    br::LineDecoder decoder;
    const std::size_t cut = size == 0 ? 0 : data[0] % (size + 1);
    for (const std::string_view part : {bytes.substr(0, cut), bytes.substr(cut)}) {
        for (const br::Decoded& d : decoder.feed(part)) {
            if (!d.ok()) {
                if (d.error.empty())
                    std::abort();
                continue;
            }
            const std::string wire = br::format(d.message);
            if (wire.size() > br::kMaxLineBytes + 2)
                std::abort();
            const br::Decoded again = br::decodeLine(std::string_view(wire).substr(0, wire.size() - 2));
            if (!again.ok() || br::format(again.message) != wire)
                std::abort();
        }
    }
    return 0;
}
