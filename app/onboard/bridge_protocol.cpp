#include "bridge_protocol.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <system_error>

namespace parkbot::onboard::bridge {

namespace {

constexpr char kHex[] = "0123456789ABCDEF";

/// Printable copy of a line for an error message.
std::string printable(std::string_view s)
{
    std::string out(s.substr(0, kMaxLineBytes + 8));
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E)
            c = '?';
    return out;
}

std::string safeText(std::string_view s)
{
    std::string out(s);
    for (char& c : out)
        if (c == '$' || c == '*' || static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E)
            c = '?';
    return out;
}

std::string fixed(double v, int decimals)
{
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    std::string s(buf, r.ptr);
    if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos)
        s.erase(0, 1); // "-0.000" -> "0.000": no signed zero on the wire
    return s;
}

std::vector<std::string_view> split(std::string_view body, std::size_t maxFields)
{
    std::vector<std::string_view> f;
    while (f.size() + 1 < maxFields) {
        const auto comma = body.find(',');
        if (comma == std::string_view::npos)
            break;
        f.push_back(body.substr(0, comma));
        body.remove_prefix(comma + 1);
    }
    f.push_back(body);
    return f;
}

/// Field parsing that records the first problem in *error.
struct Fields {
    std::vector<std::string_view> f;
    std::string error;

    bool count(std::string_view type, std::size_t n)
    {
        if (f.size() == n + 1)
            return true;
        error = std::string(type) + " needs " + std::to_string(n) + " field" + (n == 1 ? "" : "s") + ", got " +
                std::to_string(f.size() - 1);
        return false;
    }
    template <class T> T integer(std::size_t i, const char* name, long long lo, long long hi)
    {
        long long v = 0;
        const std::string_view s = f[i];
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || r.ec != std::errc{} || r.ptr != s.data() + s.size()) {
            fail(name, s, "is not an integer");
            return T{};
        }
        if (v < lo || v > hi) {
            fail(name, s, "is out of range " + std::to_string(lo) + ".." + std::to_string(hi));
            return T{};
        }
        return static_cast<T>(v);
    }
    double number(std::size_t i, const char* name, double limit)
    {
        double v = 0.0;
        const std::string_view s = f[i];
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || r.ec != std::errc{} || r.ptr != s.data() + s.size() || !std::isfinite(v)) {
            fail(name, s, "is not a number");
            return 0.0;
        }
        if (std::abs(v) > limit) {
            fail(name, s, "is beyond +-" + fixed(limit, 0));
            return 0.0;
        }
        return v;
    }
    double range(std::size_t i, const char* name, double lo, double hi)
    {
        const double v = number(i, name, HUGE_VAL);
        if (error.empty() && (v < lo || v > hi))
            fail(name, f[i], "is out of range " + fixed(lo, 0) + ".." + fixed(hi, 0));
        return v;
    }
    bool flag(std::size_t i, const char* name)
    {
        if (f[i] == "1")
            return true;
        if (f[i] != "0")
            fail(name, f[i], "is not 0 or 1");
        return false;
    }
    std::uint16_t id(std::size_t i) { return integer<std::uint16_t>(i, "id", 0, 65535); }
    void fail(const char* name, std::string_view value, const std::string& what)
    {
        if (error.empty())
            error = std::string(name) + " '" + printable(value) + "' " + what;
    }
};

bool isCode(std::string_view s)
{
    if (s.empty() || s.size() > 16)
        return false;
    for (char c : s)
        if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
            return false;
    return true;
}

