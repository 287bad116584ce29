#pragma once
// STATUSTEXT longer than its 50-byte text field, the MAVLink 2 way: chunks that share a non-zero
// `id`, numbered by `chunk_seq`; every chunk but the last fills all 50 bytes, the last is shorter
// (zero-terminated; an empty last chunk follows a text that is a multiple of 50 bytes). A
// receiver that does not reassemble (QGroundControl does) shows the pieces. Pure functions over
// bytes, no Qt.

#include "parkbot/comms/mavlink/messages_system.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace parkbot::comms::mavlink {

/// The frames for one text (UTF-8 bytes, split at byte 50 even inside a character: receivers
/// join the bytes before decoding). A text of up to 50 bytes is one message with id 0.
std::vector<msg::Statustext> chunkStatusText(std::uint8_t severity, const std::string& text, std::uint16_t id);

/// Joins the chunks of long STATUSTEXTs as they arrive.
class StatusTextAssembler {
public:
    struct Text {
        std::uint8_t severity = 0;
        std::string text; ///< UTF-8; a lost chunk shows as "…" in its place
    };
    /// Feeds one STATUSTEXT received at now_s: the whole texts it completes (a single message at
    /// once; a chunked one at its last chunk), plus any chunked text left unfinished for longer
    /// than kStale_s (its last chunk lost), emitted as far as it came.
    std::vector<Text> add(const msg::Statustext& m, double now_s);

    static constexpr double kStale_s = 3.0;
    static constexpr std::size_t kMaxPending = 16; ///< texts being assembled at once, the oldest go first

private:
    struct Pending {
        std::uint8_t severity = 0;
        std::map<std::uint8_t, std::string> chunks;
        double first_s = 0;
    };
    static Text join(const Pending& p, int lastSeq);
    std::map<std::uint16_t, Pending> pending_;
};

} // namespace parkbot::comms::mavlink
