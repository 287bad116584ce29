#include "parkbot/comms/gnss/ntrip_protocol.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace parkbot::gnss {
namespace {

std::string lower(std::string_view s)
{
    std::string o(s);
    std::transform(o.begin(), o.end(), o.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return o;
}

// Also strips '\n': a GGA from makeGga() ends with CRLF, and as the Ntrip-GGA header its LF
// would end the request early (regressionNtripGgaHeaderKeepsRequestWhole).
bool blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && blank(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && blank(s.back()))
        s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> split(std::string_view s, char sep)
{
    std::vector<std::string_view> out;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= s.size(); ++i)
        if (i == s.size() || s[i] == sep) {
            out.push_back(s.substr(start, i - start));
            start = i + 1;
        }
    return out;
}

std::optional<double> number(std::string_view s)
{
    s = trim(s);
    double v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size())
        return std::nullopt;
    return v;
}

std::optional<int> integer(std::string_view s)
{
    s = trim(s);
    int v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size())
        return std::nullopt;
    return v;
}

} // namespace

std::string base64(std::string_view in)
{
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned v = static_cast<unsigned char>(in[i]) << 16 | static_cast<unsigned char>(in[i + 1]) << 8 |
            static_cast<unsigned char>(in[i + 2]);
        out += k[v >> 18 & 63];
        out += k[v >> 12 & 63];
        out += k[v >> 6 & 63];
        out += k[v & 63];
    }
    if (i + 1 == in.size()) {
        const unsigned v = static_cast<unsigned char>(in[i]) << 16;
        out += k[v >> 18 & 63];
        out += k[v >> 12 & 63];
        out += "==";
    } else if (i + 2 == in.size()) {
        const unsigned v = static_cast<unsigned char>(in[i]) << 16 | static_cast<unsigned char>(in[i + 1]) << 8;
        out += k[v >> 18 & 63];
        out += k[v >> 12 & 63];
        out += k[v >> 6 & 63];
        out += '=';
    }
    return out;
}

std::string buildNtripRequest(const NtripRequest& r)
{
    std::string req = "GET /" + r.mountpoint + (r.version >= 2 ? " HTTP/1.1\r\n" : " HTTP/1.0\r\n");
    if (r.version >= 2) {
        req += "Host: " + r.host + ":" + std::to_string(r.port) + "\r\n";
        req += "Ntrip-Version: Ntrip/2.0\r\n";
    }
    req += "User-Agent: " + r.user_agent + "\r\n";
    if (!r.user.empty() || !r.password.empty())
        req += "Authorization: Basic " + base64(r.user + ":" + r.password) + "\r\n";
    if (r.version >= 2 && !r.gga.empty()) {
        std::string g(trim(r.gga));
        req += "Ntrip-GGA: " + g + "\r\n";
    }
    req += "Accept: */*\r\nConnection: close\r\n\r\n";
    return req;
}

namespace {

std::string percentDecode(std::string_view s, std::string_view url)
{
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '%') {
            out += s[i];
            continue;
        }
        unsigned v = 0;
        auto [p, ec] = std::from_chars(s.data() + i + 1, s.data() + std::min(s.size(), i + 3), v, 16);
        if (i + 2 >= s.size() || ec != std::errc() || p != s.data() + i + 3)
            throw Error("NTRIP URL '" + std::string(url) + "': bad %-escape at '" + std::string(s.substr(i, 3)) + "'");
        out += static_cast<char>(v);
        i += 2;
    }
    return out;
}

} // namespace

NtripRequest parseNtripUrl(std::string_view url)
{
    NtripRequest r;
    std::string_view rest = url;
    for (std::string_view scheme : {"ntrip://", "http://"})
        if (rest.substr(0, scheme.size()) == scheme) {
            rest.remove_prefix(scheme.size());
            break;
        }
    if (rest.size() == url.size())
        throw Error("NTRIP URL '" + std::string(url) + "': expected ntrip://[USER:PASSWORD@]HOST[:PORT]/MOUNTPOINT");
    const auto slash = rest.find('/');
    std::string_view authority = rest.substr(0, slash);
    if (slash != std::string_view::npos)
        r.mountpoint = std::string(rest.substr(slash + 1));
    if (const auto at = authority.rfind('@'); at != std::string_view::npos) {
        const std::string_view cred = authority.substr(0, at);
        const auto colon = cred.find(':');
        r.user = percentDecode(cred.substr(0, colon), url);
        if (colon != std::string_view::npos)
            r.password = percentDecode(cred.substr(colon + 1), url);
        authority.remove_prefix(at + 1);
    }
    const auto colon = authority.rfind(':');
    r.host = std::string(authority.substr(0, colon));
    if (colon != std::string_view::npos) {
        const auto port = integer(authority.substr(colon + 1));
        if (!port || *port < 1 || *port > 65535)
            throw Error("NTRIP URL '" + std::string(url) + "': bad port '" + std::string(authority.substr(colon + 1)) + "'");
        r.port = static_cast<std::uint16_t>(*port);
    }
    if (r.host.empty())
        throw Error("NTRIP URL '" + std::string(url) + "': no host");
    if (r.mountpoint.find_first_of("/ ?#") != std::string::npos)
        throw Error("NTRIP URL '" + std::string(url) + "': bad mountpoint '" + r.mountpoint + "'");
    return r;
}

