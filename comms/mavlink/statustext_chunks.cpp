#include "parkbot/comms/mavlink/statustext_chunks.hpp"

#include <algorithm>
#include <cstring>

namespace parkbot::comms::mavlink {

namespace {
constexpr std::size_t kField = 50; // STATUSTEXT's text field, bytes

std::string textOf(const msg::Statustext& m)
{
    const std::size_t n = static_cast<std::size_t>(std::find(m.text.begin(), m.text.end(), '\0') - m.text.begin());
    return std::string(m.text.data(), n);
}
} // namespace

std::vector<msg::Statustext> chunkStatusText(std::uint8_t severity, const std::string& text, std::uint16_t id)
{
    std::vector<msg::Statustext> out;
    const auto piece = [&](std::size_t from, std::size_t n, std::uint16_t chunkId, std::uint8_t seq) {
        msg::Statustext m;
        m.severity = severity;
        m.id = chunkId;
        m.chunk_seq = seq;
        std::memcpy(m.text.data(), text.data() + from, n);
        out.push_back(m);
    };
    if (text.size() <= kField) {
        piece(0, text.size(), 0, 0);
        return out;
    }
    // 255 chunks of 50 bytes at most (chunk_seq is one byte): longer texts are cut there.
    const std::size_t length = std::min(text.size(), kField * 255 - 1);
    std::uint8_t seq = 0;
    std::size_t at = 0;
    for (; at + kField <= length; at += kField)
        piece(at, kField, id, seq++);
    piece(at, length - at, id, seq); // shorter than 50 (possibly empty): the end
    return out;
}

StatusTextAssembler::Text StatusTextAssembler::join(const Pending& p, int lastSeq)
{
    Text t;
    t.severity = p.severity;
    for (int s = 0; s <= lastSeq; ++s) {
        const auto it = p.chunks.find(static_cast<std::uint8_t>(s));
        t.text += it != p.chunks.end() ? it->second : std::string("\u2026");
    }
    return t;
}

std::vector<StatusTextAssembler::Text> StatusTextAssembler::add(const msg::Statustext& m, double now_s)
{
    std::vector<Text> done;
    for (auto it = pending_.begin(); it != pending_.end();) {
        if (now_s - it->second.first_s > kStale_s) {
            done.push_back(join(it->second, it->second.chunks.rbegin()->first));
            done.back().text += "\u2026";
            it = pending_.erase(it);
        } else {
            ++it;
        }
    }
    const std::string text = textOf(m);
    if (m.id == 0) {
        done.push_back({m.severity, text});
        return done;
    }
    auto [it, fresh] = pending_.try_emplace(m.id);
    if (fresh) {
        it->second.severity = m.severity;
        it->second.first_s = now_s;
        if (pending_.size() > kMaxPending) { // many texts cut short at once: the oldest goes
            auto oldest = std::min_element(pending_.begin(), pending_.end(),
                                           [](const auto& a, const auto& b) { return a.second.first_s < b.second.first_s; });
            if (oldest != it)
                pending_.erase(oldest);
        }
    }
    it->second.chunks[m.chunk_seq] = text;
    if (text.size() < kField) { // the last chunk
        done.push_back(join(it->second, m.chunk_seq));
        pending_.erase(it);
    }
    return done;
}

} // namespace parkbot::comms::mavlink
