#pragma once
// NTRIP (v1 and v2) as pure functions: the request, the caster's reply header, HTTP chunked
// transfer decoding and the source table (no Qt, no sockets).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace parkbot::gnss {

std::string base64(std::string_view bytes);

struct NtripRequest {
    std::string host;
    std::uint16_t port = 2101;
    std::string mountpoint;   ///< without the leading '/'; empty asks for the source table
    std::string user, password;
    int version = 2;          ///< 1: "GET /M HTTP/1.0"; 2: HTTP/1.1 + "Ntrip-Version: Ntrip/2.0"
    std::string gga;          ///< v2: sent as the Ntrip-GGA header when not empty
    std::string user_agent = "NTRIP Parkbot/0.1";
};
std::string buildNtripRequest(const NtripRequest& r);

/// Parses "ntrip://[USER[:PASSWORD]@]HOST[:PORT][/MOUNTPOINT]" (also http://; port 2101 by
/// default; %XX escapes in user and password). Throws parkbot::Error naming the bad part.
NtripRequest parseNtripUrl(std::string_view url);

enum class NtripReplyKind {
    Incomplete,   ///< the header has not ended yet
    Stream,       ///< "ICY 200 OK" (v1) or "HTTP/1.x 200" (v2): correction data follows
    SourceTable,  ///< "SOURCETABLE 200 OK" (v1) or a v2 200 with Content-Type gnss/sourcetable
    Unauthorized, ///< 401
    NotFound,     ///< 404
    Error,        ///< any other status, or something that is not HTTP/NTRIP
};

struct NtripReply {
    NtripReplyKind kind = NtripReplyKind::Incomplete;
    int status = 0;
    std::string status_line;
    std::map<std::string, std::string> headers; ///< names lower-cased
    std::size_t header_bytes = 0;               ///< where the body starts
    bool chunked = false;
    std::optional<std::size_t> content_length;
    std::string message; ///< human-readable: what the caster said
};

/// Parses the start of a caster's reply. "ICY 200 OK" replies from v1 casters may end their
/// header with a single CRLF; the body starts right after it.
NtripReply parseNtripReply(std::string_view bytes);

/// HTTP/1.1 chunked transfer decoding, incremental.
class ChunkedDecoder {
public:
    /// Appends decoded body bytes of input to out; false once the framing is broken (see error()).
    bool feed(std::string_view input, std::string& out);
    bool finished() const { return state_ == State::Done; }
    const std::string& error() const { return error_; }

private:
    enum class State { Size, Data, DataEnd, Trailer, Done, Broken };
    State state_ = State::Size;
    std::string line_;
    std::size_t remaining_ = 0;
    std::string error_;
};

struct SourceTableStream {
    std::string mountpoint, identifier, format, format_details;
    int carrier = 0;
    std::string nav_system, network, country;
    std::optional<double> lat_deg, lon_deg;
    bool nmea_required = false; ///< the caster wants the rover's GGA
    int solution = 0;           ///< 0 single base, 1 network
    std::string generator, compression, authentication, fee;
    std::optional<int> bitrate;
};
struct SourceTableCaster {
    std::string host, identifier, operator_name, country;
    std::uint16_t port = 0;
    std::optional<double> lat_deg, lon_deg;
};
struct SourceTable {
    std::vector<SourceTableStream> streams;
    std::vector<SourceTableCaster> casters;
    std::vector<std::string> networks;
    bool complete = false;            ///< ENDSOURCETABLE seen
    std::vector<std::string> problems; ///< lines that could not be read, with their line number
    const SourceTableStream* find(std::string_view mountpoint) const;
};
/// Parses source-table lines (the body after the header; CRLF or LF line ends).
SourceTable parseSourceTable(std::string_view text);

} // namespace parkbot::gnss