NtripReply parseNtripReply(std::string_view bytes)
{
    NtripReply r;
    const auto firstEnd = bytes.find('\n');
    if (firstEnd == std::string_view::npos) {
        if (bytes.size() > 4096) {
            r.kind = NtripReplyKind::Error;
            r.message = "caster reply has no status line in its first 4096 bytes";
        }
        return r;
    }
    r.status_line = std::string(trim(bytes.substr(0, firstEnd)));
    const std::string_view line = r.status_line;
    // v1 stream: "ICY 200 OK" then the data right away (some casters add one empty line).
    if (line.rfind("ICY 200", 0) == 0) {
        r.kind = NtripReplyKind::Stream;
        r.status = 200;
        r.header_bytes = firstEnd + 1;
        if (bytes.substr(r.header_bytes, 2) == "\r\n")
            r.header_bytes += 2;
        else if (bytes.substr(r.header_bytes, 1) == "\n")
            r.header_bytes += 1;
        r.message = "stream accepted (NTRIP v1)";
        return r;
    }
    // Everything else has a header block ending with an empty line.
    std::size_t end = bytes.find("\r\n\r\n");
    std::size_t endLen = 4;
    const std::size_t lf = bytes.find("\n\n");
    if (lf != std::string_view::npos && (end == std::string_view::npos || lf < end)) {
        end = lf;
        endLen = 2;
    }
    if (end == std::string_view::npos) {
        if (bytes.size() > 16384) {
            r.kind = NtripReplyKind::Error;
            r.message = "caster reply header does not end within 16384 bytes";
        } else if (line.find("401") != std::string_view::npos && line.rfind("HTTP/", 0) == 0) {
            // str2str answers a wrong password with the status line alone and closes.
            r.kind = NtripReplyKind::Unauthorized;
            r.status = 401;
            r.header_bytes = firstEnd + 1;
            r.message = "caster refused the user name or password (401 Unauthorized)";
        }
        return r;
    }
    r.header_bytes = end + endLen;
    for (std::string_view h : split(bytes.substr(firstEnd + 1, end - firstEnd - 1), '\n')) {
        h = trim(h);
        const auto colon = h.find(':');
        if (colon != std::string_view::npos)
            r.headers[lower(trim(h.substr(0, colon)))] = std::string(trim(h.substr(colon + 1)));
    }
    if (auto it = r.headers.find("transfer-encoding"); it != r.headers.end())
        r.chunked = lower(it->second).find("chunked") != std::string::npos;
    if (auto it = r.headers.find("content-length"); it != r.headers.end())
        if (auto n = integer(it->second); n && *n >= 0)
            r.content_length = static_cast<std::size_t>(*n);
    if (line.rfind("SOURCETABLE 200", 0) == 0) {
        r.kind = NtripReplyKind::SourceTable;
        r.status = 200;
        r.message = "caster sent its source table";
        return r;
    }
    if (line.rfind("HTTP/", 0) != 0) {
        r.kind = NtripReplyKind::Error;
        r.message = "caster reply is not HTTP or NTRIP: '" + std::string(line.substr(0, 80)) + "'";
        return r;
    }
    const auto parts = split(line, ' ');
    r.status = parts.size() > 1 ? integer(parts[1]).value_or(0) : 0;
    const std::string type = r.headers.count("content-type") ? lower(r.headers["content-type"]) : std::string();
    if (r.status == 200) {
        r.kind = type.find("sourcetable") != std::string::npos ? NtripReplyKind::SourceTable : NtripReplyKind::Stream;
        r.message = r.kind == NtripReplyKind::Stream ? "stream accepted (NTRIP v2)" : "caster sent its source table";
    } else if (r.status == 401) {
        r.kind = NtripReplyKind::Unauthorized;
        r.message = "caster refused the user name or password (401 Unauthorized)";
    } else if (r.status == 404) {
        r.kind = NtripReplyKind::NotFound;
        r.message = "caster does not know this mountpoint (404 Not Found)";
    } else {
        r.kind = NtripReplyKind::Error;
        r.message = "caster answered '" + r.status_line + "'";
    }
    return r;
}