std::optional<Message> parseBody(std::string_view body, std::string* error)
{
    const std::string_view type = body.substr(0, body.find(','));
    // Free text goes last and may hold commas: split no further than the fixed fields.
    const std::size_t maxFields = type == "RAKR" ? 4 : type == "FLT" ? 3 : 16;
    Fields p{split(body, maxFields), {}};
    std::optional<Message> m;
    if (type == "DRV") {
        if (p.count(type, 3))
            m = Drive{p.integer<std::uint16_t>(1, "seq", 0, 65535), p.number(2, "speed_mps", 5.0),
                      p.number(3, "yawRate_radps", 10.0)};
    } else if (type == "RAKE") {
        if (p.count(type, 1))
            m = RakeStart{p.id(1)};
    } else if (type == "BRSH") {
        if (p.count(type, 2))
            m = Brush{p.id(1), p.flag(2, "on")};
    } else if (type == "ESTP") {
        if (p.count(type, 2))
            m = EStop{p.id(1), p.flag(2, "engaged")};
    } else if (type == "PING") {
        if (p.count(type, 1))
            m = Ping{p.id(1)};
    } else if (type == "PONG") {
        if (p.count(type, 1))
            m = Pong{p.id(1)};
    } else if (type == "ACK") {
        if (p.count(type, 2)) {
            if (!isCode(p.f[1]))
                p.fail("type", p.f[1], "is not a message type");
            m = Ack{std::string(p.f[1]), p.id(2)};
        }
    } else if (type == "ODO") {
        if (p.count(type, 3))
            m = Odometry{p.integer<std::uint32_t>(1, "t_ms", 0, 4294967295LL),
                         p.integer<std::int32_t>(2, "left_mm", -2147483648LL, 2147483647LL),
                         p.integer<std::int32_t>(3, "right_mm", -2147483648LL, 2147483647LL)};
    } else if (type == "GYR") {
        if (p.count(type, 2))
            m = Gyro{p.integer<std::uint32_t>(1, "t_ms", 0, 4294967295LL), p.number(2, "yawRate_radps", 35.0)};
    } else if (type == "BAT") {
        if (p.count(type, 2))
            m = Battery{p.range(1, "voltage_V", 0, 100), p.range(2, "percent", 0, 100)};
    } else if (type == "RAKR") {
        if (p.count(type, 3))
            m = RakeResult{p.id(1), p.flag(2, "success"), std::string(p.f[3])};
    } else if (type == "BTN") {
        if (p.count(type, 1))
            m = EStopButton{p.id(1)};
    } else if (type == "FLT") {
        if (p.count(type, 2)) {
            if (!isCode(p.f[1]))
                p.fail("code", p.f[1], "is not a fault code (A-Z, 0-9, _; 1 to 16)");
            m = Fault{std::string(p.f[1]), std::string(p.f[2])};
        }
    } else {
        p.error = "unknown message type '" + printable(type) + "'";
    }
    if (!p.error.empty()) {
        *error = p.error;
        return std::nullopt;
    }
    return m;
}

std::string body(const Message& m)
{
    struct Visitor {
        std::string operator()(const Drive& d) const
        {
            return "DRV," + std::to_string(d.seq) + ',' + fixed(d.speed_mps, 3) + ',' + fixed(d.yawRate_radps, 4);
        }
        std::string operator()(const RakeStart& r) const { return "RAKE," + std::to_string(r.id); }
        std::string operator()(const Brush& b) const { return "BRSH," + std::to_string(b.id) + (b.on ? ",1" : ",0"); }
        std::string operator()(const EStop& e) const { return "ESTP," + std::to_string(e.id) + (e.engaged ? ",1" : ",0"); }
        std::string operator()(const Ping& p) const { return "PING," + std::to_string(p.id); }
        std::string operator()(const Pong& p) const { return "PONG," + std::to_string(p.id); }
        std::string operator()(const Ack& a) const { return "ACK," + a.type + ',' + std::to_string(a.id); }
        std::string operator()(const Odometry& o) const
        {
            return "ODO," + std::to_string(o.t_ms) + ',' + std::to_string(o.left_mm) + ',' + std::to_string(o.right_mm);
        }
        std::string operator()(const Gyro& g) const
        {
            return "GYR," + std::to_string(g.t_ms) + ',' + fixed(g.yawRate_radps, 5);
        }
        std::string operator()(const Battery& b) const
        {
            return "BAT," + fixed(b.voltage_V, 2) + ',' + fixed(b.percent, 1);
        }
        std::string operator()(const RakeResult& r) const
        {
            return "RAKR," + std::to_string(r.id) + (r.success ? ",1," : ",0,") + safeText(r.detail);
        }
        std::string operator()(const EStopButton& b) const { return "BTN," + std::to_string(b.id); }
        std::string operator()(const Fault& f) const { return "FLT," + f.code + ',' + safeText(f.text); }
    };
    return std::visit(Visitor{}, m);
}

} // namespace

