// libFuzzer target: the MAVLink byte-stream parser and tlog reader on arbitrary bytes, fed
// in fuzzer-chosen chunks. Must never crash, hang or read out of bounds, and must keep its
// promises: the buffer stays capped, counters match what was delivered, a known id is never
// delivered unchecked, every delivered frame re-serialises to bytes that parse back to the
// same frame, and chunking does not change what is found.
#include "parkbot/comms/mavlink/parser.hpp"
#include "parkbot/comms/mavlink/registry.hpp"
#include "parkbot/comms/mavlink/tlog.hpp"

#include <cstdlib>

using namespace parkbot::comms::mavlink;

namespace {

void check(bool ok)
{
    if (!ok)
        std::abort();
}

void checkFrame(const Parser::Parsed& p)
{
    check(p.known == (findMessageInfo(p.frame.msgid) != nullptr)); // unknown ids only raw
    if (p.known)
        withMessageType(p.frame.msgid, [&](auto m) {
            using M = decltype(m);
            volatile auto decoded = unpackPayload<M>(p.frame.payload.data(), p.frame.payload.size());
            (void)decoded;
        });
    const std::vector<std::uint8_t> bytes = serialize(p.frame);
    const FrameAt again = frameAt(bytes.data(), bytes.size());
    check(again.length == bytes.size());
    check(again.status == (p.known ? FrameStatus::Ok : FrameStatus::Unknown));
    check(serialize(again.frame) == bytes);
}

std::vector<std::vector<std::uint8_t>> parse(const std::uint8_t* data, std::size_t size, std::size_t chunk, Parser& parser)
{
    std::vector<std::vector<std::uint8_t>> frames;
    const auto sink = [&](Parser::Parsed&& p) {
        checkFrame(p);
        frames.push_back(serialize(p.frame));
    };
    for (std::size_t i = 0; i < size; i += chunk) {
        parser.feed(data + i, std::min(chunk, size - i), sink);
        check(parser.pending() <= 2 * kMaxFrameLength);
    }
    parser.flush(sink);
    check(parser.pending() == 0);
    check(frames.size() == parser.stats().frames);
    return frames;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0)
        return 0;
    const std::size_t chunk = 1 + data[0] % 64;
    Parser chunked;
    Parser whole;
    const auto a = parse(data + 1, size - 1, chunk, chunked);
    const auto b = parse(data + 1, size - 1, size, whole);
    check(a == b);
    const TlogContents t = parseTlog(std::vector<std::uint8_t>(data, data + size));
    check(t.records.size() == t.stats.frames);
    for (const TlogRecord& r : t.records)
        checkFrame(r.parsed);
    return 0;
}