bool ChunkedDecoder::feed(std::string_view in, std::string& out)
{
    std::size_t i = 0;
    while (i < in.size()) {
        switch (state_) {
        case State::Size:
        case State::Trailer: {
            const char c = in[i++];
            if (c != '\n') {
                if (line_.size() > 256) {
                    state_ = State::Broken;
                    error_ = "chunk size line longer than 256 bytes";
                    return false;
                }
                line_ += c;
                break;
            }
            const std::string_view l = trim(line_);
            if (state_ == State::Trailer) {
                if (l.empty())
                    state_ = State::Done;
                line_.clear();
                break;
            }
            const std::string_view hex = l.substr(0, l.find(';'));
            std::size_t n = 0;
            auto [p, ec] = std::from_chars(hex.data(), hex.data() + hex.size(), n, 16);
            if (hex.empty() || ec != std::errc() || p != hex.data() + hex.size()) {
                state_ = State::Broken;
                error_ = "bad chunk size '" + std::string(l.substr(0, 32)) + "'";
                return false;
            }
            line_.clear();
            remaining_ = n;
            state_ = n == 0 ? State::Trailer : State::Data;
            break;
        }
        case State::Data: {
            const std::size_t n = std::min(remaining_, in.size() - i);
            out.append(in.data() + i, n);
            i += n;
            remaining_ -= n;
            if (remaining_ == 0)
                state_ = State::DataEnd;
            break;
        }
        case State::DataEnd: {
            const char c = in[i++];
            if (c == '\n')
                state_ = State::Size;
            else if (c != '\r') {
                state_ = State::Broken;
                error_ = "chunk not followed by CRLF";
                return false;
            }
            break;
        }
        case State::Done:
            return true; // anything after the last chunk is ignored
        case State::Broken:
            return false;
        }
    }
    return state_ != State::Broken;
}

const SourceTableStream* SourceTable::find(std::string_view mountpoint) const
{
    for (const auto& s : streams)
        if (s.mountpoint == mountpoint)
            return &s;
    return nullptr;
}

SourceTable parseSourceTable(std::string_view text)
{
    SourceTable t;
    std::size_t lineNo = 0;
    for (std::string_view line : split(text, '\n')) {
        ++lineNo;
        line = trim(line);
        if (line.empty())
            continue;
        if (line == "ENDSOURCETABLE") {
            t.complete = true;
            break;
        }
        const auto f = split(line, ';');
        auto at = [&](std::size_t i) { return i < f.size() ? std::string(trim(f[i])) : std::string(); };
        if (f[0] == "STR") {
            if (f.size() < 2 || at(1).empty()) {
                t.problems.push_back("line " + std::to_string(lineNo) + ": STR without a mountpoint");
                continue;
            }
            SourceTableStream s;
            s.mountpoint = at(1);
            s.identifier = at(2);
            s.format = at(3);
            s.format_details = at(4);
            s.carrier = integer(at(5)).value_or(0);
            s.nav_system = at(6);
            s.network = at(7);
            s.country = at(8);
            s.lat_deg = number(at(9));
            s.lon_deg = number(at(10));
            s.nmea_required = at(11) == "1";
            s.solution = integer(at(12)).value_or(0);
            s.generator = at(13);
            s.compression = at(14);
            s.authentication = at(15);
            s.fee = at(16);
            s.bitrate = integer(at(17));
            t.streams.push_back(std::move(s));
        } else if (f[0] == "CAS") {
            SourceTableCaster c;
            c.host = at(1);
            c.port = static_cast<std::uint16_t>(integer(at(2)).value_or(0));
            c.identifier = at(3);
            c.operator_name = at(4);
            c.country = at(6);
            c.lat_deg = number(at(7));
            c.lon_deg = number(at(8));
            t.casters.push_back(std::move(c));
        } else if (f[0] == "NET") {
            t.networks.push_back(at(1));
        } else {
            t.problems.push_back("line " + std::to_string(lineNo) + ": unknown record '" + std::string(f[0].substr(0, 16)) + "'");
        }
    }
    return t;
}

} // namespace parkbot::gnss