std::uint8_t checksum(std::string_view s)
{
    std::uint8_t x = 0;
    for (char c : s)
        x ^= static_cast<std::uint8_t>(c);
    return x;
}

std::string_view typeName(const Message& m)
{
    static constexpr std::string_view names[] = {"DRV", "RAKE", "BRSH", "ESTP", "PING", "ACK", "ODO",
                                                 "GYR", "BAT",  "RAKR", "BTN",  "FLT",  "PONG"};
    return names[m.index()];
}

std::string format(const Message& m)
{
    std::string b = body(m);
    if (b.size() > kMaxLineBytes - 4) // '$' + "*hh"
        b.resize(kMaxLineBytes - 4);   // only free text can be this long: cut its end
    const std::uint8_t c = checksum(b);
    return '$' + b + '*' + kHex[c >> 4] + kHex[c & 0x0F] + "\r\n";
}

Decoded decodeLine(std::string_view line)
{
    Decoded d;
    const auto refuse = [&](const std::string& why, Decoded::Refusal kind = Decoded::Refusal::Checksum) {
        d.error = "'" + printable(line) + "': " + why;
        d.refusal = kind;
        return d;
    };
    if (line.empty() || line.front() != '$')
        return refuse("does not start with '$'");
    const auto star = line.rfind('*');
    if (star == std::string_view::npos || star + 3 != line.size())
        return refuse("no checksum (a line ends in *hh)");
    const auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9')
            return c - '0';
        if (c >= 'A' && c <= 'F')
            return c - 'A' + 10;
        if (c >= 'a' && c <= 'f')
            return c - 'a' + 10;
        return -1;
    };
    const int hi = hex(line[star + 1]), lo = hex(line[star + 2]);
    if (hi < 0 || lo < 0)
        return refuse("checksum is not two hex digits");
    const std::string_view b = line.substr(1, star - 1);
    const std::uint8_t computed = checksum(b);
    if (computed != hi * 16 + lo)
        return refuse(std::string("checksum ") + line[star + 1] + line[star + 2] + ", computed " + kHex[computed >> 4] +
                      kHex[computed & 0x0F]);
    std::string why;
    if (auto m = parseBody(b, &why)) {
        d.message = std::move(*m);
        return d;
    }
    return refuse(why, Decoded::Refusal::Content);
}

std::vector<Decoded> LineDecoder::feed(std::string_view bytes)
{
    std::vector<Decoded> out;
    for (char c : bytes) {
        if (c == '$') {
            if (inLine_ && !line_.empty() && !dropping_) {
                ++stats_.checksumErrors;
                Decoded d;
                d.error = "'" + printable(line_) + "': cut short by the next '$'";
                d.refusal = Decoded::Refusal::Checksum;
                out.push_back(std::move(d));
            }
            line_.assign(1, c);
            inLine_ = true;
            dropping_ = false;
            continue;
        }
        if (!inLine_) {
            if (c != '\r' && c != '\n')
                ++stats_.noiseBytes;
            continue;
        }
        if (c == '\n') {
            endLine(out);
            continue;
        }
        if (dropping_)
            continue;
        if (c == '\r')
            continue; // CR LF or LF alone; a CR inside a line is dropped as line noise
        if (line_.size() >= kMaxLineBytes) {
            ++stats_.overlong;
            Decoded d;
            d.refusal = Decoded::Refusal::Overlong;
            d.error = "'" + printable(line_.substr(0, 24)) + "...': longer than " + std::to_string(kMaxLineBytes) +
                      " bytes, dropped";
            out.push_back(std::move(d));
            dropping_ = true;
            line_.clear();
            continue;
        }
        line_.push_back(c);
    }
    return out;
}

void LineDecoder::endLine(std::vector<Decoded>& out)
{
    const bool wasDropping = dropping_;
    inLine_ = false;
    dropping_ = false;
    if (wasDropping)
        return;
    Decoded d = decodeLine(line_);
    line_.clear();
    if (d.ok())
        ++stats_.lines;
    else if (d.refusal == Decoded::Refusal::Checksum)
        ++stats_.checksumErrors;
    else
        ++stats_.malformed;
    out.push_back(std::move(d));
}

} // namespace parkbot::onboard::bridge
