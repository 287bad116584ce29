#pragma once
// The one link address form used everywhere (command line, settings, GUI):
//   udp://:14550            listen on UDP port 14550 (all interfaces), answer whoever talks
//   udp://HOST:PORT         send to HOST:PORT (and receive on the same socket)
//   tcp://HOST:PORT         TCP client;  tcp://:PORT  TCP server
//   serial:///dev/ttyUSB0?baud=57600   serial port, any baud (default 57600)
// Pure C++ (no Qt), so the core-side tools and tests can use it too.

#include <cstdint>
#include <string>

namespace parkbot::comms {

struct LinkUrl {
    enum class Scheme { Udp, Tcp, Serial };
    Scheme scheme = Scheme::Udp;
    std::string host;      ///< empty: listen (udp/tcp server)
    std::uint16_t port = 0;
    std::string device;    ///< serial device path
    std::uint32_t baud = 57600;

    bool listens() const { return scheme != Scheme::Serial && host.empty(); }
    std::string toString() const;

    /// Throws parkbot::Error with a message naming the offending part of text.
    static LinkUrl parse(const std::string& text);
};

} // namespace parkbot::comms
