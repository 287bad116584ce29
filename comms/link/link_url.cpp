#include "parkbot/comms/link_url.hpp"

#include "parkbot/core/error.hpp"

#include <charconv>

namespace parkbot::comms {
namespace {

std::uint32_t parseNumber(const std::string& text, const std::string& what, const std::string& url,
                          std::uint32_t min, std::uint32_t max)
{
    std::uint32_t value = 0;
    const auto* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || value < min || value > max)
        throw Error("link '" + url + "': " + what + " '" + text + "' is not a number from " + std::to_string(min)
                    + " to " + std::to_string(max));
    return value;
}

} // namespace

LinkUrl LinkUrl::parse(const std::string& text)
{
    const auto sep = text.find("://");
    if (sep == std::string::npos)
        throw Error("link '" + text + "': expected udp://HOST:PORT, udp://:PORT, tcp://HOST:PORT or serial:///DEVICE?baud=N");
    const std::string scheme = text.substr(0, sep);
    const std::string rest = text.substr(sep + 3);
    LinkUrl url;
    if (scheme == "serial") {
        url.scheme = Scheme::Serial;
        const auto q = rest.find('?');
        url.device = rest.substr(0, q);
        if (url.device.empty())
            throw Error("link '" + text + "': serial link needs a device, e.g. serial:///dev/ttyUSB0?baud=57600");
        if (q != std::string::npos) {
            const std::string query = rest.substr(q + 1);
            if (query.rfind("baud=", 0) != 0)
                throw Error("link '" + text + "': unknown serial option '" + query + "' (only baud=N)");
            url.baud = parseNumber(query.substr(5), "baud rate", text, 300, 12000000);
        }
        return url;
    }
    if (scheme == "udp")
        url.scheme = Scheme::Udp;
    else if (scheme == "tcp")
        url.scheme = Scheme::Tcp;
    else
        throw Error("link '" + text + "': unknown scheme '" + scheme + "' (udp, tcp or serial)");
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos)
        throw Error("link '" + text + "': missing port, e.g. " + scheme + "://:14550");
    url.host = rest.substr(0, colon);
    if (url.host.size() >= 2 && url.host.front() == '[' && url.host.back() == ']')
        url.host = url.host.substr(1, url.host.size() - 2);
    url.port = static_cast<std::uint16_t>(parseNumber(rest.substr(colon + 1), "port", text, 1, 65535));
    return url;
}

std::string LinkUrl::toString() const
{
    switch (scheme) {
    case Scheme::Serial:
        return "serial://" + device + "?baud=" + std::to_string(baud);
    case Scheme::Udp:
        return "udp://" + host + ":" + std::to_string(port);
    case Scheme::Tcp:
        return "tcp://" + host + ":" + std::to_string(port);
    }
    return {};
}

} // namespace parkbot::comms
