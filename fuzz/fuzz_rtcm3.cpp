// libFuzzer target: RTCM 3 framing, fields, station positions and the diagnostics, and the
// NTRIP layer the corrections arrive through (reply header, chunked transfer, source table).
#include "parkbot/comms/gnss/ntrip_protocol.hpp"
#include "parkbot/comms/gnss/rtcm2.hpp"
#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/comms/gnss/rtcm_diagnostics.hpp"
#include "parkbot/comms/gnss/rtcm_fragments.hpp"

#include <algorithm>
#include <cstdint>
#include <span>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // The seeds are whole receiver logs: their first 16 KiB keep each run fast.
    size = std::min<std::size_t>(size, 16384);
    const std::span<const std::uint8_t> bytes(data, size);
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    (void)parkbot::gnss::rtcm3MessageType(bytes);
    (void)parkbot::gnss::rtcm3StationId(bytes);
    (void)parkbot::gnss::decodeStationPosition(bytes);
    (void)parkbot::gnss::countRtcm3(text);
    parkbot::gnss::RtcmDiagnostics d;
    d.setRobotPosition(45.0, 7.6, 300.0);
    d.addBytes(text, 1.0);
    (void)d.warning(2.0);
    (void)d.bytesPerSecond(2.0);
    if (size <= parkbot::gnss::kRtcm3MaxPayload) {
        const std::string frame = parkbot::gnss::rtcm3Frame(bytes);
        d.addBytes(frame, 3.0);
        (void)d.baselineM();
    }
    // GPS_RTCM_DATA fragments: any packet sequence must reassemble or be rejected, never crash.
    parkbot::gnss::RtcmReassembler r;
    std::size_t pos = 0;
    while (pos + 2 <= size) {
        const std::uint8_t flags = data[pos];
        const std::size_t len = std::min<std::size_t>(data[pos + 1] % 181, size - pos - 2);
        (void)r.add(flags, bytes.subspan(pos + 2, len));
        pos += 2 + len;
    }
    // RTCM 2 (older mountpoints): bit-serial synchronisation over any bytes.
    parkbot::gnss::Rtcm2Framer rtcm2;
    (void)rtcm2.feed(bytes);
    // The same bytes as a caster's reply: header, then the body chunked and as a source table.
    const parkbot::gnss::NtripReply reply = parkbot::gnss::parseNtripReply(text);
    const std::string_view body = text.substr(std::min(reply.header_bytes, text.size()));
    parkbot::gnss::ChunkedDecoder chunked;
    std::string decoded;
    for (std::size_t i = 0; i < body.size(); i += 97)
        if (!chunked.feed(body.substr(i, 97), decoded))
            break;
    (void)parkbot::gnss::parseSourceTable(body);
    return 0;
}
